#include "rubicon/text/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "rubicon/io/input_file.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::text {

namespace fs = std::filesystem;

namespace {
// The offset of the first byte that is not part of well-formed UTF-8 (no overlong forms,
// surrogates or code points above U+10FFFF), or npos.
std::size_t firstInvalidUtf8(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            ++i;
            continue;
        }
        std::size_t length = 0;
        unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
        if (c >= 0xC2 && c <= 0xDF) length = 2;
        else if (c >= 0xE0 && c <= 0xEF) {
            length = 3;
            if (c == 0xE0) low = 0xA0;
            if (c == 0xED) high = 0x9F;
        } else if (c >= 0xF0 && c <= 0xF4) {
            length = 4;
            if (c == 0xF0) low = 0x90;
            if (c == 0xF4) high = 0x8F;
        } else {
            return i;
        }
        if (i + length > text.size()) return i;
        for (std::size_t k = 1; k < length; ++k) {
            const auto b = static_cast<unsigned char>(text[i + k]);
            if (b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xBF)) return i;
        }
        i += length;
    }
    return std::string_view::npos;
}
}  // namespace

std::shared_ptr<const SourceText> readSourceFile(const fs::path& path, Diagnostics& diagnostics) {
    SourceLocation where{std::make_shared<SourceText>(SourceText{path.string(), ""}), 0, 0, 1};
    std::string bytes;
    try {
        bytes = io::readInput(path, kMaxInputBytes);
    } catch (const io::InputFault& e) {
        diagnostics.error(where, e.what());
        return nullptr;
    }
    auto source = std::make_shared<SourceText>(SourceText{path.string(), std::move(bytes)});
    if (source->text.find('\0') != std::string::npos) {
        diagnostics.error(where, "is a binary file, expected text (UTF-8)");
        return nullptr;
    }
    if (const std::size_t bad = firstInvalidUtf8(source->text); bad != std::string::npos) {
        // Located at the offending byte; the quoted line stops just before it (it is not text).
        const std::string& text = source->text;
        const std::size_t lineStart = bad == 0 ? 0 : text.rfind('\n', bad - 1) + 1;  // npos + 1 == 0
        const auto line = static_cast<std::uint32_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n') + 1);
        const std::uint32_t column = codePointCount(std::string_view(text).substr(lineStart, bad - lineStart)) + 1;
        diagnostics.error(SourceLocation{std::make_shared<SourceText>(SourceText{path.string(), text.substr(0, bad)}), line, column, 1},
                          fmt::format("byte 0x{:02X} is not UTF-8 text; rubicon reads UTF-8 files (is this a binary file, or "
                                      "text in another encoding?)",
                                      static_cast<unsigned>(static_cast<unsigned char>(text[bad]))));
        return nullptr;
    }
    return source;
}

std::optional<YamlFile> YamlFile::load(const fs::path& path, Diagnostics& diagnostics) {
    std::shared_ptr<const SourceText> source = readSourceFile(path, diagnostics);
    if (!source) return std::nullopt;
    return parse(std::move(source), diagnostics);
}

std::optional<YamlFile> YamlFile::parse(std::shared_ptr<const SourceText> source, Diagnostics& diagnostics) {
    YamlFile file;
    file.source_ = std::move(source);
    try {
        file.root_ = YAML::Load(file.source_->text);
    } catch (const YAML::Exception& e) {
        SourceLocation where{file.source_, static_cast<std::uint32_t>(std::max(0, e.mark.line) + 1),
                             static_cast<std::uint32_t>(std::max(0, e.mark.column) + 1), 1};
        diagnostics.error(where, fmt::format("YAML syntax: {}", e.msg));
        return std::nullopt;
    }
    if (!file.root_ || file.root_.IsNull()) {
        diagnostics.error(SourceLocation{file.source_, 1, 1, 1}, "file is empty; expected a YAML mapping");
        return std::nullopt;
    }
    return file;
}

fs::path YamlFile::directory() const { return fs::path(source_->path).parent_path(); }

namespace {
// Code points from the start of the line to a byte offset in the text.
std::uint32_t columnOf(const std::string& text, std::size_t pos) {
    std::size_t lineStart = text.rfind('\n', pos == 0 ? 0 : pos - 1);
    lineStart = (lineStart == std::string::npos || pos == 0) ? 0 : lineStart + 1;
    if (pos > 0 && text[pos - 1] == '\n') lineStart = pos;
    return codePointCount(std::string_view(text).substr(lineStart, pos - lineStart)) + 1;
}
}  // namespace

