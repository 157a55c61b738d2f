// The independent audit agrees with the sweeps: committed motion is clean, forged motion is not.
#include <gtest/gtest.h>

#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/units.hpp"
#include "test_support.hpp"

using namespace rubicon;
using engine::AuditTrack;
using engine::MotionStep;
using test::box;

TEST(Audit, FindsThePenetrationOfAStepThroughAThinSheet) {
    auto model = test::boxRobot({0.2, 0.2, 0.2}, 2.5);
    std::vector<engine::ObstacleSpec> obstacles{box("sheet", {0.01, 3, 3}, {1.25, 0, 0})};
    AuditTrack track{"robot", model, engine::Pose::Identity(), {}, {}};
    track.steps.push_back({MotionStep{*model->findParameter("x"), +1, 2.5}, model->initialValues(), -1});
    auto report = engine::audit(obstacles, track);
    ASSERT_EQ(report.findings.size(), 1u);
    EXPECT_EQ(report.findings[0].obstacle, "sheet");
    EXPECT_EQ(report.findings[0].body, "body");
    EXPECT_GT(report.findings[0].depth, 0.005);
    EXPECT_NEAR(report.findings[0].fraction, 0.5, 0.1);
    EXPECT_GE(report.samples, 1000u);  // 2.5 m at 2.5 mm resolution
}

TEST(Audit, ToleratesRestingContactWithinTheTolerance) {
    auto model = test::boxRobot({1, 1, 1}, 1.0);
    std::vector<engine::ObstacleSpec> obstacles{box("slab", {10, 10, 1}, {0, 0, -0.5})};
    std::vector<double> start = model->initialValues();
    start[*model->findParameter("z")] = 1.0;
    AuditTrack track{"robot", model, engine::Pose::Identity(), {}, {}};
    track.steps.push_back({MotionStep{*model->findParameter("z"), -1, 0.503}, start, -1});
    auto report = engine::audit(obstacles, track);
    EXPECT_TRUE(report.clean());
    EXPECT_NEAR(report.deepest, 0.003, 5e-4);
    track.steps[0].step.magnitude = 0.51;
    EXPECT_FALSE(engine::audit(obstacles, track).clean());
}

TEST(Audit, ConfirmsThatMotionCommittedBySweepsIsCollisionFree) {
    // The crane carries a panel towards a wall across its path, raising it while blocked.
    auto crane = test::shippedRobot("tower-crane.robot.yaml");
    std::vector<engine::ObstacleSpec> obstacles{box("ground", {200, 200, 1}, {0, 0, -0.5}, engine::ObstacleKind::ground),
                                                box("wall", {0.3, 12, 9}, {14, 14, 4.5})};
    engine::CollisionWorld world;
    for (const auto& o : obstacles) world.addObstacle(o);
    std::vector<double> start = crane->initialValues();
    const std::size_t theta = *crane->findParameter("theta"), z = *crane->findParameter("z");
    start[z] = 6.0;
    auto id = world.addRobot("crane", crane, engine::Pose::Identity(), start);
    engine::CarriedLoad panel{"W1", {{engine::BoxShape{Eigen::Vector3d(2.5, 0.09, 1.35)}, engine::Pose::Identity()}}, engine::Pose::Identity(), 5800};
    panel.toolToObject.translation() = Eigen::Vector3d(0, 0, -1.35);
    world.attachLoad(id, panel);

    AuditTrack track{"crane", crane, engine::Pose::Identity(), {panel}, {}};
    int raised = 0;
    while (world.configuration(id)[theta] < 90 * units::degree) {
        MotionStep step = engine::fullStep(*crane, theta, +1);
        auto verdict = world.checkStep(id, step, {});
        if (!verdict.valid()) {
            step = engine::fullStep(*crane, z, +1);
            verdict = world.checkStep(id, step, {});
            ASSERT_TRUE(verdict.valid()) << engine::describe(*crane, step, verdict);
            ++raised;
        }
        std::vector<double> from(world.configuration(id).begin(), world.configuration(id).end());
        track.steps.push_back({step, from, 0});
        world.setConfiguration(id, verdict.values);
    }
    EXPECT_GT(raised, 0) << "the wall should have blocked the slew";
    auto report = engine::audit(obstacles, track);
    EXPECT_TRUE(report.clean()) << report.findings.size() << " penetrations, first: "
                                << (report.findings.empty() ? "" : report.findings[0].body + " in " + report.findings[0].obstacle);
    EXPECT_GT(report.samples, track.steps.size() * 10);
    EXPECT_LT(report.deepest, 1e-3);
}

