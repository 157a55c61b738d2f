// Task plans: what a good plan loads into, and every kind of bad input, each reported at
// file:line:column with what was expected (docs/task-plans.md).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <numbers>

#include "rubicon/scenes/task_plan.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

// A small valid plan; each test replaces one piece of it. Robot and behaviour files are the
// shipped ones, named by absolute path since the plan is written to a temporary folder.
struct PlanText {
    std::string components = R"yaml(components:
  W-1:
    kind: wall_panel
    box: [5, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(-15, 10, 2.55)"
    placement: "translate(18, 8, 1.35)"
    hold: "translate(0, 0, 1.35)"
  P-1:
    kind: pallet
    box: [1.2, 1.0, 0.144]
    mass: 1 t
    delivery: "translate(-10, -20, 0.072)"
    placement: "translate(12, 0, 0.072)"
)yaml";
    std::string agents;
    std::string zones = R"yaml(keep_out:
  office: {box: [6, 4, 60], pose: "translate(-30, -30, 30)", active: always}
  grouting: {box: [8, 8, 60], pose: "translate(0, 18, 30)", during: [G-1]}
)yaml";
    std::string tasks = R"yaml(tasks:
  - {id: T-1, component: W-1, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min}
  - {id: S-1, component: P-1, robot: tow, place: "translate(5, -20, 0.072)", final: false}
  - {id: L-1, component: P-1, robot: crane, hold: "translate(0, 0, 0.072)", after: [S-1]}
  - {id: G-1, crew: crew, duration: 1.5 h, after: [T-1]}
)yaml";
    PlanText() {
        const std::string root = test::sourceRoot().string();
        agents =
            "agents:\n"
            "  crane:\n"
            "    robot: " +
            root +
            "/robots/tower-crane.robot.yaml\n"
            "    behaviour: " +
            root +
            "/behaviours/tower-crane.site.motion\n"
            "    initial: {theta: 146, x: 18, z: 12}\n"
            "    hourly_cost: 25000\n"
            "  tow:\n"
            "    robot: " +
            root +
            "/robots/tow-motor.robot.yaml\n"
            "    behaviour: " +
            root +
            "/behaviours/tow-motor.motion\n"
            "    placement: \"translate(-18, -20, 0)\"\n"
            "  crew:\n"
            "    crew: 4\n"
            "    hourly_cost: 4500\n";
    }
    std::string text() const { return "plan: test\ncurrency: JPY\nsite:\n  ground: {size: [120, 120]}\n" + components + agents + zones + tasks; }
};

scenes::TaskPlan load(const std::string& text, const std::string& name = "test.plan.yaml") {
    return scenes::loadTaskPlan(test::writeFile(name, text));
}

// Every error as "line:column: message".
std::vector<std::string> errorsOf(const std::string& text) {
    try {
        load(text);
    } catch (const InputError& e) {
        return test::errorLines(e);
    }
    return {};
}

// The line (1-based) of the first line of `text` holding `needle`.
int lineOf(const std::string& text, const std::string& needle) {
    int line = 1;
    for (std::size_t at = 0, end; at < text.size(); at = end + 1, ++line) {
        end = text.find('\n', at);
        if (end == std::string::npos) end = text.size();
        if (text.substr(at, end - at).find(needle) != std::string::npos) return line;
    }
    return 0;
}

::testing::AssertionResult hasError(const std::vector<std::string>& errors, int line, const std::string& part) {
    for (const std::string& e : errors)
        if (e.starts_with(std::to_string(line) + ":") && e.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    std::string all;
    for (const std::string& e : errors) all += "\n  " + e;
    return ::testing::AssertionFailure() << "no error on line " << line << " containing '" << part << "'; errors:" << all;
}

}  // namespace

