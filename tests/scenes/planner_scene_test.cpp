// The planner behind the scripts (docs/motion-language.md, "Search") on the scenes of
// scenes/planner/: where the script is stuck and a way exists, the task is done, moved in part by
// the planner, and the audit finds no penetration; with `planner: none` the script fails with its
// own reason, as before; where no way exists, the task is rejected with both the script's reason
// and what the planner tried.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rubicon/behaviours/planner.hpp"
#include "rubicon/behaviours/runner.hpp"
#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace rubicon;
using behaviours::Phase;
namespace fs = std::filesystem;

namespace {

scenes::TaskPlan scene(const std::string& name) { return scenes::loadTaskPlan(test::sourceRoot() / "scenes/planner" / (name + ".plan.yaml")); }

scenes::SimulationResult run(const scenes::TaskPlan& plan) {
    scenes::SimulationOptions options;
    options.keepTrajectories = true;
    options.recordReplay = false;
    return scenes::simulate(plan, options);
}

// The same plan with its robots' planner off: the script alone, as the paper ran it.
scenes::TaskPlan scriptOnly(scenes::TaskPlan plan) {
    for (scenes::RobotAgent& r : plan.robots) r.planner.algorithm = "none";
    return plan;
}

// The independent audit (engine::audit) of the plan's single robot task: against the site, and
// the component where it stood before it was lifted and after it was set down.
engine::AuditReport audited(const scenes::TaskPlan& plan, const scenes::TaskOutcome& out) {
    const scenes::TaskSpec& task = plan.tasks[out.task];
    const scenes::ComponentSpec& c = plan.components[task.component];
    const scenes::RobotAgent& agent = plan.robots[task.robot];
    engine::CollisionWorld world;
    const auto robot = world.addRobot(agent.id, agent.model, agent.placement, agent.initial);
    const behaviours::PickAndPlaceTask job = test::auditedJob(plan, out.task);
    behaviours::TaskRun taskRun;
    taskRun.trajectory = out.trajectory;
    std::vector<engine::AuditObstacle> obstacles;
    for (const engine::ObstacleSpec& o : plan.site) obstacles.push_back({o, 0});
    std::size_t lifted = out.trajectory.size(), setDown = out.trajectory.size();
    for (std::size_t i = 0; i < out.trajectory.size(); ++i) {
        if (out.trajectory[i].phase != Phase::to_pickup && lifted == out.trajectory.size()) lifted = i;
        if (out.trajectory[i].phase == Phase::returning && setDown == out.trajectory.size()) setDown = i;
    }
    // The component standing at its pick-up is an obstacle until it is lifted: the track is cut
    // there (the audit's obstacles can only appear), as the safety test does.
    engine::AuditTrack track = behaviours::auditTrack(world, robot, taskRun, job);
    engine::AuditTrack before = track, after = track;
    before.steps.resize(lifted);
    after.steps.erase(after.steps.begin(), after.steps.begin() + static_cast<std::ptrdiff_t>(lifted));
    std::vector<engine::AuditObstacle> withPallet = obstacles;
    withPallet.push_back({{c.id, engine::ObstacleKind::component, c.pieces, job.pickPose, 0.0, {}}, 0});
    engine::AuditReport report = engine::audit(withPallet, before);
    obstacles.push_back({{c.id, engine::ObstacleKind::component, c.pieces, job.placePose, 0.0, {}}, setDown - lifted});
    const engine::AuditReport second = engine::audit(obstacles, after);
    report.findings.insert(report.findings.end(), second.findings.begin(), second.findings.end());
    report.samples += second.samples;
    return report;
}

std::size_t plannedSteps(const scenes::TaskOutcome& out) {
    std::size_t n = 0;
    for (const auto& s : out.trajectory) n += s.planned ? 1 : 0;
    return n;
}

// Values of a parameter over the planned steps of a phase, after each step.
std::vector<double> plannedValues(const scenes::TaskPlan& plan, const scenes::TaskOutcome& out, Phase phase, const std::string& parameter) {
    const auto& model = *plan.robots[plan.tasks[out.task].robot].model;
    const std::size_t p = *model.findParameter(parameter);
    std::vector<double> values;
    std::vector<double> after(model.parameterCount());
    for (const auto& s : out.trajectory) {
        if (!s.planned || s.phase != phase) continue;
        engine::applyStep(model, s.from, s.step, after);
        values.push_back(after[p]);
    }
    return values;
}

struct Stuck {
    std::string scene;
    std::string scriptSays;  // what the script's sentence says, planner off
};

class WhereTheScriptIsStuck : public ::testing::TestWithParam<Stuck> {};

}  // namespace

