// The region a step passes through (swept_volume.hpp): the boxes hold every pose of every moving
// piece over the step, and the separating-axis test tells boxes apart exactly.
#include <gtest/gtest.h>

#include <variant>

#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/swept_volume.hpp"
#include "rubicon/engine/units.hpp"
#include "test_support.hpp"

using namespace rubicon;
using engine::OrientedBox;

namespace {

OrientedBox obb(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Matrix3d& axes = Eigen::Matrix3d::Identity()) {
    return OrientedBox{centre, axes, half};
}

Eigen::Matrix3d about(const Eigen::Vector3d& axis, double degrees) {
    return Eigen::AngleAxisd(degrees * units::degree, axis.normalized()).toRotationMatrix();
}

bool inside(const OrientedBox& box, const Eigen::Vector3d& p) {
    const Eigen::Vector3d local = box.axes.transpose() * (p - box.centre);
    return (local.cwiseAbs() - box.halfExtents).maxCoeff() <= 1e-9;
}

// The corners of a shape's bounding box in its own frame.
std::vector<Eigen::Vector3d> corners(const engine::ConvexShape& shape) {
    Eigen::Vector3d half;
    if (const auto* b = std::get_if<engine::BoxShape>(&shape)) half = b->halfExtents;
    else if (const auto* c = std::get_if<engine::CylinderShape>(&shape)) half = Eigen::Vector3d(c->radius, c->radius, c->halfLength);
    else {
        std::vector<Eigen::Vector3d> points = std::get<engine::ConvexHullShape>(shape).points;
        return points;
    }
    std::vector<Eigen::Vector3d> out;
    for (int c = 0; c < 8; ++c) out.emplace_back((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(), (c & 4) ? half.z() : -half.z());
    return out;
}

// Whether every point lies in one box of the volume (a convex piece in a box is wholly in it).
bool heldByOneBox(const engine::SweptVolume& volume, const std::vector<Eigen::Vector3d>& points) {
    for (const OrientedBox& box : volume.boxes) {
        bool all = true;
        for (const Eigen::Vector3d& p : points) all = all && inside(box, p);
        if (all) return true;
    }
    return false;
}

// Every moving piece, rope and load of the robot at 201 moments of the step is in the volume.
void expectHeld(const engine::CollisionWorld& world, engine::RobotId id, const engine::MotionStep& step, const engine::SweptVolume& volume) {
    const engine::RobotModel& model = world.model(id);
    const std::vector<double> from(world.configuration(id).begin(), world.configuration(id).end());
    std::vector<double> values(from.size());
    std::vector<engine::Pose> frames(model.frames().size());
    const std::uint64_t moved = model.stepEffect(step.parameter).movedFrames;
    for (int k = 0; k <= 200; ++k) {
        engine::MotionStep part = step;
        part.magnitude = step.magnitude * k / 200.0;
        engine::applyStep(model, from, part, values);
        engine::computeFramePoses(model, world.placement(id), values, frames);
        for (const engine::PartSpec& p : model.parts()) {
            if (p.rope) {
                if (!((moved >> p.rope->fromFrame) & 1u) && !((moved >> p.rope->toFrame) & 1u)) continue;
                EXPECT_TRUE(heldByOneBox(volume, {frames[p.rope->fromFrame].translation(), frames[p.rope->toFrame].translation()}))
                    << p.name << " at " << k / 2.0 << "% of the step";
                continue;
            }
            if (!((moved >> p.frame) & 1u)) continue;
            for (const engine::ShapePiece& piece : p.pieces) {
                std::vector<Eigen::Vector3d> points;
                for (const Eigen::Vector3d& c : corners(piece.shape)) points.push_back(frames[p.frame] * p.offset * piece.offset * c);
                EXPECT_TRUE(heldByOneBox(volume, points)) << p.name << " at " << k / 2.0 << "% of the step";
            }
        }
        if (const engine::CarriedLoad* load = world.load(id))
            for (const engine::ShapePiece& piece : load->pieces) {
                std::vector<Eigen::Vector3d> points;
                for (const Eigen::Vector3d& c : corners(piece.shape))
                    points.push_back(frames[model.load()->frame] * load->toolToObject * piece.offset * c);
                EXPECT_TRUE(heldByOneBox(volume, points)) << "the load at " << k / 2.0 << "% of the step";
            }
    }
}

struct LoadedCrane {
    std::shared_ptr<const engine::RobotModel> model = test::shippedRobot("tower-crane.robot.yaml");
    engine::CollisionWorld world;
    engine::RobotId id;
    LoadedCrane() {
        std::vector<double> start = model->initialValues();
        start[*model->findParameter("z")] = 12.0;
        id = world.addRobot("crane", model, engine::Pose::Identity(), start);
        engine::CarriedLoad panel{
            "W1", {{engine::BoxShape{Eigen::Vector3d(2.5, 0.09, 1.35)}, engine::Pose::Identity()}}, engine::Pose::Identity(), 5800};
        panel.toolToObject.translation() = Eigen::Vector3d(0, 0, -1.35);
        world.attachLoad(id, panel);
    }
    std::size_t parameter(const char* name) const { return *model->findParameter(name); }
};

}  // namespace

TEST(OrientedBoxes, OverlapWhereTheyShareSpaceAndNotWhereAFaceSeparatesThem) {
    EXPECT_TRUE(engine::overlap(obb({0, 0, 0}, {1, 1, 1}), obb({1.5, 0, 0}, {1, 1, 1})));
    EXPECT_TRUE(engine::overlap(obb({0, 0, 0}, {1, 1, 1}), obb({2, 0, 0}, {1, 1, 1})));  // touching
    EXPECT_FALSE(engine::overlap(obb({0, 0, 0}, {1, 1, 1}), obb({2.01, 0, 0}, {1, 1, 1})));
    // Turned 45 degrees, a unit cube reaches sqrt(2) along its diagonal.
    EXPECT_TRUE(engine::overlap(obb({0, 0, 0}, {1, 1, 1}), obb({2.4, 0, 0}, {1, 1, 1}, about({0, 0, 1}, 45))));
    EXPECT_FALSE(engine::overlap(obb({0, 0, 0}, {1, 1, 1}), obb({2.45, 0, 0}, {1, 1, 1}, about({0, 0, 1}, 45))));
}

TEST(OrientedBoxes, AreToldApartByAnEdgeAxisWhereNoFaceSeparatesThem) {
    // Two long bars crossing at right angles one above the other, each tilted so that no face
    // normal of either separates them: only the cross product of their long edges does.
    const OrientedBox a = obb({0, 0, 0}, {5, 0.1, 0.1}, about({0, 1, 0}, 30));
    const OrientedBox b = obb({0, 0, 0.5}, {0.1, 5, 0.1}, about({1, 0, 0}, 30));
    EXPECT_FALSE(engine::overlap(a, b));
    const OrientedBox c = obb({0, 0, 0.15}, {0.1, 5, 0.1}, about({1, 0, 0}, 30));
    EXPECT_TRUE(engine::overlap(a, c));
}

TEST(SweptVolume, HoldsEveryPoseOfACraneSlewWithItsRopeAndLoad) {
    LoadedCrane crane;
    // Out on the jib, where the arc of a slew is widest.
    std::vector<double> values(crane.world.configuration(crane.id).begin(), crane.world.configuration(crane.id).end());
    values[crane.parameter("x")] = 35.0;
    crane.world.setConfiguration(crane.id, values);
    for (double degrees : {1.0, 10.0, 45.0}) {
        engine::MotionStep slew = engine::fullStep(*crane.model, crane.parameter("theta"), +1);
        slew.magnitude = degrees * units::degree;
        const engine::SweptVolume volume = crane.world.sweptVolume(crane.id, slew);
        ASSERT_FALSE(volume.empty());
        expectHeld(crane.world, crane.id, slew, volume);
    }
}

TEST(SweptVolume, HoldsEveryPoseOfAHoistAndATrolleyStep) {
    LoadedCrane crane;
    for (const char* name : {"z", "x"}) {
        const engine::MotionStep step = engine::fullStep(*crane.model, crane.parameter(name), +1);
        const engine::SweptVolume volume = crane.world.sweptVolume(crane.id, step);
        ASSERT_FALSE(volume.empty()) << name;
        expectHeld(crane.world, crane.id, step, volume);
    }
}

TEST(SweptVolume, HoldsEveryPoseOfATowMotorTurningAndDriving) {
    auto model = test::shippedRobot("tow-motor.robot.yaml");
    engine::CollisionWorld world;
    const auto id = world.addRobot("tow", model, engine::Pose::Identity(), model->initialValues());
    for (std::size_t p = 0; p < model->parameterCount(); ++p) {
        const engine::MotionStep step = engine::fullStep(*model, p, +1);
        expectHeld(world, id, step, world.sweptVolume(id, step));
    }
}

TEST(SweptVolume, MeetsWhatTheArcPassesThoughNeitherEndTouchesIt) {
    LoadedCrane crane;
    std::vector<double> values(crane.world.configuration(crane.id).begin(), crane.world.configuration(crane.id).end());
    values[crane.parameter("x")] = 35.0;
    crane.world.setConfiguration(crane.id, values);
    engine::MotionStep slew = engine::fullStep(*crane.model, crane.parameter("theta"), +1);
    slew.magnitude = 20 * units::degree;
    const engine::SweptVolume volume = crane.world.sweptVolume(crane.id, slew);
    // The hook's path half-way round: a small box there meets the volume; one 3 m outside the
    // arc, and one well below the load, do not.
    std::vector<engine::Pose> frames(crane.model->frames().size());
    engine::MotionStep half = slew;
    half.magnitude *= 0.5;
    std::vector<double> halfway(values.size());
    engine::applyStep(*crane.model, values, half, halfway);
    engine::computeFramePoses(*crane.model, engine::Pose::Identity(), halfway, frames);
    const Eigen::Vector3d hook = frames[engine::RobotModel::toolFrame].translation();
    const Eigen::Vector3d outward = Eigen::Vector3d(hook.x(), hook.y(), 0).normalized();
    auto probe = [](const Eigen::Vector3d& at) {
        engine::SweptVolume v;
        v.add(obb(at, {0.1, 0.1, 0.1}));
        return v;
    };
    EXPECT_TRUE(volume.meets(probe(hook - Eigen::Vector3d(0, 0, 1.35))));
    EXPECT_FALSE(volume.meets(probe(hook + 3.0 * outward - Eigen::Vector3d(0, 0, 1.35))));
    EXPECT_FALSE(volume.meets(probe(hook - Eigen::Vector3d(0, 0, 5.0))));
    EXPECT_FALSE(crane.world.sweptVolume(crane.id, slew).meets(engine::SweptVolume{}));
}

TEST(SweptVolume, OfALoadTurnHoldsTheLoadThroughoutTheTurn) {
    LoadedCrane crane;
    const engine::Pose from = crane.world.load(crane.id)->toolToObject;
    engine::Pose to = from;
    to.linear() = about({0, 0, 1}, 30);
    const engine::SweptVolume volume = crane.world.loadTurnVolume(crane.id, to);
    const engine::Pose loadFrame = crane.world.framePoses(crane.id)[crane.model->load()->frame];
    for (int k = 0; k <= 100; ++k) {
        engine::Pose offset = from;
        offset.linear() = about({0, 0, 1}, 30.0 * k / 100);
        std::vector<Eigen::Vector3d> points;
        for (const Eigen::Vector3d& c : corners(engine::BoxShape{Eigen::Vector3d(2.5, 0.09, 1.35)})) points.push_back(loadFrame * offset * c);
        EXPECT_TRUE(heldByOneBox(volume, points)) << k << "% of the turn";
    }
}
