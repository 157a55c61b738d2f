// The building's robots, read from their robot files: what the generator takes from their models.
#include "building_robots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "rubicon/engine/kinematics.hpp"
#include "rubicon/robots/robot_file.hpp"

namespace rubicon::scenes::detail {

namespace fs = std::filesystem;

namespace {

// Why the generator reads the file, said after the file's own errors.
void noteWhy(Diagnostics& d, const fs::path& file, const char* robot) {
    d.note(SourceLocation{std::make_shared<SourceText>(SourceText{file.string(), ""}), 0, 0, 1},
           fmt::format("the building generator lays the building out for the {} in this robot file (docs/demo-building.md)", robot));
}

[[noreturn]] void lacks(const engine::RobotModel& model, const std::string& what) {
    throw InputError(model.definition().where,
                     fmt::format("robot file '{}' has no {}, which the building generator needs of a tower crane (docs/demo-building.md)",
                                 model.definition().where.path(), what));
}

std::size_t parameterOf(const engine::RobotModel& model, const char* name) {
    const std::optional<std::size_t> i = model.findParameter(name);
    if (!i) lacks(model, fmt::format("parameter {}", name));
    return *i;
}

// Every point of a piece that bounds it, in the frame `pose` puts it in: a box's or a hull's
// corners (their farthest points in any direction are among them), a cylinder's bounding box's.
template <typename Visit>
void forEachCorner(const engine::ShapePiece& piece, const engine::Pose& pose, Visit&& visit) {
    auto box = [&](const Eigen::Vector3d& half) {
        for (int i = 0; i < 8; ++i)
            visit(pose * Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 4) ? half.z() : -half.z()));
    };
    if (const auto* b = std::get_if<engine::BoxShape>(&piece.shape)) box(b->halfExtents);
    else if (const auto* c = std::get_if<engine::CylinderShape>(&piece.shape)) box(Eigen::Vector3d(c->radius, c->radius, c->halfLength));
    else
        for (const Eigen::Vector3d& p : std::get<engine::ConvexHullShape>(piece.shape).points) visit(pose * p);
}

CraneFigures craneFigures(const engine::RobotModel& model, double height) {
    CraneFigures c;
    c.height = height;
    const std::size_t theta = parameterOf(model, "tool.theta"), x = parameterOf(model, "tool.x"), z = parameterOf(model, "tool.z");
    c.minRadius = model.parameter(x).minimum;
    c.maxRadius = model.parameter(x).maximum;
    c.hookLowest = model.parameter(z).minimum;
    c.hookHighest = model.parameter(z).maximum;
    if (!model.load()) lacks(model, "'load'");
    c.load = *model.load();

    // Which parts slew without hoisting, and which never move, from the frames each step moves.
    const std::uint64_t slews = model.stepEffect(theta).movedFrames & ~model.stepEffect(z).movedFrames;
    std::uint64_t moves = 0;
    for (std::size_t i = 0; i < model.parameterCount(); ++i) moves |= model.stepEffect(i).movedFrames;
    // The crane unslewed with its trolley run out to the jib's tip, on a base at the origin.
    std::vector<double> values = model.initialValues();
    values[theta] = 0.0;
    values[x] = c.maxRadius;
    std::vector<engine::Pose> frames(model.frames().size());
    engine::computeFramePoses(model, engine::Pose::Identity(), values, frames);
    c.slewingBottom = 1e300, c.slewingTop = -1e300;
    for (const engine::PartSpec& part : model.parts()) {
        const std::uint64_t bit = std::uint64_t{1} << part.frame;
        const bool slewing = (slews & bit) != 0, fixed = (moves & bit) == 0 && !part.onGround;
        if (!slewing && !fixed) continue;
        for (const engine::ShapePiece& piece : part.pieces)
            forEachCorner(piece, engine::partPose(part, frames) * piece.offset, [&](const Eigen::Vector3d& p) {
                const double fromAxis = std::hypot(p.x(), p.y());
                if (fixed) c.towerHalfWidth = std::max(c.towerHalfWidth, fromAxis);
                if (!slewing) return;
                c.slewingReach = std::max(c.slewingReach, fromAxis);
                c.slewingBottom = std::min(c.slewingBottom, p.z());
                c.slewingTop = std::max(c.slewingTop, p.z());
            });
    }
    if (c.slewingReach == 0.0) lacks(model, "part that slews with tool.theta (a jib)");
    return c;
}

std::optional<text::YamlFile> read(const fs::path& file, const char* robot) {
    Diagnostics d;
    std::optional<text::YamlFile> parsed = text::YamlFile::load(file, d);
    if (!parsed) {
        noteWhy(d, file, robot);
        throw InputError(std::move(d));
    }
    return parsed;
}

std::shared_ptr<const engine::RobotModel> load(const text::YamlFile& file, const fs::path& path, const char* robot,
                                               const robots::Configuration& configuration = {}) {
    Diagnostics d;
    std::shared_ptr<const engine::RobotModel> model = robots::loadRobotFile(file, d, configuration);
    if (!model) {
        noteWhy(d, path, robot);
        throw InputError(std::move(d));
    }
    return model;
}

}  // namespace

BuildingRobots::BuildingRobots(const fs::path& craneFile, const fs::path& towMotorFile) {
    craneFile_ = read(craneFile, "tower crane");
    const std::shared_ptr<const engine::RobotModel> crane = load(*craneFile_, craneFile, "tower crane");
    craneWhere_ = crane->definition().where;
    const auto& dimensions = crane->definition().dimensions;
    const auto height = std::find_if(dimensions.begin(), dimensions.end(), [](const engine::DimensionValue& v) { return v.name == "height"; });
    // The crane grows with the building: the generator sets each crane's height.
    if (height == dimensions.end() || height->dimension != units::length) lacks(*crane, "length dimension 'height' (the hook's highest point)");
    height_ = *height;
    atDefault_ = craneFigures(*crane, height_.value);

    const std::optional<text::YamlFile> towMotorText = read(towMotorFile, "tow-motor");
    const std::shared_ptr<const engine::RobotModel> towMotor = load(*towMotorText, towMotorFile, "tow-motor");
    if (!towMotor->load())
        throw InputError(towMotor->definition().where,
                         fmt::format("robot file '{}' has no 'load', which the building generator needs of the tow-motor that carries its "
                                     "pallets (docs/demo-building.md)",
                                     towMotorFile.string()));
    towMotor_.maxLoad = towMotor->load()->maximumMass;
    std::vector<engine::Pose> frames(towMotor->frames().size());
    engine::computeFramePoses(*towMotor, engine::Pose::Identity(), towMotor->initialValues(), frames);
    towMotor_.forkReach = engine::baseToTool(frames).translation().x();
}

CraneFigures BuildingRobots::crane(double height) const {
    if (height == height_.value) return atDefault_;  // as the plan leaves it: no `configure`
    robots::DimensionSetting setting;
    setting.name = "height";
    setting.value = height;
    setting.unit = units::length;
    setting.nameWhere = setting.where = craneWhere_;
    return craneFigures(*load(*craneFile_, craneWhere_.path(), "tower crane", {setting}), height);
}

}  // namespace rubicon::scenes::detail
