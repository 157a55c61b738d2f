#pragma once
// Reading YAML input with located errors: strict maps (unknown and duplicate keys are errors),
// quantities with units, and expressions inside scalars located at their own column.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/text/expression.hpp"
#include "rubicon/text/lexer.hpp"

namespace rubicon::text {

// Input files larger than this are refused before parsing (from a pipe or a device: read up to it).
inline constexpr std::size_t kMaxInputBytes = 64u * 1024u * 1024u;

// Lengths in files, and the positions of constant poses, are at most this far from zero (metres):
// a replay keeps positions as float32, to about 1 mm out to here (docs/replay-format.md).
inline constexpr double kMaxLength = 10000.0;

// Reads a whole text file (rubicon::io::readInput): refuses missing, unreadable, oversized and
// binary files, and files that are not UTF-8.
std::shared_ptr<const SourceText> readSourceFile(const std::filesystem::path& path, Diagnostics& diagnostics);

class YamlFile {
public:
    // Parses the file; syntax errors become located diagnostics and the result is empty.
    static std::optional<YamlFile> load(const std::filesystem::path& path, Diagnostics& diagnostics);
    static std::optional<YamlFile> parse(std::shared_ptr<const SourceText> source, Diagnostics& diagnostics);

    const YAML::Node& root() const { return root_; }
    const std::shared_ptr<const SourceText>& source() const { return source_; }
    std::filesystem::path directory() const;

    // Where a node starts; for scalars the caret spans the scalar.
    SourceLocation locate(const YAML::Node& node) const;
    // Where a scalar's text begins (after an opening quote), for lexing what is inside it.
    SourceLocation scalarStart(const YAML::Node& node) const;

private:
    std::shared_ptr<const SourceText> source_;
    YAML::Node root_;
};

// Reads the keys of one mapping, refusing duplicates and, on finish(), any key not asked for.
class MapReader {
public:
    MapReader(const YamlFile& file, const YAML::Node& node, std::string what, Diagnostics& diagnostics);
    bool valid() const { return valid_; }
    std::optional<YAML::Node> optional(std::string_view key);
    std::optional<YAML::Node> required(std::string_view key);
    // The location of a key (for messages about its value as a whole).
    SourceLocation keyLocation(std::string_view key) const;
    // Reports each key that no optional()/required() call asked for.
    void finish();
    const std::vector<std::pair<YAML::Node, YAML::Node>>& entries() const { return entries_; }

private:
    const YamlFile& file_;
    YAML::Node node_;
    std::string what_;
    Diagnostics& d_;
    bool valid_ = false;
    std::vector<std::pair<YAML::Node, YAML::Node>> entries_;
    std::vector<std::string> keys_;
    std::unordered_map<std::string, std::size_t> index_;  // into keys_: large maps (100,000 components) stay linear
    std::vector<bool> used_;
    std::vector<std::string> asked_;
};

// The string value of a scalar node ("expected a string" otherwise).
std::optional<std::string> readString(const YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& diagnostics);
std::optional<bool> readBool(const YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& diagnostics);

// A number with an optional unit ("0.25 m", "-360", "1 deg", "16 t"), converted to SI. A bare
// number takes the default unit of `expected`; a unit of another dimension is an error. NaN and
// infinities are refused. Where the file declares `constants` (a robot file's dimensions), the
// quantity may also be an expression of them: "height + 0.5 m", "jib / 2".
std::optional<double> readQuantity(const YamlFile& file, const YAML::Node& node, units::Dimension expected, const units::DefaultUnits& defaults,
                                   std::string_view what, Diagnostics& diagnostics, const Constants* constants = nullptr);

// The tokens of an expression written in a scalar, located in the file.
std::vector<Token> scalarTokens(const YamlFile& file, const YAML::Node& node, Diagnostics& diagnostics);

// Reads `units: {length: cm, angle: rad}` into defaults (metres and degrees when absent).
units::DefaultUnits readDefaultUnits(const YamlFile& file, const std::optional<YAML::Node>& node, Diagnostics& diagnostics);

}  // namespace rubicon::text
