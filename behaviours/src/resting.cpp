#include "resting.hpp"

#include <cmath>

#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/tolerances.hpp"

namespace rubicon::behaviours::detail {

RestingRule::RestingRule(const engine::RobotModel& model, const engine::Pose& placement, std::span<const double> values,
                         std::vector<Eigen::Vector3d> points, double reach)
    : vertical_(model.parameterCount(), false), points_(std::move(points)), reach_(reach) {
    std::vector<engine::Pose> before(model.frames().size()), after(model.frames().size());
    engine::computeFramePoses(model, placement, values, before);
    std::vector<double> moved(values.size());
    for (std::size_t p = 0; p < model.parameterCount(); ++p) {
        if (!model.parameter(p).steppable() || !model.stepEffect(p).straight) continue;
        engine::applyStep(model, values, engine::fullStep(model, p, +1), moved);
        engine::computeFramePoses(model, placement, moved, after);
        const engine::Pose& a = before[engine::RobotModel::toolFrame];
        const engine::Pose& b = after[engine::RobotModel::toolFrame];
        const Eigen::Vector3d d = b.translation() - a.translation();
        vertical_[p] =
            d.head<2>().norm() < engine::tolerance::kAtTarget && std::abs(d.z()) > 0.0 && (a.linear() - b.linear()).norm() < engine::tolerance::kSame;
        if (vertical_[p] && !lifter_) lifter_ = std::make_pair(p, d.z() > 0.0 ? +1 : -1);
    }
}

bool RestingRule::allowsStanding(const Eigen::Vector3d& tool) const {
    for (const Eigen::Vector3d& point : points_)
        if ((tool - point).head<2>().norm() <= engine::tolerance::kArrival && std::abs(tool.z() - point.z()) <= reach_) return true;
    return false;
}

bool RestingRule::allowsStep(std::size_t parameter, const Eigen::Vector3d& tool) const {
    return parameter < vertical_.size() && vertical_[parameter] && allowsStanding(tool);
}

}  // namespace rubicon::behaviours::detail
