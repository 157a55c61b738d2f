// A chart's time axis in calendar dates and times (calendar_axis.hpp).
#include "calendar_axis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "viewer_charts.hpp"

namespace rubicon::render::viewer {

namespace {

constexpr double kMostTicks = 12.0;
constexpr int kDay = 86400;
constexpr double kWeek = 7.0 * kDay;
// Steps within a day that divide it, so that every day's ticks fall at the same times.
constexpr std::array<int, 18> kTimeOfDaySteps = {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800, 14400, 21600, 43200};

bool onAxis(double t, double end) { return t >= -1e-6 && t <= end * (1.0 + 1e-12) + 1e-6; }

void addTick(std::vector<CalendarTick>& ticks, double t, std::string label) {
    // A time the clocks pass twice (or skip) can give one instant twice.
    if (!ticks.empty() && std::abs(ticks.back().time - t) < 0.5) return;
    ticks.push_back({t, std::move(label)});
}

// The name of the period that holds second 0, unless one begins so soon after it that the two
// names would overlap.
void nameFirstPeriod(CalendarAxisMarks& marks, const scenes::WorkingCalendar& calendar, double end, const char* format) {
    if (!marks.periods.empty() && marks.periods.front().time < 0.5) return;
    if (!marks.periods.empty() && marks.periods.front().time < 0.18 * end) return;
    marks.periods.insert(marks.periods.begin(), {0.0, calendar.localText(0.0, format)});
}

}  // namespace

CalendarAxisMarks calendarAxisMarks(const scenes::WorkingCalendar& calendar, double end) {
    CalendarAxisMarks marks;
    end = std::max(end, 1.0);
    const std::int32_t firstDay = calendar.localDayOf(0.0), lastDay = calendar.localDayOf(end);
    if (end <= 2.0 * kDay) {
        // Times of day.
        int step = kTimeOfDaySteps.back();
        for (const int s : kTimeOfDaySteps)
            if (end / s <= kMostTicks) {
                step = s;
                break;
            }
        const char* format = step < 60 ? "%H:%M:%S" : "%H:%M";
        for (std::int32_t day = firstDay; day <= lastDay; ++day) {
            const double dayStart = calendar.atLocalTime(day, 0);
            if (day > firstDay && onAxis(dayStart, end)) marks.periods.push_back({dayStart, calendar.localText(dayStart, "%a %Y-%m-%d")});
            // Only the steps near [0, end] (an hour's daylight-saving shift either way).
            const int from = std::max(0, static_cast<int>(std::floor((-dayStart - 3600.0) / step)));
            const int to = std::min(kDay / step - 1, static_cast<int>(std::ceil((end - dayStart + 3600.0) / step)));
            for (int k = from; k <= to; ++k) {
                const double t = calendar.atLocalTime(day, k * step);
                if (onAxis(t, end)) addTick(marks.ticks, t, calendar.localText(t, format));
            }
        }
        nameFirstPeriod(marks, calendar, end, "%a %Y-%m-%d");
    } else if (end <= 21.0 * kDay) {
        // Days (every other day past twelve), the months named.
        const int step = end / kDay <= kMostTicks ? 1 : 2;
        for (std::int32_t day = firstDay; day <= lastDay; ++day) {
            const double t = calendar.atLocalTime(day, 0);
            if (!onAxis(t, end)) continue;
            if (day % step == 0) addTick(marks.ticks, t, calendar.localText(t, "%a %d"));
            if (calendar.localText(t, "%d") == "01") marks.periods.push_back({t, calendar.localText(t, "%B %Y")});
        }
        nameFirstPeriod(marks, calendar, end, "%B %Y");
    } else {
        // Mondays (every W-th), the months named.
        int weeks = 1;
        for (const int w : {1, 2, 4, 8, 13, 26, 52})
            if (end / (w * kWeek) <= kMostTicks) {
                weeks = w;
                break;
            }
        if (end / (weeks * kWeek) > kMostTicks) weeks = static_cast<int>(std::ceil(end / kWeek / kMostTicks));
        for (std::int32_t day = firstDay; day <= lastDay; ++day) {
            const double t = calendar.atLocalTime(day, 0);
            if (!onAxis(t, end)) continue;
            // 1970-01-05 (day 4) was a Monday.
            const long long fromFirstMonday = static_cast<long long>(day) - 4;
            if (fromFirstMonday % 7 == 0 && (fromFirstMonday / 7) % weeks == 0) addTick(marks.ticks, t, calendar.localText(t, "%d %b"));
            if (calendar.localText(t, "%d") == "01") marks.periods.push_back({t, calendar.localText(t, "%B %Y")});
        }
        nameFirstPeriod(marks, calendar, end, "%B %Y");
    }
    double at = 0.0;
    for (const auto& [from, to] : calendar.workingStretches(0.0, end)) {
        if (from > at) marks.offShift.emplace_back(at, from);
        at = to;
    }
    if (end > at) marks.offShift.emplace_back(at, end);
    return marks;
}

std::string calendarTimeGrid(const scenes::WorkingCalendar& calendar, double end, const std::function<double(double)>& x, double y0, double y1,
                             double labelY) {
    const CalendarAxisMarks marks = calendarAxisMarks(calendar, end);
    std::string svg = "<g class=\"off-shift\">";
    for (const auto& [from, to] : marks.offShift)
        svg += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="#8a94a0" fill-opacity="0.16"/>)", svgNumber(x(from)), svgNumber(y0),
                           svgNumber(x(to) - x(from)), svgNumber(y1 - y0));
    svg += "</g><g class=\"axis calendar\">";
    for (const CalendarTick& tick : marks.ticks) {
        const double at = x(tick.time);
        svg += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#d5d9de" stroke-width="1"/>)", svgNumber(at), svgNumber(y0),
                           svgNumber(y1));
        svg += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle" font-size="11" fill="#5b6570">{}</text>)", svgNumber(at), svgNumber(labelY),
                           escapeHtml(tick.label));
    }
    for (const CalendarTick& period : marks.periods) {
        const double at = x(period.time);
        svg += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#9aa3ad" stroke-width="1"/>)", svgNumber(at), svgNumber(y0),
                           svgNumber(labelY + 3.0));
        svg += fmt::format(R"(<text class="period" x="{}" y="{}" font-size="11" font-weight="600" fill="#3b4550">{}</text>)", svgNumber(at + 3.0),
                           svgNumber(labelY + kCalendarAxisExtraHeight), escapeHtml(period.label));
    }
    return svg + "</g>";
}

}  // namespace rubicon::render::viewer
