#pragma once
// Located messages about input: every error a user sees names file:line:column, shows the line
// with a caret under the place, and says what was expected.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rubicon {

// The text of one input file, kept so that a message can quote the offending line.
struct SourceText {
    std::string path;
    std::string text;
    // The 1-based line `line` without its newline ("" past the end).
    std::string_view lineText(std::uint32_t line) const;
};

// A place in a source file. Line and column are 1-based; the column counts code points.
struct SourceLocation {
    std::shared_ptr<const SourceText> source;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    std::uint32_t length = 1;  // how many code points the caret underlines

    bool known() const { return source != nullptr && line > 0; }
    std::string path() const { return source ? source->path : std::string("<input>"); }
    // "file:line:column" (or just the file when the place is unknown).
    std::string describe() const;
    // The same place moved `codePoints` columns to the right on the same line.
    SourceLocation shifted(std::uint32_t codePoints, std::uint32_t newLength = 1) const;
};

enum class Severity : std::uint8_t { error, warning, note };

struct Diagnostic {
    Severity severity = Severity::error;
    SourceLocation where;
    std::string message;
};

// What a message shows of its input (docs/reliability.md, "Bounds"): a long line is quoted only
// in a window of this many code points around its place, a message is cut after this many, and
// the diagnostics of one file are printed this many before a count of the rest.
inline constexpr std::size_t kQuotedColumns = 160;
inline constexpr std::size_t kMessageCodePoints = 2000;
inline constexpr std::size_t kPrintedDiagnostics = 50;

// "file:line:col: error: message" followed by the quoted line and a caret. Control characters of
// the input (escape sequences, newlines, bidirectional overrides) are shown escaped.
std::string format(const Diagnostic& d);

// Text from an input made safe for a terminal: control characters (C0, DEL, C1), bidirectional
// controls and bytes that are not UTF-8 become escapes ("\x1b", "\u202e"); the rest is kept.
std::string printable(std::string_view text);

// Collects diagnostics so that one pass over a file can report several errors.
class Diagnostics {
public:
    void error(SourceLocation where, std::string message);
    void warning(SourceLocation where, std::string message);
    void note(SourceLocation where, std::string message);
    void append(const Diagnostics& other);
    // Orders the diagnostics by file, line and column (a stable sort: notes stay after their error).
    void sortByLocation();

    bool hasErrors() const { return errorCount_ > 0; }
    std::size_t errorCount() const { return errorCount_; }
    const std::vector<Diagnostic>& all() const { return items_; }
    // The diagnostics formatted, one after another: of each file the first `limit`, then for
    // each file with more a line that counts the rest.
    std::string formatAll(std::size_t limit = kPrintedDiagnostics) const;

private:
    std::vector<Diagnostic> items_;
    std::size_t errorCount_ = 0;
};

// Thrown by loaders when input is wrong; carries every diagnostic found.
class InputError : public std::runtime_error {
public:
    explicit InputError(Diagnostics diagnostics);
    InputError(SourceLocation where, std::string message);
    const Diagnostics& diagnostics() const { return diagnostics_; }

private:
    Diagnostics diagnostics_;
};

// Number of code points in a UTF-8 string (bytes that are not continuation bytes).
std::uint32_t codePointCount(std::string_view utf8);

}  // namespace rubicon
