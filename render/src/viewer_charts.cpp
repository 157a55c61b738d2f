// The Gantt chart, the running cost and the cost by agent as SVG (viewer_charts.hpp).
#include "viewer_charts.hpp"
#include "calendar_axis.hpp"
#include "rubicon/engine/tolerances.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace rubicon::render::viewer {

namespace {

// A run of no cost still divides its bars by something.
constexpr double kLeastCost = 1e-9;

// Tableau's ten colours: distinct, and readable in print.
constexpr std::array<const char*, 10> palette = {"#4e79a7", "#f28e2b", "#59a14f", "#b07aa1", "#76b7b2",
                                                 "#edc948", "#9c755f", "#ff9da7", "#bab0ac", "#e15759"};
constexpr const char* rejectedColour = "#c0262d";

struct Axis {
    ChartLayout layout;
    double end = 1.0;                                   // seconds: the makespan (1 when nothing took time)
    const scenes::WorkingCalendar* calendar = nullptr;  // the run's: its axis in dates (calendar_axis.hpp)
    // Below the plot: one row of labels, two with a calendar (the days' or months' names).
    double height() const { return calendar ? 22.0 + kCalendarAxisExtraHeight : 22.0; }
    double x(double t) const { return layout.left + std::clamp(t / end, 0.0, 1.0) * (layout.width - layout.left - layout.right); }
};

Axis axisOf(const RunReport& run, const ChartLayout& layout) {
    double end = run.makespan;
    for (const RunTask& t : run.tasks) end = std::max(end, t.end);
    return Axis{layout, end > 0.0 ? end : 1.0, run.calendar ? &*run.calendar : nullptr};
}

// A tick step for a time axis of `end` seconds: about six to twelve ticks at round times.
double timeStep(double end) {
    static const double steps[] = {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800, 21600, 43200, 86400, 172800, 604800};
    for (const double s : steps)
        if (end / s <= 12.0) return s;
    return std::ceil(end / 12.0 / 604800.0) * 604800.0;
}

std::string tickLabel(double t, double step) {
    const long long s = std::llround(t);
    if (step >= 3600.0 && std::fmod(step, 3600.0) == 0.0) return fmt::format("{} h", s / 3600);
    if (step >= 60.0) return fmt::format("{}:{:02}", s / 3600, (s / 60) % 60);
    return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

// Vertical grid lines and labels at the tick times, from y0 to y1; labels at labelY.
std::string timeGrid(const Axis& axis, double y0, double y1, double labelY) {
    if (axis.calendar)
        return calendarTimeGrid(
            *axis.calendar, axis.end, [&](double t) { return axis.x(t); }, y0, y1, labelY);
    const double step = timeStep(axis.end);
    std::string svg = "<g class=\"axis\">";
    for (int i = 0;; ++i) {
        const double t = i * step;
        if (t > axis.end * (1.0 + engine::tolerance::kWhole)) break;
        const double x = axis.x(t);
        svg += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#d5d9de" stroke-width="1"/>)", svgNumber(x), svgNumber(y0),
                           svgNumber(y1));
        svg += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle" font-size="11" fill="#5b6570">{}</text>)", svgNumber(x), svgNumber(labelY),
                           tickLabel(t, step));
    }
    return svg + "</g>";
}

std::string rootAttributes(const Axis& axis, double height, const char* cls, const char* label) {
    return fmt::format(
        R"(<svg xmlns="http://www.w3.org/2000/svg" class="{}" viewBox="0 0 {} {}" role="img" aria-label="{}" data-left="{}" data-right="{}" data-width="{}" data-end="{}" font-family="system-ui, -apple-system, 'Segoe UI', Roboto, 'DejaVu Sans', sans-serif">)",
        cls, svgNumber(axis.layout.width), svgNumber(height), label, svgNumber(axis.layout.left), svgNumber(axis.layout.right),
        svgNumber(axis.layout.width), axis.end);
}

