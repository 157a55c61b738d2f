#pragma once
// A simulated run's report.json read back (docs/cli.md, "Outputs of simulate"): every command
// that draws or lists a run (render, export, view, report, audit) reads it through this.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rubicon/scenes/calendar.hpp"

namespace rubicon::scenes {

struct RunPhase {
    std::string name;  // to_pickup, transport, placing, returning
    double start = 0.0, end = 0.0;
    // "script", "planner" or "script and planner"; "" where no step was taken or the report
    // predates the planner.
    std::string movedBy;
    long long plannedSteps = 0;
};

// A robot task's lift against its robot's load chart (docs/cli.md, "lift"): kg and metres.
struct RunLift {
    double mass = 0.0;         // kg: the component's
    double riggingMass = 0.0;  // kg: what hung from the hook with it (0 in reports that predate it)
    double load = 0.0;         // kg: the two together, what the shares are of
    double pickUpRadius = 0.0, pickUpCapacity = 0.0;
    double setDownRadius = 0.0, setDownCapacity = 0.0;
    std::optional<double> chartShare;  // the largest of the shares below; none where the chart gives nothing
    // The share at each point (none: beyond the chart), and the committed path's worst point
    // (none in reports that predate it, or where the load was never carried).
    std::optional<double> pickUpShare, setDownShare;
    std::optional<double> pathWorstRadius, pathWorstCapacity, pathWorstShare;
    std::string flag;  // "none", "warning", "critical"; "" in reports that predate it
};

// A robot's load chart as the report gives it: capacity (kg) against radius (m).
struct RunLoadChart {
    std::string robot;
    double maximumMass = 0.0;
    std::vector<std::pair<double, double>> points;
};

// The report's `lifts` block: the plan's thresholds (fractions) and the charts lifts were
// measured against.
struct RunLiftSettings {
    double warning = 0.75, critical = 0.90;
    std::vector<RunLoadChart> charts;
};

// A predecessor of a task, with its lag (docs/schedules.md, "Lags in `after`").
struct RunPredecessor {
    std::string task;
    double lag = 0.0;      // seconds
    bool elapsed = false;  // counted in continuous time (report.json's `elapsed: true`), not working time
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
    std::vector<RunPredecessor> after;  // none in reports before schedules
    std::optional<RunLift> lift;        // robots with a load chart; none in reports that predate it
};

struct RunReport {
    std::string plan, currency;
    std::vector<RunTask> tasks;  // the plan's order: replay events' task indices point here
    // Every robot and crew, robots first, in the plan's order, with its cost.
    std::vector<std::pair<std::string, double>> costByAgent;
    double makespan = 0.0, cost = 0.0, distance = 0.0, waited = 0.0;
    long long steps = 0;
    std::size_t feasible = 0, rejected = 0;
    RunLiftSettings lifts;
    // Where the plan had a calendar (docs/cli.md, "Dates"): the dates of the run's seconds, and the
    // makespan in working days and the overtime.
    std::optional<WorkingCalendar> calendar;
    double workingDays = 0.0, overtime = 0.0;
    double firstStart = 0.0, lastEnd = 0.0;  // seconds: the span the dates of the totals give
};

// Reads a `rubicon simulate` report. Throws InputError (file:line:column) for a file that is
// missing, not JSON, not rubicon's, or from `rubicon check` (which moves nothing).
RunReport readRunReport(const std::filesystem::path& reportJson);

}  // namespace rubicon::scenes