TEST_P(WhereTheScriptIsStuck, ThePlannerFindsTheWayAndTheAuditFindsNoPenetration) {
    const scenes::TaskPlan plan = scene(GetParam().scene);
    const scenes::SimulationResult result = run(plan);
    ASSERT_EQ(result.rejected, 0u) << result.tasks[0].reason;
    const scenes::TaskOutcome& out = result.tasks[0];
    EXPECT_GT(plannedSteps(out), 10u);
    bool somePhaseBoth = false;
    for (const auto& p : out.phases) somePhaseBoth = somePhaseBoth || p.run.movedBy() == "script and planner";
    EXPECT_TRUE(somePhaseBoth);
    EXPECT_LT(out.positionError, 1e-3);
    const engine::AuditReport report = audited(plan, out);
    EXPECT_TRUE(report.clean()) << report.findings.size() << " findings; first: "
                                << (report.findings.empty() ? "" : report.findings[0].body + " in " + report.findings[0].obstacle);
    EXPECT_GT(report.samples, 1000u);
    // Every step within its parameter's step, every value within its limits.
    const auto& model = *plan.robots[0].model;
    std::vector<double> after(model.parameterCount());
    for (const auto& s : out.trajectory) {
        if (s.kind != behaviours::CommittedStep::Kind::robot_step) continue;
        EXPECT_LE(s.step.magnitude, model.parameter(s.step.parameter).step + 1e-12);
        engine::applyStep(model, s.from, s.step, after);
        EXPECT_FALSE(engine::findLimitViolation(model, after));
    }
}

