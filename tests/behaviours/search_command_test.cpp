// The search command (docs/motion-language.md, "Search"): a script hands a phase to the planner,
// alone or as a chain's fallback, and is told plainly when no planner is behind it or none finds
// a way. Each step the planner proposes is swept and committed like a script's.
#include <gtest/gtest.h>

#include <algorithm>

#include "rubicon/behaviours/program.hpp"
#include "rubicon/behaviours/runner.hpp"
#include "test_support.hpp"

using namespace rubicon;
using behaviours::Phase;

namespace {

// A 1 m box that flies in x, y and z within a 20 m cube, in steps of 0.5 m.
std::shared_ptr<const engine::RobotModel> flyingBox() {
    return test::robotFromText(R"(
robot: box
base:
  parameters:
    x: {initial: 0, step: 0.5, min: -10, max: 10}
    y: {initial: 0, step: 0.5, min: -10, max: 10}
    z: {initial: 0, step: 0.5, min: -10, max: 10}
parts:
  body: {frame: base, box: [1, 1, 1]}
load: {max: 1 t}
)",
                               "flying-box.robot.yaml");
}

struct Flight {
    std::shared_ptr<const engine::RobotModel> model = flyingBox();
    engine::CollisionWorld world;
    engine::RobotId id = world.addRobot("box", model, engine::Pose::Identity(), model->initialValues());
    std::vector<behaviours::CommittedStep> trajectory;

    double value(const char* p) const { return world.configuration(id)[*model->findParameter(p)]; }
    behaviours::BehaviourRun run(const std::string& script, std::vector<double> goals, const std::string& planner = "RRTConnect",
                                 std::uint64_t budget = behaviours::kDefaultPlannerBudget) {
        Diagnostics d;
        auto parsed = behaviours::parseScript(std::make_shared<SourceText>(SourceText{"test.motion", script}), d);
        if (parsed) program_ = behaviours::bindScript(*parsed, model, d);
        if (!program_) {
            ADD_FAILURE() << d.formatAll();
            behaviours::BehaviourRun failed;
            failed.success = false;
            return failed;
        }
        behaviours::RunOptions options;
        options.planner.algorithm = planner;
        options.planner.budget = budget;
        return behaviours::runBehaviour(world, id, *program_, goals, {Phase::to_pickup, false}, {}, 0.0, trajectory, options);
    }

private:
    std::optional<behaviours::Program> program_;
};

// A wall across x = 2 from y = -10 to 10 and z = -10 to 1.5: the box passes only over it.
void addWall(engine::CollisionWorld& world) { world.addObstacle(test::box("wall", {0.4, 20, 11.5}, {2, 0, -4.25})); }

}  // namespace

TEST(SearchCommand, AloneTakesThePhaseToItsGoalOverAWall) {
    Flight f;
    addWall(f.world);
    const auto run = f.run("chain { search };", {4, 0, 0});
    ASSERT_TRUE(run.success) << run.reason;
    EXPECT_DOUBLE_EQ(f.value("x"), 4.0);
    EXPECT_DOUBLE_EQ(f.value("y"), 0.0);
    EXPECT_DOUBLE_EQ(f.value("z"), 0.0);
    EXPECT_EQ(run.movedBy(), "planner");
    EXPECT_EQ(run.planned, run.committed);
    ASSERT_EQ(run.searches.size(), 1u);
    EXPECT_TRUE(run.searches[0].forCommand);
    EXPECT_TRUE(run.searches[0].solved);
    double highest = -10;
    for (const auto& step : f.trajectory) {
        EXPECT_TRUE(step.planned);
        highest = std::max(highest, step.from[2]);
    }
    EXPECT_GE(highest, 2.0) << "the box's bottom clears the wall's top (1.5 m)";
}

TEST(SearchCommand, AsAChainsFallbackItTakesTheRestOfThePhase) {
    Flight f;
    addWall(f.world);
    // x first; where the wall refuses it, the planner, which keeps the chain until its way ends
    // at the goal.
    const auto run = f.run("chain { move_to(x, goal(x)), search };", {4, 0, 0});
    ASSERT_TRUE(run.success) << run.reason;
    EXPECT_DOUBLE_EQ(f.value("x"), 4.0);
    EXPECT_EQ(run.movedBy(), "script and planner");
    EXPECT_GT(run.planned, 0u);
    EXPECT_LT(run.planned, run.committed);
    ASSERT_EQ(run.searches.size(), 1u) << "one way, followed to its end";
    EXPECT_TRUE(run.searches[0].forCommand) << run.searches[0].summary;
    // The script's steps come first, then the planner's only.
    const auto firstPlanned = std::find_if(f.trajectory.begin(), f.trajectory.end(), [](const auto& s) { return s.planned; });
    EXPECT_TRUE(std::all_of(firstPlanned, f.trajectory.end(), [](const auto& s) { return s.planned; }));
    EXPECT_EQ(firstPlanned - f.trajectory.begin(), 2) << "x from 0 to 1 m, where the wall refuses the next step";
}

TEST(SearchCommand, WithNoPlannerBehindTheScriptItSaysSo) {
    Flight f;
    const auto run = f.run("chain { search };", {4, 0, 0}, "none");
    EXPECT_FALSE(run.success);
    EXPECT_NE(run.reason.find("search: no planner is behind this script (its agent's planner is none)"), std::string::npos) << run.reason;
    EXPECT_EQ(run.committed, 0u);
    EXPECT_DOUBLE_EQ(f.value("x"), 0.0);
}

TEST(SearchCommand, AtItsGoalItIsDone) {
    Flight f;
    const auto run = f.run("chain { search };", {0, 0, 0});
    EXPECT_TRUE(run.success) << run.reason;
    EXPECT_EQ(run.committed, 0u);
    EXPECT_TRUE(run.searches.empty()) << "nothing to search for";
}

TEST(SearchCommand, WhereNoWayExistsTheScriptIsToldWhatThePlannerTried) {
    Flight f;
    // A closed box around the goal.
    f.world.addObstacle(test::box("floor", {4, 4, 0.4}, {6, 6, 4}));
    f.world.addObstacle(test::box("roof", {4, 4, 0.4}, {6, 6, 8}));
    f.world.addObstacle(test::box("west", {0.4, 4, 4.4}, {4.2, 6, 6}));
    f.world.addObstacle(test::box("east", {0.4, 4, 4.4}, {7.8, 6, 6}));
    f.world.addObstacle(test::box("south", {4, 0.4, 4.4}, {6, 4.2, 6}));
    f.world.addObstacle(test::box("north", {4, 0.4, 4.4}, {6, 7.8, 6}));
    const auto run = f.run("chain { search };", {6, 6, 6}, "RRTConnect", 5000);
    EXPECT_FALSE(run.success);
    EXPECT_NE(run.reason.find("search: the planner (RRTConnect, a budget of 5,000 step checks) found no way"), std::string::npos) << run.reason;
    EXPECT_EQ(run.reason.find("search: search:"), std::string::npos) << run.reason;
    EXPECT_EQ(run.searches.size(), 1u) << "no second search from where the first found no way: " << run.reason;
    EXPECT_EQ(run.committed, 0u) << "nothing of a way that does not arrive is taken";
}
