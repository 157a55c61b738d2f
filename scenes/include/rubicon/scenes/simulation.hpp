#pragma once
// Simulating a task plan: agents work in parallel in simulated time wherever predecessors allow;
// each robot task runs its behaviour through a pick-and-place (generate and test); a placed
// component becomes an obstacle for all later motion; impossible tasks are rejected with a reason
// and the run goes on. Also the fast feasibility check that runs no motion.

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/behaviours/runner.hpp"
#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/task_plan.hpp"

namespace rubicon::scenes {

// Why a task was rejected (docs/cli.md lists them with their sentences).
enum class Rejection : std::uint8_t {
    none,
    out_of_reach,              // a pick-up or placement the robot's tool cannot reach within its limits
    over_capacity,             // the load is over the robot's capacity (load chart) at the pick-up, on the way, or at the placement
    placement_occupied,        // the placement (or pick-up) pose intersects what is already there
    no_collision_free_motion,  // the behaviour found no collision-free motion (its reason says where and why)
    predecessor_rejected,      // a task it comes after was rejected
    never_started,             // its agents or predecessors never became free (a plan that deadlocks)
};
std::string_view code(Rejection rejection);

// A keep-out zone a task's load met: how long it waited for the zone to close, and how many
// proposed steps the zone refused (the behaviour went another way, or failed).
struct KeepOutEncounter {
    std::string zone;
    double waited = 0.0;  // seconds
    std::size_t refusedSteps = 0;
};

// A point of a lift where the robot carried its load: the tool's radius (m) and the load chart's
// capacity there (kg).
struct CarriedLiftPoint {
    double radius = 0.0;
    double capacity = 0.0;
};

struct TaskOutcome {
    std::size_t task = 0;
    std::string id;
    std::string component;            // robot tasks
    std::vector<std::string> agents;  // the robot and the crew, or the crew
    double start = std::numeric_limits<double>::quiet_NaN();
    double end = std::numeric_limits<double>::quiet_NaN();
    std::size_t steps = 0;                  // committed motion steps
    double distance = 0.0;                  // metres the tool travelled
    double waited = 0.0;                    // seconds waiting for other robots and closing keep-out zones
    std::vector<KeepOutEncounter> keepOut;  // by zone name
    double cost = 0.0;                      // in the plan's currency
    double overtime = 0.0;                  // seconds of a robot task outside working time (a plan's calendar): overtime
    bool feasible = true;
    Rejection rejection = Rejection::none;
    std::string reason;
    double positionError = 0.0, angleError = 0.0;  // of a placed component, metres and radians
    std::vector<behaviours::PhaseRun> phases;
    std::vector<behaviours::CommittedStep> trajectory;  // when SimulationOptions::keepTrajectories
    // The committed configuration, while the load was carried, where it took the largest share of
    // the robot's load chart (robots with a chart; none in a feasibility check).
    std::optional<CarriedLiftPoint> worstCarried;
    double duration() const { return end - start; }
};

// One row of the timeline: what an agent did when.
struct TimelineRow {
    std::string task;
    std::string agent;
    std::string activity;  // to_pickup, connect, transport, align, placing, disconnect, returning, work, waiting
    double start = 0.0, end = 0.0;
    std::string detail;  // a wait's: whom it waited for and why
};

struct SimulationResult {
    std::string plan;
    bool motionSimulated = true;  // false: checkFeasibility (no start, end, steps or cost)
    std::string currency;
    std::vector<TaskOutcome> tasks;  // in the plan's order
    double makespan = 0.0;           // seconds from the first start to the last end
    std::map<std::string, double> costByAgent;
    double totalCost = 0.0;
    std::size_t rejected = 0;
    std::vector<TimelineRow> timeline;        // by start time
    std::optional<WorkingCalendar> calendar;  // the plan's: the outputs give dates where it has one
    ReplayHeader replayHeader;
    std::vector<ReplayFrame> replay;               // by time (empty when a ReplaySink took them)
    engine::CollisionWorld::Statistics collision;  // sweeps done and their like
};

// Where a simulation's replay goes as it is made: the header first, then the frames in time order.
struct ReplaySink {
    virtual ~ReplaySink() = default;
    virtual void header(const ReplayHeader& header) = 0;
    virtual void frame(const ReplayFrame& frame) = 0;
};

class TraceWriter;

struct SimulationOptions {
    bool recordReplay = true;
    ReplaySink* replaySink = nullptr;  // with recordReplay: frames go here instead of into SimulationResult::replay
    bool keepTrajectories = false;     // for the audit: every committed step of every task
    TraceWriter* trace = nullptr;      // hears every decision of every behaviour (rubicon/scenes/trace.hpp)
    behaviours::Budget budget;
    double waitQuantum = 1.0;  // seconds between tries of a step waiting for another robot or a zone
    // Called after each task ends: tasks ended so far, all tasks, and the process time.
    std::function<void(std::size_t done, std::size_t total, double time)> progress;
    // Called every few hundred actions; may throw to stop the simulation (io::Interrupted).
    std::function<void()> checkpoint;
};

SimulationResult simulate(const TaskPlan& plan, const SimulationOptions& options = {});

// Feasibility only, fast: for every task in order, reach, capacity at the pick-up and the
// placement, the placement against what earlier tasks built, and rejected predecessors. It runs
// no motion, so a task it passes may still find no collision-free motion when simulated.
SimulationResult checkFeasibility(const TaskPlan& plan);

}  // namespace rubicon::scenes
