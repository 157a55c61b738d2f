#pragma once
// A simulated run's report.json as the viewer and the HTML report need it: every task with its
// times, cost and rejection, the agents in the plan's order, and the totals. (sequence.hpp's
// readReport keeps only what pictures need.)

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rubicon::render::viewer {

struct RunPhase {
    std::string name;  // to_pickup, transport, placing, returning
    double start = 0.0, end = 0.0;
    // "script", "planner" or "script and planner"; "" where no step was taken or the report
    // predates the planner.
    std::string movedBy;
    long long plannedSteps = 0;
};

struct RunTask {
    std::string id, kind;                // kind: "robot" or "crew"
    std::string agent, crew, component;  // "" where report.json has null
    bool feasible = true;
    std::string reasonCode, reason;  // rejected tasks only
    double start = 0.0, end = 0.0;   // seconds of process time (a rejected task: when it was rejected)
    double cost = 0.0, distance = 0.0, waited = 0.0;
    long long steps = 0;
    std::vector<RunPhase> phases;
};

// Who moved a robot task: "script" where its script took every step, "script and planner: 412
// of 1,300 steps found by search (transport, placing)" where the planner took some, "" for a
// crew's task or a report from before the planner.
std::string movedBy(const RunTask& task);

struct RunReport {
    std::string plan, currency;
    std::vector<RunTask> tasks;  // the plan's order: replay events' task indices point here
    // Every robot and crew, robots first, in the plan's order, with its cost.
    std::vector<std::pair<std::string, double>> costByAgent;
    double makespan = 0.0, cost = 0.0, distance = 0.0, waited = 0.0;
    long long steps = 0;
    std::size_t feasible = 0, rejected = 0;
};

// Reads a `rubicon simulate` report. Throws InputError (file:line:column) for a file that is
// missing, not JSON, not rubicon's, or from `rubicon check`.
RunReport readRunReport(const std::filesystem::path& reportJson);

// "1:02:03" for 3723 s; "12,345" for 12345.4; "12.5 h"; text escaped for HTML.
std::string clock(double seconds);
std::string grouped(double amount);
std::string escapeHtml(const std::string& text);

// A template with every {{NAME}} replaced by its value (std::logic_error for a name not given).
std::string filled(std::string_view templ, const std::vector<std::pair<std::string, std::string>>& values);
// Writes a whole file; RenderError when it cannot.
void writeFile(const std::filesystem::path& path, std::string_view contents);

}  // namespace rubicon::render::viewer
