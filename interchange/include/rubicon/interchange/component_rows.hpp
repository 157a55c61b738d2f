#pragma once
// The rows of a components table as the components and tasks of a plan (docs/import.md): each
// row one component and the robot task that places it, checked (ids, numbers, shapes, agents,
// predecessors and their cycles) and put in the default order, floor by floor.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/interchange/csv_columns.hpp"
#include "rubicon/interchange/csv_reader.hpp"

namespace rubicon::interchange {

// A named place components are delivered to (a truck's bed): its surface's centre and heading.
struct DeliveryArea {
    std::string name;
    double x = 0.0, y = 0.0, z = 0.0;  // metres
    // Radians; none: each component is turned on it so that it arrives above its place already in
    // its placement orientation, as a load hanging from a slewing jib turns with the jib.
    std::optional<double> yaw;
    SourceLocation where;
};

// A robot of the base plan, and where its base stands (the centre of its slew).
struct RobotBase {
    std::string id;
    double x = 0.0, y = 0.0;
};

// What the rows may name: the base plan's agents, and the delivery areas.
struct RowContext {
    ImportUnits units;
    std::vector<RobotBase> robots;
    std::vector<std::string> crews;
    std::vector<DeliveryArea> areas;
};

// What a component was in another program's model (an IFC element), kept in the plan's `source`.
struct ElementSource {
    std::string file, globalId, name, entity;
};

struct ImportedRow {
    std::size_t row = 0;  // the record's number in the file (1 is the header)
    SourceLocation where;
    std::string id, kind;
    std::optional<std::array<double, 3>> box;  // metres
    std::optional<std::string> mesh;           // as the table names it (relative to the table)
    std::optional<double> mass, density;       // kg, kg/m3
    std::string placement, delivery;           // poses, in the transform language
    std::optional<std::string> hold, colour;
    std::optional<ElementSource> source;
    long long floor = 0;
    std::string task, robot;
    std::optional<std::string> crew;
    double connect = 0.0, align = 0.0, disconnect = 0.0;  // seconds
    std::vector<std::size_t> after;                       // rows (indices into ImportedRows::rows) whose tasks come first
    std::array<SourceLocation, 6> origins;                // where each part came from, for messages about the written plan
    std::array<bool, 6> verbatim{};                       // the part is its cell's text as written (a pose)
};

// Which part of a row an origin is for.
enum class RowPart : std::uint8_t { row, shape, placement, delivery, hold, after };

struct ImportedRows {
    std::vector<ImportedRow> rows;  // in the plan's order: by floor, then as the table lists them
};

// The columns a components table may have.
const std::vector<ColumnSpec>& componentColumns();

// Reads every row of the table; errors are reported (all of them, in one pass) to `diagnostics`.
ImportedRows readComponentRows(const CsvTable& table, const RowContext& context, Diagnostics& diagnostics);

// The delivery areas of a side table (name, x, y, z, yaw).
std::vector<DeliveryArea> readDeliveryAreas(const CsvTable& table, const ImportUnits& units, Diagnostics& diagnostics);

// Whether `id` is a plan id: letters, digits, '-', '_' and '.'.
bool isPlanId(std::string_view id);

}  // namespace rubicon::interchange
