// The paper's crane hoist script, run as printed, on scenes like the paper's figures 7 to 11.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "rubicon/behaviours/program.hpp"
#include "rubicon/behaviours/runner.hpp"
#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/units.hpp"
#include "scenes.hpp"

using namespace rubicon;
using behaviours::Phase;
using test::at;

namespace {

// Records refusals: which obstacle blocked which command.
struct Refusals : behaviours::Observer {
    std::vector<std::pair<std::size_t, std::string>> seen;  // command line, obstacle or limit
    void refused(const behaviours::Proposal& p, const engine::StepVerdict& v) override {
        seen.emplace_back(p.command->where.line, v.obstacle.empty() ? std::string("limit") : v.obstacle);
    }
};

struct CraneScene {
    std::shared_ptr<const engine::RobotModel> crane = test::shippedRobot("tower-crane.robot.yaml");
    behaviours::Program program;
    engine::CollisionWorld world;
    std::vector<engine::ObstacleSpec> obstacles;
    engine::RobotId id;
    Refusals refusals;

    explicit CraneScene(const std::filesystem::path& script = test::sourceRoot() / "behaviours/tower-crane.paper.motion")
        : program(behaviours::loadProgram(script, crane)) {
        add(test::box("ground", {200, 200, 1}, {0, 0, -0.5}, engine::ObstacleKind::ground));
        add(boxAt("trailer", {6, 2.5, 0.5}, at(-15, 10, 0.25, 146)));
    }
    void add(engine::ObstacleSpec spec) {
        obstacles.push_back(spec);
        world.addObstacle(std::move(spec));
    }
    static engine::ObstacleSpec boxAt(const std::string& name, Eigen::Vector3d size, const engine::Pose& pose,
                                      engine::ObstacleKind kind = engine::ObstacleKind::site) {
        engine::ObstacleSpec o = test::box(name, size, {0, 0, 0}, kind);
        o.pose = pose;
        return o;
    }
    static engine::Pose polar(double radius, double degrees, double z, double yawDegrees) {
        return at(radius * std::cos(degrees * units::degree), radius * std::sin(degrees * units::degree), z, yawDegrees);
    }
    void placeCrane() {
        std::vector<double> start = crane->initialValues();
        start[*crane->findParameter("theta")] = 120 * units::degree;
        start[*crane->findParameter("x")] = 14;
        start[*crane->findParameter("z")] = 12;
        id = world.addRobot("crane", crane, engine::Pose::Identity(), start);
    }
    behaviours::TaskRun run(const behaviours::PickAndPlaceTask& task) {
        behaviours::RunOptions options;
        options.observer = &refusals;
        return behaviours::runPickAndPlace(world, id, program, task, 0.0, options);
    }
};

// The panel stands on the trailer along the jib and goes onto a slab 1 m high across the way.
behaviours::PickAndPlaceTask panelOverTheWall() { return test::wallPanelTask("W1", at(-15, 10, 0.5 + 1.35, 146), at(18, 8, 1.0 + 1.35, 0)); }

std::vector<std::size_t> linesOf(const std::vector<test::Run>& runs, Phase phase) {
    std::vector<std::size_t> lines;
    for (const auto& r : runs)
        if (r.phase == phase) lines.push_back(r.command ? r.command->where.line : 0);
    return lines;
}

}  // namespace

