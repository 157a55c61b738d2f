#include "rubicon/interchange/csv_reader.hpp"

#include <fmt/format.h>

#include <string_view>

namespace rubicon::interchange {

namespace {

// A cursor over the text that knows its line and column in code points.
class Cursor {
public:
    Cursor(std::string_view text, std::size_t start) : text_(text), at_(start) {}
    bool done() const { return at_ >= text_.size(); }
    char peek(std::size_t ahead = 0) const { return at_ + ahead < text_.size() ? text_[at_ + ahead] : '\0'; }
    std::uint32_t line() const { return line_; }
    std::uint32_t column() const { return column_; }
    void advance() {
        const char c = text_[at_++];
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
            ++column_;
        }
    }
    // A record's end: LF, CRLF, or a CR alone (old Mac files).
    bool atLineBreak() const { return peek() == '\n' || peek() == '\r'; }
    void skipLineBreak() {
        if (peek() == '\r') {
            advance();
            --column_;  // a CR is not a column of its own
            if (peek() != '\n') {
                ++line_;
                column_ = 1;
                return;
            }
        }
        if (peek() == '\n') advance();
    }

private:
    std::string_view text_;
    std::size_t at_;
    std::uint32_t line_ = 1;
    std::uint32_t column_ = 1;
};

}  // namespace

CsvTable readCsv(std::shared_ptr<const SourceText> source, Diagnostics& diagnostics) {
    CsvTable table;
    table.source = source;
    const std::string_view text = source->text;
    Cursor cursor(text, text.starts_with("\xEF\xBB\xBF") ? 3 : 0);
    auto here = [&](std::uint32_t length = 1) { return SourceLocation{source, cursor.line(), cursor.column(), length}; };
    std::size_t number = 0;
    while (!cursor.done()) {
        CsvRecord record;
        record.number = ++number;
        record.where = here();
        bool recordEnded = false;
        while (!recordEnded) {
            CsvCell cell;
            cell.where = here();
            if (cursor.peek() == '"') {
                const SourceLocation opening = here();
                cell.quoted = true;
                cursor.advance();
                bool closed = false;
                while (!cursor.done()) {
                    if (cursor.peek() == '"') {
                        if (cursor.peek(1) == '"') {
                            cell.text += '"';
                            cursor.advance();
                            cursor.advance();
                            continue;
                        }
                        cursor.advance();
                        closed = true;
                        break;
                    }
                    cell.text += cursor.peek();
                    cursor.advance();
                }
                if (!closed) {
                    diagnostics.error(opening,
                                      "this quoted field is never closed: a '\"' is missing (a quote inside a quoted field is written '\"\"')");
                    table.records.push_back(std::move(record));
                    return table;
                }
                if (!cursor.done() && cursor.peek() != ',' && !cursor.atLineBreak()) {
                    diagnostics.error(here(), "text after a quoted field's closing quote; expected ',' or the end of the line");
                    while (!cursor.done() && cursor.peek() != ',' && !cursor.atLineBreak()) cursor.advance();
                }
            } else {
                while (!cursor.done() && cursor.peek() != ',' && !cursor.atLineBreak()) {
                    if (cursor.peek() == '"') {
                        diagnostics.error(here(),
                                          "a quote inside a field that is not quoted; quote the whole field (\"...\") and write the quote '\"\"'");
                    }
                    cell.text += cursor.peek();
                    cursor.advance();
                }
            }
            record.cells.push_back(std::move(cell));
            if (cursor.peek() == ',') {
                cursor.advance();
            } else {
                cursor.skipLineBreak();
                recordEnded = true;
            }
        }
        const bool blank = record.cells.size() == 1 && record.cells.front().text.empty();
        if (blank) {
            --number;
            continue;
        }
        table.records.push_back(std::move(record));
    }
    if (!table.records.empty()) {
        const std::size_t fields = table.records.front().cells.size();
        for (const CsvRecord& record : table.records) {
            if (record.cells.size() == fields) continue;
            const SourceLocation where = record.cells.size() > fields ? record.cells[fields].where : record.cells.back().where;
            diagnostics.error(where, fmt::format("row {} has {} fields, the header {}", record.number, record.cells.size(), fields));
        }
    }
    return table;
}

}  // namespace rubicon::interchange
