// Lift utilisation (docs/cli.md, "lift"; docs/task-plans.md, "lifts"): the share of a crane's load
// chart at the pick-up, at the worst point of the committed path and at the set-down, checked
// against figures worked out by hand from a chart chosen so that they are exact; the flags at the
// plan's thresholds; the thresholds' bad input, located; and the rigging counted in every load.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

// The shipped tower crane with a chart of our own: 10 t out to 20 m, then straight down to 5 t at
// 40 m, so 7.5 t at 30 m (capacity = 10 t - 0.25 t/m x (r - 20 m)); `rigging` its load.rigging
// line, if any.
std::string craneFile(const std::string& rigging = "") {
    std::ifstream in(test::sourceRoot() / "robots/tower-crane.robot.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string robot = text.str();
    const std::size_t from = robot.find("\nload:\n"), to = robot.find("\n# Inverse kinematics");
    EXPECT_NE(from, std::string::npos);
    EXPECT_NE(to, std::string::npos);
    robot.replace(from, to - from,
                  "\nload:\n  frame: tool\n  max: 10 t\n" + rigging + "  chart:\n    - [2.5 m, 10 t]\n    - [20 m, 10 t]\n    - [40 m, 5 t]\n");
    return test::writeFile("chart.robot.yaml", robot).string();
}

// Raise, trolley out to 30 m, slew, trolley back in, lower (carrying, to 30 cm above the set-down,
// where the crew turns the load): a path that swings out beyond both
// of its ends (each at 20 m).
std::string swingOutScript() {
    return test::writeFile("swing-out.motion",
                           "units length m;\n"
                           "chain { move_to (z, max(z, 2 + goal(z))) };\n"
                           "chain { move_to (x, 30) };\n"
                           "chain { move_to (θ, goal(θ)) };\n"
                           "chain { move_to (x, goal(x)) };\n"
                           "which { transport: chain { move_to (z, 0.3 + goal(z)) }; default: chain { move_to (z, goal(z)) }; };\n")
        .string();
}

// A 6 t block picked up at 20 m and set down at 20 m on the other side of the crane; `task` more
// keys of its task, `rigging` the crane's load.rigging line.
std::string planText(const std::string& lifts, const std::string& delivery, const std::string& task = "", const std::string& rigging = "") {
    return fmt::format(R"yaml(plan: swing-out
{}site:
  ground: {{size: [100, 100]}}
components:
  B-1:
    kind: block
    box: [1, 1, 1]
    mass: 6 t
    delivery: "{}"
    placement: "translate(0, 20, 0.5)"
    hold: "translate(0, 0, 0.5)"
agents:
  crane:
    robot: {}
    behaviour: {}
    initial: {{theta: 0, x: 20, z: 10}}
tasks:
  - {{id: T-1, component: B-1, robot: crane{}}}
)yaml",
                       lifts, delivery, craneFile(rigging), swingOutScript(), task);
}

scenes::TaskPlan planWith(const std::string& lifts, const std::string& delivery = "translate(20, 0, 0.5)", const std::string& task = "",
                          const std::string& rigging = "") {
    return scenes::loadTaskPlan(test::writeFile("swing-out.plan.yaml", planText(lifts, delivery, task, rigging)));
}

nlohmann::json liftOf(const scenes::TaskPlan& plan, const scenes::SimulationResult& result) {
    return nlohmann::json::parse(scenes::reportJson(plan, result)).at("tasks").at(0).at("lift");
}

// Every error as "line:column: message".
std::vector<std::string> thresholdErrors(const std::string& lifts) {
    try {
        planWith(lifts);
    } catch (const InputError& e) {
        return test::errorLines(e);
    }
    return {};
}

std::string joined(const std::vector<std::string>& lines) {
    std::string all;
    for (const std::string& l : lines) all += l + "\n";
    return all;
}

}  // namespace

