#pragma once
// A chart's time axis in the dates and times of a run's calendar (docs/viewer.md, "Charts"):
// ticks at calendar boundaries (times of day within a couple of days, days within three weeks,
// Mondays beyond), a second row naming the day, month or year they fall in, and the time outside
// working hours shaded. The charts of a run without a calendar keep their process-time axis.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rubicon/scenes/calendar.hpp"

namespace rubicon::render::viewer {

struct CalendarTick {
    double time = 0.0;  // run seconds
    std::string label;
};

struct CalendarAxisMarks {
    std::vector<CalendarTick> ticks;                  // grid lines, with their labels ("16:00", "Fri 30", "03 May")
    std::vector<CalendarTick> periods;                // where each day (or month) begins, named ("Fri 2027-04-30", "May 2027")
    std::vector<std::pair<double, double>> offShift;  // [from, to) outside working time
};

// The marks of an axis from 0 to `end` run seconds: at most 12 ticks, in the calendar's zone.
CalendarAxisMarks calendarAxisMarks(const scenes::WorkingCalendar& calendar, double end);

// The axis as SVG: the off-shift shading and the grid lines from y0 to y1, tick labels at labelY
// and the periods' names a row below it; `x` maps run seconds to the chart's x.
std::string calendarTimeGrid(const scenes::WorkingCalendar& calendar, double end, const std::function<double(double)>& x, double y0, double y1,
                             double labelY);

// How much taller a chart's axis is with the periods' row.
inline constexpr double kCalendarAxisExtraHeight = 13.0;

}  // namespace rubicon::render::viewer
