#include "rubicon/engine/inverse_kinematics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/tolerances.hpp"

namespace rubicon::engine {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// The damped least squares of `solve`: central differences of these steps (radians, metres),
// damping from kInitialDamping (never under kLeastDamping), done when the residual is kSolved.
constexpr double kDifferenceAngle = 1e-7, kDifferenceLength = 1e-6;
constexpr double kInitialDamping = 1e-3, kLeastDamping = 1e-9;
constexpr double kSolved = 1e-11;

double heading(const Pose& p) { return std::atan2(p.linear()(1, 0), p.linear()(0, 0)); }
double wrap(double a) { return std::remainder(a, kTwoPi); }

// The parameters inverse kinematics may change: those a step drives, or a rule moves.
std::vector<std::size_t> movable(const RobotModel& model) {
    std::vector<std::size_t> list;
    for (std::size_t p = 0; p < model.parameterCount(); ++p) {
        bool ruled = false;
        for (const MotionRule& r : model.rules()) ruled = ruled || r.target == p;
        if (model.parameter(p).steppable() || ruled) list.push_back(p);
    }
    return list;
}

struct Problem {
    const RobotModel& model;
    const Pose& placement;
    const Pose& target;
    std::vector<std::size_t> unknowns;
    bool withHeading = false;
    double headingWeight = 1.0;  // metres per radian
    mutable std::vector<Pose> frames;

    Eigen::VectorXd residual(std::span<const double> values) const {
        frames.resize(model.frames().size());
        computeFramePoses(model, placement, values, frames);
        const Pose& tool = frames[RobotModel::toolFrame];
        Eigen::VectorXd r(withHeading ? 4 : 3);
        r.head<3>() = tool.translation() - target.translation();
        if (withHeading) r[3] = headingWeight * wrap(heading(tool) - heading(target));
        return r;
    }
    Eigen::MatrixXd jacobian(std::vector<double> values) const {
        const Eigen::VectorXd r0 = residual(values);
        Eigen::MatrixXd j(r0.size(), static_cast<Eigen::Index>(unknowns.size()));
        for (std::size_t k = 0; k < unknowns.size(); ++k) {
            const std::size_t p = unknowns[k];
            const double h = model.parameter(p).angular() ? kDifferenceAngle : kDifferenceLength;
            const double keep = values[p];
            values[p] = keep + h;
            const Eigen::VectorXd plus = residual(values);
            values[p] = keep - h;
            const Eigen::VectorXd minus = residual(values);
            values[p] = keep;
            j.col(static_cast<Eigen::Index>(k)) = (plus - minus) / (2 * h);
        }
        return j;
    }
    void clamp(std::vector<double>& values) const {
        for (std::size_t p : unknowns) {
            const ParameterSpec& spec = model.parameter(p);
            values[p] = std::clamp(values[p], spec.minimum, spec.maximum);
        }
    }
    // Levenberg-Marquardt from `values`, within the limits.
    void solve(std::vector<double>& values) const {
        double lambda = kInitialDamping;
        Eigen::VectorXd r = residual(values);
        for (int iteration = 0; iteration < 200 && r.norm() > kSolved; ++iteration) {
            const Eigen::MatrixXd j = jacobian(values);
            const Eigen::MatrixXd jtj = j.transpose() * j;
            const Eigen::VectorXd g = j.transpose() * r;
            bool improved = false;
            for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
                Eigen::MatrixXd a = jtj;
                a.diagonal() += lambda * (jtj.diagonal().array() + kLeastDamping).matrix();
                const Eigen::VectorXd delta = a.ldlt().solve(-g);
                std::vector<double> next = values;
                for (std::size_t k = 0; k < unknowns.size(); ++k) next[unknowns[k]] += delta[static_cast<Eigen::Index>(k)];
                clamp(next);
                const Eigen::VectorXd rn = residual(next);
                if (rn.norm() < r.norm()) {
                    values = std::move(next);
                    r = rn;
                    lambda = std::max(kLeastDamping, lambda / 4);
                    improved = true;
                } else {
                    lambda *= 8;
                }
            }
            if (!improved) break;
        }
    }
};

}  // namespace

