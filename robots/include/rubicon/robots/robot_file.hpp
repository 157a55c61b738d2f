#pragma once
// Robot description files: the capability half of the paper's motion file (docs/robot-files.md).

#include <filesystem>
#include <memory>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/robot_model.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::robots {

// A motion step takes at most this long (seconds): durations stay representable however many steps
// a run takes (docs/reliability.md, "Bounds").
inline constexpr double kMaxTimeStep = 3600.0;

// A value a task plan gives one of a robot file's dimensions (`configure: {height: 40 m}`), with
// where it says so. A number written without a unit takes the plan's default unit of the
// dimension's kind.
struct DimensionSetting {
    std::string name;
    double value = 0.0;                    // SI where `unit` is given, else as written
    std::optional<units::Dimension> unit;  // the kind of the unit it was written with
    units::DefaultUnits defaults;          // of the file it was written in
    SourceLocation nameWhere, where;       // its name, and its value
};
using Configuration = std::vector<DimensionSetting>;

// Loads and checks a robot file, its dimensions set as `configuration` says (the rest at their
// defaults). Reports every problem found to `diagnostics` (a setting's at the setting) and returns
// null when there was an error.
std::shared_ptr<const engine::RobotModel> loadRobotFile(const std::filesystem::path& path, Diagnostics& diagnostics,
                                                        const Configuration& configuration = {});

// The same, of a file already read and parsed (what `rubicon validate` read once, from a pipe say).
std::shared_ptr<const engine::RobotModel> loadRobotFile(const text::YamlFile& file, Diagnostics& diagnostics,
                                                        const Configuration& configuration = {});

// The same, throwing InputError with all diagnostics on error.
std::shared_ptr<const engine::RobotModel> loadRobotFile(const std::filesystem::path& path);

}  // namespace rubicon::robots
