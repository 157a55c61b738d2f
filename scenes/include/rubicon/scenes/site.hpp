#pragma once
// Site objects read from YAML: the ground, trucks, storage, walls, keep-out volumes.

#include <optional>
#include <vector>

#include "rubicon/engine/collision_world.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::scenes {

// Reads a mapping of obstacles, each
//   name: {kind: ground|site|component|keep_out, box: [sx, sy, sz] | cylinder: {radius, length},
//          pose: "translate(...) * rotate_z(...)", density: 2400 kg/m3, colour: '#rrggbb'}
std::vector<engine::ObstacleSpec> readObstacles(const text::YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults,
                                                Diagnostics& diagnostics);

// A density: a plain number in kg/m^3, or with "kg/m3" or "t/m3" after it.
std::optional<double> readDensity(const text::YamlFile& file, const YAML::Node& node, Diagnostics& diagnostics);

// A single convex shape: `box: [...]` or `cylinder: {radius, length}` read from a map's fields.
std::optional<engine::ConvexShape> readShape(const text::YamlFile& file, text::MapReader& fields, const SourceLocation& owner,
                                             const units::DefaultUnits& defaults, Diagnostics& diagnostics);

// Reads parameter values such as {theta: -90 deg, x: 20} over the model's initial values; names
// are qualified or unambiguous bare names, and each value must be within its limits.
std::optional<std::vector<double>> readConfiguration(const text::YamlFile& file, const YAML::Node& node, const engine::RobotModel& model,
                                                     const std::string& robotName, const units::DefaultUnits& defaults, Diagnostics& diagnostics);

}  // namespace rubicon::scenes
