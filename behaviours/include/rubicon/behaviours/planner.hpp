#pragma once
// A motion planner behind the behaviours (OMPL): when a script is stuck, a search of the robot's
// configuration space for a way to the phase's goal. It proposes and the engine tests, as a
// script does: every state is checked by CollisionWorld::checkConfiguration and every motion
// between two states, turned into the robot's own steps (engine::Steering), by
// CollisionWorld::checkStepFrom; it never touches Bullet. What it finds is a list of motion steps
// that the runner then commits one at a time, each only after its sweep is free, as a script's.
//
// Deterministic: the search is seeded for each plan (from the plan, the task and the phase), and
// its budget is a number of step checks, not time. The planners offered are the single-threaded
// geometric planners of OMPL whose results depend on nothing but their seed (PRM and PRM* poll
// for a solution from a second thread by the clock, so they are not: LazyPRM and LazyPRM* stand
// in; docs/motion-language.md, "Search").

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "rubicon/engine/collision_world.hpp"
#include "rubicon/engine/motion.hpp"

namespace rubicon::behaviours {

// Step checks a search may use by default (and a quarter more to shorten what it found).
inline constexpr std::uint64_t kDefaultPlannerBudget = 100000;

struct PlannerSettings {
    std::string algorithm = "RRTConnect";  // one of plannerAlgorithms(), or "none"
    std::uint64_t budget = kDefaultPlannerBudget;
    std::uint64_t seed = 1;  // mixed with the task and the phase
    bool enabled() const { return algorithm != "none"; }
};

// The planners a plan may name, the default first.
const std::vector<std::string>& plannerAlgorithms();

// A slewing sector a crane may not enter (per-crane zoning, docs/task-plans.md): the bearings of
// its tool from its base, counter-clockwise from `from` to `to` (radians, 0 along the site's x),
// entered by no step's end; with `loadedOnly`, only while it carries a load.
struct SlewSector {
    std::string name;  // for messages: "slewing sector 1 of crane-2 (200 deg to 250 deg)"
    double from = 0.0, to = 0.0;
    bool loadedOnly = false;
    bool contains(double bearing) const;
};
// The first sector the robot's tool is in at `values`, if any (its load counted as `loaded`).
const SlewSector* sectorEntered(std::span<const SlewSector> sectors, const engine::CollisionWorld& world, engine::RobotId robot,
                                std::span<const double> values, bool loaded);

struct PlanRequest {
    std::vector<double> goal;  // goal(p) for every parameter (NaN: keep where it is)
    std::vector<Eigen::Vector3d> restingPoints;
    double restingReach = 0.35;
    std::uint64_t seed = 1;           // this search's
    std::vector<SlewSector> sectors;  // where the robot may not slew
};

struct PlanOutcome {
    bool solved = false;
    std::vector<engine::MotionStep> steps;                     // from where the robot is, to the goal
    std::size_t checks = 0;                                    // step and state checks spent
    std::size_t states = 0;                                    // states the search kept
    std::size_t waypoints = 0;                                 // of the path, after simplification
    double nearest = std::numeric_limits<double>::infinity();  // metres: the tool's closest approach to its goal
    std::string blocker;                                       // what refused the most steps and states
    std::size_t blockerRefusals = 0, refusals = 0;
    std::string why;  // not solved: why ("the goal itself is taken by 'wall'", "no way within the budget")
    // "the planner (RRTConnect, a budget of 20000 step checks) found a way of 412 steps" or what it
    // tried and how near it came.
    std::string describe(const PlannerSettings& settings) const;
};

// Searches from the robot's current configuration in `world` to `request.goal`. Other robots
// stand where they are now.
PlanOutcome planMotion(const engine::CollisionWorld& world, engine::RobotId robot, const PlanRequest& request, const PlannerSettings& settings);

}  // namespace rubicon::behaviours
