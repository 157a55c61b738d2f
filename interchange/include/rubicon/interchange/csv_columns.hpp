#pragma once
// The columns of an imported CSV table: names with their unit in the header (`x_mm`, `mass_t`,
// `connect_min`), the default units of bare names (`--units mm,t`), and the cells read as
// numbers, located (docs/import.md, "Units").

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/interchange/csv_reader.hpp"

namespace rubicon::interchange {

// What a column holds: the quantities carry a unit, the rest (a plain number, a scale) none.
enum class Quantity : std::uint8_t { text, integer, number, length, angle, time, mass, density };

struct ColumnSpec {
    std::string_view name;
    Quantity quantity;
};

// The unit bare numbers of each quantity are in, as factors to SI.
struct ImportUnits {
    double length = 1.0;
    double angle = 0.017453292519943295;  // degrees
    double time = 1.0;
    double mass = 1.0;
    double density = 1.0;  // kg/m3
    double factor(Quantity q) const;
};

// "mm,t,min" (each a unit a header could carry: m mm cm km, deg rad, s min h, kg t, kg_m3 t_m3):
// the defaults of bare names; throws std::invalid_argument naming the word it does not know.
ImportUnits parseUnitList(std::string_view list);

// A column of the table as its header names it.
struct Column {
    std::size_t index = 0;  // the field's place in each record
    const ColumnSpec* spec = nullptr;
    double toSi = 1.0;  // what one of the header's unit is in SI
    SourceLocation where;
};

// The columns a header names, by `specs`. An unknown name, a unit that does not fit its column
// (`x_kg`), a unit on a column of text, and a column named twice are located errors.
class Columns {
public:
    Columns(const CsvRecord& header, const std::vector<ColumnSpec>& specs, const ImportUnits& defaults, Diagnostics& diagnostics);
    // The column of that name, if the header has it.
    const Column* find(std::string_view name) const;

private:
    std::vector<Column> columns_;
};

// Reading one record's cells by column, with located errors.
class RowReader {
public:
    RowReader(const CsvRecord& record, const Columns& columns, Diagnostics& diagnostics) : record_(record), columns_(columns), d_(diagnostics) {}
    // The cell of a column, if the header has the column and the cell is not empty (spaces trimmed).
    std::optional<std::string> text(std::string_view column) const;
    // The cell's place (the record's start where the header lacks the column).
    SourceLocation where(std::string_view column) const;
    // Where the cell's text starts (after an opening quote).
    SourceLocation textStart(std::string_view column) const;
    const CsvCell* cell(std::string_view column) const;
    // A number in the column's unit, as SI; an empty cell gives nothing, a bad number an error.
    std::optional<double> number(std::string_view column) const;
    std::optional<long long> integer(std::string_view column) const;
    // An error at the column's cell, naming the row and the column.
    void error(std::string_view column, const std::string& message) const;
    const CsvRecord& record() const { return record_; }

private:
    const CsvRecord& record_;
    const Columns& columns_;
    Diagnostics& d_;
};

}  // namespace rubicon::interchange
