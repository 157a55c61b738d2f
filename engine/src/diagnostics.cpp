#include "rubicon/engine/diagnostics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace rubicon {

std::string_view SourceText::lineText(std::uint32_t line) const {
    std::size_t start = 0;
    for (std::uint32_t current = 1; current < line; ++current) {
        std::size_t newline = text.find('\n', start);
        if (newline == std::string::npos) return {};
        start = newline + 1;
    }
    std::size_t end = text.find('\n', start);
    std::string_view result(text);
    result = result.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!result.empty() && result.back() == '\r') result.remove_suffix(1);
    return result;
}

std::string SourceLocation::describe() const {
    if (!known()) return path();
    return fmt::format("{}:{}:{}", path(), line, column);
}

SourceLocation SourceLocation::shifted(std::uint32_t codePoints, std::uint32_t newLength) const {
    SourceLocation moved = *this;
    moved.column += codePoints;
    moved.length = newLength;
    return moved;
}

std::uint32_t codePointCount(std::string_view utf8) {
    std::uint32_t count = 0;
    for (unsigned char c : utf8)
        if ((c & 0xC0u) != 0x80u) ++count;
    return count;
}

namespace {
const char* severityName(Severity s) {
    switch (s) {
        case Severity::error: return "error";
        case Severity::warning: return "warning";
        case Severity::note: return "note";
    }
    return "error";
}

// The byte length of the code point starting at text[i] (an invalid byte is one of its own).
std::size_t codePointLength(std::string_view text, std::size_t i) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 1;
    if (i + n > text.size()) return 1;
    for (std::size_t k = 1; k < n; ++k)
        if ((static_cast<unsigned char>(text[i + k]) & 0xC0u) != 0x80u) return 1;
    return n;
}

// Splits UTF-8 text into code points, at most `most` of them (the rest is not looked at).
std::vector<std::string_view> codePoints(std::string_view text, std::size_t most = static_cast<std::size_t>(-1)) {
    std::vector<std::string_view> out;
    for (std::size_t i = 0; i < text.size() && out.size() < most;) {
        const std::size_t n = codePointLength(text, i);
        out.push_back(text.substr(i, n));
        i += n;
    }
    return out;
}

// The byte offset of code point `index` (0-based) of the text, or its size past the end.
std::size_t byteOfCodePoint(std::string_view text, std::size_t index) {
    std::size_t i = 0;
    for (std::size_t k = 0; k < index && i < text.size(); ++k) i += codePointLength(text, i);
    return i;
}

// One code point as it is shown: itself, or an escape when a terminal would act on it.
std::string shown(std::string_view cp, bool keepTab) {
    const auto c = static_cast<unsigned char>(cp[0]);
    if (cp.size() == 1) {
        if (c == '\t' && keepTab) return "\t";
        if (c == '\n') return "\\n";
        if (c == '\t') return "\\t";
        if (c == '\r') return "\\r";
        if (c < 0x20 || c == 0x7F || c >= 0x80) return fmt::format("\\x{:02x}", c);
        return std::string(cp);
    }
    // C1 controls (U+0080..U+009F) and the bidirectional overrides and isolates, which reorder
    // what a terminal shows.
    std::uint32_t u = 0;
    if (cp.size() == 2) u = ((c & 0x1Fu) << 6) | (static_cast<unsigned char>(cp[1]) & 0x3Fu);
    if (cp.size() == 3) u = ((c & 0x0Fu) << 12) | ((static_cast<unsigned char>(cp[1]) & 0x3Fu) << 6) | (static_cast<unsigned char>(cp[2]) & 0x3Fu);
    if ((u >= 0x80 && u <= 0x9F) || (u >= 0x202A && u <= 0x202E) || (u >= 0x2066 && u <= 0x2069) || u == 0x200E || u == 0x200F || u == 0x061C)
        return fmt::format("\\u{:04x}", u);
    return std::string(cp);
}

// The quoted line from code point `first`, at most kQuotedColumns of it, with a caret line under
// it; tabs are kept so the caret lines up.
std::string caretLines(const SourceLocation& where, std::size_t first) {
    std::string_view line = where.source->lineText(where.line);
    const std::size_t caret = where.column == 0 ? 0 : where.column - 1;
    const std::size_t startByte = byteOfCodePoint(line, first);
    const std::vector<std::string_view> points = codePoints(line.substr(startByte), kQuotedColumns + 1);
    const bool more = points.size() > kQuotedColumns;
    const std::size_t shownPoints = std::min(points.size(), kQuotedColumns);
    std::string gutter = fmt::format("{:>5} | ", where.line);
    std::string marker(gutter.size() - 2, ' ');
    marker += "| ";
    std::string quoted;
    if (first > 0) {
        quoted += "...";
        marker += "   ";
    }
    for (std::size_t i = 0; i < shownPoints; ++i) {
        const std::string piece = shown(points[i], true);
        quoted += piece;
        if (first + i < caret) {
            if (piece == "\t") marker += '\t';
            else marker += std::string(codePointCount(piece), ' ');
        }
    }
    if (more) quoted += "...";
    marker += '^';
    const std::size_t end = first + shownPoints;
    const std::size_t underline = std::min<std::size_t>(where.length, caret < end ? end - caret : 1);
    for (std::size_t i = 1; i < underline; ++i) marker += '~';
    return fmt::format("{}{}\n{}\n", gutter, quoted, marker);
}

