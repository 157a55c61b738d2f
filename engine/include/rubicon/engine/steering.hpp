#pragma once
// Steering: the robot's own motion steps from one configuration to another, for a planner that
// searches configuration space. No code per robot type: what a step does comes from the robot
// file's motion rules (StepEffect), so a crane's path is a staircase of slew, trolley and hoist
// steps, and a tow-motor's turns on the spot, drives along its axis (rules 3 and 4) and turns
// again, by construction.
//
// The parameters of a robot fall into four kinds:
//   direct   a step of its own that changes only itself (rule 2): a crane's slew, trolley, hoist
//   driver   a step of its own that changes others too through rules: a tow-motor's x_step
//   driven   no step of its own, changed by a driver's rules: a tow-motor's y
//   fixed    neither: not part of the search
// A segment from `a` to `b` becomes: for each driver, the direct parameter its rules read (an
// orientation) turned until the driver's step points along the driven parameters' displacement
// (forwards or backwards, whichever needs less turning), then the driver driven that far; then
// every direct parameter to its value at `b`, in proportion (a staircase near the straight line).
// Each step is at most the parameter's step and shortened to land on its target. The steps from
// `b` to `a` are those from `a` to `b` reversed: a segment sweeps the same space either way.

#include <optional>
#include <span>
#include <vector>

#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/robot_model.hpp"

namespace rubicon::engine {

class Steering {
public:
    explicit Steering(const RobotModel& model);

    const RobotModel& model() const { return model_; }
    // The parameters a search moves (direct, drivers and driven), in the model's order.
    const std::vector<std::size_t>& searched() const { return searched_; }
    // A length for each parameter (its own step, a driven one's its driver's): distances in a
    // search are counted in steps, so that metres and radians compare.
    double scale(std::size_t parameter) const { return scale_[parameter]; }

    // The steps from `a` to `b`; false when the robot's steps cannot take it there (its rules
    // allow no orientation that points a driver along the displacement). `reached` is where they
    // end: `b`, to within rounding.
    bool steer(std::span<const double> a, std::span<const double> b, std::vector<MotionStep>& steps, std::vector<double>& reached) const;

    // An estimate of the steps between two configurations (a metric for a search's nearest
    // neighbours): each direct parameter's distance in its steps, and each driver's drive.
    double distance(std::span<const double> a, std::span<const double> b) const;

    // The parameters that turn a driver's direction (a tow-motor's heading): a search treats them
    // as following the way it drives.
    std::vector<std::size_t> orienting() const;
    // Where each orienting parameter would be to drive from `a` straight towards `b` (the turn
    // from `a`'s the least, forwards or backwards), written into `out`; false where `a` and `b`
    // differ in nothing a driver moves.
    bool headingTowards(std::span<const double> a, std::span<const double> b, std::span<double> out) const;

private:
    enum class Kind : unsigned char { fixed, direct, driver, driven };
    bool steerForward(std::span<const double> a, std::span<const double> b, std::vector<MotionStep>& steps, std::vector<double>& reached) const;
    // The value of driver i's orienting parameter at which its step points along `delta` from
    // `cur` (nearest `cur`'s), if there is one.
    std::optional<double> alignment(std::size_t i, std::span<const double> cur, const std::vector<double>& delta) const;
    // Appends steps taking the direct parameters in `which` from `cur` to their values in `to`,
    // interleaved in proportion; `cur` is updated.
    void staircase(std::vector<double>& cur, std::span<const double> to, const std::vector<std::size_t>& which, std::vector<MotionStep>& steps) const;
    // The displacement of the driven parameters per unit of driver d's step variable, at `q`.
    void driveDirection(std::size_t driver, std::span<const double> q, std::vector<double>& out) const;

    const RobotModel& model_;
    std::vector<Kind> kind_;
    std::vector<double> scale_;
    std::vector<std::size_t> searched_, direct_, drivers_;
    std::vector<std::vector<std::size_t>> moves_;      // per driver: the parameters its step changes
    std::vector<std::optional<std::size_t>> orients_;  // per driver: the direct parameter its direction depends on
};

}  // namespace rubicon::engine
