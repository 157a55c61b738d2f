#include "rubicon/engine/motion.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/tolerances.hpp"
#include "rubicon/engine/units.hpp"

namespace rubicon::engine {

namespace {
// The bisection of landingMagnitude ends when its bracket is this share of the step.
constexpr double kBracketEnd = 1e-15;
}  // namespace

MotionStep fullStep(const RobotModel& model, std::size_t parameter, int direction) {
    return MotionStep{parameter, direction >= 0 ? 1 : -1, model.parameter(parameter).step};
}

void applyStep(const RobotModel& model, std::span<const double> from, const MotionStep& step, std::span<double> to) noexcept {
    const std::size_t n = model.parameterCount();
    std::array<double, 3 * kMaxParameters> slots{};
    fillSlots(model, from, slots);
    const SlotLayout layout = model.slots();
    slots[layout.step(step.parameter)] = step.direction * step.magnitude;
    for (std::size_t i = 0; i < n; ++i) to[i] = from[i];
    const StepEffect& effect = model.stepEffect(step.parameter);
    if (effect.rules.empty()) {
        // Rule (2): p <- p + p_step.
        to[step.parameter] = from[step.parameter] + step.direction * step.magnitude;
        return;
    }
    // Every rule reads the values at t, so the order of evaluation does not matter.
    bool ownRule = false;
    for (std::size_t r : effect.rules) {
        const MotionRule& rule = model.rules()[r];
        to[rule.target] = rule.expression.evaluate(slots);
        ownRule = ownRule || rule.target == step.parameter;
    }
    bool changedByRule2 = false;
    for (std::size_t c : effect.changed) changedByRule2 = changedByRule2 || (c == step.parameter && !ownRule);
    if (changedByRule2) to[step.parameter] = from[step.parameter] + step.direction * step.magnitude;
}

std::optional<LimitViolation> findLimitViolation(const RobotModel& model, std::span<const double> values) {
    for (std::size_t i = 0; i < model.parameterCount(); ++i) {
        const ParameterSpec& p = model.parameter(i);
        const double v = values[i];
        if (!(v >= p.minimum - kLimitSlack)) return LimitViolation{i, v, p.minimum, false};
        if (!(v <= p.maximum + kLimitSlack)) return LimitViolation{i, v, p.maximum, true};
    }
    return std::nullopt;
}

double landingMagnitude(const RobotModel& model, std::span<const double> from, const MotionStep& step, std::size_t target, double goal) {
    std::array<double, kMaxParameters> to{};
    const std::span<double> out(to.data(), model.parameterCount());
    auto valueAt = [&](double magnitude) {
        MotionStep s = step;
        s.magnitude = magnitude;
        applyStep(model, from, s, out);
        return out[target];
    };
    const double start = from[target];
    const double end = valueAt(step.magnitude);
    const double before = goal - start;
    const double after = goal - end;
    if (before == 0.0) return 0.0;
    if (end == start || (before > 0) == (after > 0) || after == 0.0) return step.magnitude;

    // The goal lies strictly inside the step. Exact for rules affine in the step variable;
    // otherwise refined by bisection on the sign change.
    double h = step.magnitude * before / (end - start);
    if (std::abs(valueAt(h) - goal) <= tolerance::kSame * std::max(1.0, std::abs(goal))) return h;
    double lo = 0.0, hi = step.magnitude;
    for (int i = 0; i < 200 && hi - lo > kBracketEnd * step.magnitude; ++i) {
        double mid = 0.5 * (lo + hi);
        ((goal - valueAt(mid) > 0) == (before > 0) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double stepDuration(const RobotModel& model, const MotionStep& step) {
    const double full = model.parameter(step.parameter).step;
    return full > 0.0 ? model.timeStep() * step.magnitude / full : 0.0;
}

std::string formatValue(const ParameterSpec& parameter, double value) {
    if (parameter.angular()) return fmt::format("{:g} deg", value / units::degree);
    return fmt::format("{:g} m", value);
}

std::string describe(const RobotModel& model, const MotionStep& step) {
    const ParameterSpec& p = model.parameter(step.parameter);
    return fmt::format("{}{} {}", step.direction > 0 ? '+' : '-', p.qualifiedName(), formatValue(p, step.magnitude));
}

std::string describe(const RobotModel& model, const LimitViolation& violation) {
    const ParameterSpec& p = model.parameter(violation.parameter);
    return fmt::format("{} would be {}, {} its {} {}", p.qualifiedName(), formatValue(p, violation.value), violation.aboveMaximum ? "above" : "below",
                       violation.aboveMaximum ? "maximum" : "minimum", formatValue(p, violation.limit));
}

}  // namespace rubicon::engine