TEST(TaskPlan, TheGoodPlanLoads) {
    const PlanText p;
    const scenes::TaskPlan plan = load(p.text());
    EXPECT_EQ(plan.name, "test");
    ASSERT_EQ(plan.components.size(), 2u);
    EXPECT_NEAR(plan.components[0].mass, 5 * 0.18 * 2.7 * 2400, 1e-6);
    EXPECT_NEAR(plan.components[1].mass, 1000, 1e-9);
    ASSERT_EQ(plan.robots.size(), 2u);
    ASSERT_EQ(plan.crews.size(), 1u);
    EXPECT_EQ(plan.crews[0].size, 4);
    EXPECT_NEAR(plan.crews[0].hourlyCost(), 18000, 1e-9);
    ASSERT_EQ(plan.tasks.size(), 4u);
    EXPECT_EQ(plan.tasks[0].connectTime, 180.0);
    EXPECT_EQ(plan.tasks[3].kind, scenes::TaskSpec::Kind::crew);
    EXPECT_EQ(plan.tasks[3].duration, 5400.0);
    EXPECT_EQ(plan.tasks[3].predecessors, std::vector<std::size_t>{0});
    ASSERT_EQ(plan.zones.size(), 2u);
    EXPECT_TRUE(plan.zones[0].always);
    EXPECT_EQ(plan.zones[1].duringTasks, std::vector<std::size_t>{3});
    // The pallet set down at the staging point is picked up there by its next task.
    ASSERT_TRUE(plan.tasks[2].pick.has_value());
    EXPECT_LT((plan.tasks[2].pick->translation() - Eigen::Vector3d(5, -20, 0.072)).norm(), 1e-12);
    EXPECT_FALSE(plan.tasks[1].final);
    EXPECT_TRUE(plan.tasks[2].final);
}

TEST(TaskPlan, JsonIsAcceptedToo) {
    const std::string root = test::sourceRoot().string();
    const std::string json = std::string(R"json({"plan": "json", "site": {"ground": {"size": [50, 50]}},
 "components": {"W-1": {"kind": "wall_panel", "box": [5, 0.18, 2.7], "mass": "5.8 t",
   "delivery": "translate(-15, 10, 2.55)", "placement": "translate(18, 8, 1.35)"}},
 "agents": {"crane": {"robot": ")json") +
        root + R"json(/robots/tower-crane.robot.yaml", "behaviour": ")json" + root +
        R"json(/behaviours/tower-crane.site.motion"}},
 "tasks": [{"id": "T-1", "component": "W-1", "robot": "crane"}]})json";
    const scenes::TaskPlan plan = load(json, "test.plan.json");
    EXPECT_EQ(plan.name, "json");
    EXPECT_NEAR(plan.components[0].mass, 5800, 1e-9);
    EXPECT_EQ(plan.tasks.size(), 1u);
}

TEST(TaskPlanErrors, UnknownField) {
    PlanText p;
    p.components.replace(p.components.find("    hold:"), 9, "    hould:");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "hould:"), "'hould'"));
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "hould:"), "did you mean 'hold'"));
}

TEST(TaskPlanErrors, UnknownTopLevelField) {
    PlanText p;
    const std::string text = p.text() + "schedule: fast\n";
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "schedule:"), "'schedule'"));
}

TEST(TaskPlanErrors, MissingPlanFile) {
    try {
        scenes::loadTaskPlan(test::temporaryFolder() / "nowhere.plan.yaml");
        FAIL() << "a missing plan loaded";
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("nowhere.plan.yaml"), std::string::npos) << e.diagnostics().formatAll();
    }
}

TEST(TaskPlanErrors, MissingRobotFile) {
    PlanText p;
    p.agents.replace(p.agents.find("tow-motor.robot.yaml"), 20, "tow-mower.robot.yaml");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "tow-mower"), "tow-mower.robot.yaml"));
}

TEST(TaskPlanErrors, MissingBehaviourFile) {
    PlanText p;
    p.agents.replace(p.agents.find("tower-crane.site.motion"), 23, "tower-crane.none.motion");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "tower-crane.none.motion"), "tower-crane.none.motion"));
}

TEST(TaskPlanErrors, ComponentPlacedByNoTask) {
    PlanText p;
    p.components +=
        "  W-2:\n    kind: wall_panel\n    box: [3, 0.18, 2.7]\n    mass: 3 t\n"
        "    delivery: \"translate(-15, 10, 2.55)\"\n    placement: \"translate(10, 8, 1.35)\"\n";
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "W-2:"), "component 'W-2' is placed by no task"));
}