TEST(CranePaperScript, CarriesAPanelOverAWallAsThePaperFiguresShow) {
    CraneScene s;
    s.add(CraneScene::boxAt("slab", {7, 7, 1}, at(18, 8, 0.5), engine::ObstacleKind::component));
    s.add(CraneScene::boxAt("wall", {20, 0.3, 6}, CraneScene::polar(20, 85, 3, 85)));
    s.placeCrane();
    const auto task = panelOverTheWall();
    const auto run = s.run(task);
    ASSERT_TRUE(run.success) << run.reason;
    const auto runs = test::runsOf(run);
    SCOPED_TRACE(test::describe(runs));

    // Transport, in order: raise clear (line 10), slew (14) with raises while the wall blocks it
    // (16), trolley out to the goal radius (18; the trolley-in chain has nothing to do, since the
    // panel is nearer the mast at the pick-up), stop 30 cm above the goal (24).
    const std::vector<std::size_t> transport = linesOf(runs, Phase::transport);
    ASSERT_GE(transport.size(), 5u);
    EXPECT_EQ(transport.front(), 10u);
    EXPECT_NE(std::find(transport.begin(), transport.end(), 16u), transport.end()) << "no raise while blocked";
    EXPECT_EQ(std::find(transport.begin(), transport.end(), 12u), transport.end()) << "the trolley should not come in";
    const auto firstSlew = std::find(transport.begin(), transport.end(), 14u);
    const auto firstRaise = std::find(transport.begin(), transport.end(), 16u);
    const auto trolleyOut = std::find(transport.begin(), transport.end(), 18u);
    const auto standOff = std::find(transport.begin(), transport.end(), 24u);
    EXPECT_LT(firstSlew, firstRaise);
    EXPECT_LT(firstRaise, trolleyOut);
    EXPECT_LT(trolleyOut, standOff);
    EXPECT_EQ(transport.back(), 0u) << "the crew turns the load last";
    bool wallBlockedTheSlew = false;
    for (const auto& [line, obstacle] : s.refusals.seen) wallBlockedTheSlew = wallBlockedTheSlew || (line == 14 && obstacle == "wall");
    EXPECT_TRUE(wallBlockedTheSlew);

    // It stops 30 cm above the goal, and the placing phase only lowers (line 27).
    const std::size_t z = *s.crane->findParameter("z");
    const behaviours::CommittedStep* firstPlacing = nullptr;
    for (const auto& step : run.trajectory)
        if (!firstPlacing && step.phase == Phase::placing) firstPlacing = &step;
    ASSERT_TRUE(firstPlacing);
    EXPECT_NEAR(firstPlacing->from[z], (task.placePose * task.holdPoint).translation().z() + 0.30, 1e-9);
    for (std::size_t line : linesOf(runs, Phase::placing)) EXPECT_EQ(line, 27u);

    // The panel ends at its placement pose, and the independent audit finds no penetration.
    EXPECT_LT(run.positionError, 1e-3);
    EXPECT_LT(run.angleError, 0.01 * units::degree);
    const auto report = engine::audit(s.obstacles, behaviours::auditTrack(s.world, s.id, run, task));
    EXPECT_TRUE(report.clean()) << report.findings.size() << " penetrations; first: "
                                << (report.findings.empty() ? "" : report.findings[0].body + " in " + report.findings[0].obstacle);
    EXPECT_GT(report.samples, 1000u);
}

// Lifting anchors off the panel's centre line (a panel with a door opening, say): the crew turns
// the hanging panel about the hook, so the hook stays over the anchors, the placing phase's goal is
// where transport left the hook, and the panel is set down at its placement.
TEST(CranePaperScript, APanelHeldOffItsCentreIsTurnedAboutTheHookAndSetDownAtItsPlacement) {
    CraneScene s;
    s.add(CraneScene::boxAt("slab", {7, 7, 1}, at(18, 8, 0.5), engine::ObstacleKind::component));
    s.placeCrane();
    auto task = panelOverTheWall();
    task.holdPoint = at(1.2, 0, 1.35);
    const auto run = s.run(task);
    ASSERT_TRUE(run.success) << run.reason;
    SCOPED_TRACE(test::describe(test::runsOf(run)));

    std::size_t turns = 0;
    for (const auto& step : run.trajectory) {
        if (step.kind != behaviours::CommittedStep::Kind::load_turn) continue;
        ++turns;
        const Eigen::Vector3d hookInLoad = step.turnTo.inverse(Eigen::Isometry).translation();
        EXPECT_LT((hookInLoad - task.holdPoint.translation()).norm(), 1e-9) << "the hook left the anchors during the turn";
    }
    EXPECT_GT(turns, 0u) << "the panel needs turning: it is picked up at 146 degrees and placed at 0";
    for (std::size_t line : linesOf(test::runsOf(run), Phase::placing)) EXPECT_EQ(line, 27u) << "placing only lowers";
    EXPECT_LT(run.positionError, 1e-3);
    EXPECT_LT(run.angleError, 0.01 * units::degree);
    const auto report = engine::audit(s.obstacles, behaviours::auditTrack(s.world, s.id, run, task));
    EXPECT_TRUE(report.clean()) << report.findings.size() << " penetrations";
}

