#pragma once
// Robot description files: the capability half of the paper's motion file (docs/robot-files.md).

#include <filesystem>
#include <memory>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/robot_model.hpp"
#include "rubicon/robots/yaml_reader.hpp"

namespace rubicon::robots {

// A motion step takes at most this long (seconds): durations stay representable however many steps
// a run takes (docs/reliability.md, "Bounds").
inline constexpr double kMaxTimeStep = 3600.0;

// Loads and checks a robot file. Reports every problem found to `diagnostics` and returns null
// when there was an error.
std::shared_ptr<const engine::RobotModel> loadRobotFile(const std::filesystem::path& path, Diagnostics& diagnostics);

// The same, of a file already read and parsed (what `rubicon validate` read once, from a pipe say).
std::shared_ptr<const engine::RobotModel> loadRobotFile(const text::YamlFile& file, Diagnostics& diagnostics);

// The same, throwing InputError with all diagnostics on error.
std::shared_ptr<const engine::RobotModel> loadRobotFile(const std::filesystem::path& path);

}  // namespace rubicon::robots
