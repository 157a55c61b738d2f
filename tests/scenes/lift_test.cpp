// A robot task's lift figures in report.json (docs/cli.md, "lift"), checked by hand against the
// tower crane's load chart (robots/tower-crane.robot.yaml).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

// The paper's panel plan, with the panel set down at `placement` and the robot files found from
// wherever the plan is written.
scenes::TaskPlan panelPlanSetDownAt(const std::string& placement) {
    const auto root = test::sourceRoot();
    std::ifstream in(root / "scenes/paper-panel/panel.plan.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string plan = text.str();
    for (std::size_t at = plan.find("../../"); at != std::string::npos; at = plan.find("../../")) plan.replace(at, 6, root.string() + "/");
    const std::string original = "placement: \"translate(18, 8, 1.55)\"";
    const std::size_t at = plan.find(original);
    EXPECT_NE(at, std::string::npos);
    if (at != std::string::npos) plan.replace(at, original.size(), "placement: \"" + placement + "\"");
    const auto file = test::temporaryFolder() / "panel.plan.yaml";
    std::ofstream(file) << plan;
    return scenes::loadTaskPlan(file);
}

const nlohmann::json& taskNamed(const nlohmann::json& report, const std::string& id) {
    for (const nlohmann::json& t : report.at("tasks"))
        if (t.at("id") == id) return t;
    throw std::runtime_error("no task " + id);
}

}  // namespace

TEST(Lift, TheFiguresAreTheLoadChartsAtThePickUpAndTheSetDown) {
    // Set down at 27.5 m: between the chart's 25 m (12.8 t) and 30 m (10.7 t) points, 11.75 t.
    const scenes::TaskPlan plan = panelPlanSetDownAt("translate(27.5, 0, 1.55)");
    const nlohmann::json report = nlohmann::json::parse(scenes::reportJson(plan, scenes::checkFeasibility(plan)));
    const nlohmann::json& lift = taskNamed(report, "T-panel").at("lift");
    EXPECT_DOUBLE_EQ(lift.at("mass_kg").get<double>(), 5832.0);  // 5 x 0.18 x 2.7 m at 2400 kg/m3
    // Picked up from the truck at (-15, 10): sqrt(15^2 + 10^2) = 18.028 m, in the chart's flat 16 t.
    EXPECT_DOUBLE_EQ(lift.at("pick_up_radius_m").get<double>(), 18.028);
    EXPECT_DOUBLE_EQ(lift.at("pick_up_capacity_kg").get<double>(), 16000.0);
    EXPECT_DOUBLE_EQ(lift.at("set_down_radius_m").get<double>(), 27.5);
    EXPECT_DOUBLE_EQ(lift.at("set_down_capacity_kg").get<double>(), 11750.0);
    // The worse of the two: 5832 / 11750.
    EXPECT_DOUBLE_EQ(lift.at("chart_share").get<double>(), 0.4963);
}

TEST(Lift, TheReportReadsBackWithItsLift) {
    const auto root = test::sourceRoot();
    const auto run = test::writeRunFolder(scenes::loadTaskPlan(root / "scenes/paper-panel/panel.plan.yaml"), test::temporaryFolder() / "run", false);
    const scenes::RunReport report = scenes::readRunReport(run / "report.json");
    ASSERT_EQ(report.tasks.size(), 2u);
    const scenes::RunTask& panel = report.tasks[1];
    ASSERT_TRUE(panel.lift);
    EXPECT_DOUBLE_EQ(panel.lift->mass, 5832.0);
    EXPECT_DOUBLE_EQ(panel.lift->pickUpRadius, 18.028);
    EXPECT_DOUBLE_EQ(panel.lift->setDownRadius, 19.698);  // (18, 8)
    EXPECT_DOUBLE_EQ(panel.lift->setDownCapacity, 16000.0);
    ASSERT_TRUE(panel.lift->chartShare);
    EXPECT_DOUBLE_EQ(*panel.lift->chartShare, 0.3645);  // 5832 / 16000
    // The trolley never ran out beyond the chart's flat 16 t (to 20 m) with the panel on the hook.
    ASSERT_TRUE(panel.lift->pathWorstCapacity);
    EXPECT_DOUBLE_EQ(*panel.lift->pathWorstCapacity, 16000.0);
    EXPECT_LE(*panel.lift->pathWorstRadius, 20.0);
    EXPECT_EQ(panel.lift->pathWorstShare, 0.3645);
    EXPECT_EQ(panel.lift->flag, "none");
    EXPECT_DOUBLE_EQ(report.lifts.warning, 0.75);
    EXPECT_DOUBLE_EQ(report.lifts.critical, 0.9);
    ASSERT_EQ(report.lifts.charts.size(), 1u);
    EXPECT_EQ(report.lifts.charts[0].robot, "crane");
    EXPECT_EQ(report.lifts.charts[0].points.back(), (std::pair<double, double>{50.0, 6400.0}));
}