std::string taskTitle(const RunReport& run, const RunTask& t) {
    std::string title = t.id;
    if (!t.component.empty()) title += " · " + t.component;
    title += fmt::format(" · {}–{}", clock(t.start), clock(t.end));
    if (t.feasible) title += fmt::format(" · {} {}", grouped(t.cost), run.currency);
    else title += fmt::format(" · rejected: {}: {}", t.reasonCode, t.reason);
    return escapeHtml(title);
}

double phaseOpacity(const std::string& phase) {
    if (phase == "to_pickup") return 0.5;
    if (phase == "placing") return 0.75;
    if (phase == "returning") return 0.4;
    return 1.0;  // transport
}

}  // namespace

std::string ganttSvg(const RunReport& run, bool links, const ChartLayout& layout) {
    const Axis axis = axisOf(run, layout);
    std::vector<std::string> agents;
    for (const auto& [agent, cost] : run.costByAgent) agents.push_back(agent);
    for (const RunTask& t : run.tasks)
        for (const std::string* a : {&t.agent, &t.crew})
            if (!a->empty() && std::find(agents.begin(), agents.end(), *a) == agents.end()) agents.push_back(*a);
    std::map<std::string, std::size_t> row;
    for (std::size_t i = 0; i < agents.size(); ++i) row[agents[i]] = i;

    constexpr double top = 8.0, rowHeight = 26.0, barHeight = 16.0;
    const double rowsBottom = top + rowHeight * static_cast<double>(std::max<std::size_t>(agents.size(), 1));
    const double height = rowsBottom + axis.height();
    std::string svg = rootAttributes(axis, height, "gantt", "Gantt chart of every task by agent");
    svg +=
        R"~(<defs><pattern id="rejected-hatch" width="6" height="6" patternUnits="userSpaceOnUse" patternTransform="rotate(45)"><rect width="6" height="6" fill="#f6d5d6"/><line x1="0" y1="0" x2="0" y2="6" stroke="#c0262d" stroke-width="3"/></pattern></defs>)~";
    // Rows: a band each, the agent's name at the left.
    for (std::size_t i = 0; i < agents.size(); ++i) {
        const double y = top + rowHeight * static_cast<double>(i);
        svg += fmt::format(R"(<rect x="0" y="{}" width="{}" height="{}" fill="{}"/>)", svgNumber(y), svgNumber(layout.width), svgNumber(rowHeight),
                           i % 2 == 0 ? "#f5f7f9" : "#ffffff");
        std::string label = agents[i];
        const auto fits = static_cast<std::size_t>(std::max((layout.left - 12.0) / 7.0, 4.0));  // characters of 12 px text
        if (label.size() > fits) label = label.substr(0, fits - 1) + "…";
        svg += fmt::format(R"(<text x="8" y="{}" font-size="12" font-weight="600" fill="#27313b">{}</text>)", svgNumber(y + rowHeight / 2 + 4),
                           escapeHtml(label));
    }
    svg += timeGrid(axis, top, rowsBottom, rowsBottom + 15.0);
    svg += "<g class=\"bars\">";
    for (std::size_t k = 0; k < run.tasks.size(); ++k) {
        const RunTask& t = run.tasks[k];
        std::string bar = fmt::format(R"(<g class="bar{}" data-task="{}" data-start="{}"><title>{}</title>)", t.feasible ? "" : " rejected", k,
                                      t.start, taskTitle(run, t));
        for (const std::string* agent : {&t.agent, &t.crew}) {
            if (agent->empty()) continue;
            if (agent == &t.crew && t.crew == t.agent) continue;
            const std::size_t r = row[*agent];
            const char* colour = palette[r % palette.size()];
            const double y = top + rowHeight * static_cast<double>(r) + (rowHeight - barHeight) / 2;
            const double x0 = axis.x(t.start), x1 = axis.x(t.end);
            const double w = std::max(x1 - x0, 1.0);
            if (!t.feasible) {
                if (x1 - x0 >= 1.0)
                    bar += fmt::format(R"~(<rect x="{}" y="{}" width="{}" height="{}" fill="url(#rejected-hatch)" stroke="{}" stroke-width="0.8"/>)~",
                                       svgNumber(x0), svgNumber(y), svgNumber(w), svgNumber(barHeight), rejectedColour);
                // A mark where it was rejected: a red triangle over the row.
                bar += fmt::format(R"(<path d="M{} {}l5 -8h-10z" fill="{}" stroke="#ffffff" stroke-width="0.8"/>)", svgNumber(x1),
                                   svgNumber(y + barHeight / 2 + 4), rejectedColour);
                continue;
            }
            const bool phased = agent == &t.agent && t.kind == "robot" && !t.phases.empty() && x1 - x0 >= 4.0;
            if (!phased) {
                bar += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="{}"{}/>)", svgNumber(x0), svgNumber(y), svgNumber(w),
                                   svgNumber(barHeight), colour, agent == &t.crew ? R"( fill-opacity="0.8")" : "");
                continue;
            }
            for (const RunPhase& p : t.phases) {
                const double px0 = axis.x(p.start), px1 = axis.x(p.end);
                if (px1 - px0 <= 0.0) continue;
                bar += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="{}" fill-opacity="{}"/>)", svgNumber(px0), svgNumber(y),
                                   svgNumber(px1 - px0), svgNumber(barHeight), colour, phaseOpacity(p.name));
            }
            // A hairline between tasks, so that back-to-back tasks read as separate bars.
            bar += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#ffffff" stroke-width="0.6"/>)", svgNumber(x0),
                               svgNumber(y), svgNumber(w), svgNumber(barHeight));
        }
        bar += "</g>";
        svg += links ? fmt::format(R"(<a href="#task-{}">{}</a>)", escapeHtml(t.id), bar) : bar;
    }
    svg += "</g>";
    svg += fmt::format(R"(<line class="playhead" x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#d62728" stroke-width="1.5" visibility="hidden"/>)",
                       svgNumber(axis.x(0.0)), svgNumber(top - 4), svgNumber(rowsBottom));
    return svg + "</svg>";
}

