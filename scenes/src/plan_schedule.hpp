#pragma once
// The parts of a task plan that come from a schedule (docs/schedules.md): a task's `after` with
// lags, and the plan's `schedule:` key. The rule that merges a schedule into the plan is
// rubicon_schedules'; this reads the keys and applies what it says.

#include <optional>
#include <string>

#include "rubicon/scenes/task_plan.hpp"

namespace rubicon::scenes::detail {

struct AfterEntry {
    std::string task;
    SourceLocation where;
    double lag = 0.0;      // seconds after the predecessor's end
    bool elapsed = false;  // `elapsed_lag`: continuous time, whatever the calendar
};

// One entry of a task's `after`: a task id, {task: ID, lag: DURATION} (working time where the plan
// has a calendar) or {task: ID, elapsed_lag: DURATION} (continuous time).
std::optional<AfterEntry> readAfterEntry(const text::YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults, Diagnostics& d);

// `schedule: {file: F.xml, link: {by: name, pattern: "Place {component}"}}` or
// `link: {by: field, field: Text1}`: reads the schedule and gives each linked task the schedule's
// predecessors (instead of its own `after`) and, for a crew task, its duration.
void applySchedule(const text::YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults, TaskPlan& plan, Diagnostics& d);

}  // namespace rubicon::scenes::detail
