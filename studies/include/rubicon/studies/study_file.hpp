#pragma once
// A study file (docs/studies.md): a base plan, the axes that vary (a path into the plan's YAML and
// the values it takes), the full grid of them or a seeded sample, and the figures to collect.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/hash.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::studies {

struct AxisValue {
    YAML::Node node;       // as the study file writes it
    std::string text;      // for the table: the scalar, or the value in YAML's flow style
    SourceLocation where;  // in the study file
};

struct Axis {
    std::string name;  // the table's column: `name`, or the path
    std::string path;  // into the plan: "agents.crane-1.placement", "tasks.*.connect"
    SourceLocation where;
    std::vector<AxisValue> values;
};

struct Sample {
    std::uint64_t count = 0;
    std::uint64_t seed = 0;
    SourceLocation where;
};

// What a variant's run gives the table: one of the named figures, or a field of report.json by
// its path ("totals.cost_by_agent.crane-1").
struct Figure {
    std::string name;
    SourceLocation where;
};

struct Study {
    std::string name;
    std::filesystem::path file;  // the study file
    std::filesystem::path base;  // the base plan, as the study file's folder sees it (none: an axis 'base' names them)
    std::string baseText;        // the base plan as the study file names it
    // The plans variants start from: the base plan, or each value of the axis whose path is
    // `base` (plans of other sequences, say), in its order.
    std::vector<std::filesystem::path> bases;
    std::optional<std::size_t> baseAxis;
    std::vector<Axis> axes;
    std::optional<Sample> sample;  // none: the full grid
    std::vector<Figure> collect;
    // What a results folder keeps to know its study: the study file's bytes and the base plan's.
    io::Digest hash;
    std::shared_ptr<const text::YamlFile> yaml;  // the study file, for the axes' values' places
};

// The most variants a study runs, grid or sample: each is a file in the results folder.
inline constexpr std::uint64_t kMaxVariants = 100000;

// The number of variants of the full grid (0 when an axis has no values; saturates).
std::uint64_t gridSize(const Study& study);

// The axis path whose values are whole base plans, not a field of one.
inline constexpr const char* kBaseAxis = "base";

// The figures rubicon knows by name (docs/studies.md, "collect").
const std::vector<std::string>& namedFigures();

// Reads and checks a study file; throws InputError with every problem, located. The axes' paths
// are checked against the base plan by expandVariants (variants.hpp), which needs the plan.
Study loadStudy(const std::filesystem::path& path);

}  // namespace rubicon::studies
