// The tow-motor takes a pallet to a point 20 m away, past a stack standing in its way; and on the
// demonstration site it goes from a pallet it has staged to the next one in the yard.
#include <gtest/gtest.h>

#include "rubicon/behaviours/program.hpp"
#include "rubicon/behaviours/runner.hpp"
#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/units.hpp"
#include "scenes.hpp"

using namespace rubicon;
using behaviours::Phase;
using test::at;

namespace {

struct Refused : behaviours::Observer {
    std::vector<std::string> obstacles;
    void refused(const behaviours::Proposal&, const engine::StepVerdict& v) override { obstacles.push_back(v.obstacle); }
};

// A pallet as the building generator writes it (scenes/src/building.cpp): three runners, a deck
// and its load; the forks hold it 3 cm short of its centre, so the carriage clears its edge.
behaviours::PickAndPlaceTask sitePallet(const std::string& name, const engine::Pose& pick, const engine::Pose& place) {
    behaviours::PickAndPlaceTask task;
    task.component = name;
    for (double y : {-0.45, 0.0, 0.45}) task.pieces.push_back({engine::BoxShape{Eigen::Vector3d(0.6, 0.05, 0.05)}, at(0, y, -0.022)});
    task.pieces.push_back({engine::BoxShape{Eigen::Vector3d(0.6, 0.5, 0.022)}, at(0, 0, 0.05)});
    task.pieces.push_back({engine::BoxShape{Eigen::Vector3d(0.55, 0.45, 0.4)}, at(0, 0, 0.472)});
    task.mass = 1000;
    task.pickPose = pick;
    task.placePose = place;
    task.holdPoint = at(-0.03, 0, 0.028);
    return task;
}

}  // namespace

TEST(TowMotor, TakesAPalletTwentyMetresPastAnObstacle) {
    auto tow = test::shippedRobot("tow-motor.robot.yaml");
    auto program = behaviours::loadProgram(test::sourceRoot() / "behaviours/tow-motor.motion", tow);
    ASSERT_TRUE(program.usesRelativeGoals);
    engine::CollisionWorld world;
    const std::vector<engine::ObstacleSpec> obstacles{
        test::box("ground", {200, 200, 1}, {0, 0, -0.5}, engine::ObstacleKind::ground),
        test::box("stack", {2, 3, 2}, {10, 0.5, 1})};  // across the straight line from the pallet to its place
    for (const auto& o : obstacles) world.addObstacle(o);
    std::vector<double> start = tow->initialValues();
    start[*tow->findParameter("x")] = -8;
    const auto id = world.addRobot("tow", tow, engine::Pose::Identity(), start);
    auto task = test::palletTask("P1", at(0, 0, 0.072), at(20, 0, 0.072));
    task.returnTool = at(14, -6, 0.3, 180);

    // The script alone drives straight at the stack and stops there.
    {
        engine::CollisionWorld alone;
        for (const auto& o : obstacles) alone.addObstacle(o);
        const auto robot = alone.addRobot("tow", tow, engine::Pose::Identity(), start);
        const auto stuck = behaviours::runPickAndPlace(alone, robot, program, task, 0.0, {});
        EXPECT_FALSE(stuck.success);
        EXPECT_NE(stuck.reason.find("P1: transport: " + (test::sourceRoot() / "behaviours/tow-motor.motion").string()), std::string::npos)
            << stuck.reason;
        EXPECT_NE(stuck.reason.find("would hit 'stack'"), std::string::npos) << stuck.reason;
    }
    Refused refused;
    behaviours::RunOptions options;
    options.observer = &refused;
    options.planner = behaviours::PlannerSettings{};  // RRTConnect, as task plans have it
    const auto run = behaviours::runPickAndPlace(world, id, program, task, 0.0, options);
    const auto runs = test::runsOf(run);
    SCOPED_TRACE(test::describe(runs));
    ASSERT_TRUE(run.success) << run.reason;

    // The pallet is 20 m from where it was, where it was meant to go.
    EXPECT_LT(run.positionError, 1e-3);
    EXPECT_LT(run.angleError, 0.01 * units::degree);
    EXPECT_NEAR((run.finalPose.translation() - task.pickPose.translation()).norm(), 20.0, 1e-3);
    // The stack blocked the script's straight way, and the planner took the truck round it: the
    // transport's later steps are the planner's.
    EXPECT_NE(std::find(refused.obstacles.begin(), refused.obstacles.end(), "stack"), refused.obstacles.end());
    std::size_t planned = 0;
    for (const auto& step : run.trajectory) planned += step.phase == Phase::transport && step.planned ? 1 : 0;
    EXPECT_GT(planned, 10u);
    ASSERT_GE(run.phases.size(), 2u);
    EXPECT_EQ(run.phases[1].run.movedBy(), "script and planner");
    // It backed out of the pallet and drove to where it was sent.
    const auto tool = world.framePoses(id)[engine::RobotModel::toolFrame];
    EXPECT_LT((tool.translation() - task.returnTool->translation()).head<2>().norm(), 1e-3);
    // Committed motion is collision-free (the pallet is an obstacle once it is set down).
    std::vector<engine::AuditObstacle> audited;
    for (const auto& o : obstacles) audited.push_back({o, 0});
    engine::ObstacleSpec pallet{task.component, engine::ObstacleKind::component, task.pieces, run.finalPose, 0.0, {}};
    std::size_t setDown = 0;
    for (std::size_t i = 0; i < run.trajectory.size(); ++i)
        if (run.trajectory[i].phase == Phase::returning && setDown == 0) setDown = i;
    audited.push_back({pallet, setDown});
    const auto report = engine::audit(audited, behaviours::auditTrack(world, id, run, task));
    EXPECT_TRUE(report.clean()) << (report.findings.empty() ? "" : report.findings[0].body + " in " + report.findings[0].obstacle);
}

