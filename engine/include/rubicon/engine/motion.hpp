#pragma once
// Motion steps and motion rules. A motion step is one parameter's step variable taken with a
// sign; taking it evaluates, simultaneously from the values at t, every rule that contains that
// step variable. Parameters without a rule keep their value if fixed (rule 1) and add their step
// if they move (rule 2). Limits are checked on the result.

#include <optional>
#include <span>
#include <string>

#include "rubicon/engine/robot_model.hpp"

namespace rubicon::engine {

struct MotionStep {
    std::size_t parameter = 0;  // whose step variable is taken
    int direction = 1;          // +1 or -1
    double magnitude = 0.0;     // (0, step]: a full step, or shorter to land on a target
};

// The full step of a parameter in a direction.
MotionStep fullStep(const RobotModel& model, std::size_t parameter, int direction);

// Values after the step (no limit check). `to` must hold parameterCount() values and may not
// alias `from`.
void applyStep(const RobotModel& model, std::span<const double> from, const MotionStep& step, std::span<double> to) noexcept;

// A parameter outside its limits.
struct LimitViolation {
    std::size_t parameter = 0;
    double value = 0.0;
    double limit = 0.0;
    bool aboveMaximum = false;
};

// Values within this of a limit count as on it (steps of 0.25 m add up with rounding error).
inline constexpr double kLimitSlack = 1e-9;

// The first parameter outside [minimum, maximum], if any.
std::optional<LimitViolation> findLimitViolation(const RobotModel& model, std::span<const double> values);

// The magnitude of `step` shortened so that parameter `target` lands on `goal` instead of
// passing it; the step's own magnitude when it does not reach the goal or does not move it.
double landingMagnitude(const RobotModel& model, std::span<const double> from, const MotionStep& step, std::size_t target, double goal);

// Seconds the step takes: the robot's time step, scaled for a shortened step.
double stepDuration(const RobotModel& model, const MotionStep& step);

// "+tool.theta 1 deg", "tool.z would be 50.25 m, above its maximum 50 m".
std::string describe(const RobotModel& model, const MotionStep& step);
std::string describe(const RobotModel& model, const LimitViolation& violation);
// A parameter value in file units: "12.5 m", "90 deg".
std::string formatValue(const ParameterSpec& parameter, double value);

}  // namespace rubicon::engine
