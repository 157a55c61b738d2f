// Lags on a working calendar (docs/schedules.md, "Lags in working time"): a working lag (`lag`)
// counts working time only, over a night, a weekend and a holiday; an elapsed lag (`elapsed_lag`)
// counts every second; without a calendar both are continuous. Times are computed by hand from
// MS Project's standard day (08:00-12:00, 13:00-17:00, Monday to Friday).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rubicon/scenes/calendar.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "run_folders.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

// Crew work alone (fast): A, then B after A with the given `after` entry's lag.
std::string lagPlan(const std::string& calendar, const std::string& lagEntry) {
    return "plan: lag-test\n" + calendar +
        "site:\n  ground: {size: [10, 10]}\ncomponents: {}\nagents:\n  crew-a: {crew: 1, hourly_cost: 1000}\n  crew-b: {crew: 1, hourly_cost: "
        "1000}\ntasks:\n  - {id: A, crew: crew-a, duration: 30 min}\n  - {id: B, crew: crew-b, duration: 30 min, after: [{task: A, " +
        lagEntry + "}]}\n";
}

scenes::SimulationResult simulateLagPlan(const std::string& text) {
    return scenes::simulate(scenes::loadTaskPlan(test::writeFile("lag.plan.yaml", text)));
}

// When B starts, as the calendar's local time.
std::string startOfB(const std::string& calendar, const std::string& lagEntry) {
    const scenes::SimulationResult r = simulateLagPlan(lagPlan(calendar, lagEntry));
    const scenes::TaskOutcome& b = test::taskOutcome(r, "B");
    EXPECT_TRUE(b.feasible) << b.reason;
    return r.calendar->isoTime(b.start);
}

// Thursday 16:00; A ends at 16:30.
const std::string kThursday = "calendar:\n  start: 2027-04-29T16:00\n  time_zone: Europe/Paris\n";
// Friday 16:00; A ends at 16:30; Monday 3 May may be a holiday.
const std::string kFriday = "calendar:\n  start: 2027-04-30T16:00\n  time_zone: Europe/Paris\n";
const std::string kFridayBeforeAHoliday = kFriday + "  holidays: [2027-05-03]\n";

constexpr double kLagTestHour = 3600.0;

}  // namespace

TEST(CalendarLags, AWorkingLagOverANightCountsOnlyWorkingTime) {
    // Half an hour on Thursday (16:30-17:00), an hour and a half on Friday from 08:00.
    EXPECT_EQ(startOfB(kThursday, "lag: 2 h"), "2027-04-30T09:30:00+02:00");
    // Sixteen hours: Thursday's half hour, Friday's eight, Monday's first seven and a half.
    EXPECT_EQ(startOfB(kThursday, "lag: 16 h"), "2027-05-03T16:30:00+02:00");
}

TEST(CalendarLags, AWorkingLagOverAWeekendAndAHolidayCountsOnlyWorkingTime) {
    // Half an hour on Friday, then Monday 08:00-09:30.
    EXPECT_EQ(startOfB(kFriday, "lag: 2 h"), "2027-05-03T09:30:00+02:00");
    // With Monday a holiday: Tuesday.
    EXPECT_EQ(startOfB(kFridayBeforeAHoliday, "lag: 2 h"), "2027-05-04T09:30:00+02:00");
}

TEST(CalendarLags, ALagEndingOutsideWorkingTimeOrAsItBeginsStartsTheTaskWhenWorkResumes) {
    // Friday's half hour and Monday's four morning hours end at 12:00, outside working time: the
    // lag's wake-up, then the shift's, start B at 13:00.
    EXPECT_EQ(startOfB(kFriday, "lag: 4.5 h"), "2027-05-03T13:00:00+02:00");
    // An elapsed lag that ends just as the shift begins (Friday 16:30 + 63.5 h = Monday 08:00): one
    // wake-up, at the same instant, starts it then.
    EXPECT_EQ(startOfB(kFriday, "elapsed_lag: 63.5 h"), "2027-05-03T08:00:00+02:00");
}

