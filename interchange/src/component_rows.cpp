#include "rubicon/interchange/component_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "decimal_text.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::interchange {

namespace {

using detail::decimalText;

// Lengths in plans lie within this of the site's origin (docs/task-plans.md, "Conventions").
constexpr double kMaxLength = 10000.0;
constexpr double kMaxDuration = 365.0 * 86400.0;

std::string poseText(double x, double y, double z, double yaw) {
    std::string s = fmt::format("translate({}, {}, {})", decimalText(x), decimalText(y), decimalText(z));
    const std::string degrees = decimalText(yaw * 180.0 / std::numbers::pi);
    if (degrees != "0") s += fmt::format(" * rotate_z({})", degrees);
    return s;
}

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
        checkUnique(
            result, [](const ImportedRow& r) { return r.task; }, "task id", RowPart::row);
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
        readTask(row, item);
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
        readTask(row, item);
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
            return;
        }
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
        placedAt_ = {at[0], at[1], yaw};
    }

    void readDelivery(const RowReader& row, ImportedRow& item) {
        item.origins[static_cast<int>(RowPart::delivery)] = row.textStart("delivery");
        const std::optional<std::string> text = row.text("delivery");
        if (!text) {
            row.error("delivery", "the delivery is empty: give a pose, or the name of a delivery area");
            return;
        }
        // A word alone is the name of an area; a pose is a transform (`translate(...)`).
        if (!isPlanId(*text)) {
            item.delivery = *text;
            item.verbatim[static_cast<int>(RowPart::delivery)] = true;
            return;
        }
        const auto area = std::find_if(context_.areas.begin(), context_.areas.end(), [&](const DeliveryArea& a) { return a.name == *text; });
        if (area == context_.areas.end()) {
            std::vector<std::string> names;
            for (const DeliveryArea& a : context_.areas) names.push_back(a.name);
            row.error("delivery",
                      context_.areas.empty() ? fmt::format("'{}' names a delivery area, but none are given (--delivery-areas FILE)", *text)
                                             : fmt::format("unknown delivery area '{}'; {}", *text, text::suggestion(*text, names)));
            return;
        }
        // A box stands on the area's surface; a mesh's own frame is put there.
        const double lift = item.box ? (*item.box)[2] / 2.0 : 0.0;
        item.delivery = poseText(area->x, area->y, area->z + lift, area->yaw ? *area->yaw : yawForTheSlew(item, *area));
    }

    // The yaw on the area that the slew from the area to the place turns into the placement's
    // yaw. A placement given as a transform text has no centre and yaw known here: the area's
    // heading, 0, is kept.
    double yawForTheSlew(const ImportedRow& item, const DeliveryArea& area) const {
        const auto robot = std::find_if(context_.robots.begin(), context_.robots.end(), [&](const RobotBase& r) { return r.id == item.robot; });
        if (!placedAt_ || robot == context_.robots.end()) return 0.0;
        const auto [x, y, yaw] = *placedAt_;
        const double slewAtPick = std::atan2(area.y - robot->y, area.x - robot->x), slewAtPlace = std::atan2(y - robot->y, x - robot->x);
        double turned = yaw - slewAtPlace + slewAtPick;
        while (turned > std::numbers::pi) turned -= 2.0 * std::numbers::pi;
        while (turned <= -std::numbers::pi) turned += 2.0 * std::numbers::pi;
        return turned;
    }

    void readTask(const RowReader& row, ImportedRow& item) {
        item.task = row.text("task").value_or("T-" + item.id);
        if (row.text("task") && !isPlanId(item.task))
            row.error("task", fmt::format("'{}' is not an id: use letters, digits, '-', '_' and '.'", item.task));
        std::vector<std::string> robots;
        for (const RobotBase& r : context_.robots) robots.push_back(r.id);
        if (auto robot = row.text("robot")) {
            if (std::find(robots.begin(), robots.end(), *robot) == robots.end())
                row.error("robot", fmt::format("the base plan has no robot '{}'; {}", *robot, text::suggestion(*robot, robots)));
            item.robot = *robot;
        } else if (robots.size() == 1) {
            item.robot = robots.front();
        } else {
            row.error("robot",
                      context_.robots.empty() ? std::string("the base plan has no robot to place the component")
                                              : fmt::format("the base plan has {} robots; name one in a 'robot' column", context_.robots.size()));
        }
        if (auto crew = row.text("crew")) {
            if (std::find(context_.crews.begin(), context_.crews.end(), *crew) == context_.crews.end())
                row.error("crew", fmt::format("the base plan has no crew '{}'; {}", *crew, text::suggestion(*crew, context_.crews)));
            item.crew = *crew;
        } else if (context_.crews.size() == 1) {
            item.crew = context_.crews.front();
        }
        for (auto [column, field] :
             {std::pair{"connect", &item.connect}, std::pair{"align", &item.align}, std::pair{"disconnect", &item.disconnect}}) {
            if (const std::optional<double> value = row.number(column)) {
                if (*value < 0.0 || *value > kMaxDuration) row.error(column, "a crew step takes from 0 to 365 days");
                else *field = *value;
            }
        }
        item.origins[static_cast<int>(RowPart::after)] = row.where("after");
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

    void linkPredecessors(ImportedRows& rows, const std::vector<std::string>& texts, const std::vector<SourceLocation>& places,
                          const std::vector<bool>& quoted) {
        std::map<std::string, std::size_t> byId;
        std::vector<std::string> ids;
        for (std::size_t i = 0; i < rows.rows.size(); ++i) {
            byId.emplace(rows.rows[i].id, i);
            ids.push_back(rows.rows[i].id);
        }
        for (std::size_t i = 0; i < rows.rows.size(); ++i) {
            ImportedRow& row = rows.rows[i];
            for (const auto& [name, offset] : listItems(texts[i])) {
                const SourceLocation where = places[i].shifted(offset + (quoted[i] ? 1 : 0), codePointCount(name));
                const auto it = byId.find(name);
                if (it == byId.end())
                    d_.error(where, fmt::format("row {}, column 'after': unknown component '{}'; {}", row.row, name, text::suggestion(name, ids)));
                else if (it->second == i) d_.error(where, fmt::format("row {}, column 'after': '{}' cannot come after itself", row.row, name));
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
                    const std::size_t to = rows.rows[node].after[next++];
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
    // table's order) comes after every row of the floor below it (the nearest lower floor the
    // table has), and the floor's other rows that name none come after that first one, so that a
    // floor starts once the floor below is done with as many predecessors written as rows (each
    // after every row below would be rows squared). Explicit predecessors replace the rule.
    void orderByFloor(ImportedRows& rows) {
        std::map<long long, std::vector<std::size_t>> floors;
        for (std::size_t i = 0; i < rows.rows.size(); ++i) floors[rows.rows[i].floor].push_back(i);
        std::vector<std::size_t> order;
        const std::vector<std::size_t>* below = nullptr;
        for (const auto& [floor, members] : floors) {
            std::optional<std::size_t> first;
            for (const std::size_t i : members) {
                order.push_back(i);
                if (explicitAfter_[i] || below == nullptr) continue;
                if (first) {
                    rows.rows[i].after = {*first};
                } else {
                    rows.rows[i].after = *below;
                    first = i;
                }
            }
            below = &members;
        }
        std::vector<std::size_t> newIndex(rows.rows.size());
        for (std::size_t k = 0; k < order.size(); ++k) newIndex[order[k]] = k;
        std::vector<ImportedRow> sorted;
        for (const std::size_t i : order) {
            ImportedRow row = std::move(rows.rows[i]);
            for (std::size_t& p : row.after) p = newIndex[p];
            sorted.push_back(std::move(row));
        }
        rows.rows = std::move(sorted);
    }

    const CsvTable& table_;
    const RowContext& context_;
    Diagnostics& d_;
    std::vector<bool> explicitAfter_;
    std::optional<std::array<double, 3>> placedAt_;  // the row's placement as x, y, yaw, when given so
};

}  // namespace

bool isPlanId(std::string_view id) {
    return !id.empty() &&
        std::all_of(id.begin(), id.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'; });
}

const std::vector<ColumnSpec>& componentColumns() {
    static const std::vector<ColumnSpec> columns = {
        {"id", Quantity::text},        {"kind", Quantity::text},     {"size_x", Quantity::length},   {"size_y", Quantity::length},
        {"size_z", Quantity::length},  {"mesh", Quantity::text},     {"mass", Quantity::mass},       {"density", Quantity::density},
        {"x", Quantity::length},       {"y", Quantity::length},      {"z", Quantity::length},        {"yaw", Quantity::angle},
        {"placement", Quantity::text}, {"delivery", Quantity::text}, {"hold", Quantity::text},       {"colour", Quantity::text},
        {"floor", Quantity::integer},  {"task", Quantity::text},     {"robot", Quantity::text},      {"crew", Quantity::text},
        {"connect", Quantity::time},   {"align", Quantity::time},    {"disconnect", Quantity::time}, {"after", Quantity::text},
        {"notes", Quantity::text},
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