TEST(LiftUtilisation, TheSharesAtThePickUpTheWorstPointOfThePathAndTheSetDown) {
    const scenes::TaskPlan plan = planWith("");
    const scenes::SimulationResult result = scenes::simulate(plan);
    ASSERT_TRUE(result.tasks.at(0).feasible) << result.tasks.at(0).reason;
    const nlohmann::json lift = liftOf(plan, result);
    EXPECT_DOUBLE_EQ(lift.at("mass_kg").get<double>(), 6000.0);
    EXPECT_DOUBLE_EQ(lift.at("rigging_mass_kg").get<double>(), 0.0);  // the robot file gives none
    EXPECT_DOUBLE_EQ(lift.at("load_kg").get<double>(), 6000.0);
    EXPECT_DOUBLE_EQ(lift.at("pick_up_radius_m").get<double>(), 20.0);
    EXPECT_DOUBLE_EQ(lift.at("pick_up_capacity_kg").get<double>(), 10000.0);
    EXPECT_DOUBLE_EQ(lift.at("pick_up_share").get<double>(), 0.6);  // 6 t of 10 t
    // The trolley ran out to 30 m with the block on the hook: 7.5 t there, 6 / 7.5 = 0.8.
    EXPECT_DOUBLE_EQ(lift.at("path_worst_radius_m").get<double>(), 30.0);
    EXPECT_DOUBLE_EQ(lift.at("path_worst_capacity_kg").get<double>(), 7500.0);
    EXPECT_DOUBLE_EQ(lift.at("path_worst_share").get<double>(), 0.8);
    EXPECT_DOUBLE_EQ(lift.at("set_down_radius_m").get<double>(), 20.0);
    EXPECT_DOUBLE_EQ(lift.at("set_down_share").get<double>(), 0.6);
    EXPECT_DOUBLE_EQ(lift.at("chart_share").get<double>(), 0.8);
    EXPECT_EQ(lift.at("flag"), "warning");  // above the default 75 %, not above 90 %
}

TEST(LiftUtilisation, ACheckKnowsOnlyTheTwoEnds) {
    const scenes::TaskPlan plan = planWith("");
    const nlohmann::json lift = liftOf(plan, scenes::checkFeasibility(plan));
    EXPECT_TRUE(lift.at("path_worst_radius_m").is_null());
    EXPECT_TRUE(lift.at("path_worst_share").is_null());
    EXPECT_DOUBLE_EQ(lift.at("chart_share").get<double>(), 0.6);
    EXPECT_EQ(lift.at("flag"), "none");
}

TEST(LiftUtilisation, FlagsAtTheThresholds) {
    scenes::TaskPlan plan = planWith("");
    const scenes::SimulationResult result = scenes::simulate(plan);
    ASSERT_TRUE(result.tasks.at(0).feasible) << result.tasks.at(0).reason;
    // A share exactly on a line is not over it.
    plan.lifts = {0.8, 0.9};
    EXPECT_EQ(liftOf(plan, result).at("flag"), "none");
    plan.lifts = {0.7999, 0.9};
    EXPECT_EQ(liftOf(plan, result).at("flag"), "warning");
    plan.lifts = {0.7, 0.8};
    EXPECT_EQ(liftOf(plan, result).at("flag"), "warning");
    plan.lifts = {0.7, 0.7999};
    EXPECT_EQ(liftOf(plan, result).at("flag"), "critical");
    const nlohmann::json lifts = nlohmann::json::parse(scenes::reportJson(plan, result)).at("lifts");
    EXPECT_EQ(lifts.at("lifts"), 1);
    EXPECT_EQ(lifts.at("criticals"), 1);
    EXPECT_EQ(lifts.at("warnings"), 0);
    EXPECT_EQ(lifts.at("charts").at(0).at("chart"), nlohmann::json::parse("[[2.5, 10000.0], [20.0, 10000.0], [40.0, 5000.0]]"));
    const std::string summary = scenes::summaryText(plan, result);
    EXPECT_NE(
        summary.find("lifts: 1 against a load chart, the highest 80.0% (T-1); over the warning line (70%): 0, over the critical line (79.99%): 1"),
        std::string::npos)
        << summary;
    EXPECT_NE(summary.find("  T-1: critical: 80.0% of the chart on the way (30.0 m); pick-up 60.0%, on the way 80.0%, set-down 60.0%"),
              std::string::npos)
        << summary;
}

