// The working calendar (docs/task-plans.md, "calendar"): its arithmetic, the rule at a shift's end
// (a lift in hand finishes, as overtime; nothing starts outside working time; crew work pauses),
// weekends, holidays, breaks, a daylight-saving change, located errors, and the dates the outputs
// carry.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rubicon/scenes/calendar.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

// A plan of crew work alone (no motion: fast), with `calendar` as its calendar block.
std::string crewPlan(const std::string& calendar, const std::string& tasks) {
    return "plan: calendar-test\n" + calendar +
        "site:\n  ground: {size: [10, 10]}\ncomponents: {}\nagents:\n  crew-a: {crew: 2, hourly_cost: 1000}\n  crew-b: {crew: 1, hourly_cost: "
        "1000}\ntasks:\n" +
        tasks;
}

scenes::TaskPlan load(const std::string& text) { return scenes::loadTaskPlan(test::writeFile("calendar.plan.yaml", text)); }

std::string calendarErrors(const std::string& text) {
    try {
        load(text);
    } catch (const InputError& e) {
        return e.diagnostics().formatAll();
    }
    return "";
}

const std::string kStandardWeek = "calendar:\n  start: 2027-04-30T16:00\n  time_zone: Europe/Paris\n  holidays: [2027-05-03]\n";

constexpr double kHour = 3600.0;

}  // namespace

TEST(Calendar, WorkingTimeFollowsTheWeekTheBreaksAndTheHolidays) {
    const scenes::WorkingCalendar calendar = *load(crewPlan(kStandardWeek, "  - {id: G, crew: crew-a, duration: 1 h}\n")).calendar;
    // Friday 16:00 is second 0; MS Project's standard day: 08:00-12:00 and 13:00-17:00.
    EXPECT_TRUE(calendar.working(0.0));
    EXPECT_TRUE(calendar.working(kHour - 1.0));
    EXPECT_FALSE(calendar.working(kHour));  // 17:00: the shift is over
    EXPECT_DOUBLE_EQ(calendar.endOfWorking(0.0), kHour);
    // Over the weekend and the holiday Monday: Tuesday 08:00 is 3 days and 16 hours on.
    EXPECT_DOUBLE_EQ(calendar.nextWorking(kHour), 88.0 * kHour);
    EXPECT_EQ(calendar.isoTime(88.0 * kHour), "2027-05-04T08:00:00+02:00");
    // Six hours of work from Friday 16:00: one on Friday, four on Tuesday morning, one after lunch.
    EXPECT_DOUBLE_EQ(calendar.afterWorkingTime(0.0, 6.0 * kHour), 88.0 * kHour + 6.0 * kHour);
    EXPECT_DOUBLE_EQ(calendar.workingTimeBetween(0.0, 94.0 * kHour), 6.0 * kHour);
    // Friday's last hour (1/8 of its day) and five of Tuesday's eight.
    EXPECT_DOUBLE_EQ(calendar.workingDays(0.0, 94.0 * kHour), 0.125 + 0.625);
}

TEST(Calendar, CrewWorkPausesAtTheShiftsEndOverTheWeekendAndTheHolidayAndForABreak) {
    const std::string calendar = kStandardWeek + "  breaks: [\"10:00-10:15\"]\n";
    const scenes::TaskPlan plan = load(crewPlan(calendar, "  - {id: G, crew: crew-a, duration: 3 h}\n"));
    const scenes::SimulationResult r = scenes::simulate(plan);
    const scenes::TaskOutcome& g = test::taskOutcome(r, "G");
    EXPECT_DOUBLE_EQ(g.start, 0.0);
    // One hour on Friday, then Tuesday 08:00-10:00: the break after it is not needed.
    EXPECT_DOUBLE_EQ(g.end, 88.0 * kHour + 2.0 * kHour);
    // Its cost is its three hours of work, not the nights and the weekend between.
    EXPECT_DOUBLE_EQ(g.cost, 2 * 1000.0 * 3.0);
    std::vector<std::pair<double, double>> rows;
    for (const scenes::TimelineRow& row : r.timeline) rows.emplace_back(row.start, row.end);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0], std::make_pair(0.0, kHour));
    EXPECT_EQ(rows[1], std::make_pair(88.0 * kHour, 90.0 * kHour));

    const scenes::SimulationResult longer = scenes::simulate(load(crewPlan(calendar, "  - {id: G, crew: crew-a, duration: 3.5 h}\n")));
    // Half an hour more: Tuesday 08:00-10:00, the break, 10:15-10:45.
    EXPECT_EQ(longer.calendar->isoTime(test::taskOutcome(longer, "G").end), "2027-05-04T10:45:00+02:00");
}