TEST_P(WhereTheScriptIsStuck, WithoutThePlannerTheScriptFailsWithItsOwnReason) {
    const scenes::SimulationResult result = run(scriptOnly(scene(GetParam().scene)));
    ASSERT_EQ(result.rejected, 1u);
    const scenes::TaskOutcome& out = result.tasks[0];
    EXPECT_EQ(out.rejection, scenes::Rejection::no_collision_free_motion);
    EXPECT_NE(out.reason.find(GetParam().scriptSays), std::string::npos) << out.reason;
    EXPECT_EQ(out.reason.find("the planner"), std::string::npos) << out.reason;
    EXPECT_EQ(plannedSteps(out), 0u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, WhereTheScriptIsStuck,
                         ::testing::Values(Stuck{"trolley-in",
                                                 "tower-crane.paper.motion:14: chain failed: every command was blocked; "
                                                 "move_to (θ, goal(θ)): load 'W-panel' would hit 'tower'"},
                                           Stuck{"other-way-round",
                                                 "tower-crane.paper.motion:14: chain failed: every command was blocked; "
                                                 "move_to (θ, goal(θ)): load 'W-panel' would hit 'wall'"},
                                           Stuck{"gap-on-the-other-side", "tow-motor.motion:"}, Stuck{"dead-end", "tow-motor.motion:"},
                                           Stuck{"two-walls", "tow-motor.motion:"}),
                         [](const auto& param) {
                             std::string name = param.param.scene;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(PlannerScenes, TheCraneTakesItsLoadInsideTheTower) {
    const scenes::TaskPlan plan = scene("trolley-in");
    const scenes::SimulationResult result = run(plan);
    ASSERT_EQ(result.rejected, 0u);
    // The tower stands between 25 m and 35 m from the mast; the long way round is closed.
    const std::vector<double> radius = plannedValues(plan, result.tasks[0], Phase::transport, "x");
    ASSERT_FALSE(radius.empty());
    EXPECT_LT(*std::min_element(radius.begin(), radius.end()), 25.0);
}

TEST(PlannerScenes, TheCraneSlewsTheLongWayRound) {
    const scenes::TaskPlan plan = scene("other-way-round");
    const scenes::SimulationResult result = run(plan);
    ASSERT_EQ(result.rejected, 0u);
    // From 0 (east) to north: not through 45 degrees, where the wall is, but clockwise, through
    // south and west (a slew of -270 degrees).
    const std::vector<double> slew = plannedValues(plan, result.tasks[0], Phase::transport, "theta");
    ASSERT_FALSE(slew.empty());
    EXPECT_LT(*std::min_element(slew.begin(), slew.end()), -180.0 * units::degree);
}

TEST(PlannerScenes, TheTowMotorGoesThroughTheGapOnItsLeft) {
    const scenes::TaskPlan plan = scene("gap-on-the-other-side");
    const scenes::SimulationResult result = run(plan);
    ASSERT_EQ(result.rejected, 0u);
    // The gap is between 4 m and 8 m north of the straight line.
    const std::vector<double> y = plannedValues(plan, result.tasks[0], Phase::to_pickup, "y");
    ASSERT_FALSE(y.empty());
    EXPECT_GT(*std::max_element(y.begin(), y.end()), 4.0);
}

TEST(PlannerScenes, TheTowMotorBacksOutOfTheDeadEnd) {
    const scenes::TaskPlan plan = scene("dead-end");
    const scenes::SimulationResult result = run(plan);
    ASSERT_EQ(result.rejected, 0u);
    // Its first planned steps drive it backwards (it faces the bay's end and cannot turn in it).
    const auto& out = result.tasks[0];
    const auto first = std::find_if(out.trajectory.begin(), out.trajectory.end(), [](const auto& s) { return s.planned; });
    ASSERT_NE(first, out.trajectory.end());
    const auto& model = *plan.robots[0].model;
    EXPECT_EQ(first->step.parameter, *model.findParameter("x"));
    EXPECT_EQ(first->step.direction, -1);
    // And out of the bay (its end wall 2.65 m ahead of where the truck's middle starts, its open end 5.5 m behind).
    const std::vector<double> x = plannedValues(plan, out, Phase::to_pickup, "x");
    EXPECT_LT(*std::min_element(x.begin(), x.end()), -4.0);
}

// Where there is no way, the task is rejected within the budget, and its sentence says where the
// script stopped and what the planner tried.
TEST(PlannerScenes, WhereNoWayExistsTheTaskIsRejectedWithBothHalvesOfTheSentence) {
    for (const auto& [file, script] :
         {std::pair<std::string, std::string>{"scenes/planner/courtyard.plan.yaml", "tower-crane.paper.motion:14: chain failed"},
          std::pair<std::string, std::string>{"scenes/infeasible/no-collision-free-motion.plan.yaml", "tower-crane.site.motion:14: chain failed"}}) {
        SCOPED_TRACE(file);
        const scenes::TaskPlan plan = scenes::loadTaskPlan(test::sourceRoot() / file);
        const scenes::SimulationResult result = run(plan);
        ASSERT_EQ(result.rejected, 1u);
        const scenes::TaskOutcome& out = result.tasks[0];
        EXPECT_EQ(out.rejection, scenes::Rejection::no_collision_free_motion);
        EXPECT_NE(out.reason.find(script), std::string::npos) << out.reason;
        const std::uint64_t budget = plan.robots[0].planner.budget;
        EXPECT_NE(out.reason.find(fmt::format("; then the planner (RRTConnect, a budget of {} step checks) found no way: ",
                                              budget == 20000 ? "20,000" : "100,000")),
                  std::string::npos)
            << out.reason;
        // Within its budget (and a quarter more to shorten a way, which it found none to shorten).
        std::size_t checks = 0;
        for (const auto& p : out.phases)
            for (const auto& s : p.run.searches) {
                EXPECT_FALSE(s.solved);
                EXPECT_LE(s.checks, budget + budget / 4);
                checks += s.checks;
            }
        EXPECT_GT(checks, 0u);
    }
    // The courtyard: the search went round until its budget was spent, and says how near it came
    // and what stopped it most; under the canopy, the goal itself is taken.
    const scenes::SimulationResult court = run(scene("courtyard"));
    EXPECT_NE(court.tasks[0].reason.find("no way within the budget; it kept "), std::string::npos) << court.tasks[0].reason;
    EXPECT_NE(court.tasks[0].reason.find(" m of the goal (the tool); what refused it most: 'court-"), std::string::npos) << court.tasks[0].reason;
    const scenes::SimulationResult canopy = run(scenes::loadTaskPlan(test::sourceRoot() / "scenes/infeasible/no-collision-free-motion.plan.yaml"));
    EXPECT_NE(canopy.tasks[0].reason.find("the goal itself is not free ('canopy' is there)"), std::string::npos) << canopy.tasks[0].reason;
}

// The same plan gives the same bytes, with the planner searching: its seed comes from the plan,
// and whatever else was planned in the process before does not change it.
TEST(PlannerScenes, SearchesAreDeterministic) {
    const scenes::TaskPlan plan = scene("gap-on-the-other-side");
    const std::string first = scenes::reportJson(plan, run(plan));
    (void)run(scene("trolley-in"));  // other searches in between
    EXPECT_EQ(scenes::reportJson(plan, run(plan)), first);
    // Another seed: another search (and, here, another way).
    scenes::TaskPlan reseeded = plan;
    reseeded.robots[0].planner.seed = 12345;
    const scenes::SimulationResult other = run(reseeded);
    EXPECT_EQ(other.rejected, 0u);
}

// Every planner rubicon offers, on a scene where the script is stuck: each searches
// deterministically, and every way found is followed to the goal.
TEST(PlannerScenes, EveryPlannerOffered) {
    std::size_t solved = 0;
    for (const std::string& algorithm : behaviours::plannerAlgorithms()) {
        SCOPED_TRACE(algorithm);
        scenes::TaskPlan plan = scene("other-way-round");
        plan.robots[0].planner.algorithm = algorithm;
        const scenes::SimulationResult a = run(plan), b = run(plan);
        EXPECT_EQ(scenes::reportJson(plan, a), scenes::reportJson(plan, b));
        solved += a.rejected == 0 ? 1 : 0;
        if (a.rejected == 0) EXPECT_LT(a.tasks[0].positionError, 1e-3);
        else EXPECT_NE(a.tasks[0].reason.find(fmt::format("then the planner ({}, ", algorithm)), std::string::npos) << a.tasks[0].reason;
    }
    EXPECT_GE(solved, behaviours::plannerAlgorithms().size() - 3) << "most planners should find the long way round";
}

// The demonstration building: the tow-motor's simple script with the planner behind it builds it
// in the same time as the script tuned for its site did alone (kept as test data), with nothing
// rejected; the crane's script is never stuck there.
TEST(DemonstrationBuilding, TheSimpleScriptWithThePlannerTakesAsLongAsTheTunedOneAlone) {
    const scenes::TaskPlan shipped = scenes::loadTaskPlan(test::sourceRoot() / "scenes/demo-building/building.plan.yaml");
    scenes::TaskPlan tuned = scriptOnly(shipped);
    for (scenes::RobotAgent& r : tuned.robots)
        if (r.behaviourFile.filename() == "tow-motor.motion")
            r.behaviour = std::make_shared<const behaviours::Program>(
                behaviours::loadProgram(test::sourceRoot() / "tests/data/tow-motor.site-tuned.motion", r.model));
    scenes::SimulationOptions options;
    options.recordReplay = false;
    const scenes::SimulationResult withPlanner = scenes::simulate(shipped, options), alone = scenes::simulate(tuned, options);
    EXPECT_EQ(alone.rejected, 0u);
    EXPECT_EQ(withPlanner.rejected, 0u);
    EXPECT_DOUBLE_EQ(withPlanner.makespan, alone.makespan);
    std::size_t cranePlanned = 0, towPlanned = 0;
    for (const scenes::TaskOutcome& t : withPlanner.tasks)
        for (const behaviours::PhaseRun& p : t.phases) {
            const scenes::RobotAgent& agent = shipped.robots[shipped.tasks[t.task].robot];
            (agent.behaviourFile.filename() == "tow-motor.motion" ? towPlanned : cranePlanned) += p.run.planned;
        }
    EXPECT_EQ(cranePlanned, 0u) << "the crane's script is never stuck on the demonstration site";
    EXPECT_GT(towPlanned, 0u) << "the simple tow-motor script is, and the planner finds its way";
}