TEST(LiftUtilisation, ThePlanSetsTheThresholds) {
    const scenes::TaskPlan plan = planWith("lifts: {warning: 50 %, critical: 87.5%}\n");
    EXPECT_DOUBLE_EQ(plan.lifts.warning, 0.5);
    EXPECT_DOUBLE_EQ(plan.lifts.critical, 0.875);
    const scenes::SimulationResult check = scenes::checkFeasibility(plan);
    EXPECT_EQ(liftOf(plan, check).at("flag"), "warning");  // 0.6 at both ends
    const std::string summary = scenes::summaryText(plan, check);
    EXPECT_NE(summary.find("over the warning line (50%): 1, over the critical line (87.5%): 0"), std::string::npos) << summary;
    const scenes::TaskPlan one = planWith("lifts: {critical: 95 %}\n");
    EXPECT_DOUBLE_EQ(one.lifts.warning, 0.75);
    EXPECT_DOUBLE_EQ(one.lifts.critical, 0.95);
}

TEST(LiftUtilisation, BadThresholdsAreLocated) {
    // The plan's second line holds `lifts`: "lifts: {warning: " is 17 characters.
    EXPECT_EQ(joined(thresholdErrors("lifts: {warning: 0.75}\n")), "2:18: 'lifts.warning' must be a percentage, like 75 %; found '0.75'\n");
    EXPECT_EQ(joined(thresholdErrors("lifts: {warning: 75 t}\n")), "2:18: 'lifts.warning' must be a percentage, like 75 %; found '75 t'\n");
    EXPECT_EQ(joined(thresholdErrors("lifts: {warning: 120 %}\n")), "2:18: 'lifts.warning' must be above 0 % and at most 100 %; found 120 %\n");
    EXPECT_EQ(joined(thresholdErrors("lifts: {warning: 95 %, critical: 90 %}\n")),
              "2:18: 'lifts.warning' (95 %) is above 'lifts.critical' (90 %): a lift is a warning before it is critical\n");
    EXPECT_EQ(joined(thresholdErrors("lifts: {critical: 60 %}\n")),
              "2:19: 'lifts.warning' (75 %) is above 'lifts.critical' (60 %): a lift is a warning before it is critical\n");
    const std::vector<std::string> unknown = thresholdErrors("lifts: {warn: 80 %}\n");
    ASSERT_EQ(unknown.size(), 1u);
    EXPECT_TRUE(unknown[0].starts_with("2:9: ")) << unknown[0];
}

TEST(LiftUtilisation, ALiftBeyondTheChartIsCritical) {
    // Delivered at 45 m, beyond the chart's last point (40 m): no capacity there, so no share.
    const scenes::TaskPlan plan = planWith("", "translate(45, 0, 0.5)");
    const scenes::SimulationResult result = scenes::checkFeasibility(plan);
    const nlohmann::json lift = liftOf(plan, result);
    EXPECT_DOUBLE_EQ(lift.at("pick_up_capacity_kg").get<double>(), 0.0);
    EXPECT_TRUE(lift.at("pick_up_share").is_null());
    EXPECT_DOUBLE_EQ(lift.at("set_down_share").get<double>(), 0.6);
    EXPECT_TRUE(lift.at("chart_share").is_null());
    EXPECT_EQ(lift.at("flag"), "critical");
    const std::string summary = scenes::summaryText(plan, result);
    EXPECT_NE(summary.find("  T-1: critical: beyond the chart at the pick-up (45.0 m); pick-up beyond the chart, set-down 60.0%\n"),
              std::string::npos)
        << summary;
}