TEST(CranePaperScript, RaisesWhileABlockStandsOnTheTrolleysRadialPath) {
    CraneScene s;
    const double angle = std::atan2(8.5, 19.5) / units::degree;  // the placement's direction
    s.add(CraneScene::boxAt("slab", {7, 7, 1}, at(19.5, 8.5, 0.5), engine::ObstacleKind::component));
    s.add(CraneScene::boxAt("block", {0.4, 1.6, 5}, CraneScene::polar(19.7, angle, 2.5, angle)));
    s.placeCrane();
    // The panel hangs across the jib, so that the slew passes inside the block.
    auto task = test::wallPanelTask("W2", at(-15, 10, 0.5 + 1.35, 236), CraneScene::polar(std::hypot(19.5, 8.5), angle, 1.0 + 1.35, angle + 90));
    const auto run = s.run(task);
    ASSERT_TRUE(run.success) << run.reason;
    const auto runs = test::runsOf(run);
    SCOPED_TRACE(test::describe(runs));
    // Trolley out (line 18) with raises (line 20) while the block is in the way, then out again.
    const std::vector<std::size_t> transport = linesOf(runs, Phase::transport);
    const auto out = std::find(transport.begin(), transport.end(), 18u);
    ASSERT_NE(out, transport.end());
    const auto raise = std::find(out, transport.end(), 20u);
    ASSERT_NE(raise, transport.end()) << "no raise while the block stood in the way";
    EXPECT_NE(std::find(raise, transport.end(), 18u), transport.end());
    bool blocked = false;
    for (const auto& [line, obstacle] : s.refusals.seen) blocked = blocked || (line == 18 && obstacle == "block");
    EXPECT_TRUE(blocked);
    EXPECT_LT(run.positionError, 1e-3);
    EXPECT_LT(run.angleError, 0.01 * units::degree);
    EXPECT_TRUE(engine::audit(s.obstacles, behaviours::auditTrack(s.world, s.id, run, task)).clean());
}

TEST(CranePaperScript, FailsWithTheReasonWhenTheWallIsTooTall) {
    CraneScene s;
    s.add(CraneScene::boxAt("slab", {7, 7, 1}, at(18, 8, 0.5), engine::ObstacleKind::component));
    // Taller than the panel can be lifted over, lower than the jib.
    s.add(CraneScene::boxAt("tall wall", {20, 0.3, 51}, CraneScene::polar(20, 85, 25.5, 85)));
    s.placeCrane();
    const auto run = s.run(panelOverTheWall());
    ASSERT_FALSE(run.success);
    // The file and line of the chain, the command, what blocked it, and why the fallback could not help.
    EXPECT_NE(run.reason.find("W1: transport: "), std::string::npos) << run.reason;
    EXPECT_NE(run.reason.find("tower-crane.paper.motion:14: chain failed: every command was blocked"), std::string::npos) << run.reason;
    EXPECT_TRUE(std::regex_search(run.reason, std::regex("move_to \\(θ, goal\\(θ\\)\\): [a-z' W1]+ would hit 'tall wall'"))) << run.reason;
    EXPECT_NE(run.reason.find("move_dir (z, dir(z, max(z))): nothing left to do"), std::string::npos) << run.reason;
    // It raised as far as the hook goes before giving up.
    EXPECT_NEAR(s.world.configuration(s.id)[*s.crane->findParameter("z")], 50.0, 1e-9);
    EXPECT_EQ(run.failure, behaviours::TaskFailure::no_motion);
}

// What ended a failed task is data, not words to be looked for in its sentence: a panel the
// load chart lets the crane carry at the pick-up but not out to its placement fails as over
// capacity, and a placement beyond the jib as out of reach.
TEST(CranePaperScript, AFailureSaysAsDataWhetherTheLoadChartOrTheReachStoppedIt) {
    {
        CraneScene s;
        s.placeCrane();
        behaviours::PickAndPlaceTask heavy = test::wallPanelTask("W-heavy", at(-15, 10, 0.5 + 1.35, 146), CraneScene::polar(45, 20, 1.35, 0));
        heavy.mass = 9000;  // within the chart's 16 t at 18 m; over its 7.1 t at 45 m
        const auto run = s.run(heavy);
        ASSERT_FALSE(run.success);
        EXPECT_EQ(run.failure, behaviours::TaskFailure::over_capacity) << run.reason;
        EXPECT_NE(run.reason.find("would exceed the capacity"), std::string::npos) << run.reason;
    }
    {
        CraneScene s;
        s.placeCrane();
        const auto run = s.run(test::wallPanelTask("W-far", at(-15, 10, 0.5 + 1.35, 146), CraneScene::polar(80, 20, 1.35, 0)));
        ASSERT_FALSE(run.success);
        EXPECT_EQ(run.failure, behaviours::TaskFailure::out_of_reach) << run.reason;
    }
}