TEST(Calendar, NothingStartsOutsideWorkingTimeATaskReadyAfterTheShiftWaitsForTheNextWorkingDay) {
    const scenes::TaskPlan plan = load(crewPlan(kStandardWeek,
                                                "  - {id: A, crew: crew-a, duration: 1 h}\n"
                                                "  - {id: B, crew: crew-b, duration: 30 min, after: [A]}\n"));
    const scenes::SimulationResult r = scenes::simulate(plan);
    // A ends at 17:00 on Friday; B is ready then, and starts on Tuesday at 08:00.
    EXPECT_DOUBLE_EQ(test::taskOutcome(r, "A").end, kHour);
    EXPECT_EQ(r.calendar->isoTime(test::taskOutcome(r, "B").start), "2027-05-04T08:00:00+02:00");
    EXPECT_DOUBLE_EQ(r.makespan, 88.5 * kHour);
}

TEST(Calendar, ADaylightSavingChangeMovesTheWorkingHoursInRunSeconds) {
    // Europe/Paris goes from +01:00 to +02:00 on Sunday 28 March 2027: from Friday 16:00 to Monday
    // 08:00 local is 63 hours, not 64.
    const std::string calendar = "calendar:\n  start: 2027-03-26T16:00\n  time_zone: Europe/Paris\n";
    const scenes::SimulationResult r = scenes::simulate(load(crewPlan(calendar, "  - {id: G, crew: crew-a, duration: 2 h}\n")));
    const scenes::TaskOutcome& g = test::taskOutcome(r, "G");
    EXPECT_DOUBLE_EQ(g.end, 63.0 * kHour + kHour);
    EXPECT_EQ(r.calendar->isoTime(g.start), "2027-03-26T16:00:00+01:00");
    EXPECT_EQ(r.calendar->isoTime(g.end), "2027-03-29T09:00:00+02:00");
}

TEST(Calendar, ALiftInHandAtTheShiftsEndFinishesAsOvertimeAndTheNextWaitsForTheNextShift) {
    // The shipped example: the crane's second lift starts just before 17:00 on a Friday.
    const scenes::TaskPlan plan = scenes::loadTaskPlan(test::sourceRoot() / "scenes/calendar/panel-shift.plan.yaml");
    scenes::SimulationOptions options;
    options.recordReplay = false;
    const scenes::SimulationResult r = scenes::simulate(plan, options);
    const scenes::WorkingCalendar& calendar = *r.calendar;
    const scenes::TaskOutcome& panel = test::taskOutcome(r, "T-panel");
    ASSERT_TRUE(panel.feasible) << panel.reason;
    EXPECT_TRUE(calendar.working(panel.start));
    EXPECT_FALSE(calendar.working(panel.end));
    EXPECT_GT(panel.overtime, 0.0);
    EXPECT_DOUBLE_EQ(panel.overtime, panel.end - calendar.endOfWorking(panel.start));
    EXPECT_DOUBLE_EQ(test::taskOutcome(r, "T-standing").overtime, 0.0);
    // The grouting after it is ready after the shift: it waits for Tuesday (Monday is a holiday).
    EXPECT_EQ(calendar.isoTime(test::taskOutcome(r, "G-panel").start), "2027-05-04T08:00:00+02:00");
}

TEST(Calendar, TheOutputsCarryDatesAndTheMakespanInWorkingDays) {
    const scenes::TaskPlan plan = load(crewPlan(kStandardWeek,
                                                "  - {id: A, crew: crew-a, duration: 1 h}\n"
                                                "  - {id: B, crew: crew-b, duration: 30 min, after: [A]}\n"));
    const scenes::SimulationResult r = scenes::simulate(plan);
    const nlohmann::json report = nlohmann::json::parse(scenes::reportJson(plan, r));
    EXPECT_EQ(report.at("tasks").at(1).at("start"), "2027-05-04T08:00:00+02:00");
    EXPECT_EQ(report.at("tasks").at(1).at("end"), "2027-05-04T08:30:00+02:00");
    EXPECT_EQ(report.at("tasks").at(1).at("start_s"), 88.0 * kHour);
    EXPECT_EQ(report.at("totals").at("start"), "2027-04-30T16:00:00+02:00");
    EXPECT_EQ(report.at("totals").at("end"), "2027-05-04T08:30:00+02:00");
    EXPECT_DOUBLE_EQ(report.at("totals").at("makespan_working_days").get<double>(), 0.1875);  // 1 h + 0.5 h of 8
    EXPECT_EQ(report.at("calendar").at("time_zone"), "Europe/Paris");
    EXPECT_EQ(report.at("calendar").at("hours").at("mon"), nlohmann::json({"08:00-12:00", "13:00-17:00"}));
    const std::string timeline = scenes::timelineCsv(r);
    EXPECT_EQ(timeline.substr(0, timeline.find('\n')), "task,agent,activity,start_s,end_s,duration_s,detail,start,end");
    EXPECT_NE(timeline.find(",2027-05-04T08:00:00+02:00,2027-05-04T08:30:00+02:00\n"), std::string::npos) << timeline;
    const std::string summary = scenes::summaryText(plan, r);
    EXPECT_NE(summary.find("dates: 2027-04-30T16:00:00+02:00 to 2027-05-04T08:30:00+02:00 (Europe/Paris)"), std::string::npos) << summary;
    EXPECT_NE(summary.find("working days: 0.19"), std::string::npos) << summary;
}