// Rigging (docs/robot-files.md, "Loads and load charts"): the hook block, slings and spreader hang
// from the hook with every load, so the chart is read for the component and the rigging together.
TEST(LiftUtilisation, TheCranesRiggingIsPartOfEveryLoad) {
    const scenes::TaskPlan plan = planWith("", "translate(20, 0, 0.5)", "", "  rigging: 500 kg\n");
    const scenes::SimulationResult result = scenes::simulate(plan);
    ASSERT_TRUE(result.tasks.at(0).feasible) << result.tasks.at(0).reason;
    const nlohmann::json lift = liftOf(plan, result);
    EXPECT_DOUBLE_EQ(lift.at("mass_kg").get<double>(), 6000.0);
    EXPECT_DOUBLE_EQ(lift.at("rigging_mass_kg").get<double>(), 500.0);
    EXPECT_DOUBLE_EQ(lift.at("load_kg").get<double>(), 6500.0);
    EXPECT_DOUBLE_EQ(lift.at("pick_up_share").get<double>(), 0.65);       // 6.5 t of 10 t
    EXPECT_DOUBLE_EQ(lift.at("path_worst_share").get<double>(), 0.8667);  // 6.5 t of 7.5 t at 30 m
    EXPECT_DOUBLE_EQ(lift.at("set_down_share").get<double>(), 0.65);
    EXPECT_DOUBLE_EQ(lift.at("chart_share").get<double>(), 0.8667);
    EXPECT_EQ(lift.at("flag"), "warning");
}

TEST(LiftUtilisation, ATaskGivesItsLiftItsOwnRigging) {
    // A spreader beam: 1 t of rigging on this lift instead of the crane's 0.5 t, so 7 t in all.
    const scenes::TaskPlan plan = planWith("", "translate(20, 0, 0.5)", ", rigging: 1 t", "  rigging: 500 kg\n");
    const scenes::SimulationResult result = scenes::simulate(plan);
    ASSERT_TRUE(result.tasks.at(0).feasible) << result.tasks.at(0).reason;
    const nlohmann::json lift = liftOf(plan, result);
    EXPECT_DOUBLE_EQ(lift.at("rigging_mass_kg").get<double>(), 1000.0);
    EXPECT_DOUBLE_EQ(lift.at("load_kg").get<double>(), 7000.0);
    EXPECT_DOUBLE_EQ(lift.at("pick_up_share").get<double>(), 0.7);
    EXPECT_DOUBLE_EQ(lift.at("path_worst_share").get<double>(), 0.9333);  // 7 t of 7.5 t
    EXPECT_EQ(lift.at("flag"), "critical");
    const std::string summary = scenes::summaryText(plan, result);
    EXPECT_NE(summary.find("  T-1: critical: 93.3% of the chart on the way (30.0 m); pick-up 70.0%, on the way 93.3%, set-down 70.0%; load "
                           "7.00 t with 1.00 t of rigging\n"),
              std::string::npos)
        << summary;
    // The task's 0 is a value of its own, not "the crane's".
    const scenes::TaskPlan none = planWith("", "translate(20, 0, 0.5)", ", rigging: 0 kg", "  rigging: 500 kg\n");
    EXPECT_DOUBLE_EQ(liftOf(none, scenes::checkFeasibility(none)).at("load_kg").get<double>(), 6000.0);
}