TEST(CalendarLags, AnElapsedLagCountsEverySecondAndTheTaskStartsInWorkingTime) {
    // Sixteen hours from Thursday 16:30 is Friday 08:30, working time: B starts then.
    EXPECT_EQ(startOfB(kThursday, "elapsed_lag: 16 h"), "2027-04-30T08:30:00+02:00");
    // Two hours from Friday 16:30 is 18:30, after the shift: B waits for Monday 08:00.
    EXPECT_EQ(startOfB(kFriday, "elapsed_lag: 2 h"), "2027-05-03T08:00:00+02:00");
    // Curing over the weekend: 64 hours is Monday 08:30 (Tuesday 08:00 when Monday is a holiday).
    EXPECT_EQ(startOfB(kFriday, "elapsed_lag: 64 h"), "2027-05-03T08:30:00+02:00");
    EXPECT_EQ(startOfB(kFridayBeforeAHoliday, "elapsed_lag: 64 h"), "2027-05-04T08:00:00+02:00");
}

TEST(CalendarLags, WithoutACalendarBothLagsAreContinuous) {
    for (const std::string entry : {"lag: 16 h", "elapsed_lag: 16 h"}) {
        const scenes::SimulationResult r = simulateLagPlan(lagPlan("", entry));
        EXPECT_DOUBLE_EQ(test::taskOutcome(r, "B").start, 0.5 * kLagTestHour + 16.0 * kLagTestHour) << entry;
    }
}

TEST(CalendarLags, TheReportMarksAnElapsedLagAndReadsItBack) {
    const scenes::TaskPlan plan = scenes::loadTaskPlan(test::writeFile("lag.plan.yaml", lagPlan(kFriday, "elapsed_lag: 2 h")));
    ASSERT_EQ(plan.tasks[1].predecessorLagElapsed, std::vector<bool>{true});
    const std::filesystem::path run = test::writeRunFolder(plan, test::temporaryFolder() / "lag-run", false);
    const scenes::RunReport report = scenes::readRunReport(run / "report.json");
    ASSERT_EQ(report.tasks[1].after.size(), 1u);
    EXPECT_EQ(report.tasks[1].after[0].task, "A");
    EXPECT_DOUBLE_EQ(report.tasks[1].after[0].lag, 2.0 * kLagTestHour);
    EXPECT_TRUE(report.tasks[1].after[0].elapsed);

    // A working lag has no `elapsed` key: reports without elapsed lags keep their bytes.
    const scenes::TaskPlan working = scenes::loadTaskPlan(test::writeFile("lag.plan.yaml", lagPlan(kFriday, "lag: 2 h")));
    const nlohmann::json json = nlohmann::json::parse(scenes::reportJson(working, scenes::simulate(working), "lag-test"));
    EXPECT_EQ(json.at("tasks").at(1).at("after").at(0), (nlohmann::json{{"task", "A"}, {"lag_s", 7200}}));
}

TEST(CalendarLags, ALagAndAnElapsedLagOnOneEntryAreRefusedAtTheirPlace) {
    try {
        scenes::loadTaskPlan(test::writeFile("lag.plan.yaml", lagPlan(kFriday, "lag: 2 h, elapsed_lag: 2 h")));
        FAIL() << "the plan was loaded";
    } catch (const InputError& e) {
        const std::vector<std::string> lines = test::errorLines(e);
        ASSERT_EQ(lines.size(), 1u) << e.diagnostics().formatAll();
        // Line 13, B's task.
        EXPECT_TRUE(lines[0].starts_with("13:")) << lines[0];
        EXPECT_NE(lines[0].find("'lag' (working time) or 'elapsed_lag' (continuous time), not both"), std::string::npos) << lines[0];
    }
}
