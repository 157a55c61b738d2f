// The charts' time axis in calendar dates (docs/viewer.md, "Charts"): ticks at times of day, days
// and Mondays as the run is hours, days or weeks long, computed by hand for Europe/Paris; a
// daylight-saving change; the time outside working hours shaded; and the charts of a run without
// a calendar keep their process-time axis.
#include <gtest/gtest.h>

#include "calendar_axis.hpp"
#include "rubicon/scenes/calendar.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "run_fixture.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"
#include "viewer_charts.hpp"

using namespace rubicon;

namespace {

// A calendar as a plan gives it (MS Project's standard week), prepared.
scenes::WorkingCalendar parisCalendar(const std::string& start) {
    scenes::WorkingCalendar c;
    c.start = start;
    c.timeZone = "Europe/Paris";
    for (int d = 0; d < 5; ++d) c.week[static_cast<std::size_t>(d)] = {{8 * 3600, 12 * 3600}, {13 * 3600, 17 * 3600}};
    c.prepare();
    return c;
}

std::vector<std::string> tickLabels(const std::vector<render::viewer::CalendarTick>& ticks) {
    std::vector<std::string> out;
    for (const auto& t : ticks) out.push_back(t.label);
    return out;
}

constexpr double kAxisHour = 3600.0;

}  // namespace

TEST(CalendarAxis, WithinAFewHoursTheTicksAreTimesOfDayAndTheDayIsNamed) {
    const scenes::WorkingCalendar c = parisCalendar("2027-04-30T16:50");
    const render::viewer::CalendarAxisMarks marks = render::viewer::calendarAxisMarks(c, 5.0 * kAxisHour);
    // Five hours: every half hour from 17:00 (ten ticks), the first 10 minutes in.
    EXPECT_EQ(tickLabels(marks.ticks),
              (std::vector<std::string>{"17:00", "17:30", "18:00", "18:30", "19:00", "19:30", "20:00", "20:30", "21:00", "21:30"}));
    EXPECT_DOUBLE_EQ(marks.ticks.front().time, 600.0);
    EXPECT_EQ(tickLabels(marks.periods), std::vector<std::string>{"Fri 2027-04-30"});
    // Working time ends at 17:00: the rest is shaded.
    ASSERT_EQ(marks.offShift.size(), 1u);
    EXPECT_EQ(marks.offShift[0], std::make_pair(600.0, 5.0 * kAxisHour));
}

TEST(CalendarAxis, OverMidnightTheNextDayIsNamedWhereItBegins) {
    const scenes::WorkingCalendar c = parisCalendar("2027-04-30T16:50");
    const render::viewer::CalendarAxisMarks marks = render::viewer::calendarAxisMarks(c, 10.0 * kAxisHour);
    EXPECT_EQ(tickLabels(marks.ticks).front(), "17:00");
    EXPECT_EQ(tickLabels(marks.ticks).back(), "02:00");
    EXPECT_EQ(marks.ticks.size(), 10u);
    ASSERT_EQ(marks.periods.size(), 2u);
    EXPECT_EQ(marks.periods[1].label, "Sat 2027-05-01");
    EXPECT_DOUBLE_EQ(marks.periods[1].time, 7.0 * kAxisHour + 600.0);
}

TEST(CalendarAxis, OverDaysTheTicksAreMidnightsAndOverMonthsMondays) {
    const scenes::WorkingCalendar c = parisCalendar("2027-04-30T16:50");
    // Four days (the calendar panel's run): each midnight, the new month named.
    const render::viewer::CalendarAxisMarks days = render::viewer::calendarAxisMarks(c, 88.5 * kAxisHour);
    EXPECT_EQ(tickLabels(days.ticks), (std::vector<std::string>{"Sat 01", "Sun 02", "Mon 03", "Tue 04"}));
    EXPECT_DOUBLE_EQ(days.ticks[0].time, 7.0 * kAxisHour + 600.0);
    EXPECT_EQ(tickLabels(days.periods), std::vector<std::string>{"May 2027"});
    // Shaded: Friday after 17:00 to Monday 08:00, Monday's lunch, Monday 17:00 to Tuesday 08:00
    // (the run ends at 09:20 on Tuesday, in working time).
    ASSERT_EQ(days.offShift.size(), 3u);
    EXPECT_EQ(days.offShift[0], std::make_pair(600.0, 600.0 + 63.0 * kAxisHour));
    EXPECT_EQ(days.offShift[1], std::make_pair(600.0 + 67.0 * kAxisHour, 600.0 + 68.0 * kAxisHour));
    EXPECT_EQ(days.offShift[2], std::make_pair(600.0 + 72.0 * kAxisHour, 600.0 + 87.0 * kAxisHour));

    // Sixty days, to Tuesday 29 June: each Monday, from 3 May; June named where it begins.
    const render::viewer::CalendarAxisMarks weeks = render::viewer::calendarAxisMarks(c, 60.0 * 24.0 * kAxisHour);
    EXPECT_EQ(tickLabels(weeks.ticks),
              (std::vector<std::string>{"03 May", "10 May", "17 May", "24 May", "31 May", "07 Jun", "14 Jun", "21 Jun", "28 Jun"}));
    EXPECT_EQ(tickLabels(weeks.periods), (std::vector<std::string>{"May 2027", "June 2027"}));
}

TEST(CalendarAxis, ADaylightSavingChangeSkipsTheHourItSkips) {
    // Paris goes from +01:00 to +02:00 at 02:00 on Sunday 28 March 2027.
    const scenes::WorkingCalendar c = parisCalendar("2027-03-27T20:00");
    const render::viewer::CalendarAxisMarks marks = render::viewer::calendarAxisMarks(c, 10.0 * kAxisHour);
    EXPECT_EQ(tickLabels(marks.ticks),
              (std::vector<std::string>{"20:00", "21:00", "22:00", "23:00", "00:00", "01:00", "03:00", "04:00", "05:00", "06:00", "07:00"}));
    for (std::size_t i = 0; i < marks.ticks.size(); ++i) EXPECT_DOUBLE_EQ(marks.ticks[i].time, kAxisHour * static_cast<double>(i)) << i;
}

TEST(CalendarAxis, TheGanttChartOfACalendarRunHasDatesAndShadingAndOneWithoutHasNeither) {
    const auto plan = scenes::loadTaskPlan(test::sourceRoot() / "scenes/calendar/panel-shift.plan.yaml");
    const auto run = test::writeRunFolder(plan, test::temporaryFolder() / "panel-shift", false);
    const render::viewer::RunReport dated = render::viewer::readRunReport(run / "report.json");
    const std::string gantt = render::viewer::ganttSvg(dated, false), cost = render::viewer::costCurveSvg(dated);
    for (const std::string* svg : {&gantt, &cost}) {
        EXPECT_NE(svg->find("<g class=\"off-shift\"><rect "), std::string::npos);
        EXPECT_NE(svg->find(">Sat 01</text>"), std::string::npos);
        EXPECT_NE(svg->find(">May 2027</text>"), std::string::npos);
        EXPECT_EQ(svg->find(" h</text>"), std::string::npos) << "no process-time ticks";
    }
    const render::viewer::RunReport undated = render::viewer::readRunReport(test::paperPanelRun() / "report.json");
    const std::string plain = render::viewer::ganttSvg(undated, false);
    EXPECT_EQ(plain.find("off-shift"), std::string::npos);
    EXPECT_EQ(plain.find("calendar"), std::string::npos);
    EXPECT_NE(plain.find("<g class=\"axis\"><line "), std::string::npos);
}
