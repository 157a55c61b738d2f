// The checks a task passes before it moves, and the feasibility-only run of a plan.
#include <fmt/format.h>

#include "plan_world.hpp"
#include "rubicon/engine/inverse_kinematics.hpp"
#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/tolerances.hpp"

namespace rubicon::scenes {

std::string_view code(Rejection rejection) {
    switch (rejection) {
        case Rejection::none: return "none";
        case Rejection::out_of_reach: return "out_of_reach";
        case Rejection::over_capacity: return "over_capacity";
        case Rejection::placement_occupied: return "placement_occupied";
        case Rejection::no_collision_free_motion: return "no_collision_free_motion";
        case Rejection::predecessor_rejected: return "predecessor_rejected";
        case Rejection::never_started: return "never_started";
    }
    return "?";
}

namespace detail {

PlanWorld::PlanWorld(const TaskPlan& plan) {
    for (const engine::ObstacleSpec& o : plan.site) world.addObstacle(o);
    for (const KeepOutZone& z : plan.zones)
        if (z.always) world.addObstacle(z.volume);
    for (const RobotAgent& r : plan.robots) robots.push_back(world.addRobot(r.id, r.model, r.placement, r.initial));
}

TaskPoses posesOf(const TaskPlan& plan, const TaskSpec& task) {
    const ComponentSpec& c = plan.components[task.component];
    return TaskPoses{task.pick.value_or(c.delivery), task.place.value_or(c.placement), task.hold.value_or(c.hold)};
}

std::optional<LiftFigures> liftFigures(const TaskPlan& plan, const TaskSpec& task) {
    if (task.kind != TaskSpec::Kind::robot) return std::nullopt;
    const RobotAgent& agent = plan.robots[task.robot];
    const engine::RobotModel& model = *agent.model;
    if (!model.load() || model.load()->chart.empty()) return std::nullopt;
    const TaskPoses poses = posesOf(plan, task);
    std::vector<engine::Pose> frames(model.frames().size());
    // The radius as the engine's capacity check finds it: the tool's, at its goal.
    auto radiusAt = [&](const engine::Pose& pose) -> std::optional<double> {
        const engine::GoalSolution goal = engine::solveGoal(model, agent.placement, agent.initial, pose * poses.hold);
        if (!goal.reachable()) return std::nullopt;
        engine::computeFramePoses(model, agent.placement, goal.values, frames);
        return engine::toolRadius(frames);
    };
    const std::optional<double> pickUp = radiusAt(poses.pick), setDown = radiusAt(poses.place);
    if (!pickUp || !setDown) return std::nullopt;
    const engine::LoadSpec& load = *model.load();
    const double component = plan.components[task.component].mass, rigging = riggingMass(plan, task);
    return LiftFigures{component, rigging, component + rigging, *pickUp, load.capacityAt(*pickUp), *setDown, load.capacityAt(*setDown)};
}

double riggingMass(const TaskPlan& plan, const TaskSpec& task) {
    if (task.kind != TaskSpec::Kind::robot) return 0.0;
    if (task.rigging) return *task.rigging;
    const engine::RobotModel& model = *plan.robots[task.robot].model;
    return model.load() ? model.load()->riggingMass : 0.0;
}

TaskOutcome blankOutcome(const TaskPlan& plan, std::size_t t) {
    const TaskSpec& task = plan.tasks[t];
    TaskOutcome out;
    out.task = t;
    out.id = task.id;
    if (task.kind == TaskSpec::Kind::robot) {
        out.component = plan.components[task.component].id;
        out.agents.push_back(plan.robots[task.robot].id);
    }
    if (task.crew) out.agents.push_back(plan.crews[*task.crew].id);
    return out;
}

engine::ObstacleSpec componentObstacle(const ComponentSpec& component, const engine::Pose& pose) {
    engine::ObstacleSpec o;
    o.name = component.id;
    o.kind = engine::ObstacleKind::component;
    o.pieces = component.pieces;
    o.pose = pose;
    double volume = 0.0;
    for (const auto& piece : component.pieces) volume += engine::volume(piece.shape);
    o.density = volume > 0.0 ? component.mass / volume : 0.0;
    return o;
}

PreCheck checkBeforeMotion(const TaskPlan& plan, const TaskSpec& task, const engine::CollisionWorld& world, engine::RobotId robot) {
    const ComponentSpec& component = plan.components[task.component];
    const engine::RobotModel& model = world.model(robot);
    const TaskPoses poses = posesOf(plan, task);
    const engine::LoadSpec& load = *model.load();
    const double rigging = riggingMass(plan, task);
    std::vector<engine::Pose> frames(model.frames().size());
    for (const auto& [what, pose] : {std::pair{"pick-up", poses.pick}, std::pair{"placement", poses.place}}) {
        const engine::Pose toolTarget = pose * poses.hold;
        const engine::GoalSolution goal = engine::solveGoal(model, world.placement(robot), world.configuration(robot), toolTarget);
        if (!goal.reachable())
            return {Rejection::out_of_reach,
                    fmt::format("the {} of '{}' is out of reach of '{}': its tool comes no nearer than {:.2f} m within its limits", what,
                                component.id, world.robotName(robot), goal.positionError)};
        engine::computeFramePoses(model, world.placement(robot), goal.values, frames);
        const double radius = engine::toolRadius(frames);
        const double capacity = load.capacityAt(radius);
        if (component.mass + rigging > capacity + engine::tolerance::kMass)
            return {Rejection::over_capacity,
                    fmt::format("'{}' ({:.2f} t{}) is over the capacity of '{}' at its {}: {:.2f} t at {:.1f} m radius", component.id,
                                (component.mass + rigging) / 1000.0, rigging > 0.0 ? fmt::format(" with {:.2f} t of rigging", rigging / 1000.0) : "",
                                world.robotName(robot), what, capacity / 1000.0, radius)};
    }
    const double tolerance = world.settings().restingTolerance;
    const auto overlaps = world.obstacleOverlaps(componentObstacle(component, poses.place), tolerance);
    if (!overlaps.empty())
        return {Rejection::placement_occupied,
                fmt::format("the placement of '{}' intersects '{}' by {:.0f} mm", component.id, overlaps.front().obstacle,
                            1000.0 * overlaps.front().depth)};
    return {};
}

}  // namespace detail

SimulationResult checkFeasibility(const TaskPlan& plan) {
    detail::PlanWorld w(plan);
    SimulationResult result;
    result.plan = plan.name;
    result.currency = plan.currency;
    result.calendar = plan.calendar;
    result.motionSimulated = false;
    // In the order the simulation offers tasks their agents (startOrder): each after its
    // predecessors, the plan's order breaking ties; so check and simulate agree on what can start.
    const std::vector<std::size_t> order = startOrder(plan);

    result.tasks.resize(plan.tasks.size());
    for (std::size_t t : order) {
        const TaskSpec& task = plan.tasks[t];
        TaskOutcome& out = result.tasks[t];
        out = detail::blankOutcome(plan, t);
        for (std::size_t p : task.predecessors) {
            if (!result.tasks[p].feasible) {
                out.feasible = false;
                out.rejection = Rejection::predecessor_rejected;
                out.reason = fmt::format("it comes after '{}', which was rejected", plan.tasks[p].id);
                break;
            }
        }
        if (out.feasible && task.kind == TaskSpec::Kind::robot) {
            const detail::PreCheck check = detail::checkBeforeMotion(plan, task, w.world, w.robots[task.robot]);
            if (check.rejection != Rejection::none) {
                out.feasible = false;
                out.rejection = check.rejection;
                out.reason = check.reason;
            } else if (task.final) {
                const detail::TaskPoses poses = detail::posesOf(plan, task);
                w.world.addObstacle(detail::componentObstacle(plan.components[task.component], poses.place));
            }
        }
        if (!out.feasible) ++result.rejected;
    }
    return result;
}

}  // namespace rubicon::scenes