TEST(CranePaperScript, ThetaAndItsGreekLetterMeanTheSame) {
    // The printed script writes θ; the same script with "theta" gives the same run.
    std::ifstream in(test::sourceRoot() / "behaviours/tower-crane.paper.motion");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text = std::regex_replace(text, std::regex("θ"), "theta");
    ASSERT_EQ(text.find("θ"), std::string::npos);
    const auto ascii = test::writeFile("ascii.motion", text);

    auto trajectoryOf = [](const std::filesystem::path& script) {
        CraneScene s(script);
        s.add(CraneScene::boxAt("slab", {7, 7, 1}, at(18, 8, 0.5), engine::ObstacleKind::component));
        s.add(CraneScene::boxAt("wall", {20, 0.3, 6}, CraneScene::polar(20, 85, 3, 85)));
        s.placeCrane();
        const auto run = s.run(panelOverTheWall());
        EXPECT_TRUE(run.success) << run.reason;
        std::vector<std::vector<double>> states;
        for (const auto& step : run.trajectory) states.push_back(step.from);
        return states;
    };
    const auto greek = trajectoryOf(test::sourceRoot() / "behaviours/tower-crane.paper.motion");
    EXPECT_EQ(greek, trajectoryOf(ascii));
    EXPECT_GT(greek.size(), 100u);
}

// Robots moving at the same time (ExecutionHooks::crossing): a step found free waits while the
// simulation says another robot's step under way meets its region, then goes ahead; the wait
// names that robot, and the region asked about is where the step really passes.
TEST(CranePaperScript, AStepCrossingAnotherRobotsStepUnderWayWaitsUntilThatStepEnds) {
    CraneScene scene;
    scene.placeCrane();
    const engine::RobotId other = scene.world.addRobot("crane-2", scene.crane, at(150, 150, 0, 0), scene.crane->initialValues());
    behaviours::ExecutionHooks hooks;
    hooks.transient = [](const engine::StepVerdict& v) { return v.hitKind == engine::HitKind::robot; };
    const double otherStepEnds = 42.0;
    std::size_t asked = 0;
    hooks.crossing = [&](const std::function<engine::SweptVolume()>& region, double time) -> std::optional<behaviours::StepInProgress> {
        ++asked;
        const engine::SweptVolume volume = region();
        EXPECT_FALSE(volume.empty());
        // The hook stands inside what the step passes.
        const Eigen::Vector3d hook = scene.world.framePoses(scene.id)[engine::RobotModel::toolFrame].translation();
        EXPECT_TRUE(volume.bounds.contains(hook));
        if (time < otherStepEnds) return behaviours::StepInProgress{other, otherStepEnds};
        return std::nullopt;
    };
    behaviours::PickAndPlaceExecution execution(scene.world, scene.id, scene.program, panelOverTheWall(), 0.0, {}, hooks);
    while (!execution.finished()) execution.advance();
    const behaviours::TaskRun& run = execution.result();
    ASSERT_TRUE(run.success) << run.reason;
    EXPECT_GE(asked, run.trajectory.size());
    ASSERT_FALSE(run.trajectory.empty());
    EXPECT_DOUBLE_EQ(run.trajectory.front().start, otherStepEnds) << "the first step waited for the other's to end";
    ASSERT_FALSE(run.phases.empty());
    ASSERT_EQ(run.phases.front().run.waits.size(), 1u);
    const behaviours::Wait& wait = run.phases.front().run.waits.front();
    EXPECT_EQ(wait.forWhom, "crane-2");
    EXPECT_DOUBLE_EQ(wait.start, 0.0);
    EXPECT_DOUBLE_EQ(wait.end, otherStepEnds);
    EXPECT_NE(wait.why.find("crane-2's step under way"), std::string::npos) << wait.why;
    EXPECT_FALSE(wait.gaveUp);
    EXPECT_DOUBLE_EQ(run.waited, otherStepEnds);
}
