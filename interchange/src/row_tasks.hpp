#pragma once
// The tasks one row of a components table makes (docs/import.md, "Tasks"): the lift that places
// the component (its robot, crew, crew steps and own hold), optionally a staged pick-up before it
// (a lift that sets the component down elsewhere first) and crew work after it (grouting).

#include <optional>

#include "row_places.hpp"
#include "rubicon/interchange/component_rows.hpp"
#include "rubicon/interchange/csv_columns.hpp"

namespace rubicon::interchange::detail {

// Reads the row's task columns into `item`, whose shape and placement are read already; errors at
// their cells.
void readRowTasks(const RowReader& row, const RowContext& context, const std::optional<PlacedAt>& placed, ImportedRow& item);

}  // namespace rubicon::interchange::detail
