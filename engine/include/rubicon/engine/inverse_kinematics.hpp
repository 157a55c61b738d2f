#pragma once
// Inverse kinematics: the parameter values that put a robot's tool at a target pose. Behaviours
// use them as goal(p); r_goal(p) is the goal seen from the current configuration.

#include <optional>
#include <span>
#include <vector>

#include "rubicon/engine/kinematics.hpp"

namespace rubicon::engine {

struct GoalSolution {
    std::vector<double> values;      // the configuration at the target (within limits)
    double positionError = 0.0;      // metres between the tool and the target position
    double headingError = 0.0;       // radians between the tool's and the target's heading (about Z)
    bool headingControlled = false;  // the robot can turn its tool about Z without moving it
    bool reachable() const { return positionError <= 1e-3; }
};

// Solves for the tool's position first; where the robot has freedom left to turn its tool about
// the vertical (a forklift), it matches the target's heading too. Starts from `current`, keeps
// every parameter within its limits, and picks for each angle the equivalent nearest its current
// value. Parameters that no step drives (step 0 and no rule) stay as they are.
GoalSolution solveGoal(const RobotModel& model, const Pose& placement, std::span<const double> current, const Pose& toolTarget);

// The goal relative to the current configuration, in the direction parameter p's own step moves
// the robot: how far p's step still has to go. For a plain parameter (rule 2) it is goal - value;
// for a tow-motor's x (rules 3 and 4) it is the distance to the goal along its own axis, and for
// its y the distance to the goal across it.
double relativeGoal(const RobotModel& model, std::span<const double> current, std::span<const double> goal, std::size_t parameter);

}  // namespace rubicon::engine