TEST(Calendar, APlanWithoutACalendarHasNoDates) {
    const scenes::TaskPlan plan = load(crewPlan("", "  - {id: A, crew: crew-a, duration: 1 h}\n"));
    const scenes::SimulationResult r = scenes::simulate(plan);
    const nlohmann::json report = nlohmann::json::parse(scenes::reportJson(plan, r));
    EXPECT_FALSE(report.contains("calendar"));
    EXPECT_FALSE(report.at("tasks").at(0).contains("start"));
    EXPECT_FALSE(report.at("totals").contains("makespan_working_days"));
    EXPECT_EQ(scenes::timelineCsv(r), "task,agent,activity,start_s,end_s,duration_s,detail\nA,crew-a,work,0.000,3600.000,3600.000,\n");
    EXPECT_EQ(scenes::summaryText(plan, r).find("dates:"), std::string::npos);
}

TEST(Calendar, BadCalendarsAreLocatedErrors) {
    const std::string task = "  - {id: A, crew: crew-a, duration: 1 h}\n";
    struct Case {
        std::string calendar, where, what;
    };
    const std::vector<Case> cases{
        {"calendar:\n  start: 2027-02-30T08:00\n", "calendar.plan.yaml:3:10", "not a local date and time"},
        {"calendar:\n  start: 2027-04-05T08:00\n  time_zone: Europe/Atlantis\n", "calendar.plan.yaml:4:14", "unknown time zone 'Europe/Atlantis'"},
        {"calendar:\n  start: 2027-04-05T08:00\n  hours: {weekdays: [\"08:00-12:00\", \"11:00-17:00\"]}\n", "calendar.plan.yaml:4:37",
         "'11:00-17:00' overlaps '08:00-12:00'"},
        {"calendar:\n  start: 2027-04-05T08:00\n  hours: {weekdays: []}\n", "calendar.plan.yaml:3:3", "no working time"},
        {"calendar:\n  start: 2027-04-05T08:00\n  hours: {sat: [\"08:00-12:00\"]}\n  breaks: [\"00:00-24:00\"]\n", "calendar.plan.yaml:3:3",
         "no working time"},
        {"calendar:\n  start: 2027-04-05T08:00\n  holidays: [2027-13-01]\n", "calendar.plan.yaml:4:14", "'2027-13-01' is not a date"},
        {"calendar:\n  start: 2027-04-05T08:00\n  hours: {mon: [\"17:00-08:00\"]}\n", "calendar.plan.yaml:4:17", "is not a span of a day"},
        {"calendar:\n  start: 2027-04-05T08:00\n  hours: {monday: []}\n", "calendar.plan.yaml:4:11", "unknown key 'monday'"},
    };
    for (const Case& c : cases) {
        const std::string errors = calendarErrors(crewPlan(c.calendar, task));
        EXPECT_NE(errors.find(c.where), std::string::npos) << c.calendar << "\n" << errors;
        EXPECT_NE(errors.find(c.what), std::string::npos) << c.calendar << "\n" << errors;
    }
}

TEST(Calendar, ReadersGetTheCalendarBackFromReportJson) {
    const scenes::TaskPlan plan = load(crewPlan(kStandardWeek + "  breaks: [\"10:00-10:15\"]\n",
                                                "  - {id: A, crew: crew-a, duration: 1 h}\n"
                                                "  - {id: B, crew: crew-b, duration: 30 min, after: [A]}\n"));
    const scenes::SimulationResult r = scenes::simulate(plan);
    const auto file = test::writeFile("report.json", scenes::reportJson(plan, r));
    const scenes::RunReport back = scenes::readRunReport(file);
    ASSERT_TRUE(back.calendar);
    // The same dates for any second of the run, across the weekend, the holiday and the break.
    for (const double t : {0.0, kHour, 88.0 * kHour, 90.1 * kHour, 200.0 * kHour}) EXPECT_EQ(back.calendar->isoTime(t), r.calendar->isoTime(t));
    EXPECT_EQ(back.calendar->working(90.1 * kHour), r.calendar->working(90.1 * kHour));
    EXPECT_EQ(back.calendar->displayTime(88.0 * kHour), "Tue 2027-05-04 08:00 CEST");
    EXPECT_DOUBLE_EQ(back.workingDays, 0.1935);  // 1.5 h of a 7.75-hour day, to 1e-4
    EXPECT_DOUBLE_EQ(back.firstStart, 0.0);
    EXPECT_DOUBLE_EQ(back.lastEnd, 88.5 * kHour);
    // A report without a calendar gives none.
    const scenes::TaskPlan plain = load(crewPlan("", "  - {id: A, crew: crew-a, duration: 1 h}\n"));
    EXPECT_FALSE(scenes::readRunReport(test::writeFile("plain.json", scenes::reportJson(plain, scenes::simulate(plain)))).calendar);
}
