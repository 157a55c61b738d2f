#pragma once
// Behaviours-internal: when a robot may touch what it lifts or sets down. A vertical step of the
// tool within RunOptions::restingReach above or below a pick-up or placement point, and within
// 1 mm of it sideways, is a lift-off or set-down: resting contact is allowed. The script's steps
// and the planner's are judged by the same rule.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/robot_model.hpp"

namespace rubicon::behaviours::detail {

class RestingRule {
public:
    RestingRule(const engine::RobotModel& model, const engine::Pose& placement, std::span<const double> values, std::vector<Eigen::Vector3d> points,
                double reach);
    // Whether a step of `parameter`, taken with the tool at `tool`, may rest on what it touches.
    bool allowsStep(std::size_t parameter, const Eigen::Vector3d& tool) const;
    // Whether the robot may stand touching something with its tool at `tool` (a lift-off's start,
    // a set-down's end).
    bool allowsStanding(const Eigen::Vector3d& tool) const;
    const std::vector<Eigen::Vector3d>& points() const { return points_; }
    double reach() const { return reach_; }
    // The parameter whose step raises the tool straight up (+1) or lowers it (-1), if any.
    std::optional<std::pair<std::size_t, int>> lifter() const { return lifter_; }

private:
    std::vector<bool> vertical_;  // per parameter: its step moves the tool straight up or down
    std::optional<std::pair<std::size_t, int>> lifter_;
    std::vector<Eigen::Vector3d> points_;
    double reach_;
};

}  // namespace rubicon::behaviours::detail
