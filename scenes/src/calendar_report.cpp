// Dates in report.json, timeline.csv and the summary, from the plan's calendar.
#include "calendar_report.hpp"
#include "report_numbers.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>

namespace rubicon::scenes::detail {

namespace {

using nlohmann::ordered_json;

std::string spanText(const DaySpan& span) {
    return fmt::format("{:02}:{:02}-{:02}:{:02}", span.from / 3600, span.from % 3600 / 60, span.to / 3600, span.to % 3600 / 60);
}

// The first start and the last end of the run's tasks (what the makespan spans).
std::pair<double, double> runSpan(const SimulationResult& result) {
    double first = std::numeric_limits<double>::infinity(), last = 0.0;
    for (const TaskOutcome& t : result.tasks) {
        if (!std::isnan(t.start)) first = std::min(first, t.start);
        if (!std::isnan(t.end)) last = std::max(last, t.end);
    }
    return {std::isfinite(first) ? first : 0.0, std::isfinite(first) ? last : 0.0};
}

double overtimeOf(const SimulationResult& result) {
    double sum = 0.0;
    for (const TaskOutcome& t : result.tasks) sum += t.overtime;
    return sum;
}

}  // namespace

void addTaskDates(const SimulationResult& result, const TaskOutcome& task, ordered_json& json) {
    if (!result.calendar || !result.motionSimulated) return;
    const WorkingCalendar& calendar = *result.calendar;
    json["start"] = std::isfinite(task.start) ? ordered_json(calendar.isoTime(task.start)) : ordered_json(nullptr);
    json["end"] = std::isfinite(task.end) ? ordered_json(calendar.isoTime(task.end)) : ordered_json(nullptr);
    json["overtime_s"] = rounded(task.overtime, 1e3);
}

void addRunDates(const SimulationResult& result, ordered_json& report) {
    if (!result.calendar) return;
    const WorkingCalendar& calendar = *result.calendar;
    ordered_json week = ordered_json::object();
    constexpr std::array<const char*, 7> days{"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
    for (std::size_t i = 0; i < days.size(); ++i) {
        ordered_json spans = ordered_json::array();
        for (const DaySpan& s : calendar.week[i]) spans.push_back(spanText(s));
        week[days[i]] = std::move(spans);
    }
    ordered_json breaks = ordered_json::array();
    for (const DaySpan& s : calendar.breaks) breaks.push_back(spanText(s));
    report["calendar"] = {{"start", calendar.isoTime(0.0)},
                          {"time_zone", calendar.timeZone},
                          {"hours", std::move(week)},
                          {"breaks", std::move(breaks)},
                          {"holidays", calendar.holidays}};
    if (!result.motionSimulated) return;
    const auto [first, last] = runSpan(result);
    ordered_json& totals = report["totals"];
    totals["start"] = calendar.isoTime(first);
    totals["end"] = calendar.isoTime(last);
    totals["makespan_working_days"] = rounded(calendar.workingDays(first, last), 1e4);
    totals["overtime_s"] = rounded(overtimeOf(result), 1e3);
}

std::string timelineDateColumns(const SimulationResult& result) { return result.calendar ? ",start,end" : ""; }

std::string timelineDates(const SimulationResult& result, const TimelineRow& row) {
    if (!result.calendar) return "";
    return fmt::format(",{},{}", result.calendar->isoTime(row.start), result.calendar->isoTime(row.end));
}

std::string summaryDates(const SimulationResult& result) {
    if (!result.calendar || !result.motionSimulated) return "";
    const WorkingCalendar& calendar = *result.calendar;
    const auto [first, last] = runSpan(result);
    std::string out = fmt::format("dates: {} to {} ({})\n", calendar.isoTime(first), calendar.isoTime(last), calendar.timeZone);
    out += fmt::format("working days: {:.2f}; overtime: {:.0f} s\n", calendar.workingDays(first, last), overtimeOf(result));
    return out;
}

}  // namespace rubicon::scenes::detail
