#pragma once
// The dates a plan's calendar adds to a run's outputs (docs/cli.md, "Dates"). Each adds nothing
// where the run has no calendar, so that such a run's outputs stay byte for byte what they were.

#include <nlohmann/json.hpp>
#include <string>

#include "rubicon/scenes/simulation.hpp"

namespace rubicon::scenes::detail {

// A task's "start" and "end" dates and its "overtime_s".
void addTaskDates(const SimulationResult& result, const TaskOutcome& task, nlohmann::ordered_json& json);
// The run's "calendar", and the totals' "start", "end", "makespan_working_days" and "overtime_s".
void addRunDates(const SimulationResult& result, nlohmann::ordered_json& report);
// timeline.csv's header and a row's ending: ",start,end" with the row's dates.
std::string timelineDateColumns(const SimulationResult& result);
std::string timelineDates(const SimulationResult& result, const TimelineRow& row);
// The summary's lines of dates: start, end, working days, overtime.
std::string summaryDates(const SimulationResult& result);

}  // namespace rubicon::scenes::detail
