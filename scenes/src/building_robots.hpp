#pragma once
// The figures of the demonstration building's robots that its layout has to respect, taken from
// the models the project's loader makes of their robot files (docs/robot-files.md): the generator
// keeps no copy of them, so the building is laid out for the crane and tow-motor its plan names,
// at the dimensions the plan gives them. Heights are above a robot's base, radii from the crane's
// mast axis; SI.

#include <filesystem>
#include <optional>

#include "rubicon/engine/robot_model.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::scenes::detail {

// A tower crane as the plan configures it (`configure: {height: ...}`).
struct CraneFigures {
    double height = 0.0;                         // its `height` dimension, as loaded
    double minRadius = 0.0, maxRadius = 0.0;     // the trolley's limits (tool.x)
    double hookLowest = 0.0, hookHighest = 0.0;  // the hook's limits (tool.z)
    // The parts that slew but do not hoist (the jib, its counter-jib and counterweight, the
    // trolley): their farthest point from the mast axis (the jib's tip), lowest and highest points.
    double slewingReach = 0.0, slewingBottom = 0.0, slewingTop = 0.0;
    // The parts that never move and stand clear of the ground (the mast): their farthest point
    // from the mast axis, which another crane's jib must pass.
    double towerHalfWidth = 0.0;
    engine::LoadSpec load;  // its maximum and chart

    double capacityAt(double radius) const { return load.capacityAt(radius); }
};

struct TowMotorFigures {
    double forkReach = 0.0;  // how far ahead of its base origin the tool (the fork tops) is
    double maxLoad = 0.0;    // kg
};

// The two robot files, each read once; the crane is loaded again at each height a crane needs.
class BuildingRobots {
public:
    // Throws InputError, located in the file, for a file that cannot be read, is not a valid robot
    // file, or lacks what the layout needs (a crane's tool.theta, tool.x and tool.z, its `height`
    // dimension, a load; the tow-motor's load).
    BuildingRobots(const std::filesystem::path& craneFile, const std::filesystem::path& towMotorFile);

    double defaultHeight() const { return height_.value; }     // the crane's `height` when the plan sets none
    double greatestHeight() const { return height_.maximum; }  // the highest the file allows
    // The crane with its `height` set; `height` within the file's range.
    CraneFigures crane(double height) const;
    const TowMotorFigures& towMotor() const { return towMotor_; }

private:
    std::optional<text::YamlFile> craneFile_;
    engine::DimensionValue height_;
    SourceLocation craneWhere_;
    CraneFigures atDefault_;
    TowMotorFigures towMotor_;
};

}  // namespace rubicon::scenes::detail
