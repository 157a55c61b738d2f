#pragma once
// Reading CSV (RFC 4180) with every cell located: fields separated by commas, records by CRLF or
// LF, quoted fields with embedded commas, quotes ("") and line breaks, a UTF-8 byte order mark at
// the start skipped. Each cell keeps its place (the line and column of its first character, in
// code points), so that a message about a value points at it (docs/import.md).

#include <memory>
#include <string>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::interchange {

struct CsvCell {
    std::string text;  // unquoted
    SourceLocation where;
    bool quoted = false;  // written in quotes: its text starts one column after `where`
};

struct CsvRecord {
    std::size_t number = 0;  // 1 for the header, 2 for the first row below it ...
    std::vector<CsvCell> cells;
    SourceLocation where;  // its first cell
};

struct CsvTable {
    std::shared_ptr<const SourceText> source;
    std::vector<CsvRecord> records;  // the header first; wholly empty lines are left out
};

// Splits `source` into records. Errors (a quote inside an unquoted field, text after a closing
// quote, a quote never closed, a record with another count of fields than the header) are
// reported located; the records read are returned either way.
CsvTable readCsv(std::shared_ptr<const SourceText> source, Diagnostics& diagnostics);

}  // namespace rubicon::interchange
