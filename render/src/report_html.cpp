// report.html: a simulated run as one self-contained page (inline CSS and SVG, no scripts).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <system_error>
#include <tuple>

#include "report_lifts.hpp"
#include "rubicon/render/render_error.hpp"
#include "rubicon/render/viewer.hpp"
#include "rubicon/scenes/run_folder.hpp"
#include "rubicon/scenes/trace_reader.hpp"
#include "viewer_assets.hpp"
#include "viewer_charts.hpp"
#include "viewer_run.hpp"

namespace rubicon::render {

namespace fs = std::filesystem;

namespace {

using viewer::clock;
using viewer::escapeHtml;
using viewer::grouped;

// Marks the page as rubicon's, so that `rubicon report -o FILE` may replace it.
constexpr std::string_view kReportGenerator = "<meta name=\"generator\" content=\"rubicon report\">";

std::string card(const std::string& key, const std::string& value, const std::string& sub, const char* cls = "") {
    return fmt::format(R"(<div class="card {}"><div class="k">{}</div><div class="v">{}</div><div class="s">{}</div></div>)", cls, key, value, sub);
}

std::string length(double metres) { return metres >= 10000.0 ? fmt::format("{:.1f} km", metres / 1000.0) : fmt::format("{} m", grouped(metres)); }

const char* phaseName(const std::string& phase) {
    if (phase == "to_pickup") return "to pick-up";
    if (phase == "placing") return "placing";
    if (phase == "returning") return "returning";
    return "transport";
}

// "behaviours/tower-crane.paper.motion:14:1" -> "14:1".
std::string lineAndColumn(const std::string& located) {
    const auto second = located.rfind(':');
    const auto first = second == std::string::npos || second == 0 ? std::string::npos : located.rfind(':', second - 1);
    return first == std::string::npos ? located : located.substr(first + 1);
}

// From a run simulated with --trace: per task phase, the chains of its robot's script that moved
// it and how many steps each (docs/viewer.md, "The report").
struct ChainsFired {
    // task id -> "to pick-up: 10:1 ×6, 14:1 ×62 · transport: ..."
    std::map<std::string, std::string> byTask;
    struct Total {
        std::string robot, behaviour, phase, chain;
        std::set<std::string> commands, tasks;
        std::size_t steps = 0, refused = 0;
    };
    std::vector<Total> totals;  // by robot, phase and chain, in the order first seen
};

ChainsFired chainsFired(const scenes::RunTrace& trace) {
    ChainsFired out;
    std::map<std::tuple<std::string, std::string, std::string>, std::size_t> index;
    for (const scenes::TaskTrace& t : trace.tasks) {
        const scenes::TraceRobot* robot = trace.robot(t.robot);
        std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::size_t>>>> phases;
        for (const scenes::TraceRow& row : t.rows) {
            if (row.kind != scenes::TraceRow::Kind::steps || row.chain.empty()) continue;
            if (phases.empty() || phases.back().first != row.phase) phases.push_back({row.phase, {}});
            auto& chains = phases.back().second;
            const std::string at = lineAndColumn(row.chain);
            auto it = std::find_if(chains.begin(), chains.end(), [&](const auto& c) { return c.first == at; });
            if (it == chains.end()) chains.push_back({at, row.steps});
            else it->second += row.steps;
            auto [k, added] = index.emplace(std::make_tuple(t.robot, row.phase, at), out.totals.size());
            if (added) out.totals.push_back({t.robot, robot ? robot->behaviour : std::string(), row.phase, at, {}, {}, 0, 0});
            ChainsFired::Total& total = out.totals[k->second];
            total.commands.insert(row.command);
            total.tasks.insert(t.id);
            total.steps += row.steps;
            for (const scenes::TraceRefusal& r : row.refused) total.refused += r.count;
        }
        std::string text;
        for (const auto& [phase, chains] : phases) {
            text += fmt::format("{}{}: ", text.empty() ? "" : " · ", phaseName(phase));
            for (std::size_t i = 0; i < chains.size(); ++i) text += fmt::format("{}{} ×{}", i ? ", " : "", chains[i].first, chains[i].second);
        }
        if (!text.empty()) out.byTask[t.id] = text;
    }
    const auto rank = [](const std::string& phase) { return phase == "to_pickup" ? 0 : phase == "transport" ? 1 : phase == "placing" ? 2 : 3; };
    std::stable_sort(out.totals.begin(), out.totals.end(), [&](const ChainsFired::Total& a, const ChainsFired::Total& b) {
        return std::make_tuple(a.robot, rank(a.phase)) < std::make_tuple(b.robot, rank(b.phase));
    });
    return out;
}

}  // namespace

std::string reportHtml(const fs::path& run) {
    const scenes::RunFolder folder = scenes::RunFolder::open(run);
    const viewer::RunReport r = viewer::readRunReport(folder.report());
    const std::optional<ChainsFired> chains = folder.hasTrace() ? std::optional<ChainsFired>(chainsFired(scenes::readTrace(folder))) : std::nullopt;
    const std::string currency = escapeHtml(r.currency);
    std::string html;
    html +=
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, "
        "initial-scale=1\">\n";
    html += fmt::format("{}\n", kReportGenerator);
    html += fmt::format("<title>{} · rubicon report</title>\n<style>\n{}</style>\n</head>\n<body>\n<div class=\"page\">\n", escapeHtml(r.plan),
                        viewer::asset("report.css"));

    // The cover and the figures.
    std::set<std::string> robots, crews;
    for (const viewer::RunTask& t : r.tasks) {
        if (t.kind == "robot" && !t.agent.empty()) robots.insert(t.agent);
        if (!t.crew.empty()) crews.insert(t.crew);
        if (t.kind == "crew" && !t.agent.empty()) crews.insert(t.agent);
    }
    html += "<header class=\"cover\">\n<div class=\"kicker\">rubicon · construction simulation report</div>\n";
    html += fmt::format("<h1>{}</h1>\n", escapeHtml(r.plan));
    html += fmt::format(
        "<p class=\"lede\">{} task{} by {} robot{} and {} crew{}: {} feasible, {} rejected. The last task ends after {} of process time "
        "({:.2f} h), at a cost of {} {}.</p>\n</header>\n",
        r.tasks.size(), r.tasks.size() == 1 ? "" : "s", robots.size(), robots.size() == 1 ? "" : "s", crews.size(), crews.size() == 1 ? "" : "s",
        r.feasible, r.rejected, clock(r.makespan), r.makespan / 3600.0, grouped(r.cost), currency);
    html += "<section class=\"cards\" aria-label=\"Summary\">\n";
    html += card("Makespan", fmt::format("{:.2f} h", r.makespan / 3600.0), fmt::format("{} · {} s", clock(r.makespan), grouped(r.makespan)));
    html += card("Cost", grouped(r.cost), currency);
    html += card("Tasks", fmt::format("{} / {}", r.feasible, r.tasks.size()), "feasible", r.rejected ? "" : "good");
    html += card("Rejected", std::to_string(r.rejected), r.rejected ? "see below for why" : "none", r.rejected ? "bad" : "good");
    html += card("Motion steps", grouped(static_cast<double>(r.steps)), "committed, collision-free");
    std::size_t searched = 0;
    long long plannedSteps = 0;
    for (const viewer::RunTask& t : r.tasks)
        for (const viewer::RunPhase& p : t.phases) plannedSteps += p.plannedSteps;
    for (const viewer::RunTask& t : r.tasks)
        if (std::any_of(t.phases.begin(), t.phases.end(), [](const viewer::RunPhase& p) { return p.plannedSteps > 0; })) ++searched;
    html += card("Moved by search", fmt::format("{} task{}", searched, searched == 1 ? "" : "s"),
                 searched ? fmt::format("{} steps found by the planner", grouped(static_cast<double>(plannedSteps))) : "every step from the scripts");
    html += card("Tool travel", length(r.distance), fmt::format("waiting {}", clock(r.waited)));
    if (r.calendar)  // the plan's calendar (docs/cli.md, "Dates")
        html += card("Working days", fmt::format("{:.2f}", r.workingDays),
                     escapeHtml(fmt::format("{} to {} · overtime {}", r.calendar->displayTime(r.firstStart), r.calendar->displayTime(r.lastEnd),
                                            clock(r.overtime))));
    html += "</section>\n";

    // The schedule.
    html += "<section>\n<h2>Schedule <span class=\"sub\">every task by agent, in " +
        (r.calendar ? fmt::format("local time ({}), the time outside working hours shaded", escapeHtml(r.calendar->timeZone))
                    : std::string("process time")) +
        "; a robot task's phases shaded on its robot's row</span></h2>\n";
    html +=
        "<div class=\"legend\"><span style=\"--c:#4e79a7;--o:0.5\">to pick-up</span><span style=\"--c:#4e79a7\">transport</span>"
        "<span style=\"--c:#4e79a7;--o:0.75\">placing</span><span style=\"--c:#4e79a7;--o:0.4\">returning</span>"
        "<span class=\"rejected\">rejected (a red mark where it was)</span></div>\n";
    html += "<figure>" + viewer::ganttSvg(r, true) +
        "<figcaption>Hover over a bar for the task; click it for its row below.</figcaption></figure>\n</section>\n";

    html += "<section>\n<h2>Running cost <span class=\"sub\">each task's cost spread over its duration, waiting included</span></h2>\n";
    html += "<figure>" + viewer::costCurveSvg(r) + "</figure>\n</section>\n";

    // Cost by agent.
    html += "<section>\n<h2>Cost by agent</h2>\n<div class=\"split\">\n<figure>" + viewer::costByAgentSvg(r) + "</figure>\n";
    html +=
        "<table>\n<thead><tr><th>agent</th><th class=\"n\">tasks</th><th class=\"n\">busy</th><th class=\"n\">cost</th><th "
        "class=\"n\">share</th></tr></thead>\n<tbody>\n";
    for (const auto& [agent, cost] : r.costByAgent) {
        std::size_t tasks = 0;
        double busy = 0.0;
        for (const viewer::RunTask& t : r.tasks)
            if (t.agent == agent || t.crew == agent) {
                ++tasks;
                busy += std::max(t.end - t.start, 0.0);
            }
        html +=
            fmt::format("<tr><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{} {}</td><td class=\"n\">{:.1f}%</td></tr>\n",
                        escapeHtml(agent), tasks, clock(busy), grouped(cost), currency, r.cost > 0 ? 100.0 * cost / r.cost : 0.0);
    }
    html += fmt::format(
        "<tr><td><strong>total</strong></td><td class=\"n\">{}</td><td class=\"n\"></td><td class=\"n\"><strong>{} {}</strong></td><td "
        "class=\"n\">100%</td></tr>\n",
        r.tasks.size(), grouped(r.cost), currency);
    html += "</tbody>\n</table>\n</div>\n</section>\n";

    // Rejected tasks.
    html += fmt::format("<section id=\"rejected\">\n<h2>Rejected tasks <span class=\"sub\">{} of {}</span></h2>\n", r.rejected, r.tasks.size());
    if (r.rejected == 0) {
        html += "<p class=\"none\">None: every task was feasible.</p>\n";
    } else {
        html +=
            "<table>\n<thead><tr><th>task</th><th>component</th><th>agent</th><th "
            "class=\"n\">when</th><th>code</th><th>reason</th></tr></thead>\n<tbody>\n";
        for (const viewer::RunTask& t : r.tasks) {
            if (t.feasible) continue;
            html += fmt::format(
                "<tr class=\"rejected\"><td><a href=\"#task-{0}\">{0}</a></td><td>{1}</td><td>{2}</td><td "
                "class=\"n\">{3}</td><td><code>{4}</code></td><td class=\"reason\">{5}</td></tr>\n",
                escapeHtml(t.id), escapeHtml(t.component), escapeHtml(t.agent), clock(t.start), escapeHtml(t.reasonCode), escapeHtml(t.reason));
        }
        html += "</tbody>\n</table>\n";
    }
    html += "</section>\n";

    html += liftsSectionHtml(r);

    // Every task.
    html +=
        "<section>\n<h2>Every task <span class=\"sub\">in the plan's "
        "order</span></h2>\n<table>\n<thead><tr><th>task</th><th>kind</th><th>component</th>"
        "<th>agent</th><th>crew</th><th class=\"n\">start</th><th class=\"n\">end</th><th class=\"n\">duration</th><th class=\"n\">steps</th>"
        "<th class=\"n\">cost</th><th>moved by</th><th>status</th>";
    if (chains) html += "<th>script chains that moved it (line:column ×steps)</th>";
    html += "</tr></thead>\n<tbody>\n";
    for (const viewer::RunTask& t : r.tasks) {
        std::string phases;
        for (const viewer::RunPhase& p : t.phases)
            phases += fmt::format("{}{} {}", phases.empty() ? "" : "; ", phaseName(p.name), clock(p.end - p.start));
        html += fmt::format(
            "<tr id=\"task-{0}\"{1}><td><strong>{0}</strong></td><td>{2}</td><td>{3}</td><td>{4}</td><td>{5}</td><td class=\"n\">{6}</td>"
            "<td class=\"n\">{7}</td><td class=\"n\"{8}>{9}</td><td class=\"n\">{10}</td><td "
            "class=\"n\">{11}</td><td>{13}</td><td>{12}</td>{14}</tr>\n",
            escapeHtml(t.id), t.feasible ? "" : " class=\"rejected\"", escapeHtml(t.kind), escapeHtml(t.component), escapeHtml(t.agent),
            escapeHtml(t.crew), clock(t.start), clock(t.end), phases.empty() ? "" : fmt::format(" title=\"{}\"", escapeHtml(phases)),
            clock(t.end - t.start), t.steps, grouped(t.cost),
            t.feasible ? "<span class=\"status ok\">feasible</span>"
                       : fmt::format("<span class=\"status no\">rejected</span> <code>{}</code>", escapeHtml(t.reasonCode)),
            escapeHtml(viewer::movedBy(t)),
            chains ? fmt::format("<td class=\"chains\">{}</td>", chains->byTask.count(t.id) ? escapeHtml(chains->byTask.at(t.id)) : "")
                   : std::string());
    }
    html += "</tbody>\n</table>\n</section>\n";

    // The behaviours: which chains fired in which phase, and how often.
    if (chains) {
        html +=
            "<section id=\"chains\">\n<h2>Behaviour scripts <span class=\"sub\">the chains that moved the robots, by phase, from the run's "
            "trace</span></h2>\n";
        html +=
            "<table>\n<thead><tr><th>robot</th><th>script</th><th>phase</th><th>chain</th><th>its commands that moved</th><th class=\"n\">tasks</th>"
            "<th class=\"n\">steps</th><th class=\"n\">refused</th></tr></thead>\n<tbody>\n";
        for (const ChainsFired::Total& c : chains->totals) {
            std::string commands;
            for (const std::string& command : c.commands) commands += (commands.empty() ? "" : " · ") + escapeHtml(command);
            html += fmt::format(
                "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td><code>{}</code></td><td><code>{}</code></td><td class=\"n\">{}</td>"
                "<td class=\"n\">{}</td><td class=\"n\">{}</td></tr>\n",
                escapeHtml(c.robot), escapeHtml(c.behaviour), phaseName(c.phase), escapeHtml(c.chain), commands, c.tasks.size(),
                grouped(static_cast<double>(c.steps)), grouped(static_cast<double>(c.refused)));
        }
        html += "</tbody>\n</table>\n</section>\n";
    }
    html += fmt::format(
        "<footer>Written by <code>rubicon report</code> from the run's report.json (plan '{}', run {}). Times are process time from the start of the "
        "run; "
        "costs are each agent's hourly cost times the time it was busy, in {}.</footer>\n",
        escapeHtml(r.plan), folder.runId().hex(), currency);
    html += "</div>\n</body>\n</html>\n";
    return html;
}

bool isReportHtml(std::string_view firstBytes) { return firstBytes.find(kReportGenerator) != std::string_view::npos; }

}  // namespace rubicon::render
