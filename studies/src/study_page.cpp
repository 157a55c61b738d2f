// The HTML page of a study's table (docs/studies.md, "The page"): one file, no scripts or styles
// from elsewhere, so that it opens from a cluster's shared folder as from a laptop.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "rubicon/engine/markup_text.hpp"
#include "rubicon/studies/figures.hpp"
#include "rubicon/studies/study_table.hpp"

namespace rubicon::studies {

namespace {

using nlohmann::json;

std::string pageText(std::string_view text) { return markupEscaped(text); }

std::optional<double> numberOf(const std::string& figure) {
    const json value = json::parse(figure);
    if (value.is_number()) return value.get<double>();
    return std::nullopt;
}

std::string cellText(const std::string& figure) {
    const json value = json::parse(figure);
    if (value.is_null()) return "";
    return value.is_string() ? value.get<std::string>() : value.dump();
}

// An axis value that is a plain number sorts as one ("10" after "3").
std::string axisCell(const AxisValue& value) {
    const std::string& text = value.text;
    char* end = nullptr;
    const double number = value.node.IsScalar() && !text.empty() ? std::strtod(text.c_str(), &end) : 0.0;
    if (end && *end == '\0' && std::isfinite(number)) return fmt::format("<td data-value=\"{}\">{}</td>", pageText(text), pageText(text));
    return fmt::format("<td>{}</td>", pageText(text));
}

std::optional<std::size_t> figureIndex(const Study& study, std::string_view name) {
    for (std::size_t f = 0; f < study.collect.size(); ++f)
        if (study.collect[f].name == name) return f;
    return std::nullopt;
}

std::string table(const Study& study, const std::vector<StudyRow>& rows) {
    std::string html = "<table id=\"variants\"><thead><tr>";
    for (const std::string& c : tableColumns(study)) html += fmt::format("<th>{}</th>", pageText(c));
    html += "</tr></thead><tbody>\n";
    for (const StudyRow& row : rows) {
        html += fmt::format("<tr><td>{}</td>", variantName(row.variant.id));
        for (std::size_t k = 0; k < study.axes.size(); ++k) html += axisCell(study.axes[k].values[row.variant.choice[k]]);
        for (const std::string& figure : row.result.figures) {
            const auto number = numberOf(figure);
            html += number ? fmt::format("<td data-value=\"{}\">{}</td>", pageText(json(*number).dump()), pageText(cellText(figure)))
                           : fmt::format("<td>{}</td>", pageText(cellText(figure)));
        }
        html += "</tr>\n";
    }
    return html + "</tbody></table>\n";
}

// Makespan (hours) against cost, every variant a dot; the Pareto front (no other variant as fast
// and as cheap, and better in one) filled and joined. A variant with rejected tasks is hollow and
// never on the front: its makespan leaves work out.
std::string scatter(const Study& study, const std::vector<StudyRow>& rows) {
    const auto makespan = figureIndex(study, "makespan"), cost = figureIndex(study, "cost"), rejected = figureIndex(study, "rejected");
    if (!makespan || !cost) return "<p>Collect makespan and cost to see them against each other.</p>\n";
    struct Point {
        double x, y;
        bool complete;
        std::string name;
    };
    std::vector<Point> points;
    for (const StudyRow& row : rows) {
        const auto x = numberOf(row.result.figures[*makespan]), y = numberOf(row.result.figures[*cost]);
        if (!x || !y) continue;
        const bool complete = !rejected || numberOf(row.result.figures[*rejected]).value_or(1.0) == 0.0;
        points.push_back({*x / 3600.0, *y, complete, variantName(row.variant.id)});
    }
    if (points.empty()) return "<p>No variant has both a makespan and a cost.</p>\n";
    std::vector<bool> front(points.size(), false);
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!points[i].complete) continue;
        bool dominated = false;
        for (std::size_t j = 0; j < points.size() && !dominated; ++j)
            dominated = j != i && points[j].complete && points[j].x <= points[i].x && points[j].y <= points[i].y &&
                (points[j].x < points[i].x || points[j].y < points[i].y);
        front[i] = !dominated;
    }
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Point& p : points) {
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    if (x1 - x0 < 1e-9) x0 -= 0.5, x1 += 0.5;
    if (y1 - y0 < 1e-9) y0 -= 0.5, y1 += 0.5;
    // A margin, so that no dot sits on the frame.
    const double dx = (x1 - x0) * 0.05, dy = (y1 - y0) * 0.05;
    x0 -= dx, x1 += dx, y0 -= dy, y1 += dy;
    const double width = 640, height = 400, left = 80, right = 20, top = 20, bottom = 50;
    auto sx = [&](double x) { return left + (x - x0) / (x1 - x0) * (width - left - right); };
    auto sy = [&](double y) { return height - bottom - (y - y0) / (y1 - y0) * (height - top - bottom); };
    std::string svg = fmt::format("<svg id=\"pareto\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">\n", width, height, width, height);
    svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#999\"/>\n", left, top, width - left - right,
                       height - top - bottom);
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">makespan (h): {:.2f} to {:.2f}</text>\n", (left + width - right) / 2,
                       height - 15, x0, x1);
    svg += fmt::format("<text x=\"15\" y=\"{}\" transform=\"rotate(-90 15 {})\" text-anchor=\"middle\">cost: {:.0f} to {:.0f}</text>\n",
                       (top + height - bottom) / 2, (top + height - bottom) / 2, y0, y1);
    std::vector<std::size_t> onFront;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (front[i]) onFront.push_back(i);
    std::sort(onFront.begin(), onFront.end(), [&](std::size_t a, std::size_t b) { return points[a].x < points[b].x; });
    std::string line;
    for (std::size_t i : onFront) line += fmt::format("{}{:.1f},{:.1f}", line.empty() ? "" : " ", sx(points[i].x), sy(points[i].y));
    if (onFront.size() > 1) svg += fmt::format("<polyline class=\"front\" points=\"{}\" fill=\"none\" stroke=\"#c0392b\"/>\n", line);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point& p = points[i];
        svg += fmt::format(
            "<circle class=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"{}\" stroke=\"{}\"><title>{}: {:.2f} h, {:.0f}{}</title></circle>\n",
            front[i] ? "front" : "variant", sx(p.x), sy(p.y),
            !p.complete    ? "none"
                : front[i] ? "#c0392b"
                           : "#5a78c8",
            front[i] ? "#c0392b" : "#5a78c8", p.name, p.x, p.y, p.complete ? "" : ", tasks rejected");
    }
    svg += "</svg>\n";
    return svg +
        fmt::format("<p>{} variant{} on the Pareto front (red): no other variant is as fast and as cheap. Hollow: tasks were rejected.</p>\n",
                    onFront.size(), onFront.size() == 1 ? "" : "s");
}