SourceLocation YamlFile::locate(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0) return SourceLocation{source_, 0, 0, 1};
    SourceLocation where{source_, static_cast<std::uint32_t>(mark.line + 1), 1, 1};
    const auto pos = static_cast<std::size_t>(std::max(0, mark.pos));
    where.column = pos <= source_->text.size() ? columnOf(source_->text, pos) : static_cast<std::uint32_t>(mark.column + 1);
    if (node.IsScalar()) {
        const std::uint32_t length = codePointCount(node.Scalar());
        const bool quoted = pos < source_->text.size() && (source_->text[pos] == '"' || source_->text[pos] == '\'');
        where.length = std::max<std::uint32_t>(1, length + (quoted ? 2 : 0));
    }
    return where;
}

SourceLocation YamlFile::scalarStart(const YAML::Node& node) const {
    SourceLocation where = locate(node);
    const auto pos = static_cast<std::size_t>(std::max(0, node.Mark().pos));
    if (pos < source_->text.size() && (source_->text[pos] == '"' || source_->text[pos] == '\'')) where.column += 1;
    where.length = 1;
    return where;
}

MapReader::MapReader(const YamlFile& file, const YAML::Node& node, std::string what, Diagnostics& diagnostics)
    : file_(file), node_(node), what_(std::move(what)), d_(diagnostics) {
    if (!node.IsMap()) {
        d_.error(file.locate(node), fmt::format("{} must be a mapping of keys to values", what_));
        return;
    }
    valid_ = true;
    for (auto it = node.begin(); it != node.end(); ++it) {
        const YAML::Node key = it->first;
        if (!key.IsScalar()) {
            d_.error(file.locate(key), fmt::format("keys of {} must be plain names", what_));
            continue;
        }
        const std::string name = key.Scalar();
        if (!index_.emplace(name, keys_.size()).second) {
            d_.error(file.locate(key), fmt::format("duplicate key '{}' in {}", name, what_));
            continue;
        }
        keys_.push_back(name);
        used_.push_back(false);
        entries_.emplace_back(key, it->second);
    }
}

std::optional<YAML::Node> MapReader::optional(std::string_view key) {
    if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.emplace_back(key);
    const auto it = index_.find(std::string(key));
    if (it == index_.end()) return std::nullopt;
    used_[it->second] = true;
    return entries_[it->second].second;
}

std::optional<YAML::Node> MapReader::required(std::string_view key) {
    std::optional<YAML::Node> value = optional(key);
    if (!value && valid_) d_.error(file_.locate(node_), fmt::format("{} needs '{}'", what_, key));
    return value;
}

SourceLocation MapReader::keyLocation(std::string_view key) const {
    if (const auto it = index_.find(std::string(key)); it != index_.end()) return file_.locate(entries_[it->second].first);
    return file_.locate(node_);
}

void MapReader::finish() {
    for (std::size_t i = 0; i < keys_.size(); ++i) {
        if (used_[i]) continue;
        d_.error(file_.locate(entries_[i].first), fmt::format("unknown key '{}' in {}; {}", keys_[i], what_, suggestion(keys_[i], asked_)));
    }
}

std::optional<std::string> readString(const YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& diagnostics) {
    if (!node.IsScalar()) {
        diagnostics.error(file.locate(node), fmt::format("{} must be a string", what));
        return std::nullopt;
    }
    return node.Scalar();
}

std::optional<bool> readBool(const YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& diagnostics) {
    if (node.IsScalar()) {
        const std::string& s = node.Scalar();
        if (s == "true" || s == "yes" || s == "on") return true;
        if (s == "false" || s == "no" || s == "off") return false;
    }
    diagnostics.error(file.locate(node), fmt::format("{} must be true or false", what));
    return std::nullopt;
}

std::vector<Token> scalarTokens(const YamlFile& file, const YAML::Node& node, Diagnostics& diagnostics) {
    return tokenize(node.Scalar(), file.scalarStart(node), diagnostics);
}