// Robots against robots (auditBetween): two boxes whose paths cross. Each is a robot of its own,
// one driving east along y = 0, the other north along x = 1.25; when both are at the crossing at
// once they overlap, and the audit says when and which; a minute apart they never meet.
namespace {
AuditTrack drive(const std::string& name, const std::shared_ptr<const engine::RobotModel>& model, const engine::Pose& placement,
                 const std::string& parameter, double start, double length, double speed) {
    AuditTrack track{name, model, placement, {}, {}};
    engine::AuditedStep step{MotionStep{*model->findParameter(parameter), +1, length}, model->initialValues(), -1};
    step.start = start;
    step.duration = length / speed;
    track.steps.push_back(step);
    return track;
}
}  // namespace

TEST(AuditBetween, FindsTwoRobotsAtTheCrossingAtOnceAndSaysWhen) {
    auto model = test::boxRobot({0.5, 0.5, 0.5}, 2.5);
    engine::Pose southOfCrossing = engine::Pose::Identity();
    southOfCrossing.translation() = Eigen::Vector3d(1.25, -1.25, 0);
    // East from x = 0 to 2.5 in 10 s; north from y = -1.25 to 1.25 in 10 s: both at the crossing at 5 s.
    std::vector<AuditTrack> tracks{drive("east", model, engine::Pose::Identity(), "x", 0.0, 2.5, 0.25),
                                   drive("north", model, southOfCrossing, "y", 0.0, 2.5, 0.25)};
    const engine::BetweenReport report = engine::auditBetween(tracks);
    ASSERT_EQ(report.findings.size(), 1u);
    const engine::BetweenFinding& f = report.findings[0];
    EXPECT_EQ(f.body, "east's body");
    EXPECT_EQ(f.obstacle, "north's body");
    EXPECT_EQ(f.track, 0u);
    EXPECT_EQ(f.other, 1u);
    EXPECT_NEAR(f.depth, 0.5, 0.01);  // both centred on the crossing: overlapping by the whole box
    EXPECT_NEAR(f.time, 5.0, 0.1);
    EXPECT_LT(report.nearest, -0.4);

    // The second a minute later: the first has long gone (it stands at x = 2.5, 1.25 m east of the
    // crossing, 0.75 m clear of the other's path).
    tracks[1].steps[0].start = 60.0;
    const engine::BetweenReport apart = engine::auditBetween(tracks);
    EXPECT_TRUE(apart.clean()) << apart.findings[0].time;
    EXPECT_NEAR(apart.nearest, 0.75, 0.01);
}

TEST(AuditBetween, SamplesFewMomentsWhereRobotsAreFarApartAndFineOnesWhereNear) {
    auto model = test::boxRobot({0.5, 0.5, 0.5}, 10.0);
    engine::Pose far = engine::Pose::Identity(), near = engine::Pose::Identity();
    far.translation() = Eigen::Vector3d(0, 100, 0);
    near.translation() = Eigen::Vector3d(5, 0.6, 0);  // halfway, 0.1 m beside the other's path
    // The first drives 10 m east in 10 s (1 m/s).
    std::vector<AuditTrack> distant{drive("mover", model, engine::Pose::Identity(), "x", 0.0, 10.0, 1.0),
                                    drive("parked", model, far, "z", 0.0, 0.0, 1.0)};
    distant[1].steps.clear();
    distant[1].steps.push_back({MotionStep{*model->findParameter("z"), +1, 0.0}, model->initialValues(), -1});
    const engine::BetweenReport few = engine::auditBetween(distant);
    EXPECT_TRUE(few.clean());
    EXPECT_LT(few.samples, 10u);
    std::vector<AuditTrack> close = distant;
    close[1].placement = near;
    const engine::BetweenReport many = engine::auditBetween(close);
    EXPECT_TRUE(many.clean());
    EXPECT_NEAR(many.nearest, 0.1, 1e-3);
    // Never farther between two moments than the distance between them: ever finer towards the
    // middle, where only 0.1 m parts them.
    EXPECT_GT(many.samples, few.samples + 10);
}

TEST(AuditBetween, JoinsARobotsTasksIntoOneTrack) {
    auto model = test::boxRobot({0.5, 0.5, 0.5}, 2.5);
    AuditTrack first = drive("east", model, engine::Pose::Identity(), "x", 0.0, 2.5, 0.25);
    first.loads.push_back(engine::CarriedLoad{"A", {}, engine::Pose::Identity(), 100});
    first.steps[0].load = 0;
    AuditTrack second = drive("east", model, engine::Pose::Identity(), "x", 20.0, 2.5, 0.25);
    second.loads.push_back(engine::CarriedLoad{"B", {}, engine::Pose::Identity(), 100});
    second.steps[0].load = 0;
    AuditTrack joined;
    engine::appendTrack(joined, first);
    engine::appendTrack(joined, second);
    ASSERT_EQ(joined.steps.size(), 2u);
    ASSERT_EQ(joined.loads.size(), 2u);
    EXPECT_EQ(joined.steps[1].load, 1);
    EXPECT_EQ(joined.loads[1].name, "B");
    EXPECT_DOUBLE_EQ(joined.steps[1].start, 20.0);
}
