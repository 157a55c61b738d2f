// Step validation: sweeps, end-pose checks, resting contact, rotation subdivision, filtering.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubicon/engine/collision_world.hpp"
#include "rubicon/engine/units.hpp"
#include "test_support.hpp"

using namespace rubicon;
using engine::CollisionWorld;
using engine::ContactPolicy;
using engine::MotionStep;
using engine::StepOutcome;
using test::box;

namespace {

constexpr ContactPolicy kStrict{false};
constexpr ContactPolicy kResting{true};

struct BoxWorld {
    std::shared_ptr<const engine::RobotModel> model;
    CollisionWorld world;
    engine::RobotId robot;
    std::size_t x, y, z, theta;

    explicit BoxWorld(Eigen::Vector3d size = {1, 1, 1}, double step = 0.5, Eigen::Vector3d start = {0, 0, 0}, engine::WorldSettings settings = {})
        : model(test::boxRobot(size, step)), world(settings) {
        x = *model->findParameter("x");
        y = *model->findParameter("y");
        z = *model->findParameter("z");
        theta = *model->findParameter("theta");
        std::vector<double> v = model->initialValues();
        v[x] = start.x();
        v[y] = start.y();
        v[z] = start.z();
        robot = world.addRobot("robot", model, engine::Pose::Identity(), v);
    }
    engine::StepVerdict step(std::size_t p, int direction, double magnitude, ContactPolicy policy = kStrict) {
        return world.checkStep(robot, MotionStep{p, direction, magnitude}, policy);
    }
    void moveTo(std::size_t p, double value) {
        std::vector<double> v(world.configuration(robot).begin(), world.configuration(robot).end());
        v[p] = value;
        world.setConfiguration(robot, v);
    }
};

}  // namespace

TEST(StepValidation, AStepIntoAWallIsRefusedAndTheSameStepBesideItCommitted) {
    BoxWorld w;
    w.world.addObstacle(box("wall", {0.2, 4, 4}, {1.2, 0, 0}));
    auto first = w.step(w.x, +1, 0.5);  // face from 0.5 to 1.0; the wall starts at 1.1
    ASSERT_TRUE(first.valid());
    w.world.setConfiguration(w.robot, first.values);
    auto into = w.step(w.x, +1, 0.5);
    EXPECT_EQ(into.outcome, StepOutcome::contact);
    EXPECT_EQ(into.obstacle, "wall");
    EXPECT_EQ(into.movingBody, "body");
    EXPECT_NEAR(into.fraction, 0.1 / 0.5, 0.005);  // the 0.1 m gap closes a fifth of the way in

    w.moveTo(w.y, 3.0);  // beside the wall (it spans y -2..2)
    w.moveTo(w.x, 0.5);
    EXPECT_TRUE(w.step(w.x, +1, 0.5).valid());
}

TEST(StepValidation, AThinObstacleBetweenTwoClearPosesIsCaughtByTheSweep) {
    BoxWorld w({0.2, 0.2, 0.2}, 2.5);
    w.world.addObstacle(box("sheet", {0.01, 3, 3}, {1.25, 0, 0}));
    // Neither end pose touches the sheet ...
    EXPECT_TRUE(w.world.contactsAt(w.robot, std::vector<double>{0, 0, 0, 0}, 0.0).empty());
    EXPECT_TRUE(w.world.contactsAt(w.robot, std::vector<double>{2.5, 0, 0, 0}, 0.0).empty());
    // ... but the volume swept between them does.
    auto verdict = w.step(w.x, +1, 2.5);
    EXPECT_EQ(verdict.outcome, StepOutcome::contact);
    EXPECT_EQ(verdict.obstacle, "sheet");
}

TEST(StepValidation, LimitsAreCheckedBeforeAnySweep) {
    BoxWorld w;
    w.moveTo(w.x, 999.8);
    auto verdict = w.step(w.x, +1, 0.5);
    EXPECT_EQ(verdict.outcome, StepOutcome::outside_limits);
    ASSERT_TRUE(verdict.limit);
    EXPECT_EQ(verdict.limit->parameter, w.x);
    EXPECT_EQ(verdict.sweeps, 0u);
}