TEST(TaskPlanErrors, ComponentOnlySetDownOnTheWayIsNotPlaced) {
    PlanText p;
    p.tasks.replace(p.tasks.find("  - {id: L-1"), p.tasks.find("  - {id: G-1") - p.tasks.find("  - {id: L-1"), "");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "P-1:"), "component 'P-1' is placed by no task"));
}

TEST(TaskPlanErrors, TaskNamingAMissingComponent) {
    PlanText p;
    p.tasks.replace(p.tasks.find("component: W-1"), 14, "component: W-7");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "W-7"), "no component 'W-7'"));
}

TEST(TaskPlanErrors, TaskNamingACrewAsItsRobot) {
    PlanText p;
    p.tasks.replace(p.tasks.find("robot: crane, crew"), 12, "robot: crew,");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "id: T-1"), "'crew' is not a robot"));
}

TEST(TaskPlanErrors, CycleInPredecessors) {
    PlanText p;
    p.tasks.replace(p.tasks.find("disconnect: 4 min}"), 18, "disconnect: 4 min, after: [G-1]}");
    const std::string text = p.text();
    const auto errors = errorsOf(text);
    ASSERT_FALSE(errors.empty());
    bool found = false;
    for (const std::string& e : errors)
        found = found || (e.find("cycle") != std::string::npos && e.find("T-1") != std::string::npos && e.find("G-1") != std::string::npos);
    EXPECT_TRUE(found) << errors.front();
}

TEST(TaskPlanErrors, PredecessorThatDoesNotExist) {
    PlanText p;
    p.tasks.replace(p.tasks.find("after: [T-1]"), 12, "after: [T-9]");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "T-9"), "no task 'T-9'"));
}

TEST(TaskPlanErrors, PlacementInTheWrongUnits) {
    PlanText p;
    p.components.replace(p.components.find("translate(18, 8, 1.35)"), 22, "translate(18 deg, 8, 1.35)");
    const std::string text = p.text();
    const auto errors = errorsOf(text);
    ASSERT_FALSE(errors.empty());
    EXPECT_TRUE(hasError(errors, lineOf(text, "18 deg"), "length")) << errors.front();
}

TEST(TaskPlanErrors, DurationInTheWrongUnits) {
    PlanText p;
    p.tasks.replace(p.tasks.find("connect: 3 min"), 14, "connect: 3 m");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "connect: 3 m,"), "'connect' must be a time"));
}

TEST(TaskPlanErrors, DuplicateTaskIds) {
    PlanText p;
    p.tasks.replace(p.tasks.find("id: G-1"), 7, "id: T-1");
    p.zones.replace(p.zones.find("during: [G-1]"), 13, "during: [T-1]");
    const std::string text = p.text();
    const int second = lineOf(text, "id: T-1, crew");
    EXPECT_TRUE(hasError(errorsOf(text), second, "T-1"));
}

TEST(TaskPlanErrors, DuplicateComponentIds) {
    PlanText p;
    p.components +=
        "  W-1:\n    kind: wall_panel\n    box: [3, 0.18, 2.7]\n    mass: 3 t\n"
        "    delivery: \"translate(-15, 10, 2.55)\"\n    placement: \"translate(10, 8, 1.35)\"\n";
    const std::string text = p.text();
    const auto errors = errorsOf(text);
    ASSERT_FALSE(errors.empty());
    bool found = false;
    for (const std::string& e : errors) found = found || e.find("W-1") != std::string::npos;
    EXPECT_TRUE(found) << errors.front();
}

TEST(TaskPlanErrors, MissingRequiredKey) {
    PlanText p;
    p.components.replace(p.components.find("    placement: \"translate(18"),
                         p.components.find("    hold:") - p.components.find("    placement: \"translate(18"), "");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "  W-1:") + 1, "placement"));
}

TEST(TaskPlanErrors, BothMassAndDensity) {
    PlanText p;
    p.components.replace(p.components.find("    density: 2400 kg/m3"), 23, "    density: 2400 kg/m3\n    mass: 5 t");
    const std::string text = p.text();
    const auto errors = errorsOf(text);
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors.front().find("mass"), std::string::npos) << errors.front();
}