TEST(LiftUtilisation, TheRiggingCountsAgainstTheCapacity) {
    // 6 t and 4.5 t of rigging is 10.5 t, over the 10 t at the pick-up: rejected before it moves.
    const scenes::TaskPlan plan = planWith("", "translate(20, 0, 0.5)", ", rigging: 4.5 t");
    const scenes::SimulationResult check = scenes::checkFeasibility(plan);
    EXPECT_FALSE(check.tasks.at(0).feasible);
    EXPECT_EQ(check.tasks.at(0).rejection, scenes::Rejection::over_capacity);
    EXPECT_EQ(check.tasks.at(0).reason,
              "'B-1' (10.50 t with 4.50 t of rigging) is over the capacity of 'crane' at its pick-up: 10.00 t at 20.0 m radius");
    // 6 t and 2 t is 8 t: within the 10 t at both ends, over the 7.5 t at 30 m where the script
    // runs the trolley out: the engine's check of every step lets the trolley go only to 28 m,
    // where the chart gives 8 t (without the rigging it goes to 30 m: the first test).
    const scenes::TaskPlan out = planWith("", "translate(20, 0, 0.5)", ", rigging: 2 t");
    EXPECT_TRUE(scenes::checkFeasibility(out).tasks.at(0).feasible);
    const scenes::SimulationResult run = scenes::simulate(out);
    ASSERT_TRUE(run.tasks.at(0).feasible) << run.tasks.at(0).reason;
    const nlohmann::json lift = liftOf(out, run);
    EXPECT_DOUBLE_EQ(lift.at("path_worst_radius_m").get<double>(), 28.0);
    EXPECT_DOUBLE_EQ(lift.at("path_worst_capacity_kg").get<double>(), 8000.0);
    EXPECT_DOUBLE_EQ(lift.at("path_worst_share").get<double>(), 1.0);
}

namespace {

// Every error as "FILE:line:column: message", FILE without its folder.
std::vector<std::string> riggingErrors(const std::string& task, const std::string& rigging) {
    std::vector<std::string> out;
    try {
        planWith("", "translate(20, 0, 0.5)", task, rigging);
    } catch (const InputError& e) {
        for (const Diagnostic& d : e.diagnostics().all())
            if (d.severity == Severity::error)
                out.push_back(fmt::format("{}:{}:{}: {}", std::filesystem::path(d.where.source->path).filename().string(), d.where.line,
                                          d.where.column, d.message));
    }
    return out;
}

}  // namespace

TEST(LiftUtilisation, BadRiggingIsLocated) {
    // The robot file's `load:` is its line 54: `rigging:` is the third line after it.
    const std::vector<std::string> negative = riggingErrors("", "  rigging: -1 t\n");
    ASSERT_EQ(negative.size(), 1u) << joined(negative);
    EXPECT_EQ(negative[0],
              "chart.robot.yaml:57:12: load.rigging (hook block, slings) must be at least 0 and below load.max (10000 kg); got -1000 kg");
    const std::vector<std::string> length = riggingErrors("", "  rigging: 2 m\n");
    ASSERT_EQ(length.size(), 1u) << joined(length);
    EXPECT_TRUE(length[0].starts_with("chart.robot.yaml:57:12: ")) << length[0];
    EXPECT_NE(length[0].find("load.rigging"), std::string::npos) << length[0];
    const std::vector<std::string> all = riggingErrors("", "  rigging: 10 t\n");
    ASSERT_EQ(all.size(), 1u) << joined(all);
    EXPECT_EQ(all[0], "chart.robot.yaml:57:12: load.rigging (hook block, slings) must be at least 0 and below load.max (10000 kg); got 10000 kg");
    // The plan's task is its line 18: "  - {id: T-1, component: B-1, robot: crane, rigging: " is 53 characters.
    const std::vector<std::string> task = riggingErrors(", rigging: -0.5 t", "");
    ASSERT_EQ(task.size(), 1u) << joined(task);
    EXPECT_EQ(task[0], "swing-out.plan.yaml:18:54: 'rigging' (what hangs from the hook with the component) must not be negative; got -500 kg");
    const std::vector<std::string> seconds = riggingErrors(", rigging: 3 s", "");
    ASSERT_EQ(seconds.size(), 1u) << joined(seconds);
    EXPECT_TRUE(seconds[0].starts_with("swing-out.plan.yaml:18:54: ")) << seconds[0];
    EXPECT_NE(seconds[0].find("'rigging'"), std::string::npos) << seconds[0];
}
