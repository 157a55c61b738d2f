#pragma once
// scenes-internal: a plan's collision world, and the checks a task passes before it moves.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rubicon/scenes/simulation.hpp"

namespace rubicon::scenes::detail {

// The site, the always-active keep-out zones and the robots at their initial configurations.
struct PlanWorld {
    engine::CollisionWorld world;
    std::vector<engine::RobotId> robots;  // by index in plan.robots
    explicit PlanWorld(const TaskPlan& plan);
};

// Where a task picks its component up and puts it, and where its tool holds it.
struct TaskPoses {
    engine::Pose pick = engine::Pose::Identity();
    engine::Pose place = engine::Pose::Identity();
    engine::Pose hold = engine::Pose::Identity();
};
TaskPoses posesOf(const TaskPlan& plan, const TaskSpec& task);

// What a robot task must pass before it moves: the tool reaches the pick-up and the placement,
// the load is within the robot's capacity at both, and the placement is free of what is already
// built (touching within the resting tolerance is fine).
struct PreCheck {
    Rejection rejection = Rejection::none;
    std::string reason;
};
PreCheck checkBeforeMotion(const TaskPlan& plan, const TaskSpec& task, const engine::CollisionWorld& world, engine::RobotId robot);

// A robot task's lift against its robot's load chart (docs/cli.md, "lift"): the component's mass
// with the rigging's and, at the pick-up and at the set-down, the radius the robot's tool is at (its goal there, from
// the robot's initial configuration) and the chart's capacity at it. Nullopt for a crew task, a
// robot without a load chart, and a target the robot cannot reach.
struct LiftFigures {
    double componentMass = 0.0, riggingMass = 0.0;  // kg
    double mass = 0.0;                              // kg: the load the chart is read for, the two together
    double pickUpRadius = 0.0, pickUpCapacity = 0.0;
    double setDownRadius = 0.0, setDownCapacity = 0.0;
};
std::optional<LiftFigures> liftFigures(const TaskPlan& plan, const TaskSpec& task);

// What hangs from a robot task's tool besides its component (kg): the task's `rigging`, else its
// robot's load.rigging (docs/robot-files.md, "Loads and load charts").
double riggingMass(const TaskPlan& plan, const TaskSpec& task);

// A task's outcome before anything is known: its id, component and agents.
TaskOutcome blankOutcome(const TaskPlan& plan, std::size_t task);

// A component as an obstacle at a pose.
engine::ObstacleSpec componentObstacle(const ComponentSpec& component, const engine::Pose& pose);

}  // namespace rubicon::scenes::detail