TEST(TaskPlanErrors, ZoneDuringAnUnknownTask) {
    PlanText p;
    p.zones.replace(p.zones.find("during: [G-1]"), 13, "during: [G-2]");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "G-2"), "G-2"));
}

TEST(TaskPlanErrors, NotANumber) {
    PlanText p;
    p.agents.replace(p.agents.find("hourly_cost: 25000"), 18, "hourly_cost: .nan");
    const std::string text = p.text();
    EXPECT_FALSE(errorsOf(text).empty());
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, ".nan"), ""));
}

TEST(TaskPlanErrors, SeveralErrorsAreReportedInOnePass) {
    PlanText p;
    p.tasks.replace(p.tasks.find("component: W-1"), 14, "component: W-7");
    p.tasks.replace(p.tasks.find("after: [T-1]"), 12, "after: [T-9]");
    EXPECT_GE(errorsOf(p.text()).size(), 2u);
}

TEST(TaskPlan, AComponentMayBeAMesh) {
    PlanText p;
    const std::string mesh = (test::sourceRoot() / "tests/data/meshes/l-shape.obj").string();
    p.components.replace(p.components.find("    box: [5, 0.18, 2.7]"), 23, "    mesh: {file: " + mesh + "}");
    const scenes::TaskPlan plan = load(p.text());
    EXPECT_GE(plan.components[0].pieces.size(), 2u);  // a non-convex L, split into convex pieces
    EXPECT_GT(plan.components[0].mass, 0.0);
}

TEST(TaskPlanErrors, AMissingMeshFile) {
    PlanText p;
    p.components.replace(p.components.find("    box: [5, 0.18, 2.7]"), 23, "    mesh: {file: nowhere.obj}");
    const std::string text = p.text();
    const auto errors = errorsOf(text);
    EXPECT_TRUE(hasError(errors, lineOf(text, "nowhere.obj"), "nowhere.obj"));
}

// ---- Configured robots (docs/robot-files.md, "Dimensions") --------------------------------------

namespace {

const engine::ParameterSpec& toolParameter(const engine::RobotModel& model, engine::Axis axis) {
    for (const engine::ParameterSpec& p : model.parameters())
        if (p.transform == engine::TransformId::tool && p.axis == axis) return p;
    throw std::logic_error("no such parameter");
}

const engine::PartSpec& part(const engine::RobotModel& model, const std::string& name) {
    for (const engine::PartSpec& p : model.parts())
        if (p.name == name) return p;
    throw std::logic_error("no such part");
}

// A second crane beside the first, 60 m away, whose `configure:` line is `settings`.
PlanText withSecondCrane(const std::string& settings) {
    PlanText p;
    const std::string root = test::sourceRoot().string();
    p.agents.replace(p.agents.find("  crew:\n"), 0,
                     "  crane-2:\n"
                     "    robot: " +
                         root +
                         "/robots/tower-crane.robot.yaml\n"
                         "    behaviour: " +
                         root +
                         "/behaviours/tower-crane.site.motion\n"
                         "    placement: \"translate(60, 0, 0)\"\n" +
                         settings);
    return p;
}

}  // namespace

