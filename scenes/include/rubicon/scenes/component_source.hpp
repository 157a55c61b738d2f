#pragma once
// What a component was in the model it was imported from (docs/task-plans.md, "components",
// `source`): an IFC element's GlobalId, name and class, so that a result can be traced back to
// the BIM model. The simulation does not use it.

#include <string>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::scenes {

struct ComponentSource {
    std::string file, globalId, name, entity;  // all optional: empty when not given
};

// Reads `source: {file, global_id, name, entity}`; problems are reported located.
ComponentSource readComponentSource(const text::YamlFile& file, const YAML::Node& node, Diagnostics& diagnostics);

}  // namespace rubicon::scenes
