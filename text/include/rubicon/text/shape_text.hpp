#pragma once
// Built-in shapes written in YAML: `box: [sx, sy, sz]` (side lengths) and
// `cylinder: {radius, length}` (axis along Z), as robot parts, site objects and components use them.

#include <optional>

#include "rubicon/engine/shapes.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::text {

// With `constants`, a side or radius may be an expression of them (docs/robot-files.md, "Dimensions").
std::optional<engine::BoxShape> readBox(const YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults, Diagnostics& diagnostics,
                                        const Constants* constants = nullptr);
std::optional<engine::CylinderShape> readCylinder(const YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults,
                                                  Diagnostics& diagnostics, const Constants* constants = nullptr);

}  // namespace rubicon::text
