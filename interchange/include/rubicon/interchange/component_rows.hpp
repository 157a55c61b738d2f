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

// What the rows may name: the base plan's agents, its tasks (which the plan keeps, with its
// components), and the delivery areas.
struct RowContext {
    ImportUnits units;
    std::vector<RobotBase> robots;
    std::vector<std::string> crews;
    std::vector<DeliveryArea> areas;
    std::vector<std::string> baseComponents, baseTasks;
};

// Which part of a row an origin is for.
enum class RowPart : std::uint8_t { row, shape, placement, delivery, hold, after, mesh, task, stage, stageTask, stageHold, taskHold, work, count };

// The tasks one row makes: the lift that places it, a lift before it that sets it down elsewhere
// first (a staged pick-up), and crew work after it (grouting).
// `base`: a task of the base plan, which rows may come after.
enum class TaskRole : std::uint8_t { stage, lift, work, base };

// A task of a row that a task comes after.
struct Predecessor {
    std::size_t row = 0;  // an index into ImportedRows::rows (into ImportedRows::baseTasks for a base plan's task)
    TaskRole role = TaskRole::lift;
    bool operator==(const Predecessor&) const = default;
};

// The lift that sets the component down somewhere first (a laydown area), not as its placement;
// the row's own lift then picks it up there.
struct StagedPick {
    std::string task, robot;
    std::string place;  // a pose
    std::optional<std::string> hold;
};

// Crew work on the component once it is placed (grouting, bolting).
struct CrewWork {
    std::string task, crew;
    double duration = 0.0;  // seconds
};

// A mesh's reading, as `mesh: {file, units, scale, up}` of a plan.
struct MeshReading {
    std::optional<std::string> units, up;
    std::optional<double> scale;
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
    MeshReading meshReading;
    std::optional<double> mass, density;  // kg, kg/m3
    std::string placement, delivery;      // poses, in the transform language
    std::optional<std::string> hold, colour;
    std::optional<ElementSource> source;
    long long floor = 0;
    std::string task, robot;
    std::optional<std::string> crew;
    double connect = 0.0, align = 0.0, disconnect = 0.0;  // seconds
    std::optional<std::string> taskHold;                  // the lift's own hold, over the component's
    std::optional<StagedPick> stage;
    std::optional<CrewWork> work;
    std::vector<Predecessor> after;  // the tasks the row's lift (and its stage) come after
    static constexpr std::size_t kParts = static_cast<std::size_t>(RowPart::count);
    std::array<SourceLocation, kParts> origins;  // where each part came from, for messages about the written plan
    std::array<bool, kParts> verbatim{};         // the part is its cell's text as written (a pose)
    const SourceLocation& origin(RowPart part) const { return origins[static_cast<std::size_t>(part)]; }
    // The id of the row's task in that role.
    const std::string& taskOf(TaskRole role) const { return role == TaskRole::stage ? stage->task : role == TaskRole::work ? work->task : task; }
};

struct ImportedRows {
    std::vector<ImportedRow> rows;  // in the plan's order: by floor, then as the table lists them
    std::vector<std::string> baseTasks;
    // The id of a predecessor's task.
    const std::string& taskOf(const Predecessor& p) const { return p.role == TaskRole::base ? baseTasks[p.row] : rows[p.row].taskOf(p.role); }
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
