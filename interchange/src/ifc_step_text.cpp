#include "ifc_step_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace rubicon::interchange::ifc {

namespace {

// The line and column (1-based) of a byte offset.
SourceLocation locationAt(const std::shared_ptr<const SourceText>& source, std::size_t offset, std::uint32_t length = 1) {
    const std::string& t = source->text;
    offset = std::min(offset, t.size());
    const auto line = static_cast<std::uint32_t>(std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(offset), '\n') + 1);
    const std::size_t lineStart = t.rfind('\n', offset == 0 ? 0 : offset - 1);
    const std::size_t from = (lineStart == std::string::npos || offset == 0) ? 0 : lineStart + 1;
    return SourceLocation{source, line, codePointCount(std::string_view(t).substr(from, offset - from)) + 1, length};
}

bool blank(std::string_view s) {
    return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; });
}

std::string upperCase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return s;
}

}  // namespace

std::string checkStepFile(const std::shared_ptr<const SourceText>& source, Diagnostics& d) {
    const std::string& t = source->text;
    if (blank(t)) {
        d.error(SourceLocation{source, 1, 1, 1}, "the file is empty: an IFC file is STEP text (ISO-10303-21;, a HEADER and a DATA section)");
        return {};
    }
    const std::size_t first = t.find_first_not_of(" \t\r\n");
    if (t.compare(first, 13, "ISO-10303-21;") != 0) {
        d.error(locationAt(source, first), "not an IFC file: STEP text starts with 'ISO-10303-21;'");
        return {};
    }
    const std::size_t last = t.find_last_not_of(" \t\r\n");
    const std::string_view ending = "END-ISO-10303-21;";
    if (last + 1 < ending.size() || t.compare(last + 1 - ending.size(), ending.size(), ending) != 0) {
        d.error(locationAt(source, last),
                "the file is cut short: it does not end with 'END-ISO-10303-21;' (a download or a copy that stopped early?)");
        return {};
    }
    const std::size_t header = upperCase(t.substr(0, std::min<std::size_t>(t.size(), 1 << 16))).find("FILE_SCHEMA");
    if (header == std::string::npos) {
        d.error(locationAt(source, first), "the file's HEADER has no FILE_SCHEMA: rubicon reads IFC2X3 and IFC4");
        return {};
    }
    const std::size_t open = t.find('\'', header), close = open == std::string::npos ? open : t.find('\'', open + 1);
    if (close == std::string::npos) {
        d.error(locationAt(source, header), "FILE_SCHEMA names no schema: rubicon reads IFC2X3 and IFC4");
        return {};
    }
    const std::string schema = upperCase(t.substr(open + 1, close - open - 1));
    const SourceLocation at = locationAt(source, open + 1, codePointCount(schema));
    if (schema == "IFC2X3" || schema.starts_with("IFC2X3_")) return "IFC2X3";
    if (schema == "IFC4" || schema == "IFC4ADD1" || schema == "IFC4ADD2" || schema.starts_with("IFC4_ADD") || schema == "IFC4ADD2TC1") return "IFC4";
    if (schema.starts_with("IFC4X"))
        d.error(at,
                fmt::format("the schema {} is not read: rubicon's IFC reader (IFC++ of 2019) knows IFC2X3 and IFC4 only, and would lose "
                            "the entities {} adds; export the model as IFC4 or IFC2X3",
                            schema, schema));
    else d.error(at, fmt::format("unknown schema '{}': rubicon reads IFC2X3 and IFC4", schema));
    return {};
}

std::unordered_map<int, SourceLocation> entityLocations(const std::shared_ptr<const SourceText>& source) {
    std::unordered_map<int, SourceLocation> out;
    const std::string& t = source->text;
    std::uint32_t line = 1;
    std::size_t lineStart = 0;
    bool inString = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (c == '\n') {
            ++line;
            lineStart = i + 1;
        } else if (c == '\'') {
            inString = !inString;  // '' inside a string toggles twice
        } else if (c == '#' && !inString) {
            std::size_t j = i + 1;
            int id = 0;
            while (j < t.size() && std::isdigit(static_cast<unsigned char>(t[j])) && id < 100'000'000) id = id * 10 + (t[j++] - '0');
            std::size_t k = j;
            while (k < t.size() && (t[k] == ' ' || t[k] == '\t')) ++k;
            if (j > i + 1 && k < t.size() && t[k] == '=')
                out.try_emplace(id,
                                SourceLocation{source, line, codePointCount(std::string_view(t).substr(lineStart, i - lineStart)) + 1,
                                               static_cast<std::uint32_t>(j - i)});
            i = j - 1;
        }
    }
    return out;
}

}  // namespace rubicon::interchange::ifc
