#pragma once
// The figures a study collects from each variant's run (docs/studies.md, "collect"), read from the
// run's report.json as `rubicon simulate` writes it, so that a figure means what the report says.

#include <string>
#include <vector>

#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon/studies/study_file.hpp"

namespace rubicon::studies {

// The table's column of a figure: its unit in the name where it has one ("makespan_s").
std::string figureColumn(const std::string& figure);

// Each collected figure of the run, in the study's order, as a JSON value (a number, a string,
// true or false, or null for a field the report does not have).
std::vector<std::string> collectFigures(const Study& study, const scenes::TaskPlan& plan, const scenes::SimulationResult& result);

}  // namespace rubicon::studies
