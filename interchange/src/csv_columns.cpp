#include "rubicon/interchange/csv_columns.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "rubicon/text/expression.hpp"

namespace rubicon::interchange {

namespace {

struct UnitName {
    std::string_view name;
    Quantity quantity;
    double toSi;
};

constexpr double kDegree = 0.017453292519943295;

constexpr UnitName kUnits[] = {
    {"m", Quantity::length, 1.0},        {"mm", Quantity::length, 0.001}, {"cm", Quantity::length, 0.01}, {"km", Quantity::length, 1000.0},
    {"deg", Quantity::angle, kDegree},   {"rad", Quantity::angle, 1.0},   {"s", Quantity::time, 1.0},     {"min", Quantity::time, 60.0},
    {"h", Quantity::time, 3600.0},       {"kg", Quantity::mass, 1.0},     {"t", Quantity::mass, 1000.0},  {"kg_m3", Quantity::density, 1.0},
    {"t_m3", Quantity::density, 1000.0},
};

const UnitName* findUnitName(std::string_view name) {
    for (const UnitName& unit : kUnits)
        if (unit.name == name) return &unit;
    return nullptr;
}

std::string_view describe(Quantity q) {
    switch (q) {
        case Quantity::text: return "text";
        case Quantity::integer: return "a whole number";
        case Quantity::number: return "a plain number";
        case Quantity::length: return "a length";
        case Quantity::angle: return "an angle";
        case Quantity::time: return "a duration";
        case Quantity::mass: return "a mass";
        case Quantity::density: return "a density";
    }
    return "a value";
}

std::string unitsOf(Quantity q) {
    std::string names;
    for (const UnitName& unit : kUnits)
        if (unit.quantity == q) names += (names.empty() ? "" : ", ") + std::string(unit.name);
    return names;
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

}  // namespace

double ImportUnits::factor(Quantity q) const {
    switch (q) {
        case Quantity::length: return length;
        case Quantity::angle: return angle;
        case Quantity::time: return time;
        case Quantity::mass: return mass;
        case Quantity::density: return density;
        default: return 1.0;
    }
}

ImportUnits parseUnitList(std::string_view list) {
    ImportUnits units;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        const std::string_view word = trimmed(list.substr(start, end - start));
        const UnitName* unit = findUnitName(word);
        if (unit == nullptr) {
            std::vector<std::string> names;
            for (const UnitName& u : kUnits) names.emplace_back(u.name);
            throw std::invalid_argument(fmt::format("'{}' is not a unit rubicon reads in CSV; {}", word, text::suggestion(word, names)));
        }
        switch (unit->quantity) {
            case Quantity::length: units.length = unit->toSi; break;
            case Quantity::angle: units.angle = unit->toSi; break;
            case Quantity::time: units.time = unit->toSi; break;
            case Quantity::mass: units.mass = unit->toSi; break;
            case Quantity::density: units.density = unit->toSi; break;
            default: break;
        }
        start = end + 1;
    }
    return units;
}

Columns::Columns(const CsvRecord& header, const std::vector<ColumnSpec>& specs, const ImportUnits& defaults, Diagnostics& d) {
    std::vector<std::string> names;
    for (const ColumnSpec& spec : specs) names.emplace_back(spec.name);
    for (std::size_t i = 0; i < header.cells.size(); ++i) {
        const CsvCell& cell = header.cells[i];
        const std::string_view name = trimmed(cell.text);
        // The longest column name the header starts with: `size_x_mm` is `size_x` in mm.
        const ColumnSpec* spec = nullptr;
        std::string_view unit;
        for (const ColumnSpec& candidate : specs) {
            if (name == candidate.name) {
                spec = &candidate;
                unit = {};
                break;
            }
            if (name.size() > candidate.name.size() + 1 && name.starts_with(candidate.name) && name[candidate.name.size()] == '_' &&
                (spec == nullptr || candidate.name.size() > spec->name.size())) {
                spec = &candidate;
                unit = name.substr(candidate.name.size() + 1);
            }
        }
        if (spec == nullptr) {
            d.error(cell.where, fmt::format("unknown column '{}'; {}", name, text::suggestion(name, names)));
            continue;
        }
        Column column{i, spec, defaults.factor(spec->quantity), cell.where};
        if (!unit.empty()) {
            const UnitName* known = findUnitName(unit);
            if (spec->quantity == Quantity::text || spec->quantity == Quantity::integer || spec->quantity == Quantity::number) {
                d.error(cell.where, fmt::format("column '{}' holds {} and takes no unit ('{}')", spec->name, describe(spec->quantity), unit));
                continue;
            }
            if (known == nullptr) {
                d.error(cell.where,
                        fmt::format("unknown unit '{}' in column '{}'; {} takes {}", unit, name, describe(spec->quantity), unitsOf(spec->quantity)));
                continue;
            }
            if (known->quantity != spec->quantity) {
                d.error(cell.where,
                        fmt::format("the unit '{}' is {}, but column '{}' holds {} ({})", unit, describe(known->quantity), spec->name,
                                    describe(spec->quantity), unitsOf(spec->quantity)));
                continue;
            }
            column.toSi = known->toSi;
        }
        if (const Column* earlier = find(spec->name)) {
            d.error(cell.where, fmt::format("column '{}' is named twice (first in column {})", spec->name, earlier->index + 1));
            continue;
        }
        columns_.push_back(column);
    }
}

const Column* Columns::find(std::string_view name) const {
    for (const Column& column : columns_)
        if (column.spec->name == name) return &column;
    return nullptr;
}

const CsvCell* RowReader::cell(std::string_view column) const {
    const Column* c = columns_.find(column);
    if (c == nullptr || c->index >= record_.cells.size()) return nullptr;
    return &record_.cells[c->index];
}

std::optional<std::string> RowReader::text(std::string_view column) const {
    const CsvCell* c = cell(column);
    if (c == nullptr) return std::nullopt;
    const std::string_view t = trimmed(c->text);
    if (t.empty()) return std::nullopt;
    return std::string(t);
}

SourceLocation RowReader::where(std::string_view column) const {
    const CsvCell* c = cell(column);
    return c != nullptr ? c->where : record_.where;
}

SourceLocation RowReader::textStart(std::string_view column) const {
    const CsvCell* c = cell(column);
    if (c == nullptr) return record_.where;
    return c->quoted ? c->where.shifted(1) : c->where;
}

void RowReader::error(std::string_view column, const std::string& message) const {
    d_.error(where(column), fmt::format("row {}, column '{}': {}", record_.number, column, message));
}

std::optional<double> RowReader::number(std::string_view column) const {
    const std::optional<std::string> t = text(column);
    if (!t) return std::nullopt;
    double value = 0.0;
    const char* end = t->data() + t->size();
    const auto [ptr, ec] = std::from_chars(t->data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
        const Column* c = columns_.find(column);
        error(column,
              fmt::format("'{}' is not a number; expected {}{}", *t, describe(c->spec->quantity),
                          c->spec->quantity == Quantity::text || c->spec->quantity == Quantity::number
                              ? ""
                              : " as a plain number (its unit is in the header)"));
        return std::nullopt;
    }
    return value * columns_.find(column)->toSi;
}

std::optional<long long> RowReader::integer(std::string_view column) const {
    const std::optional<std::string> t = text(column);
    if (!t) return std::nullopt;
    long long value = 0;
    const char* end = t->data() + t->size();
    const auto [ptr, ec] = std::from_chars(t->data(), end, value);
    if (ec != std::errc() || ptr != end || value < -1000 || value > 1000) {
        error(column, fmt::format("'{}' is not a whole number from -1000 to 1000", *t));
        return std::nullopt;
    }
    return value;
}

}  // namespace rubicon::interchange