TEST(ConfiguredRobots, TwoCranesOfOneRobotFileStandAtTheHeightsTheirPlanGives) {
    PlanText p = withSecondCrane("    configure: {height: 30 m, jib: 40 m}\n    initial: {z: 20}\n");
    p.agents.replace(p.agents.find("    hourly_cost: 25000\n"), 0, "    configure: {height: 70 m}\n");
    const scenes::TaskPlan plan = load(p.text());
    ASSERT_EQ(plan.robots.size(), 3u);
    const engine::RobotModel& high = *plan.robots[0].model;
    const engine::RobotModel& low = *plan.robots[2].model;
    EXPECT_EQ(plan.robots[2].id, "crane-2");
    // The hook's range, the trolley's radius, the mast and the jib all follow the two figures.
    EXPECT_DOUBLE_EQ(toolParameter(high, engine::Axis::z).maximum, 70.0);
    EXPECT_DOUBLE_EQ(toolParameter(low, engine::Axis::z).maximum, 30.0);
    EXPECT_DOUBLE_EQ(toolParameter(high, engine::Axis::x).maximum, 50.0);  // its jib at the default
    EXPECT_DOUBLE_EQ(toolParameter(low, engine::Axis::x).maximum, 40.0);
    const auto mastHeight = [](const engine::RobotModel& m) {
        const engine::PartSpec& mast = part(m, "mast");
        return 2.0 * std::get<engine::BoxShape>(mast.pieces.front().shape).halfExtents.z();
    };
    EXPECT_DOUBLE_EQ(mastHeight(high), 70.5);
    EXPECT_DOUBLE_EQ(mastHeight(low), 30.5);
    EXPECT_DOUBLE_EQ(std::get<engine::BoxShape>(part(low, "jib").pieces.front().shape).halfExtents.x(), 20.25);
    // Each knows what it was given and what it kept.
    ASSERT_EQ(low.definition().dimensions.size(), 2u);
    EXPECT_TRUE(low.definition().dimensions[0].setByPlan);
    EXPECT_DOUBLE_EQ(low.definition().dimensions[0].value, 30.0);
    EXPECT_TRUE(high.definition().dimensions[0].setByPlan);
    EXPECT_FALSE(high.definition().dimensions[1].setByPlan);
    // The unconfigured tow-motor and the default crane of the same file are untouched.
    EXPECT_DOUBLE_EQ(toolParameter(*load(PlanText().text()).robots[0].model, engine::Axis::z).maximum, 50.0);
}

TEST(ConfiguredRobots, ADimensionTheFileDoesNotDeclareOrOutOfItsRangeIsLocated) {
    {
        const PlanText p = withSecondCrane("    configure: {heigth: 30 m}\n");
        const std::string text = p.text();
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "heigth"), "did you mean 'height'"));
    }
    {
        const PlanText p = withSecondCrane("    configure: {jib: 55 m}\n");
        const std::string text = p.text();
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "jib: 55"), "outside its range [30 m, 50 m]"));
    }
    {
        const PlanText p = withSecondCrane("    configure: {height: 40 deg}\n");
        const std::string text = p.text();
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "40 deg"), "is a length, not an angle"));
    }
    {
        PlanText p;
        p.agents.replace(p.agents.find("    placement: \"translate(-18, -20, 0)\"\n"), 0, "    configure: {height: 3 m}\n");
        const std::string text = p.text();
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "height: 3 m"), "declares no dimensions"));
    }
}

// ---- Start states: robots must not start inside each other or the site ---------------------------

TEST(StartStates, TwoRobotsThatStartInsideEachOtherAreALocatedErrorNamingBothParts) {
    // The second crane 20 m off, its jib (50 m, slewed towards the first) through the first's mast.
    PlanText p = withSecondCrane("    initial: {theta: 180}\n");
    p.agents.replace(p.agents.find("translate(60, 0, 0)"), 19, "translate(20, 0, 0)");
    const std::string text = p.text();
    const std::vector<std::string> errors = errorsOf(text);
    EXPECT_TRUE(hasError(errors, lineOf(text, "crane-2:"), "robot 'crane-2' starts inside robot 'crane'"));
    EXPECT_TRUE(hasError(errors, lineOf(text, "crane-2:"), "its part 'jib' overlaps 'crane "));
    EXPECT_EQ(errors.size(), 1u) << "the pair is named once";
    // Slewed away from each other, the same two cranes are fine.
    p.agents.replace(p.agents.find("theta: 180"), 10, "theta: 0");
    EXPECT_NO_THROW(load(p.text()));
}

TEST(StartStates, ARobotThatStartsInsideASiteObstacleIsALocatedError) {
    PlanText p;
    p.components.replace(0, 0, "  obstacles:\n    container: {kind: site, box: [6, 3, 3], pose: \"translate(-18, -20, 1.5)\"}\n");
    const std::string text = p.text();
    EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "  tow:"), "robot 'tow' starts inside 'container'"));
}

// ---- The start order: predecessors first, the plan's order only breaking ties --------------------

