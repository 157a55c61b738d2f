#pragma once
// robots-internal: the state of loading one robot file, shared by its parts.

#include <string>
#include <vector>

#include "rubicon/engine/robot_model.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "rubicon/text/expression.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::robots::detail {

struct RobotLoader {
    const text::YamlFile& file;
    Diagnostics& d;
    units::DefaultUnits defaults;
    engine::RobotDefinition def;
    std::vector<std::string> frameNames;  // index -> name, as frames are declared
    // Parameters that were declared but had errors: names of them are not reported again.
    std::vector<std::string> brokenParameters;
    // The file's dimensions at the values they take in this robot (docs/robot-files.md).
    text::Constants constants;

    // `dimensions:`, then the plan's settings of them.
    void readDimensions(const std::optional<YAML::Node>& node, const Configuration& configuration);

    // Resolves p, base.p, tool.p, p_step, p_initial (and Greek spellings) to slots.
    text::NameResolver parameterResolver() const;
    // Every name an expression may use, for suggestions.
    std::vector<std::string> knownNames() const;

    void readParameters(engine::TransformId transform, const YAML::Node& node);
    void readRules(const YAML::Node& node);
    void readFrames(const std::optional<YAML::Node>& base, const std::optional<YAML::Node>& tool, const std::optional<YAML::Node>& named);
    void readParts(const YAML::Node& node);
    void readLoad(const YAML::Node& node);
    void readGoals(const YAML::Node& node);
};

}  // namespace rubicon::robots::detail
