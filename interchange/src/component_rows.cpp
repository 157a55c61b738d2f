#include "rubicon/interchange/component_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "decimal_text.hpp"
#include "row_places.hpp"
#include "row_tasks.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::interchange {

namespace {

using detail::decimalText;
using detail::kMaxLength;
using detail::poseText;

bool isColour(std::string_view s) {
    return s.size() == 7 && s[0] == '#' && std::all_of(s.begin() + 1, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

// The names of a list cell: separated by ';', ',' or spaces; each with its place in the cell.
std::vector<std::pair<std::string, std::uint32_t>> listItems(const std::string& text) {
    std::vector<std::pair<std::string, std::uint32_t>> items;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ';' || text[i] == ',' || text[i] == ' ' || text[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < text.size() && text[i] != ';' && text[i] != ',' && text[i] != ' ' && text[i] != '\t') ++i;
        if (i > start) items.emplace_back(text.substr(start, i - start), codePointCount(std::string_view(text).substr(0, start)));
    }
    return items;
}

class RowMapper {
public:
    RowMapper(const CsvTable& table, const RowContext& context, Diagnostics& d) : table_(table), context_(context), d_(d) {}

    ImportedRows read() {
        ImportedRows result;
        if (table_.records.empty()) {
            d_.error(SourceLocation{table_.source, 1, 1, 1}, "the table is empty; expected a header line naming its columns (docs/import.md)");
            return result;
        }
        const Columns columns(table_.records.front(), componentColumns(), context_.units, d_);
        if (d_.hasErrors()) return result;
        for (const std::string_view required : {"id", "kind", "floor", "delivery"})
            if (columns.find(required) == nullptr) missingColumn(fmt::format("'{}'", required));
        if (columns.find("placement") == nullptr && (columns.find("x") == nullptr || columns.find("y") == nullptr || columns.find("z") == nullptr))
            missingColumn("the placement: 'x', 'y' and 'z' (and 'yaw'), or 'placement'");
        if (columns.find("mass") == nullptr && columns.find("density") == nullptr)
            missingColumn("the mass: 'mass' or 'density' (mass_t, density_kg_m3)");
        const bool boxColumns = columns.find("size_x") != nullptr && columns.find("size_y") != nullptr && columns.find("size_z") != nullptr;
        if (!boxColumns && columns.find("mesh") == nullptr) missingColumn("the shape: 'size_x', 'size_y' and 'size_z', or 'mesh'");
        if (d_.hasErrors()) return result;

        std::vector<std::string> afterTexts;
        std::vector<SourceLocation> afterPlaces;
        std::vector<bool> afterQuoted;
        for (std::size_t r = 1; r < table_.records.size(); ++r) {
            const RowReader row(table_.records[r], columns, d_);
            ImportedRow item = readRow(row);
            afterTexts.push_back(row.text("after").value_or(""));
            afterPlaces.push_back(row.where("after"));
            const CsvCell* cell = row.cell("after");
            afterQuoted.push_back(cell != nullptr && cell->quoted);
            result.rows.push_back(std::move(item));
        }
        checkUnique(
            result, [](const ImportedRow& r) { return r.id; }, "component id", RowPart::row);
        checkUniqueIds(result);
        result.baseTasks = context_.baseTasks;
        linkPredecessors(result, afterTexts, afterPlaces, afterQuoted);
        if (!d_.hasErrors()) checkCycles(result);
        if (!d_.hasErrors()) orderByFloor(result);
        return result;
    }

private:
    void missingColumn(const std::string& what) {
        d_.error(table_.records.front().where, fmt::format("a column is missing: the header names none for {} (docs/import.md)", what));
    }

    ImportedRow readRow(const RowReader& row) {
        ImportedRow item;
        item.row = row.record().number;
        item.where = row.record().where;
        item.origins.fill(item.where);
        item.id = row.text("id").value_or("");
        if (item.id.empty()) row.error("id", "the component's id is empty");
        else if (!isPlanId(item.id)) row.error("id", fmt::format("'{}' is not an id: use letters, digits, '-', '_' and '.'", item.id));
        item.origins[static_cast<int>(RowPart::row)] = row.where("id");
        item.kind = row.text("kind").value_or("");
        if (item.kind.empty()) row.error("kind", "the component's kind is empty (wall_panel, floor_slab, balcony_slab, or another word)");
        readShape(row, item);
        readMass(row, item);
        readPlacement(row, item);
        detail::readRowTasks(row, context_, placedAt_, item);
        readDelivery(row, item);
        if (auto hold = row.text("hold")) {
            item.hold = *hold;
            item.origins[static_cast<int>(RowPart::hold)] = row.textStart("hold");
            item.verbatim[static_cast<int>(RowPart::hold)] = true;
        } else if (item.box) {
            // Precast pieces are lifted by anchors cast into their top face.
            item.hold = fmt::format("translate(0, 0, {})", decimalText((*item.box)[2] / 2.0));
        }
        if (auto colour = row.text("colour")) {
            if (isColour(*colour)) item.colour = *colour;
            else row.error("colour", fmt::format("'{}' is not a colour; expected #rrggbb", *colour));
        }
        if (auto floor = row.integer("floor")) item.floor = *floor;
        else if (!row.text("floor")) row.error("floor", "the floor is empty; expected a whole number (0 the ground floor)");
        return item;
    }

    void readShape(const RowReader& row, ImportedRow& item) {
        const bool anySize = row.text("size_x") || row.text("size_y") || row.text("size_z");
        const std::optional<std::string> mesh = row.text("mesh");
        item.origins[static_cast<int>(RowPart::shape)] = row.where(mesh ? "mesh" : "size_x");
        if (anySize && mesh) {
            row.error("mesh", "both box sizes and a mesh are given; give one of them");
            return;
        }
        if (mesh) {
            item.mesh = *mesh;
            readMeshReading(row, item);
            return;
        }
        for (const char* column : {"mesh_units", "mesh_scale", "mesh_up"})
            if (row.text(column)) row.error(column, "given, but the row's shape is a box, not a mesh");
        std::array<double, 3> size{};
        bool ok = true;
        for (int axis = 0; axis < 3; ++axis) {
            const std::string column = fmt::format("size_{}", "xyz"[axis]);
            const std::optional<double> value = row.number(column);
            if (!value) {
                if (!row.text(column)) row.error(column, "no shape: give size_x, size_y and size_z, or a mesh");
                ok = false;
            } else if (*value <= 0.0 || *value > kMaxLength) {
                row.error(column, fmt::format("the size must be more than 0 and at most {} m", kMaxLength));
                ok = false;
            } else {
                size[axis] = *value;
            }
        }
        if (ok) item.box = size;
    }

    // A mesh's units, scale and up axis, as `mesh: {file, units, scale, up}` of a plan reads them
    // (docs/robot-files.md): files from CAD tools are often in millimetres, or y-up (glTF).
    void readMeshReading(const RowReader& row, ImportedRow& item) {
        item.origins[static_cast<int>(RowPart::mesh)] = row.where("mesh");
        if (auto name = row.text("mesh_units")) {
            const std::optional<units::Unit> unit = units::findUnit(*name);
            if (!unit || unit->dimension != units::length) row.error("mesh_units", fmt::format("'{}' is not a unit of length (mm, cm, m)", *name));
            else item.meshReading.units = *name;
        }
        if (const std::optional<double> scale = row.number("mesh_scale")) {
            if (*scale <= 0.0 || *scale > 1e6) row.error("mesh_scale", "a mesh's scale must be more than 0 and at most 1000000");
            else item.meshReading.scale = *scale;
        }
        if (auto up = row.text("mesh_up")) {
            if (*up != "y" && *up != "z") row.error("mesh_up", fmt::format("'{}' is not an up axis; expected 'y' or 'z'", *up));
            else item.meshReading.up = *up;
        }
    }

    void readMass(const RowReader& row, ImportedRow& item) {
        const bool mass = row.text("mass").has_value(), density = row.text("density").has_value();
        if (mass == density) {
            row.error(mass ? "density" : "mass",
                      mass ? "both a mass and a density are given; give one of them" : "give the component's mass or its density");
            return;
        }
        const char* column = mass ? "mass" : "density";
        if (const std::optional<double> value = row.number(column)) {
            if (*value <= 0.0) row.error(column, fmt::format("the {} must be more than 0", column));
            else if (mass) item.mass = *value;
            else item.density = *value;
        }
    }

    void readPlacement(const RowReader& row, ImportedRow& item) {
        if (auto text = row.text("placement")) {
            if (row.text("x") || row.text("y") || row.text("z") || row.text("yaw"))
                row.error("placement", "both a placement and x, y, z or yaw are given; give one of them");
            item.placement = *text;
            item.origins[static_cast<int>(RowPart::placement)] = row.textStart("placement");
            item.verbatim[static_cast<int>(RowPart::placement)] = true;
            placedAt_.reset();
            return;
        }
        item.origins[static_cast<int>(RowPart::placement)] = row.where("x");
        placedAt_.reset();
        std::array<double, 3> at{};
        bool ok = true;
        for (int axis = 0; axis < 3; ++axis) {
            const std::string column(1, "xyz"[axis]);
            const std::optional<double> value = row.number(column);
            if (!value) {
                if (!row.text(column)) row.error(column, "the placement is not given: give x, y and z (and yaw), or a placement");
                ok = false;
            } else if (std::abs(*value) > kMaxLength) {
                row.error(column, fmt::format("the placement lies farther than {} m from the site's origin", kMaxLength));
                ok = false;
            } else {
                at[axis] = *value;
            }
        }
        if (!ok) return;
        const double yaw = row.number("yaw").value_or(0.0);
        item.placement = poseText(at[0], at[1], at[2], yaw);
        placedAt_ = detail::PlacedAt{at[0], at[1], yaw};
    }

    void readDelivery(const RowReader& row, ImportedRow& item) {
        item.origins[static_cast<int>(RowPart::delivery)] = row.textStart("delivery");
        if (!row.text("delivery")) {
            row.error("delivery", "the delivery is empty: give a pose, or the name of a delivery area");
            return;
        }
        if (const std::optional<detail::CellPose> pose = detail::poseOfCell(row, "delivery", item, placedAt_, context_)) {
            item.delivery = pose->pose;
            item.verbatim[static_cast<int>(RowPart::delivery)] = pose->verbatim;
        }
    }

    template <typename Key>
    void checkUnique(const ImportedRows& rows, Key key, std::string_view what, RowPart part) {
        std::map<std::string, const ImportedRow*> seen;
        for (const ImportedRow& row : rows.rows) {
            const std::string name = key(row);
            if (name.empty()) continue;
            const auto [it, added] = seen.emplace(name, &row);
            if (!added)
                d_.error(row.origins[static_cast<int>(part)],
                         fmt::format("row {}: duplicate {} '{}' (row {} has it already)", row.row, what, name, it->second->row));
        }
    }

    // Every task id once, whichever task of whichever row (or the base plan) has it; every
    // component id too, the base plan's beside the table's.
    void checkUniqueIds(const ImportedRows& rows) {
        std::map<std::string, const ImportedRow*> seen;
        for (const ImportedRow& row : rows.rows)
            if (std::find(context_.baseComponents.begin(), context_.baseComponents.end(), row.id) != context_.baseComponents.end())
                d_.error(row.origin(RowPart::row),
                         fmt::format("row {}: duplicate component id '{}' (the base plan has it already)", row.row, row.id));
        for (const std::string& task : context_.baseTasks) seen.emplace(task, nullptr);
        for (const ImportedRow& row : rows.rows) {
            for (const auto& [role, part] : {std::pair{TaskRole::stage, RowPart::stageTask}, std::pair{TaskRole::lift, RowPart::task},
                                             std::pair{TaskRole::work, RowPart::work}}) {
                if ((role == TaskRole::stage && !row.stage) || (role == TaskRole::work && !row.work)) continue;
                const std::string& name = row.taskOf(role);
                if (name.empty()) continue;
                const auto [it, added] = seen.emplace(name, &row);
                if (!added)
                    d_.error(row.origin(part),
                             fmt::format("row {}: duplicate task id '{}' ({} has it already)", row.row, name,
                                         it->second ? fmt::format("row {}", it->second->row) : std::string("the base plan")));
            }
        }
    }

    // `after` names components (their lift: the component in place), tasks of the table (a
    // staged pick-up, crew work) or tasks of the base plan.
    void linkPredecessors(ImportedRows& rows, const std::vector<std::string>& texts, const std::vector<SourceLocation>& places,
                          const std::vector<bool>& quoted) {
        std::map<std::string, Predecessor> byName;
        std::vector<std::string> names;
        for (std::size_t i = 0; i < rows.rows.size(); ++i) {
            byName.emplace(rows.rows[i].id, Predecessor{i, TaskRole::lift});
            names.push_back(rows.rows[i].id);
        }
        // A task of the same name as a component is not found by it: the component comes first.
        for (std::size_t i = 0; i < rows.rows.size(); ++i) {
            const ImportedRow& row = rows.rows[i];
            for (const TaskRole role : {TaskRole::stage, TaskRole::lift, TaskRole::work}) {
                if ((role == TaskRole::stage && !row.stage) || (role == TaskRole::work && !row.work)) continue;
                byName.emplace(row.taskOf(role), Predecessor{i, role});
                names.push_back(row.taskOf(role));
            }
        }
        for (std::size_t b = 0; b < context_.baseTasks.size(); ++b) {
            byName.emplace(context_.baseTasks[b], Predecessor{b, TaskRole::base});
            names.push_back(context_.baseTasks[b]);
        }
        for (std::size_t i = 0; i < rows.rows.size(); ++i) {
            ImportedRow& row = rows.rows[i];
            for (const auto& [name, offset] : listItems(texts[i])) {
                const SourceLocation where = places[i].shifted(offset + (quoted[i] ? 1 : 0), codePointCount(name));
                const auto it = byName.find(name);
                if (it == byName.end())
                    d_.error(where,
                             fmt::format("row {}, column 'after': unknown component or task '{}'; {}", row.row, name, text::suggestion(name, names)));
                else if (it->second.role != TaskRole::base && it->second.row == i)
                    d_.error(where, fmt::format("row {}, column 'after': '{}' is this row's own; a row cannot come after itself", row.row, name));
                else if (std::find(row.after.begin(), row.after.end(), it->second) == row.after.end()) row.after.push_back(it->second);
            }
            explicitAfter_.push_back(!texts[i].empty());
        }
    }

    // A cycle of predecessors can never start: reported at the 'after' cell of one of its rows.
    void checkCycles(const ImportedRows& rows) {
        const std::size_t n = rows.rows.size();
        std::vector<int> state(n, 0);  // 0 unseen, 1 on the path, 2 done
        std::vector<std::size_t> path;
        for (std::size_t start = 0; start < n; ++start) {
            if (state[start] != 0) continue;
            // An explicit stack: a long chain of rows must not run the process out of stack.
            std::vector<std::pair<std::size_t, std::size_t>> stack{{start, 0}};
            state[start] = 1;
            path.assign(1, start);
            while (!stack.empty()) {
                auto& [node, next] = stack.back();
                if (next < rows.rows[node].after.size()) {
                    const Predecessor& p = rows.rows[node].after[next++];
                    if (p.role == TaskRole::base) continue;  // the base plan's tasks come after none of the table's
                    const std::size_t to = p.row;
                    if (state[to] == 1) {
                        reportCycle(rows, path, to);
                        return;
                    }
                    if (state[to] == 0) {
                        state[to] = 1;
                        path.push_back(to);
                        stack.emplace_back(to, 0);
                    }
                } else {
                    state[node] = 2;
                    path.pop_back();
                    stack.pop_back();
                }
            }
        }
    }

    void reportCycle(const ImportedRows& rows, const std::vector<std::size_t>& path, std::size_t back) {
        const auto from = std::find(path.begin(), path.end(), back);
        std::string chain;
        for (auto it = from; it != path.end(); ++it)
            chain += fmt::format("{}'{}' (row {})", it == from ? "" : ", which comes after ", rows.rows[*it].id, rows.rows[*it].row);
        chain += fmt::format(", which comes after '{}'", rows.rows[back].id);
        const ImportedRow& at = rows.rows[path.back()];
        d_.error(at.origins[static_cast<int>(RowPart::after)],
                 fmt::format("row {}, column 'after': a cycle of predecessors: {}; none of them could start", at.row, chain));
    }

    // Floors go up one after another: the first row of a floor that names no predecessors (in the
    // table's order) comes after every task of the floor below it (the nearest lower floor the
    // table has), and the floor's other rows that name none come after that first one's lift, so that a
    // floor starts once the floor below is done with as many predecessors written as rows (each
    // after every row below would be rows squared). Explicit predecessors replace the rule.
    void orderByFloor(ImportedRows& rows) {
        std::map<long long, std::vector<std::size_t>> floors;
        for (std::size_t i = 0; i < rows.rows.size(); ++i) floors[rows.rows[i].floor].push_back(i);
        std::vector<std::size_t> order;
        // Every task of the floor below: its lifts, and its crew work (the grout under a wall
        // carries the floor above).
        std::vector<Predecessor> below;
        for (const auto& [floor, members] : floors) {
            std::optional<std::size_t> first;
            for (const std::size_t i : members) {
                order.push_back(i);
                if (explicitAfter_[i] || below.empty()) continue;
                if (first) {
                    rows.rows[i].after = {Predecessor{*first, TaskRole::lift}};
                } else {
                    rows.rows[i].after = below;
                    first = i;
                }
            }
            below.clear();
            for (const std::size_t i : members) {
                below.push_back({i, TaskRole::lift});
                if (rows.rows[i].work) below.push_back({i, TaskRole::work});
            }
        }
        std::vector<std::size_t> newIndex(rows.rows.size());
        for (std::size_t k = 0; k < order.size(); ++k) newIndex[order[k]] = k;
        std::vector<ImportedRow> sorted;
        for (const std::size_t i : order) {
            ImportedRow row = std::move(rows.rows[i]);
            for (Predecessor& p : row.after)
                if (p.role != TaskRole::base) p.row = newIndex[p.row];
            sorted.push_back(std::move(row));
        }
        rows.rows = std::move(sorted);
    }

    const CsvTable& table_;
    const RowContext& context_;
    Diagnostics& d_;
    std::vector<bool> explicitAfter_;
    std::optional<detail::PlacedAt> placedAt_;  // the row's placement, when given as x, y, z and yaw
};

}  // namespace

bool isPlanId(std::string_view id) {
    return !id.empty() &&
        std::all_of(id.begin(), id.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'; });
}

const std::vector<ColumnSpec>& componentColumns() {
    static const std::vector<ColumnSpec> columns = {
        {"id", Quantity::text},         {"kind", Quantity::text},       {"size_x", Quantity::length},     {"size_y", Quantity::length},
        {"size_z", Quantity::length},   {"mesh", Quantity::text},       {"mass", Quantity::mass},         {"density", Quantity::density},
        {"x", Quantity::length},        {"y", Quantity::length},        {"z", Quantity::length},          {"yaw", Quantity::angle},
        {"placement", Quantity::text},  {"delivery", Quantity::text},   {"hold", Quantity::text},         {"colour", Quantity::text},
        {"floor", Quantity::integer},   {"task", Quantity::text},       {"robot", Quantity::text},        {"crew", Quantity::text},
        {"connect", Quantity::time},    {"align", Quantity::time},      {"disconnect", Quantity::time},   {"after", Quantity::text},
        {"notes", Quantity::text},      {"mesh_units", Quantity::text}, {"mesh_scale", Quantity::number}, {"mesh_up", Quantity::text},
        {"task_hold", Quantity::text},  {"stage", Quantity::text},      {"stage_task", Quantity::text},   {"stage_robot", Quantity::text},
        {"stage_hold", Quantity::text}, {"work", Quantity::text},       {"work_crew", Quantity::text},    {"work_duration", Quantity::time},
    };
    return columns;
}

ImportedRows readComponentRows(const CsvTable& table, const RowContext& context, Diagnostics& diagnostics) {
    return RowMapper(table, context, diagnostics).read();
}

std::vector<DeliveryArea> readDeliveryAreas(const CsvTable& table, const ImportUnits& units, Diagnostics& d) {
    static const std::vector<ColumnSpec> specs = {{"name", Quantity::text}, {"x", Quantity::length},  {"y", Quantity::length},
                                                  {"z", Quantity::length},  {"yaw", Quantity::angle}, {"notes", Quantity::text}};
    std::vector<DeliveryArea> areas;
    if (table.records.empty()) {
        d.error(SourceLocation{table.source, 1, 1, 1}, "the table is empty; expected the header name,x,y,z,yaw (docs/import.md)");
        return areas;
    }
    const Columns columns(table.records.front(), specs, units, d);
    for (const std::string_view required : {"name", "x", "y", "z"})
        if (columns.find(required) == nullptr)
            d.error(table.records.front().where, fmt::format("the header has no column '{}', which a table of delivery areas needs", required));
    if (d.hasErrors()) return areas;
    for (std::size_t r = 1; r < table.records.size(); ++r) {
        const RowReader row(table.records[r], columns, d);
        DeliveryArea area;
        area.name = row.text("name").value_or("");
        area.where = row.where("name");
        if (!isPlanId(area.name)) row.error("name", fmt::format("'{}' is not a name: use letters, digits, '-', '_' and '.'", area.name));
        for (const DeliveryArea& earlier : areas)
            if (earlier.name == area.name) row.error("name", fmt::format("duplicate delivery area '{}'", area.name));
        double* fields[] = {&area.x, &area.y, &area.z};
        for (int axis = 0; axis < 3; ++axis) {
            const std::string column(1, "xyz"[axis]);
            if (const std::optional<double> value = row.number(column)) {
                if (std::abs(*value) > kMaxLength)
                    row.error(column, fmt::format("the area lies farther than {} m from the site's origin", kMaxLength));
                *fields[axis] = *value;
            } else if (!row.text(column)) {
                row.error(column, "the area's position is not given");
            }
        }
        area.yaw = row.number("yaw");
        areas.push_back(std::move(area));
    }
    return areas;
}

}  // namespace rubicon::interchange
