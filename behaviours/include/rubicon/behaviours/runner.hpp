#pragma once
// Generate and test: runs a behaviour in a collision world. The interpreter proposes a step, the
// world sweeps it, and only a step the sweep finds free is committed. Also the pick-and-place of
// one component: to the pick-up, the crew connects, transport, the crew turns the load to its
// final orientation, placing, the crew disconnects, return.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/behaviours/interpreter.hpp"
#include "rubicon/behaviours/planner.hpp"
#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/collision_world.hpp"

namespace rubicon::behaviours {

// One committed motion: a robot step, or a crew turning the carried load on the hook.
struct CommittedStep {
    enum class Kind : std::uint8_t { robot_step, load_turn } kind = Kind::robot_step;
    engine::MotionStep step;
    std::vector<double> from;  // the configuration it started from
    double start = 0.0;        // process time, seconds
    double duration = 0.0;
    bool resting = false;  // resting contact was allowed (lift-off, set-down)
    Phase phase = Phase::transport;
    const BoundCommand* command = nullptr;  // what proposed it (robot steps; none: the planner, after the script)
    bool planned = false;                   // the planner proposed it (after the script, or for a search command)
    engine::Pose turnFrom = engine::Pose::Identity(), turnTo = engine::Pose::Identity();  // load turns: T_O
};

class ExecutionObserver;

struct RunOptions {
    Budget budget;
    Observer* observer = nullptr;        // hears the interpreter's decisions
    ExecutionObserver* trace = nullptr;  // hears every decision of the run (and, as an Observer, the interpreter's)
    // A vertical step of the tool within this height above or below a pick-up or placement point,
    // and within 1 mm of it sideways, is a lift-off or set-down: resting contact is allowed.
    double restingReach = 0.35;
    // The planner behind the script: when a phase's script fails, it searches for a way from where
    // the script stopped to the phase's goal, and answers the script's search commands. "none"
    // (the default here; task plans default to RRTConnect) runs the script alone, as the paper did.
    PlannerSettings planner{"none"};
    std::uint64_t planSeed = 1;  // the task's: each search mixes in its phase and its turn
    // Where the planner ends a transport: this far above the placement, where the crew turns the
    // load before it is set down (the paper's "stop clear of the goal", 30 cm).
    double transportClearance = 0.3;
    // Slewing sectors the robot may not enter (or not with a load): a step ending in one is
    // refused, as a step into an always-active keep-out zone is, and the planner keeps out too.
    std::vector<SlewSector> sectors;
};

// One search of the planner in a phase.
struct PlannerAttempt {
    bool solved = false;
    bool forCommand = false;  // for a script's search command (not after the script failed)
    std::size_t checks = 0, states = 0, steps = 0;
    std::string summary;  // PlanOutcome::describe
    // Wall-clock seconds the search took, for benchmarks (tests/benchmarks/planner_bench.cpp): it
    // varies from run to run, so no output ever writes it.
    double seconds = 0.0;
};

// One wait: a step held back for another robot, or for a keep-out zone that will close, from the
// first try to the moment that step is committed (or the wait is given up). Fallback steps the
// behaviour commits in between belong to the same wait; `wait_limit` bounds the whole of it.
struct Wait {
    double start = 0.0, end = 0.0;  // seconds
    std::string forWhom;            // the robot it waited for, or the keep-out zone
    std::string why;                // the held step and what it would hit
    bool gaveUp = false;            // the limit came first: the behaviour was told it is blocked
};

// One yield: the robot, in a cycle of robots waiting for each other and of lower priority than
// the one waiting for it, backed off along its own committed steps to let that one pass.
struct Yield {
    double start = 0.0, end = 0.0;  // seconds
    std::string toWhom;             // the robot it made way for
    std::size_t stepsBack = 0;      // steps it took back
    std::string why;                // what ended it: "it passed", or why it could back off no further
};

struct PhaseRun;

// What became of one proposed motion, for a trace (docs/trace-format.md).
enum class Decision : std::uint8_t {
    committed,  // the sweep found it free: the robot moved
    refused,    // the behaviour was told it is blocked
    waiting,    // held back for another robot, or for a keep-out zone that will close; tried again later
};
std::string_view name(Decision decision);

// Who proposed a motion.
enum class Proposer : std::uint8_t {
    script,      // a command of the behaviour script
    planner,     // the planner's way (after the script failed, or for a search command: then `command` is set)
    giving_way,  // a step back along the robot's own way, to let another robot pass
    crew,        // the crew turning the carried load on the hook
};
std::string_view name(Proposer proposer);

struct StepDecision {
    Phase phase = Phase::to_pickup;
    double time = 0.0;  // when it was tried, seconds
    Proposer by = Proposer::script;
    const engine::MotionStep* step = nullptr;  // robot steps (not the crew's turns)
    const BoundCommand* command = nullptr;     // the script's command that proposed it, if any
    double turn = 0.0;                         // crew turns: radians about the hook's vertical axis
    Decision decision = Decision::committed;
    const engine::StepVerdict* verdict = nullptr;  // refused and waiting: why
    std::string_view waitingFor;                   // waiting: the robot or zone
    double duration = 0.0;                         // committed: seconds
    std::span<const double> configuration;         // committed: where the robot now is
};

// Observes a pick-and-place (or one behaviour run) as it goes, for a trace; it must not change
// anything. Its Observer part hears the interpreter's structural decisions (falling back in a
// chain, replacing an each's member, choosing a which's module, the end of a run of the
// script); every proposed motion, whoever proposed it, comes to `decided` once per decision (a
// step held back is reported waiting once, when its wait begins).
class ExecutionObserver : public Observer {
public:
    virtual void phaseStarted(Phase, double /*time*/, std::span<const double> /*configuration*/) {}
    virtual void decided(const StepDecision&) {}
    virtual void searched(const PlannerAttempt&, double /*time*/) {}
    virtual void yieldStarted(const Yield&) {}
    virtual void yieldEnded(const Yield&) {}
    virtual void waitEnded(const Wait&) {}
    virtual void phaseEnded(const PhaseRun&) {}
    // The crew's own work: "connect", "align" (turning the load), "disconnect".
    virtual void crewWorked(std::string_view /*activity*/, double /*start*/, double /*end*/) {}
};

struct BehaviourRun {
    bool success = true;
    std::string reason;
    Cause cause = Cause::none;  // what ended it, as data: the script's (the planner's search came after it)
    Reason why;                 // failed: what stopped the script, and where (cause is why.cause())
    std::size_t committed = 0;
    std::size_t refused = 0;
    double duration = 0.0;    // seconds from its start to its end
    double waited = 0.0;      // of which spent waiting for another robot or a closing zone
    std::size_t planned = 0;  // of the committed steps, those the planner proposed
    std::vector<PlannerAttempt> searches;
    std::vector<Wait> waits;
    std::vector<Yield> yields;
    // Who moved the phase: "script", "planner", "script and planner" (or "" when nothing moved).
    std::string movedBy() const;
};

// Runs `program` from the robot's current configuration towards `goals` (goal(p) per parameter).
// Committed steps are appended to `trajectory`, timed from `startTime`.
BehaviourRun runBehaviour(engine::CollisionWorld& world, engine::RobotId robot, const Program& program, std::span<const double> goals,
                          Situation situation, std::span<const Eigen::Vector3d> restingPoints, double startTime,
                          std::vector<CommittedStep>& trajectory, const RunOptions& options = {});

// One component to pick up and place.
struct PickAndPlaceTask {
    std::string component;
    std::vector<engine::ShapePiece> pieces;             // its shape in its own frame
    double mass = 0.0;                                  // kg
    double riggingMass = 0.0;                           // kg: lifted with it, never placed (hook block, slings)
    engine::Pose pickPose = engine::Pose::Identity();   // where it is picked up (its frame, U_O)
    engine::Pose placePose = engine::Pose::Identity();  // where it is placed
    // Where the tool takes hold of it, in its own frame: the hook above a panel's lifting
    // anchors, or the fork tops under a pallet's deck.
    engine::Pose holdPoint = engine::Pose::Identity();
    std::optional<engine::Pose> returnTool;                           // where the tool goes afterwards (none: stay)
    double crewTurnStep = 0.0872664626;                               // radians per step when the crew turns the load (5 deg)
    double connectTime = 0.0, alignTime = 0.0, disconnectTime = 0.0;  // crew work, seconds
    // The component standing at its pick-up, as an obstacle in the world until it is lifted.
    std::optional<engine::ObstacleId> standing;
    bool finalPlacement = true;  // the component becomes part of the building (else it is staged)
};

struct PhaseRun {
    Phase phase = Phase::to_pickup;
    BehaviourRun run;
    double start = 0.0, end = 0.0;
};

// Why a pick-and-place failed, as data (TaskRun::reason is its sentence).
enum class TaskFailure : std::uint8_t {
    none,
    out_of_reach,   // a phase's target is beyond what the tool can reach
    over_capacity,  // the load chart refused a step the behaviour needed
    no_motion,      // no collision-free motion: the behaviour (and the planner after it) found none
};

struct TaskRun {
    bool success = true;
    std::string reason;
    TaskFailure failure = TaskFailure::none;
    std::vector<PhaseRun> phases;
    std::vector<CommittedStep> trajectory;
    double start = 0.0;
    double time = 0.0;                                  // when it ended
    double waited = 0.0;                                // seconds spent waiting for other robots and closing zones
    engine::Pose finalPose = engine::Pose::Identity();  // where the component ended up
    double positionError = 0.0, angleError = 0.0;       // from its placement pose
    std::optional<engine::ObstacleId> placed;           // the component, now an obstacle
};

// Another robot's step still in progress, which a step found free could meet.
struct StepInProgress {
    engine::RobotId robot;
    double until = 0.0;  // when it ends, seconds
};

// What the simulation around an execution wants to know and decide.
struct ExecutionHooks {
    // Whether a refused step should wait and be tried again (it was blocked only by another
    // robot or by a keep-out zone that will close) rather than be reported to the behaviour.
    std::function<bool(const engine::StepVerdict&)> transient;
    double waitQuantum = 1.0;  // seconds between tries
    double waitLimit = 600.0;  // the whole of one wait (fallback steps in it included); then the behaviour is told it is blocked
    // Robots moving at the same time: a step the sweep found free was tested against the others
    // where they stand, not where they pass while it is under way. Given the region the step
    // would pass through (computed only when asked for), the step of another robot in progress
    // at `time` that the region meets, if any: the step then waits until that one has ended and
    // is tried again, as a wait for that robot (docs/task-plans.md, "Several robots in one space").
    std::function<std::optional<StepInProgress>(const std::function<engine::SweptVolume()>& region, double time)> crossing;
    std::function<void(const CommittedStep&)> committed;  // after each committed motion
    std::function<void(double time)> attached;            // the crew has connected the component
    std::function<void(double time)> released;            // the crew has disconnected it
};

// A pick-and-place as a series of actions, one at a time, so that a simulation can interleave
// several robots in simulated time: to the pick-up, the crew connects, transport, the crew turns
// the load to its final orientation, placing, the crew disconnects, return. Each advance() does
// one action: a proposed step (committed, refused, or waiting) or a crew step.
class PickAndPlaceExecution {
public:
    PickAndPlaceExecution(engine::CollisionWorld& world, engine::RobotId robot, const Program& program, PickAndPlaceTask task, double startTime,
                          RunOptions options = {}, ExecutionHooks hooks = {});
    ~PickAndPlaceExecution();
    PickAndPlaceExecution(const PickAndPlaceExecution&) = delete;
    PickAndPlaceExecution& operator=(const PickAndPlaceExecution&) = delete;

