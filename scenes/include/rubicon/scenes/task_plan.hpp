#pragma once
// Task plans: the site, the components of a building, the agents (robots and human crews) and the
// tasks that place the components (docs/task-plans.md). A plan is loaded once into this immutable
// description; the simulation keeps its own state.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/behaviours/planner.hpp"
#include "rubicon/behaviours/program.hpp"
#include "rubicon/engine/collision_world.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/scenes/calendar.hpp"
#include "rubicon/scenes/component_source.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::scenes {

// Bounds on what a plan can make large, so that every time and cost of a run is a number the
// outputs can hold (docs/reliability.md, "Bounds").
inline constexpr double kMaxDuration = 365.0 * 86400.0;          // seconds: a crew step, a crew task, the wait limit
inline constexpr double kMaxHourlyCost = 1e9;                    // per robot, per person of a crew
inline constexpr std::size_t kMaxPlanPieces = 1'000'000;         // convex pieces of all components together
inline constexpr std::uint64_t kMaxPlannerBudget = 100'000'000;  // step checks of one search

struct ComponentSpec {
    std::string id;
    std::string kind;                                   // wall_panel, floor_slab, balcony_slab, pallet, or another word the plan uses
    std::vector<engine::ShapePiece> pieces;             // its shape in its own frame
    double mass = 0.0;                                  // kg
    engine::Pose delivery = engine::Pose::Identity();   // where it is picked up: on the truck
    engine::Pose placement = engine::Pose::Identity();  // where it goes in the building
    engine::Pose hold = engine::Pose::Identity();       // where the tool takes hold of it, in its frame
    engine::Colour colour;
    ComponentSource source;  // the model element it was imported from
    SourceLocation where;
};

struct RobotAgent {
    std::string id;
    std::filesystem::path robotFile, behaviourFile;
    std::shared_ptr<const engine::RobotModel> model;
    std::shared_ptr<const behaviours::Program> behaviour;
    engine::Pose placement = engine::Pose::Identity();  // where it stands on the site
    std::vector<double> initial;                        // its configuration at time 0
    std::optional<engine::Pose> home;                   // where its tool goes after its last task
    bool homeAfterEachTask = false;                     // ... or after every task (out of others' way)
    double hourlyCost = 0.0;                            // per hour engaged in tasks
    // The planner behind its behaviour (docs/task-plans.md, "Agents"): RRTConnect with the default
    // budget unless the plan says otherwise; "none" runs the script alone, as the paper did.
    behaviours::PlannerSettings planner;
    // Per-crane zoning: slewing sectors its tool may not enter, or not with a load.
    std::vector<behaviours::SlewSector> sectors;
    SourceLocation where;
};

struct CrewAgent {
    std::string id;
    int size = 1;  // people
    double hourlyCostPerPerson = 0.0;
    SourceLocation where;
    double hourlyCost() const { return size * hourlyCostPerPerson; }
};

// A volume loads must not enter while it is active: always, or while one of its tasks runs
// (where a crew works). It is never an obstacle for the robot doing that task itself.
struct KeepOutZone {
    std::string id;
    engine::ObstacleSpec volume;
    bool always = false;
    std::vector<std::size_t> duringTasks;  // indices into TaskPlan::tasks
    SourceLocation where;
};

struct TaskSpec {
    enum class Kind : std::uint8_t { robot, crew };
    std::string id;
    Kind kind = Kind::robot;
    // A robot task: pick the component up and place it, aided by a crew.
    std::size_t component = 0;
    std::size_t robot = 0;
    std::optional<std::size_t> crew;
    std::optional<engine::Pose> pick;   // instead of the component's delivery pose
    std::optional<engine::Pose> place;  // instead of its placement pose
    std::optional<engine::Pose> hold;   // instead of the component's hold point (a crane slinging a pallet)
    bool final = true;                  // false: the component is set down on the way (a staging area)
    std::optional<double> rigging;      // kg: this lift's rigging instead of its robot's load.rigging (a spreader for long panels)
    double connectTime = 0.0, alignTime = 0.0, disconnectTime = 0.0;  // crew steps, seconds
    // A crew task: work of a fixed duration (grouting, welding, inspection).
    double duration = 0.0;
    std::vector<std::size_t> predecessors;
    // Seconds after each predecessor's end before the task may start (`after: [{task, lag}]`, or
    // the schedule's lags); where shorter than `predecessors`, the rest are 0.
    std::vector<double> predecessorLags;
    double lagAfter(std::size_t k) const { return k < predecessorLags.size() ? predecessorLags[k] : 0.0; }
    // Which lags are elapsed time (`elapsed_lag`, an MSPDI LagFormat `ed`, `eh`, ...): with a
    // calendar they count every second, concrete curing at night too; the others count working
    // time only. Where shorter than `predecessors`, the rest are working lags.
    std::vector<bool> predecessorLagElapsed;
    bool lagIsElapsed(std::size_t k) const { return k < predecessorLagElapsed.size() && predecessorLagElapsed[k]; }
    SourceLocation where;
};

// The shares of a crane's load chart above which a lift is flagged (docs/task-plans.md, "lifts"):
// fractions, 0.75 for 75 %.
struct LiftThresholds {
    double warning = 0.75;
    double critical = 0.90;
};

struct TaskPlan {
    std::string name;
    std::filesystem::path file;
    std::string currency = "JPY";
    std::vector<engine::ObstacleSpec> site;  // ground, trucks, storage, offices ...
    std::vector<ComponentSpec> components;
    std::vector<RobotAgent> robots;
    std::vector<CrewAgent> crews;
    std::vector<KeepOutZone> zones;
    std::vector<TaskSpec> tasks;
    // Right of way between robots that wait for each other (docs/task-plans.md, "priority"): per
    // robot, its place in the plan's `priority` list, the unlisted after all the listed.
    std::vector<std::size_t> robotPriority;
    double waitLimit = 600.0;       // seconds a step may wait for another robot or a zone
    std::uint64_t plannerSeed = 1;  // the searches' seed (each task and phase mixes in its own)
    LiftThresholds lifts;
    // When work happens (docs/task-plans.md, "calendar"); none: always, and outputs carry no dates.
    std::optional<WorkingCalendar> calendar;
    // What loading found that is not an error (a mesh replaced by a shape that covers it), with
    // its place; for the caller to show.
    Diagnostics warnings;
};

// The order tasks are offered their agents in: every task after its predecessors, the plan's own
// order only breaking ties (Kahn's algorithm, the earliest listed ready task first). A plan's file
// order therefore never decides whether it can be built. Assumes no cycle (the loader refuses one).
std::vector<std::size_t> startOrder(const TaskPlan& plan);

// Loads and checks a plan (YAML, or JSON) with the robot files and behaviour scripts it names;
// throws InputError with every problem found.
TaskPlan loadTaskPlan(const std::filesystem::path& path);
// The same, of a file already read and parsed (read once: it may have come from a pipe).
TaskPlan loadTaskPlan(const text::YamlFile& file);

}  // namespace rubicon::scenes
