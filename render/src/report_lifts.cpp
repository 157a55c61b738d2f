// The HTML report's lifts: every lift's shares of its robot's load chart in a table, and an inline
// SVG of share against radius with the plan's threshold lines and each load chart's curve.
#include "report_lifts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "viewer_charts.hpp"

namespace rubicon::render {

namespace {

using viewer::escapeHtml;
using viewer::svgNumber;

std::string percent(const std::optional<double>& share) { return share ? fmt::format("{:.1f}%", 100.0 * *share) : "beyond the chart"; }

const char* flagColour(const std::string& flag) {
    if (flag == "critical") return "#c0262d";
    if (flag == "warning") return "#e08a00";
    return "#4e79a7";
}

// Share (left axis) and capacity (right axis, tonnes) against radius.
std::string liftChartSvg(const viewer::RunReport& run) {
    constexpr double width = 760.0, left = 56.0, right = 64.0, top = 14.0, plotHeight = 240.0, bottom = top + plotHeight, height = bottom + 40.0;
    double maxRadius = 1.0, maxShare = 1.0, maxCapacity = 1.0;
    for (const viewer::RunTask& t : run.tasks) {
        if (!t.lift) continue;
        maxRadius = std::max({maxRadius, t.lift->pickUpRadius, t.lift->setDownRadius, t.lift->pathWorstRadius.value_or(0.0)});
        for (const std::optional<double>& s : {t.lift->pickUpShare, t.lift->setDownShare, t.lift->pathWorstShare, t.lift->chartShare})
            if (s) maxShare = std::max(maxShare, *s);
    }
    for (const scenes::RunLoadChart& c : run.lifts.charts) {
        maxCapacity = std::max(maxCapacity, c.maximumMass);
        for (const auto& [radius, capacity] : c.points) maxRadius = std::max(maxRadius, radius), maxCapacity = std::max(maxCapacity, capacity);
    }
    maxRadius = std::ceil(maxRadius / 10.0) * 10.0;
    maxShare = std::ceil(maxShare * 10.0 + 0.5) / 10.0;  // room above the highest point
    const double topCapacity = std::ceil(maxCapacity / 2000.0) * 2000.0;
    auto x = [&](double r) { return left + r / maxRadius * (width - left - right); };
    auto y = [&](double share) { return bottom - std::min(share, maxShare) / maxShare * plotHeight; };
    auto yCapacity = [&](double kg) { return bottom - kg / topCapacity * plotHeight; };

    std::string svg = fmt::format(
        R"(<svg xmlns="http://www.w3.org/2000/svg" class="lift-chart" viewBox="0 0 {} {}" role="img" aria-label="Share of the load chart used by each lift against radius" font-family="system-ui, -apple-system, 'Segoe UI', Roboto, 'DejaVu Sans', sans-serif">)",
        svgNumber(width), svgNumber(height));
    // Grid: shares every 10 %, radii every 10 m.
    for (int s = 0; s <= static_cast<int>(std::lround(maxShare * 10.0)); ++s) {
        const double share = s / 10.0;
        svg += fmt::format(
            R"(<line x1="{}" x2="{}" y1="{}" y2="{}" stroke="#e3e7eb"/><text x="{}" y="{}" font-size="10" fill="#5b6570" text-anchor="end">{}%</text>)",
            svgNumber(left), svgNumber(width - right), svgNumber(y(share)), svgNumber(y(share)), svgNumber(left - 6), svgNumber(y(share) + 3),
            s * 10);
    }
    for (int r = 0; r <= static_cast<int>(maxRadius); r += 10)
        svg += fmt::format(
            R"(<line x1="{0}" x2="{0}" y1="{1}" y2="{2}" stroke="#eef1f4"/><text x="{0}" y="{3}" font-size="10" fill="#5b6570" text-anchor="middle">{4} m</text>)",
            svgNumber(x(r)), svgNumber(top), svgNumber(bottom), svgNumber(bottom + 14), r);
    for (int q = 0; q <= 4; ++q)
        svg += fmt::format(R"(<text x="{}" y="{}" font-size="10" fill="#8a6d3b">{:g} t</text>)", svgNumber(width - right + 6),
                           svgNumber(yCapacity(topCapacity * q / 4.0) + 3), topCapacity * q / 4.0 / 1000.0);
    svg += fmt::format(R"(<text x="{}" y="{}" font-size="11" fill="#27313b" text-anchor="middle">radius</text>)",
                       svgNumber((left + width - right) / 2), svgNumber(bottom + 32));
    // The load charts' curves, against the capacity axis.
    for (const scenes::RunLoadChart& c : run.lifts.charts) {
        std::string points;
        for (const auto& [radius, capacity] : c.points) points += fmt::format("{},{} ", svgNumber(x(radius)), svgNumber(yCapacity(capacity)));
        if (!c.points.empty()) points += fmt::format("{},{}", svgNumber(x(c.points.back().first)), svgNumber(yCapacity(0.0)));
        svg += fmt::format(
            R"(<polyline class="load-chart" points="{}" fill="none" stroke="#8a6d3b" stroke-width="1.5" stroke-dasharray="5 3"><title>{} load chart</title></polyline>)",
            points, escapeHtml(c.robot));
    }
    // The thresholds.
    for (const auto& [line, name, colour] :
         {std::tuple{run.lifts.warning, "warning", "#e08a00"}, std::tuple{run.lifts.critical, "critical", "#c0262d"}})
        svg += fmt::format(
            R"(<line class="threshold {1}" x1="{2}" x2="{3}" y1="{0}" y2="{0}" stroke="{4}" stroke-width="1.5"/><text x="{3}" y="{5}" font-size="10" fill="{4}" text-anchor="end">{1} {6:g}%</text>)",
            svgNumber(y(line)), name, svgNumber(left), svgNumber(width - right), colour, svgNumber(y(line) - 4), 100.0 * line);
    // Each lift: pick-up, the path's worst point, set-down, joined in that order.
    for (const viewer::RunTask& t : run.tasks) {
        if (!t.lift) continue;
        const scenes::RunLift& l = *t.lift;
        const char* colour = flagColour(l.flag);
        std::vector<std::pair<double, double>> points;
        if (l.pickUpShare) points.emplace_back(l.pickUpRadius, *l.pickUpShare);
        if (l.pathWorstRadius && l.pathWorstShare) points.emplace_back(*l.pathWorstRadius, *l.pathWorstShare);
        if (l.setDownShare) points.emplace_back(l.setDownRadius, *l.setDownShare);
        std::string line;
        for (const auto& [r, s] : points) line += fmt::format("{},{} ", svgNumber(x(r)), svgNumber(y(s)));
        svg += fmt::format(
            R"(<g class="lift" data-task="{}"><title>{} · {} · {}</title><polyline points="{}" fill="none" stroke="{}" stroke-opacity="0.5"/>)",
            escapeHtml(t.id), escapeHtml(t.id), percent(l.chartShare), escapeHtml(l.flag), line, colour);
        for (const auto& [r, s] : points)
            svg += fmt::format(R"(<circle cx="{}" cy="{}" r="3.5" fill="{}"/>)", svgNumber(x(r)), svgNumber(y(s)), colour);
        svg += "</g>";
    }
    svg += "</svg>";
    return svg;
}

}  // namespace

std::string liftsSectionHtml(const viewer::RunReport& run) {
    std::size_t lifts = 0, warnings = 0, criticals = 0;
    for (const viewer::RunTask& t : run.tasks) {
        if (!t.lift) continue;
        ++lifts;
        warnings += t.lift->flag == "warning" ? 1 : 0;
        criticals += t.lift->flag == "critical" ? 1 : 0;
    }
    if (lifts == 0) return {};
    std::string html = fmt::format(
        "<section id=\"lifts\">\n<h2>Crane lifts <span class=\"sub\">the share of the load chart each lift used; {} over the warning line ({:g}%), "
        "{} over "
        "the critical line ({:g}%)</span></h2>\n",
        warnings, 100.0 * run.lifts.warning, criticals, 100.0 * run.lifts.critical);
    html += "<figure>" + liftChartSvg(run) +
        "<figcaption>Each lift's share of its chart at the pick-up, the worst point of its path and the set-down (dots, left axis), the "
        "threshold lines, and each crane's load chart (dashed, right axis).</figcaption></figure>\n";
    html +=
        "<table class=\"lifts\">\n<thead><tr><th>task</th><th>robot</th><th class=\"n\">load</th><th class=\"n\">pick-up</th><th class=\"n\">worst "
        "on "
        "the way</th><th class=\"n\">set-down</th><th class=\"n\">largest share</th><th>flag</th></tr></thead>\n<tbody>\n";
    auto point = [](double radius, double capacity, const std::optional<double>& share) {
        return fmt::format("{:.1f} m · {:.2f} t · {}", radius, capacity / 1000.0, percent(share));
    };
    for (const viewer::RunTask& t : run.tasks) {
        if (!t.lift) continue;
        const scenes::RunLift& l = *t.lift;
        html += fmt::format(
            "<tr class=\"lift-{}\"><td><a href=\"#task-{}\">{}</a></td><td>{}</td><td class=\"n\">{:.2f} t{}</td><td class=\"n\">{}</td><td "
            "class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\"><strong>{}</strong></td><td><span style=\"color:{}\">{}</span></td></tr>\n",
            escapeHtml(l.flag.empty() ? "none" : l.flag), escapeHtml(t.id), escapeHtml(t.id), escapeHtml(t.agent), l.load / 1000.0,
            l.riggingMass > 0.0 ? fmt::format(" <small>({:.2f} t rigging)</small>", l.riggingMass / 1000.0) : std::string(),
            point(l.pickUpRadius, l.pickUpCapacity, l.pickUpShare),
            l.pathWorstRadius && l.pathWorstCapacity ? point(*l.pathWorstRadius, *l.pathWorstCapacity, l.pathWorstShare) : std::string("–"),
            point(l.setDownRadius, l.setDownCapacity, l.setDownShare), percent(l.chartShare), flagColour(l.flag), escapeHtml(l.flag));
    }
    html += "</tbody>\n</table>\n</section>\n";
    return html;
}

}  // namespace rubicon::render