// The quoted line with a caret line under it. A long line is quoted only around the place, a
// window of kQuotedColumns code points.
std::string caretLines(const SourceLocation& where) {
    if (!where.known()) return {};
    std::string_view line = where.source->lineText(where.line);
    if (line.empty() && where.column <= 1) return {};
    const std::size_t caret = where.column == 0 ? 0 : where.column - 1;  // 0-based code point
    // Only the window is decoded: a line may be megabytes long.
    const std::size_t firstPoint = caret > kQuotedColumns / 2 ? caret - kQuotedColumns / 2 : 0;
    const std::size_t startByte = byteOfCodePoint(line, firstPoint);
    const std::vector<std::string_view> points = codePoints(line.substr(startByte), kQuotedColumns + 1);
    std::size_t first = firstPoint, last = firstPoint + std::min(points.size(), kQuotedColumns);
    const bool more = points.size() > kQuotedColumns;
    // A window that reaches the line's end shows as much of it as fits.
    if (!more && first > 0 && last - first < kQuotedColumns) {
        const std::size_t back = std::min(first, kQuotedColumns - (last - first));
        return caretLines(where, first - back);
    }
    return caretLines(where, first);
}
// A message cut to kMessageCodePoints, saying how much was left out.
std::string bounded(const std::string& message) {
    const std::size_t cut = byteOfCodePoint(message, kMessageCodePoints);
    if (cut >= message.size()) return printable(message);
    return fmt::format("{}... ({} more characters)", printable(std::string_view(message).substr(0, cut)),
                       codePointCount(std::string_view(message).substr(cut)));
}
}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t n = codePointLength(text, i);
        out += shown(text.substr(i, n), false);
        i += n;
    }
    return out;
}

std::string format(const Diagnostic& d) {
    return fmt::format("{}: {}: {}\n{}", printable(d.where.describe()), severityName(d.severity), bounded(d.message), caretLines(d.where));
}

void Diagnostics::error(SourceLocation where, std::string message) {
    items_.push_back({Severity::error, std::move(where), std::move(message)});
    ++errorCount_;
}
void Diagnostics::warning(SourceLocation where, std::string message) { items_.push_back({Severity::warning, std::move(where), std::move(message)}); }
void Diagnostics::note(SourceLocation where, std::string message) { items_.push_back({Severity::note, std::move(where), std::move(message)}); }
void Diagnostics::append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
    errorCount_ += other.errorCount_;
}

void Diagnostics::sortByLocation() {
    std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
        const std::string pa = a.where.path(), pb = b.where.path();
        if (pa != pb) return pa < pb;
        if (a.where.line != b.where.line) return a.where.line < b.where.line;
        return a.where.column < b.where.column;
    });
}

std::string Diagnostics::formatAll(std::size_t limit) const {
    // The limit is per file, so that every file given at once (compare, validate) shows its own
    // first errors; what is left out is counted at the end of the file's.
    std::vector<std::string> files;
    std::vector<std::size_t> shown, leftErrors, leftOthers;
    auto fileOf = [&](const Diagnostic& d) {
        const std::string path = d.where.path();
        const auto it = std::find(files.begin(), files.end(), path);
        if (it != files.end()) return static_cast<std::size_t>(it - files.begin());
        files.push_back(path);
        shown.push_back(0);
        leftErrors.push_back(0);
        leftOthers.push_back(0);
        return files.size() - 1;
    };
    std::string out;
    for (const Diagnostic& d : items_) {
        const std::size_t f = fileOf(d);
        if (shown[f] < limit) {
            out += format(d);
            ++shown[f];
        } else {
            (d.severity == Severity::error ? leftErrors[f] : leftOthers[f]) += 1;
        }
    }
    for (std::size_t f = 0; f < files.size(); ++f) {
        if (leftErrors[f] + leftOthers[f] == 0) continue;
        out += fmt::format(
            "{}: ... and {} more error{}{} not shown (the first {} are)\n", printable(files[f]), leftErrors[f], leftErrors[f] == 1 ? "" : "s",
            leftOthers[f]
                ? fmt::format(" and {} more warning{} or note{}", leftOthers[f], leftOthers[f] == 1 ? "" : "s", leftOthers[f] == 1 ? "" : "s")
                : std::string(),
            limit);
    }
    return out;
}

namespace {
std::string firstMessage(const Diagnostics& d) {
    for (const Diagnostic& item : d.all())
        if (item.severity == Severity::error) return item.where.describe() + ": " + item.message;
    return "invalid input";
}
Diagnostics single(SourceLocation where, std::string message) {
    Diagnostics d;
    d.error(std::move(where), std::move(message));
    return d;
}
}  // namespace

InputError::InputError(Diagnostics diagnostics) : std::runtime_error(firstMessage(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(SourceLocation where, std::string message) : InputError(single(std::move(where), std::move(message))) {}

}  // namespace rubicon