    bool finished() const { return stage_ == Stage::done; }
    double time() const { return time_; }  // when the next action happens
    void advance();
    const TaskRun& result() const { return result_; }
    TaskRun& result() { return result_; }
    const PickAndPlaceTask& task() const { return task_; }

    // Giving way (docs/task-plans.md, "Several robots in one space"). The robot whose step is
    // held back for this one now, if any.
    std::optional<engine::RobotId> heldBy() const;
    // The robot it waits for: the one holding its step back, or the one whose step under way its
    // step would cross (ExecutionHooks::crossing; such a wait is in no cycle: it ends by itself).
    std::optional<engine::RobotId> waitsFor() const;
    // Backs off along its own committed steps of the phase, one a step, to let `other` pass;
    // false where it has none to take back (or is not moving).
    bool yieldTo(const std::string& other);
    bool yielding() const;
    // The other has passed (or can no longer be helped): the behaviour goes on from here.
    void endYield(const std::string& why);

private:
    enum class Stage : std::uint8_t { to_pickup, connect, transport, turn, placing, disconnect, returning, done };
    bool startPhase(Phase phase, const engine::Pose& toolTarget, std::vector<Eigen::Vector3d> resting);
    void stepPhase();
    void fail(std::string reason, TaskFailure failure = TaskFailure::no_motion);
    void next();  // moves to the next stage

    engine::CollisionWorld& world_;
    engine::RobotId robot_;
    const Program& program_;
    PickAndPlaceTask task_;
    RunOptions options_;
    ExecutionHooks hooks_;
    TaskRun result_;
    Stage stage_ = Stage::to_pickup;
    double time_ = 0.0;

    // The phase in progress.
    struct ActivePhase;
    std::unique_ptr<ActivePhase> phase_;
    // The crew's turn in progress.
    int turnSteps_ = 0, turnDone_ = 0;
    double turnAngle_ = 0.0;
    engine::Pose turnStart_ = engine::Pose::Identity();
};

// Runs a whole pick-and-place; on success the component is left in the world as an obstacle.
TaskRun runPickAndPlace(engine::CollisionWorld& world, engine::RobotId robot, const Program& program, const PickAndPlaceTask& task,
                        double startTime = 0.0, const RunOptions& options = {});

// The committed trajectory as the audit takes it (robot steps and load turns).
engine::AuditTrack auditTrack(const engine::CollisionWorld& world, engine::RobotId robot, const TaskRun& run, const PickAndPlaceTask& task);

}  // namespace rubicon::behaviours