TEST(StepValidation, RestingContactIsAllowedAndPenetrationRefused) {
    BoxWorld w({1, 1, 1}, 1.0, {0, 0, 0.5});  // resting on the slab: bottom face at z = 0
    w.world.addObstacle(box("slab", {10, 10, 1}, {0, 0, -0.5}, engine::ObstacleKind::component));
    EXPECT_TRUE(w.step(w.z, +1, 0.5, kResting).valid()) << "lift-off from resting contact";
    EXPECT_TRUE(w.step(w.z, +1, 0.5, kStrict).valid()) << "moving straight away from a touching face";
    EXPECT_FALSE(w.step(w.x, +1, 0.5, kStrict).valid()) << "a strict step may not slide along a face it touches";
    EXPECT_TRUE(w.step(w.x, +1, 0.5, kResting).valid());

    w.moveTo(w.z, 1.0);  // 0.5 m above the slab
    EXPECT_TRUE(w.step(w.z, -1, 0.5, kResting).valid()) << "set-down to exact touching";
    EXPECT_FALSE(w.step(w.z, -1, 0.5, kStrict).valid()) << "a strict step may not end touching";
    EXPECT_TRUE(w.step(w.z, -1, 0.503, kResting).valid()) << "3 mm is within the 5 mm resting tolerance";
    auto deep = w.step(w.z, -1, 0.508, kResting);
    EXPECT_FALSE(deep.valid()) << "8 mm is penetration";
    EXPECT_EQ(deep.obstacle, "slab");
    auto through = w.step(w.z, -1, 0.6, kResting);
    EXPECT_FALSE(through.valid());
}

TEST(StepValidation, ARotatingStepThatWouldTunnelIsSubdividedAndCaught) {
    const std::string arm = R"yaml(
robot: arm
base:
  parameters:
    theta: {initial: 0, step: 45 deg, min: -360, max: 360}
parts:
  block: {frame: base, box: [0.5, 0.5, 0.5], pose: "translate(20, 0, 0)"}
)yaml";
    auto model = test::robotFromText(arm, "arm.robot.yaml");
    ASSERT_FALSE(model->stepEffect(0).straight);
    // A thin column on the arc halfway through the slew, 1.5 m outside the chord.
    const double mid = 22.5 * units::degree;
    engine::ObstacleSpec column;
    column.name = "column";
    column.pieces.push_back({engine::CylinderShape{0.05, 2.0}, engine::Pose::Identity()});
    column.pose.translation() = Eigen::Vector3d(20 * std::cos(mid), 20 * std::sin(mid), 0);

    CollisionWorld world;
    world.addObstacle(column);
    auto robot = world.addRobot("arm", model, engine::Pose::Identity(), model->initialValues());
    auto verdict = world.checkStep(robot, engine::fullStep(*model, 0, +1), kStrict);
    EXPECT_EQ(verdict.outcome, StepOutcome::contact);
    EXPECT_EQ(verdict.obstacle, "column");
    EXPECT_GE(verdict.substeps, 39u);  // sagitta 1.52 m, 1 mm chord tolerance: ceil(sqrt(1520))
    EXPECT_NEAR(verdict.fraction, 0.5, 0.05);

    // Without subdivision, Bullet's single sweep moves the block along the chord and misses.
    engine::WorldSettings coarse;
    coarse.chordTolerance = 1e6;
    CollisionWorld blind(coarse);
    blind.addObstacle(column);
    auto robot2 = blind.addRobot("arm", model, engine::Pose::Identity(), model->initialValues());
    EXPECT_TRUE(blind.checkStep(robot2, engine::fullStep(*model, 0, +1), kStrict).valid());
}

TEST(StepValidation, ARobotNeverCollidesWithItselfOrItsLoad) {
    auto crane = test::shippedRobot("tower-crane.robot.yaml");
    CollisionWorld world;
    auto id = world.addRobot("crane", crane, engine::Pose::Identity(), crane->initialValues());
    engine::CarriedLoad panel;
    panel.name = "W1";
    panel.pieces.push_back({engine::BoxShape{Eigen::Vector3d(2.5, 0.09, 1.35)}, engine::Pose::Identity()});
    panel.toolToObject.translation() = Eigen::Vector3d(0, 0, -1.35);  // hangs touching the hook
    world.attachLoad(id, panel);
    for (std::size_t p = 0; p < crane->parameterCount(); ++p)
        for (int direction : {+1, -1}) {
            auto verdict = world.checkStep(id, engine::fullStep(*crane, p, direction), kStrict);
            EXPECT_TRUE(verdict.valid()) << engine::describe(*crane, engine::fullStep(*crane, p, direction), verdict);
        }
}

TEST(StepValidation, SeesOtherRobotsWhereTheyAreNow) {
    auto model = test::boxRobot({1, 1, 1});
    CollisionWorld world;
    auto a = world.addRobot("a", model, engine::Pose::Identity(), model->initialValues());
    engine::Pose there = engine::Pose::Identity();
    there.translation() = Eigen::Vector3d(1.2, 0, 0);  // b spans x 0.7..1.7
    auto b = world.addRobot("b", model, there, model->initialValues());
    const std::size_t x = *model->findParameter("x"), y = *model->findParameter("y");
    auto verdict = world.checkStep(a, MotionStep{x, +1, 0.5}, kStrict);
    EXPECT_EQ(verdict.outcome, StepOutcome::contact);
    EXPECT_EQ(verdict.obstacle, "b body");
    std::vector<double> away = model->initialValues();
    away[y] = 5.0;
    world.setConfiguration(b, away);
    EXPECT_TRUE(world.checkStep(a, MotionStep{x, +1, 0.5}, kStrict).valid());
}