double costAt(const RunReport& run, double time) {
    double cost = 0.0;
    for (const RunTask& t : run.tasks) {
        if (time < t.start) continue;
        if (time >= t.end || t.end <= t.start) cost += t.cost;
        else cost += t.cost * (time - t.start) / (t.end - t.start);
    }
    return cost;
}

std::string costCurveSvg(const RunReport& run, const ChartLayout& layout) {
    const Axis axis = axisOf(run, layout);
    // The curve is straight between the times tasks start or end.
    std::vector<double> times{0.0, axis.end};
    for (const RunTask& t : run.tasks) {
        times.push_back(t.start);
        times.push_back(t.end);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    // Sweep: the slope changes at starts and ends; a task of no duration is a step.
    struct Change {
        double time, slope, jump;
    };
    std::vector<Change> changes;
    for (const RunTask& t : run.tasks) {
        if (t.cost == 0.0) continue;
        if (t.end > t.start) {
            changes.push_back({t.start, t.cost / (t.end - t.start), 0.0});
            changes.push_back({t.end, -t.cost / (t.end - t.start), 0.0});
        } else {
            changes.push_back({t.start, 0.0, t.cost});
        }
    }
    std::sort(changes.begin(), changes.end(), [](const Change& a, const Change& b) { return a.time < b.time; });
    std::vector<double> values;
    double cost = 0.0, slope = 0.0, at = 0.0;
    std::size_t c = 0;
    for (const double t : times) {
        cost += slope * (t - at);
        at = t;
        while (c < changes.size() && changes[c].time <= t) {
            slope += changes[c].slope;
            cost += changes[c].jump;
            ++c;
        }
        values.push_back(cost);
    }
    const double total = std::max({cost, run.cost, 1.0});

    constexpr double top = 12.0, plotHeight = 130.0;
    const double bottom = top + plotHeight, height = bottom + axis.height();
    auto y = [&](double v) { return bottom - v / total * plotHeight; };
    std::string svg = rootAttributes(axis, height, "cost-curve", "Running cost over process time");
    if (layout.left >= 110.0) {  // room for a label beside the cost axis
        svg += fmt::format(R"(<text x="8" y="{}" font-size="12" font-weight="600" fill="#27313b">cost</text>)", svgNumber(top + 12));
        svg += fmt::format(R"(<text x="8" y="{}" font-size="11" fill="#5b6570">{}</text>)", svgNumber(top + 27), escapeHtml(run.currency));
    }
    svg += timeGrid(axis, top, bottom, bottom + 15.0);
    // Cost grid: quarters of the total.
    for (int q = 1; q <= 4; ++q) {
        const double v = total * q / 4.0;
        svg += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#e6e9ed" stroke-width="1"/>)", svgNumber(layout.left),
                           svgNumber(y(v)), svgNumber(layout.width - layout.right));
        svg += fmt::format(R"(<text x="{}" y="{}" text-anchor="end" font-size="10" fill="#5b6570">{}</text>)", svgNumber(layout.left - 4),
                           svgNumber(y(v) + 3), grouped(v));
    }
    std::string points;
    for (std::size_t i = 0; i < times.size(); ++i)
        points += fmt::format("{}{},{}", i ? " " : "", svgNumber(axis.x(times[i])), svgNumber(y(values[i])));
    svg += fmt::format(R"(<polygon points="{} {},{} {},{}" fill="#4e79a7" fill-opacity="0.14"/>)", points, svgNumber(axis.x(times.back())),
                       svgNumber(bottom), svgNumber(axis.x(0.0)), svgNumber(bottom));
    svg += fmt::format(R"(<polyline points="{}" fill="none" stroke="#2f5d8a" stroke-width="1.8" stroke-linejoin="round"/>)", points);
    svg += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#9aa3ad" stroke-width="1"/>)", svgNumber(layout.left), svgNumber(bottom),
                       svgNumber(layout.width - layout.right));
    svg += fmt::format(R"(<line class="playhead" x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#d62728" stroke-width="1.5" visibility="hidden"/>)",
                       svgNumber(axis.x(0.0)), svgNumber(top - 4), svgNumber(bottom));
    return svg + "</svg>";
}

std::string costByAgentSvg(const RunReport& run) {
    constexpr double width = 620.0, left = 110.0, right = 170.0, rowHeight = 26.0, barHeight = 16.0;
    double most = 0.0;
    for (const auto& [agent, cost] : run.costByAgent) most = std::max(most, cost);
    if (most <= 0.0) most = 1.0;
    const double height = rowHeight * static_cast<double>(std::max<std::size_t>(run.costByAgent.size(), 1)) + 8.0;
    std::string svg = fmt::format(
        R"(<svg xmlns="http://www.w3.org/2000/svg" class="cost-by-agent" viewBox="0 0 {} {}" role="img" aria-label="Cost by agent" font-family="system-ui, -apple-system, 'Segoe UI', Roboto, 'DejaVu Sans', sans-serif">)",
        svgNumber(width), svgNumber(height));
    const double total = std::max(run.cost, kLeastCost);
    for (std::size_t i = 0; i < run.costByAgent.size(); ++i) {
        const auto& [agent, cost] = run.costByAgent[i];
        const double y = 4.0 + rowHeight * static_cast<double>(i);
        const double w = cost / most * (width - left - right);
        svg += fmt::format(R"(<text x="{}" y="{}" text-anchor="end" font-size="12" font-weight="600" fill="#27313b">{}</text>)", svgNumber(left - 10),
                           svgNumber(y + rowHeight / 2 + 4), escapeHtml(agent));
        svg +=
            fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" rx="2" fill="{}"/>)", svgNumber(left),
                        svgNumber(y + (rowHeight - barHeight) / 2), svgNumber(std::max(w, 0.5)), svgNumber(barHeight), palette[i % palette.size()]);
        svg += fmt::format(R"(<text x="{}" y="{}" font-size="12" fill="#27313b">{} {} ({:.1f}%)</text>)", svgNumber(left + w + 8),
                           svgNumber(y + rowHeight / 2 + 4), grouped(cost), escapeHtml(run.currency), 100.0 * cost / total);
    }
    return svg + "</svg>";
}

std::string svgNumber(double v) {
    const double r = std::round(v * 100.0) / 100.0;
    return fmt::format("{:.2f}", r == 0.0 ? 0.0 : r);
}

}  // namespace rubicon::render::viewer