TEST(StartOrder, EveryTaskComesAfterItsPredecessorsAndOtherwiseInThePlansOrder) {
    PlanText p;
    // T-1 listed last, after the crew task that comes after it in the original.
    p.tasks = R"yaml(tasks:
  - {id: G-1, crew: crew, duration: 1.5 h, after: [T-1]}
  - {id: L-1, component: P-1, robot: crane, hold: "translate(0, 0, 0.072)", after: [S-1]}
  - {id: S-1, component: P-1, robot: tow, place: "translate(5, -20, 0.072)", final: false}
  - {id: T-1, component: W-1, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min}
)yaml";
    const scenes::TaskPlan plan = load(p.text());
    std::vector<std::string> ids;
    for (std::size_t t : scenes::startOrder(plan)) ids.push_back(plan.tasks[t].id);
    EXPECT_EQ(ids, (std::vector<std::string>{"S-1", "L-1", "T-1", "G-1"}));
    // The staged pallet is still picked up where the tow-motor set it down.
    ASSERT_TRUE(plan.tasks[1].pick.has_value());
    EXPECT_LT((plan.tasks[1].pick->translation() - Eigen::Vector3d(5, -20, 0.072)).norm(), 1e-12);
}

// ---- Keep-out zones tied to a robot's own task ----------------------------------------------------

TEST(KeepOutZones, AZoneActiveDuringARobotsOwnTaskIsWarnedOf) {
    PlanText p;
    p.zones.replace(p.zones.find("during: [G-1]"), 13, "during: [T-1]");
    const scenes::TaskPlan plan = load(p.text());
    const std::string warnings = plan.warnings.formatAll();
    EXPECT_NE(warnings.find("keep-out zone 'grouting' is active during 'T-1', a task of robot 'crane'"), std::string::npos) << warnings;
    EXPECT_EQ(load(PlanText().text()).warnings.formatAll().find("keep-out zone"), std::string::npos);
}

// ---- priority: right of way between robots ---------------------------------------------------------

TEST(Priority, TheListGivesEachRobotItsRankAndTheUnlistedComeLast) {
    PlanText p = withSecondCrane("");
    const scenes::TaskPlan plan = load(p.text() + "priority: [crane-2, crane]\n");
    ASSERT_EQ(plan.robots.size(), 3u);
    EXPECT_EQ(plan.robotPriority, (std::vector<std::size_t>{1, 3, 0}));  // crane, tow (unlisted), crane-2
}

TEST(Priority, AnUnknownRobotACrewOrARobotListedTwiceIsLocated) {
    const PlanText p;
    {
        const std::string text = p.text() + "priority: [crane, crame]\n";
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "priority:"), "no robot 'crame' among the agents; did you mean 'crane'"));
    }
    {
        const std::string text = p.text() + "priority: [crew]\n";
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "priority:"), "'crew' is a crew"));
    }
    {
        const std::string text = p.text() + "priority: [tow, tow]\n";
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "priority:"), "listed twice"));
    }
    {
        const std::string text = p.text() + "priority: crane\n";
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "priority:"), "is a list of robots"));
    }
}

TEST(SlewingSectors, AreReadInDegreesAndRefusedForARobotThatDoesNotSlew) {
    {
        PlanText p;
        p.agents.replace(p.agents.find("    hourly_cost: 25000\n"), 0,
                         "    slewing_sectors: [{from: 200 deg, to: 250 deg}, {from: -30, to: 30, with_load: true}]\n");
        const scenes::TaskPlan plan = load(p.text());
        ASSERT_EQ(plan.robots[0].sectors.size(), 2u);
        const behaviours::SlewSector& across = plan.robots[0].sectors[1];
        EXPECT_TRUE(across.loadedOnly);
        EXPECT_TRUE(across.contains(0.0));
        EXPECT_TRUE(across.contains(2.0 * std::numbers::pi - 0.1));  // -5.7 deg, across the zero
        EXPECT_FALSE(across.contains(std::numbers::pi));
        EXPECT_FALSE(plan.robots[0].sectors[0].loadedOnly);
    }
    {
        PlanText p;
        p.agents.replace(p.agents.find("    placement: \"translate(-18, -20, 0)\"\n"), 0, "    slewing_sectors: [{from: 0, to: 90}]\n");
        const std::string text = p.text();
        EXPECT_TRUE(hasError(errorsOf(text), lineOf(text, "slewing_sectors"), "robot 'tow' does not slew"));
    }
}