GoalSolution solveGoal(const RobotModel& model, const Pose& placement, std::span<const double> current, const Pose& toolTarget) {
    Problem problem{model, placement, toolTarget, movable(model), false, 1.0, {}};
    GoalSolution solution;
    solution.values.assign(current.begin(), current.end());
    if (!model.goalFormulas().empty()) {
        // The robot file's closed form, from the target seen in the base frame.
        std::vector<Pose> frames(model.frames().size());
        computeFramePoses(model, placement, current, frames);
        const Pose inBase = frames[RobotModel::baseFrame].inverse(Eigen::Isometry) * toolTarget;
        const GoalSlots layout{static_cast<std::uint32_t>(model.parameterCount())};
        std::vector<double> slots(layout.size());
        for (std::size_t p = 0; p < model.parameterCount(); ++p) slots[layout.value(p)] = current[p];
        slots[layout.targetX()] = inBase.translation().x();
        slots[layout.targetY()] = inBase.translation().y();
        slots[layout.targetZ()] = inBase.translation().z();
        slots[layout.targetYaw()] = heading(inBase);
        for (std::size_t p = 0; p < model.parameterCount(); ++p)
            if (const auto& formula = model.goalFormulas()[p]) solution.values[p] = formula->evaluate(slots);
        problem.clamp(solution.values);
    } else {
        problem.clamp(solution.values);
        problem.solve(solution.values);
    }

    // Can the tool still turn about the vertical without moving? Then match the heading as well.
    if (!problem.unknowns.empty() && model.goalFormulas().empty()) {
        problem.withHeading = true;
        const Eigen::MatrixXd j = problem.jacobian(solution.values);
        const Eigen::MatrixXd jp = j.topRows(3);
        const Eigen::RowVectorXd jh = j.row(3);
        const Eigen::MatrixXd nullProjector =
            Eigen::MatrixXd::Identity(jp.cols(), jp.cols()) - jp.completeOrthogonalDecomposition().pseudoInverse() * jp;
        solution.headingControlled = (jh * nullProjector).norm() > tolerance::kSameDirection;
        if (solution.headingControlled) problem.solve(solution.values);
        problem.withHeading = solution.headingControlled;
    }

    // Each angle becomes the equivalent nearest its current value that the limits allow.
    for (std::size_t p : problem.unknowns) {
        const ParameterSpec& spec = model.parameter(p);
        if (!spec.angular()) continue;
        double best = solution.values[p];
        for (int k = -3; k <= 3; ++k) {
            const double candidate = solution.values[p] + k * kTwoPi;
            if (candidate < spec.minimum - kLimitSlack || candidate > spec.maximum + kLimitSlack) continue;
            if (std::abs(candidate - current[p]) < std::abs(best - current[p]) || best < spec.minimum || best > spec.maximum) best = candidate;
        }
        solution.values[p] = std::clamp(best, spec.minimum, spec.maximum);
    }
    std::vector<Pose> frames(model.frames().size());
    computeFramePoses(model, placement, solution.values, frames);
    const Pose& tool = frames[RobotModel::toolFrame];
    solution.positionError = (tool.translation() - toolTarget.translation()).norm();
    solution.headingError = std::abs(wrap(heading(tool) - heading(toolTarget)));
    return solution;
}

double relativeGoal(const RobotModel& model, std::span<const double> current, std::span<const double> goal, std::size_t parameter) {
    // How the configuration changes per unit of the parameter's step variable.
    std::array<double, kMaxParameters> moved{};
    applyStep(model, current, MotionStep{parameter, +1, 1.0}, std::span<double>(moved.data(), model.parameterCount()));
    double along = 0.0, norm = 0.0;
    for (std::size_t i = 0; i < model.parameterCount(); ++i) {
        const double j = moved[i] - current[i];
        along += j * (goal[i] - current[i]);
        norm += j * j;
    }
    return norm > 0.0 ? along / norm : 0.0;
}

}  // namespace rubicon::engine