// A mean as people read it: whole seconds and yen, hundredths of smaller figures, shares to 4 places.
std::string meanText(double value) {
    const double size = std::abs(value);
    if (size >= 1000.0) return fmt::format("{:.0f}", value);
    if (size >= 1.0) return fmt::format("{:.2f}", value);
    return fmt::format("{:.4f}", value);
}

// Each figure's mean over the variants that take each value of an axis.
std::string effects(const Study& study, const std::vector<StudyRow>& rows) {
    std::string html;
    for (std::size_t k = 0; k < study.axes.size(); ++k) {
        const Axis& axis = study.axes[k];
        html += fmt::format("<h3>{}</h3>\n<table class=\"effect\"><thead><tr><th>value</th><th>variants</th>", pageText(axis.name));
        for (const Figure& f : study.collect) html += fmt::format("<th>mean {}</th>", pageText(figureColumn(f.name)));
        html += "</tr></thead><tbody>\n";
        for (std::size_t v = 0; v < axis.values.size(); ++v) {
            std::size_t count = 0;
            std::vector<double> sum(study.collect.size(), 0.0);
            std::vector<std::size_t> numbers(study.collect.size(), 0);
            for (const StudyRow& row : rows) {
                if (row.variant.choice[k] != v) continue;
                ++count;
                for (std::size_t f = 0; f < study.collect.size(); ++f)
                    if (auto n = numberOf(row.result.figures[f])) sum[f] += *n, ++numbers[f];
            }
            html += fmt::format("<tr><td>{}</td><td>{}</td>", pageText(axis.values[v].text), count);
            for (std::size_t f = 0; f < study.collect.size(); ++f)
                html += numbers[f] ? fmt::format("<td>{}</td>", meanText(sum[f] / static_cast<double>(numbers[f]))) : std::string("<td></td>");
            html += "</tr>\n";
        }
        html += "</tbody></table>\n";
    }
    return html;
}

constexpr const char* kSortScript = R"(<script>
// A click on a column's head sorts the rows by it (numbers as numbers); a second click reverses.
document.querySelectorAll('#variants th').forEach((head, column) => {
  head.addEventListener('click', () => {
    const body = document.querySelector('#variants tbody');
    const rows = Array.from(body.rows);
    const up = head.dataset.order !== 'up';
    const key = (row) => { const cell = row.cells[column]; return cell.dataset.value !== undefined ? Number(cell.dataset.value) : cell.textContent; };
    rows.sort((a, b) => { const x = key(a), y = key(b); const c = x < y ? -1 : x > y ? 1 : 0; return up ? c : -c; });
    document.querySelectorAll('#variants th').forEach((h) => delete h.dataset.order);
    head.dataset.order = up ? 'up' : 'down';
    rows.forEach((row) => body.appendChild(row));
  });
});
</script>
)";

}  // namespace

std::string studyPage(const Study& study, const std::vector<StudyRow>& rows) {
    std::string html = fmt::format(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n{}\n<title>study {}</title>\n<style>\n"
        "body {{ font-family: sans-serif; margin: 2em; }} table {{ border-collapse: collapse; margin-bottom: 1.5em; }}\n"
        "th, td {{ border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }} th {{ background: #eee; cursor: pointer; }}\n"
        "th[data-order=up]::after {{ content: ' \\25B2'; }} th[data-order=down]::after {{ content: ' \\25BC'; }}\n</style>\n</head>\n<body>\n"
        "<h1>Study {}</h1>\n<p>{} variant{} of {} ({}), study {}.</p>\n",
        kStudyPageGenerator, pageText(study.name), pageText(study.name), rows.size(), rows.size() == 1 ? "" : "s",
        study.baseText.empty() ? std::string("its base plans") : pageText(study.baseText),
        study.sample ? fmt::format("a sample of {} with seed {}", study.sample->count, study.sample->seed) : std::string("the full grid"),
        study.hash.hex());
    html += "<h2>Variants</h2>\n<p>Click a column's head to sort by it.</p>\n" + table(study, rows);
    html += "<h2>Makespan against cost</h2>\n" + scatter(study, rows);
    html += "<h2>The effect of each axis</h2>\n" + effects(study, rows);
    return html + kSortScript + "</body>\n</html>\n";
}

}  // namespace rubicon::studies
