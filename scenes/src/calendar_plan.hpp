#pragma once
// Reading a plan's `calendar:` (docs/task-plans.md, "calendar").

#include <optional>

#include "rubicon/scenes/calendar.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::scenes::detail {

// The calendar, or nothing where it has errors (each reported, located, in `diagnostics`).
std::optional<WorkingCalendar> readCalendar(const text::YamlFile& file, const YAML::Node& node, Diagnostics& diagnostics);

}  // namespace rubicon::scenes::detail