std::optional<double> readQuantity(const YamlFile& file, const YAML::Node& node, units::Dimension expected, const units::DefaultUnits& defaults,
                                   std::string_view what, Diagnostics& diagnostics, const Constants* constants) {
    const std::string kind = units::describe(expected);
    const bool vowel = !kind.empty() && std::string_view("aeiou").find(kind[0]) != std::string_view::npos;
    const std::string expectation =
        fmt::format("{} must be {}", what, expected.dimensionless() ? std::string("a number") : (vowel ? "an " : "a ") + kind);
    if (!node.IsScalar()) {
        diagnostics.error(file.locate(node), expectation);
        return std::nullopt;
    }
    Diagnostics lexing;
    std::vector<Token> tokens = scalarTokens(file, node, lexing);
    std::size_t i = 0;
    bool negative = false;
    if (i < tokens.size() && (tokens[i].kind == TokenKind::minus || tokens[i].kind == TokenKind::plus)) {
        negative = tokens[i].kind == TokenKind::minus;
        ++i;
    }
    const bool shaped = !lexing.hasErrors() && i + 2 == tokens.size() && tokens[i].kind == TokenKind::number && tokens[i + 1].kind == TokenKind::end;
    const bool named = std::any_of(tokens.begin(), tokens.end(), [](const Token& t) { return t.kind == TokenKind::identifier; });
    if (!shaped && named && constants && !constants->empty() && !lexing.hasErrors()) {
        // An expression of the file's constants.
        TokenStream stream(std::move(tokens), diagnostics);
        std::optional<ExprNode> expression = parseExpression(stream);
        if (!expression) return std::nullopt;
        if (!stream.at(TokenKind::end)) {
            diagnostics.error(stream.peek().where, fmt::format("expected an operator or the end of {}, found {}", what, quoted(stream.peek())));
            return std::nullopt;
        }
        std::optional<CompiledExpression> compiled = compileExpression(*expression, constantResolver(*constants), defaults, expected, diagnostics);
        if (!compiled) return std::nullopt;
        const double value = compiled->expression.constantResult().value_or(std::numeric_limits<double>::quiet_NaN());
        if (!std::isfinite(value)) {
            diagnostics.error(file.locate(node), fmt::format("{} is not a finite number: '{}'", what, node.Scalar()));
            return std::nullopt;
        }
        if (expected == units::length && std::abs(value) > kMaxLength) {
            diagnostics.error(file.locate(node),
                              fmt::format("{} is {:g} m; rubicon takes lengths of at most {:g} km", what, value, kMaxLength / 1000));
            return std::nullopt;
        }
        return value;
    }
    if (!shaped) {
        const char* example = expected == units::angle ? "'90 deg' or '1.5 rad'"
            : expected == units::mass                  ? "'6 t' or '500 kg'"
            : expected == units::time                  ? "'0.25 s' or '2 min'"
            : expected == units::length                ? "'2.5 m' or '30 cm'"
                                                       : "'2' or '0.5'";
        diagnostics.error(file.locate(node), fmt::format("{}, like {}; found '{}'", expectation, example, node.Scalar()));
        return std::nullopt;
    }
    const Token& number = tokens[i];
    double value = number.value;
    if (number.unit) {
        if (number.unit->dimension != expected) {
            diagnostics.error(number.where,
                              fmt::format("{}, but '{}' is a unit of {}", expectation, number.unit->name, units::describe(number.unit->dimension)));
            return std::nullopt;
        }
    } else {
        value *= defaults.factorFor(expected);
    }
    if (!std::isfinite(value)) {
        diagnostics.error(number.where, fmt::format("{}; '{}' is out of range", expectation, node.Scalar()));
        return std::nullopt;
    }
    if (expected == units::length && std::abs(value) > kMaxLength) {
        diagnostics.error(number.where,
                          fmt::format("{} is {:g} m; rubicon takes lengths of at most {:g} km", what, negative ? -value : value, kMaxLength / 1000));
        return std::nullopt;
    }
    return negative ? -value : value;
}

units::DefaultUnits readDefaultUnits(const YamlFile& file, const std::optional<YAML::Node>& node, Diagnostics& diagnostics) {
    units::DefaultUnits defaults;
    if (!node) return defaults;
    MapReader map(file, *node, "'units'", diagnostics);
    if (!map.valid()) return defaults;
    auto one = [&](std::string_view key, units::Dimension dimension, double& out) {
        std::optional<YAML::Node> value = map.optional(key);
        if (!value) return;
        std::optional<std::string> name = readString(file, *value, fmt::format("units.{}", key), diagnostics);
        if (!name) return;
        std::optional<units::Unit> unit = units::findUnit(*name);
        if (!unit || unit->dimension != dimension) {
            diagnostics.error(file.locate(*value), fmt::format("'{}' is not a unit of {}", *name, units::describe(dimension)));
            return;
        }
        out = unit->toSi;
    };
    one("length", units::length, defaults.length);
    one("angle", units::angle, defaults.angle);
    one("time", units::time, defaults.time);
    one("mass", units::mass, defaults.mass);
    map.finish();
    return defaults;
}

}  // namespace rubicon::text