TEST(StepValidation, KeepOutZonesStopLoadsButNotRobotParts) {
    BoxWorld w({0.5, 0.5, 0.5}, 1.0);
    w.world.addObstacle(box("crew zone", {2, 2, 2}, {2.0, 0, 0}, engine::ObstacleKind::keep_out));
    EXPECT_TRUE(w.step(w.x, +1, 1.0).valid()) << "the body may pass through the zone";
    engine::CarriedLoad load;
    load.name = "pallet";
    load.pieces.push_back({engine::BoxShape{Eigen::Vector3d(0.3, 0.3, 0.3)}, engine::Pose::Identity()});
    load.toolToObject.translation() = Eigen::Vector3d(0, 0, 1.0);
    w.world.attachLoad(w.robot, load);
    auto verdict = w.step(w.x, +1, 1.0);
    EXPECT_EQ(verdict.outcome, StepOutcome::contact);
    EXPECT_EQ(verdict.obstacle, "crew zone");
    EXPECT_EQ(verdict.movingBody, "load 'pallet'");
    ASSERT_TRUE(w.world.detachLoad(w.robot));
    EXPECT_TRUE(w.step(w.x, +1, 1.0).valid());
}

TEST(StepValidation, ComponentsAreRigidBodiesWithMassFromVolumeAndDensity) {
    CollisionWorld world;
    auto spec = box("W1", {5, 0.18, 2.7}, {0, 0, 1.35}, engine::ObstacleKind::component);
    spec.density = 2400;
    auto id = world.addObstacle(spec);
    EXPECT_NEAR(world.obstacleMass(id), 5 * 0.18 * 2.7 * 2400, 1e-6);
    world.removeObstacle(id);
    EXPECT_FALSE(world.contains(id));
    EXPECT_THROW(world.obstacleMass(id), std::out_of_range);
}

TEST(StepValidation, RemovedObstaclesNoLongerBlock) {
    BoxWorld w;
    auto wall = w.world.addObstacle(box("wall", {0.2, 4, 4}, {0.8, 0, 0}));
    EXPECT_FALSE(w.step(w.x, +1, 0.5).valid());
    w.world.removeObstacle(wall);
    EXPECT_TRUE(w.step(w.x, +1, 0.5).valid());
}

TEST(StepValidation, DoublePrecisionKeepsHitsFarFromTheOrigin) {
    for (double offset : {0.0, 5e5}) {
        auto model = test::boxRobot({1, 1, 1});
        CollisionWorld world;
        world.addObstacle(box("wall", {0.2, 4, 4}, {offset + 1.2, 0, 0}));
        engine::Pose placement = engine::Pose::Identity();
        placement.translation().x() = offset + 0.5;
        auto id = world.addRobot("robot", model, placement, model->initialValues());
        auto verdict = world.checkStep(id, MotionStep{*model->findParameter("x"), +1, 0.5}, kStrict);
        EXPECT_EQ(verdict.outcome, StepOutcome::contact) << "offset " << offset;
        EXPECT_NEAR(verdict.fraction, 0.2, 0.005) << "offset " << offset;
    }
}

TEST(StepValidation, BoxCornersAreExactToAboutAMillimetre) {
    // A box turned 45 degrees approaches a wall corner-first: a step ending 2 mm inside is refused.
    BoxWorld w({1, 1, 1}, 1.0);
    w.moveTo(w.theta, 45 * units::degree);
    const double corner = std::sqrt(0.5);  // the corner's distance from the centre along x
    w.world.addObstacle(box("wall", {0.2, 4, 4}, {corner + 0.1 + 0.1, 0, 0}));
    EXPECT_TRUE(w.step(w.x, +1, 0.098).valid()) << "2 mm short of the wall";
    EXPECT_FALSE(w.step(w.x, +1, 0.102).valid()) << "2 mm into the wall";
}

TEST(StepValidation, TheSameStepsGiveTheSameVerdicts) {
    auto run = [] {
        auto crane = test::shippedRobot("tower-crane.robot.yaml");
        CollisionWorld world;
        world.addObstacle(box("wall", {0.2, 10, 30}, {18, 10, 15}));
        auto id = world.addRobot("crane", crane, engine::Pose::Identity(), crane->initialValues());
        std::vector<double> fractions;
        const std::size_t theta = *crane->findParameter("theta");
        for (int i = 0; i < 60; ++i) {
            auto verdict = world.checkStep(id, engine::fullStep(*crane, theta, +1), kStrict);
            fractions.push_back(verdict.fraction);
            if (verdict.valid()) world.setConfiguration(id, verdict.values);
        }
        return fractions;
    };
    EXPECT_EQ(run(), run());
}