// The demonstration building's site (docs/demo-building.md, crane 1 at (24, -8)): the tow-motor
// stages a pallet from the yard at its spot on the staging line, facing south with its forks in
// it, and goes for the next, 3.5 m west and 20 m south in the yard, with the delivery truck east
// of its way. Its way out starts through the pallet it has just set down. The script once had its
// turns in an order chosen for this site; now it only turns and drives straight, and where it is
// stuck the planner behind it finds the way (it must not box the truck in beside the delivery
// truck, where it could neither turn nor back).
TEST(TowMotor, GoesFromAStagedPalletToTheNextInTheYardWithoutBeingBoxedInByTheTruck) {
    auto tow = test::shippedRobot("tow-motor.robot.yaml");
    auto program = behaviours::loadProgram(test::sourceRoot() / "behaviours/tow-motor.motion", tow);
    engine::CollisionWorld world;
    world.addObstacle(test::box("ground", {200, 200, 1}, {0, 0, -0.5}, engine::ObstacleKind::ground));
    world.addObstacle(test::box("truck-1", {12, 2.5, 1.2}, {24, -20, 0.6}));
    std::vector<double> start = tow->initialValues();
    start[*tow->findParameter("x")] = -15.5;  // where the generator parks it
    start[*tow->findParameter("y")] = -10;
    const auto id = world.addRobot("tow", tow, engine::Pose::Identity(), start);
    const auto first = sitePallet("P1", at(15, -28, 0.072, -90), at(15, -8, 0.072, -90));
    const auto second = sitePallet("P2", at(11.5, -28, 0.072, -90), at(11.5, -8, 0.072, -90));
    const auto waiting = world.addObstacle({second.component, engine::ObstacleKind::component, second.pieces, second.pickPose, 0.0, {}});

    behaviours::RunOptions options;
    options.planner = behaviours::PlannerSettings{};
    const auto staged = behaviours::runPickAndPlace(world, id, program, first, 0.0, options);
    ASSERT_TRUE(staged.success) << staged.reason;
    world.addObstacle({first.component, engine::ObstacleKind::component, first.pieces, staged.finalPose, 0.0, {}});
    world.removeObstacle(waiting);
    const auto next = behaviours::runPickAndPlace(world, id, program, second, 0.0, options);
    SCOPED_TRACE(test::describe(test::runsOf(next)));
    ASSERT_TRUE(next.success) << next.reason;
    EXPECT_LT(next.positionError, 1e-3);
}
