#pragma once
// scenes-internal: a crane lift's share of its load chart, from the plan's thresholds to the
// figures report.json and the summary give (docs/task-plans.md, "lifts"; docs/cli.md, "lift").

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "plan_world.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::scenes::detail {

// `lifts: {warning: 75 %, critical: 90 %}`: each a percentage above 0 and at most 100, the
// warning line not above the critical one. Either may be left out (its default stays).
LiftThresholds readLiftThresholds(const text::YamlFile& file, const YAML::Node& node, Diagnostics& diagnostics);

// A robot task's `rigging: 1.2 t`: the mass hung from the tool with its component on this lift
// (a spreader beam for long panels), instead of its robot's load.rigging; at least 0. False
// (with the error in `d`) where it is not a mass.
bool readTaskRigging(const text::YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults, std::optional<double>& rigging,
                     Diagnostics& d);

// Where the robot's tool is now, if it carries a load and has a load chart: the largest share of
// the chart its carried load has taken so far in `out` is kept (TaskOutcome::worstCarried).
void noteCarriedLift(TaskOutcome& out, const engine::CollisionWorld& world, engine::RobotId robot);

// A share's flag against the plan's lines: "critical" above the critical line, "warning" above the
// warning line, else "none"; a share of nothing (beyond the chart) is critical.
std::string_view liftFlag(std::optional<double> share, const LiftThresholds& lines);

// A task's `lift` in report.json (null where it has none), and the report's `lifts` block: the
// thresholds, every chart a lift was measured against, and how many lifts each line flagged.
nlohmann::ordered_json liftJson(const TaskPlan& plan, const TaskSpec& task, const TaskOutcome& outcome, bool motionSimulated);
nlohmann::ordered_json liftsJson(const TaskPlan& plan, const SimulationResult& result);

// The summary's lines about lifts: how many, the highest share, and every flagged lift. Empty
// where no task lifts with a load chart.
std::string liftSummary(const TaskPlan& plan, const SimulationResult& result);

}  // namespace rubicon::scenes::detail
