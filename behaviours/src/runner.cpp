#include "rubicon/behaviours/runner.hpp"

#include <fmt/format.h>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <optional>

#include "resting.hpp"
#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/tolerances.hpp"
#include "rubicon/engine/units.hpp"

namespace rubicon::behaviours {

namespace {

// How near its pick-up or placement a phase must end (the inverse kinematics' own tolerance).
constexpr double kArrivalTolerance = engine::tolerance::kArrival;            // metres
constexpr double kArrivalAngleTolerance = engine::tolerance::kArrivalAngle;  // radians (0.1 deg)
// Searches a phase may make after its script failed (the world changed under a way found: another
// robot parked in it, say), and for each search command.
constexpr int kSearchesAfterScript = 4;
constexpr int kSearchesForCommands = 16;

std::uint64_t mixed(std::uint64_t seed, std::uint64_t value) {
    std::uint64_t h = seed ^ (value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2));
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
}

}  // namespace

std::string_view name(Decision decision) {
    switch (decision) {
        case Decision::committed: return "committed";
        case Decision::refused: return "refused";
        case Decision::waiting: return "waiting";
    }
    return "?";
}

std::string_view name(Proposer proposer) {
    switch (proposer) {
        case Proposer::script: return "script";
        case Proposer::planner: return "planner";
        case Proposer::giving_way: return "giving_way";
        case Proposer::crew: return "crew";
    }
    return "?";
}

// The interpreter reports to one observer: where both the caller's and a trace listen, to both.
class BothObservers final : public Observer {
public:
    BothObservers(Observer* first, Observer* second) : first_(first), second_(second) {}
    Observer* single() { return first_ && second_ ? this : first_ ? first_ : second_; }
    void committed(const Proposal& p) override {
        each([&](Observer& o) { o.committed(p); });
    }
    void refused(const Proposal& p, const engine::StepVerdict& v) override {
        each([&](Observer& o) { o.refused(p, v); });
    }
    void fellBack(const BoundStatement& chain, std::size_t to) override {
        each([&](Observer& o) { o.fellBack(chain, to); });
    }
    void replaced(const BoundStatement& each_, std::size_t by) override {
        each([&](Observer& o) { o.replaced(each_, by); });
    }
    void chose(const BoundStatement& which, const BoundModule& m) override {
        each([&](Observer& o) { o.chose(which, m); });
    }
    void finished(const Finished& f) override {
        each([&](Observer& o) { o.finished(f); });
    }

private:
    template <class F>
    void each(F&& tell) {
        if (first_) tell(*first_);
        if (second_) tell(*second_);
    }
    Observer* first_;
    Observer* second_;
};

std::string BehaviourRun::movedBy() const {
    if (committed == 0) return "";
    if (planned == 0) return "script";
    return planned == committed ? "planner" : "script and planner";
}

// Runs one phase of a behaviour, one action at a time: the script's steps, and where the script
// fails (or asks with a search command), the planner's.
struct PhaseDriver : SearchProvider {
    engine::CollisionWorld& world;
    engine::RobotId robot;
    Situation situation;
    std::vector<double> goals;
    const RunOptions& options;
    detail::RestingRule resting;
    ExecutionObserver* trace;
    BothObservers observers;  // before the interpreter, which keeps a pointer to it
    Interpreter interpreter;
    std::optional<Proposal> pending;  // a proposal waiting for another robot or a zone
    bool pendingPlanned = false;
    // The wait under way, if any (run.waits.back() while open): from the first try of a held step
    // until it is committed, or until the behaviour is told it is blocked (the limit was reached,
    // or the step now meets something that will not move).
    std::optional<engine::MotionStep> waitingToTake;  // the held step, while a wait is open
    double waitedThisWait = 0.0;
    // Whom a wait of this phase gave up on: the phase does not wait for them again, and the
    // behaviour hears at once that they block. So `wait_limit` bounds all the waiting for one robot
    // or zone in a phase, however many fallback steps the behaviour commits and tries again
    // between (a script that raises the hook a step and waits again must not restart the clock).
    std::vector<std::string> gaveUpOn;
    // Who holds the pending step back, when it is another robot.
    std::optional<engine::RobotId> heldBy;
    std::uint64_t heldByChanges = 0;  // its bodyChanges when it last held the step back
    // Whose step under way the pending step waits for (ExecutionHooks::crossing).
    std::optional<engine::RobotId> waitsForStepOf;
    // Giving way: the way from the phase's start to here as a stack of the steps that made it
    // (steps taken back while giving way are popped from it, not pushed), so that each yield backs
    // off further along the way the robot came, never forward again.
    std::vector<engine::MotionStep> wayHere;
    bool yielding = false;
    // Those it gave way to in this phase until it had no more steps to take back: it does not
    // give way to them again in this phase.
    std::vector<std::string> backedOffInVainFor;
    bool searchAgain = false;  // it gave way while following the planner's way
    BehaviourRun run;
    double start;
    std::uint64_t seed;
    double now;  // the time of the action in progress (for what a trace hears from inside it)

    // After the script failed: the planner's way, followed step by step.
    bool following = false;
    std::string scriptReason;
    Reason scriptWhy;  // why the script failed
    std::vector<engine::MotionStep> way;
    std::size_t nextOnWay = 0;
    int searchesAfterScript = 0;
    // For search commands: the way last found, and where the robot is expected to be on it.
    std::vector<engine::MotionStep> commandWay;
    std::size_t nextOnCommandWay = 0;
    std::vector<double> expected;
    int searchesForCommands = 0;
    // Where a search command last found no way: a search after the script fails from there
    // would ask the same question again.
    std::vector<double> failedSearchAt;

    PhaseDriver(engine::CollisionWorld& w, engine::RobotId r, const Program& program, std::span<const double> g, Situation s,
                std::vector<Eigen::Vector3d> restingPoints, const RunOptions& o, double startTime, std::uint64_t phaseSeed)
        : world(w), robot(r), situation(s), goals(g.begin(), g.end()), options(o),
          resting(w.model(r), w.placement(r), w.configuration(r), std::move(restingPoints), o.restingReach), trace(o.trace),
          observers(o.observer, o.trace), interpreter(program, g, s, o.budget, observers.single(), o.planner.enabled() ? this : nullptr),
          start(startTime), seed(phaseSeed), now(startTime) {}
    PhaseDriver(const PhaseDriver&) = delete;
    PhaseDriver& operator=(const PhaseDriver&) = delete;

    Eigen::Vector3d tool() const { return world.framePoses(robot)[engine::RobotModel::toolFrame].translation(); }

    // Where the planner goes: the phase's goal; a transport stops clear above it for the crew.
    std::vector<double> searchGoal() const {
        std::vector<double> g = goals;
        if (situation.phase == Phase::transport && resting.lifter()) {
            const auto [p, up] = *resting.lifter();
            const engine::ParameterSpec& spec = world.model(robot).parameter(p);
            if (std::isfinite(g[p])) g[p] = std::clamp(g[p] + up * options.transportClearance, spec.minimum, spec.maximum);
        }
        return g;
    }

    PlanOutcome search(bool forCommand) {
        const int turn = searchesAfterScript + searchesForCommands;
        PlanRequest request{searchGoal(), resting.points(), options.restingReach, mixed(seed, static_cast<std::uint64_t>(turn)), options.sectors};
        const auto began = std::chrono::steady_clock::now();
        PlanOutcome outcome = planMotion(world, robot, request, options.planner);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - began;
        run.searches.push_back(
            {outcome.solved, forCommand, outcome.checks, outcome.states, outcome.steps.size(), outcome.describe(options.planner), took.count()});
        if (trace) trace->searched(run.searches.back(), now);
        return outcome;
    }

    // After the script has failed: a way from here, or false when the planner found none (its
    // sentence is then added to the script's).
    bool searchAfterScript() {
        if (searchesAfterScript >= kSearchesAfterScript) return false;
        ++searchesAfterScript;
        PlanOutcome outcome = search(false);
        if (!outcome.solved) return false;
        following = true;
        way = std::move(outcome.steps);
        nextOnWay = 0;
        return true;
    }

    void endWait(double time, bool gaveUp) {
        if (!waitingToTake) return;
        run.waits.back().end = time;
        run.waits.back().gaveUp = gaveUp;
        if (gaveUp) gaveUpOn.push_back(run.waits.back().forWhom);
        if (trace) trace->waitEnded(run.waits.back());
        waitingToTake.reset();
        waitedThisWait = 0.0;
    }

    bool finish(bool success, std::string reason, double time, const Reason& why = {}) {
        endWait(time, !success);
        run.success = success;
        run.reason = std::move(reason);
        run.cause = success ? Cause::none : why.cause();
        if (!success) run.why = why;
        run.duration = time - start;
        return false;
    }

    Answer searchStep(std::span<const double> configuration) override {
        const std::vector<double> target = searchGoal();
        bool atGoal = true;
        for (std::size_t p = 0; p < configuration.size(); ++p)
            if (std::isfinite(target[p]) && std::abs(configuration[p] - target[p]) > engine::tolerance::kAtTarget) atGoal = false;
        if (atGoal) return {Answer::Kind::done, {}, {}};
        const bool onWay = nextOnCommandWay < commandWay.size() && expected.size() == configuration.size() &&
            std::equal(expected.begin(), expected.end(), configuration.begin(),
                       [](double a, double b) { return std::abs(a - b) < engine::tolerance::kSame; });
        if (!onWay) {
            if (searchesForCommands >= kSearchesForCommands)
                return {Answer::Kind::cannot, {}, fmt::format("the planner has searched {} times in this phase already", searchesForCommands)};
            ++searchesForCommands;
            PlanOutcome outcome = search(true);
            if (!outcome.solved) {
                failedSearchAt.assign(configuration.begin(), configuration.end());
                return {Answer::Kind::cannot, {}, outcome.describe(options.planner)};
            }
            commandWay = std::move(outcome.steps);
            nextOnCommandWay = 0;
            if (commandWay.empty()) return {Answer::Kind::done, {}, {}};
        }
        const engine::MotionStep step = commandWay[nextOnCommandWay++];
        expected.resize(configuration.size());
        engine::applyStep(world.model(robot), configuration, step, expected);
        return {Answer::Kind::step, step, {}};
    }

    // One action: propose (or re-try a waiting proposal), test, commit or refuse or wait.
    // Returns false once the behaviour has finished (run.success says how).
    // The next step back along the way the robot came in this phase, if there is one.
    std::optional<engine::MotionStep> stepBack() const {
        if (wayHere.empty()) return std::nullopt;
        engine::MotionStep back = wayHere.back();
        back.direction = -back.direction;
        return back;
    }

    bool startYield(const std::string& other, double time) {
        if (yielding) return true;
        if (!stepBack()) return false;
        // Backing off did not let that one through before: it is the other's turn to give way
        // (else the two would meet, back off and meet again until the step budget ran out).
        if (std::find(backedOffInVainFor.begin(), backedOffInVainFor.end(), other) != backedOffInVainFor.end()) return false;
        endWait(time, false);
        // The held step is dropped: afterwards the script starts again from where the robot
        // ends up (Interpreter::displaced), and the planner's way is searched again.
        pending.reset();
        heldBy.reset();
        waitsForStepOf.reset();
        yielding = true;
        run.yields.push_back(Yield{time, time, other, 0, {}});
        if (trace) trace->yieldStarted(run.yields.back());
        return true;
    }

    void stopYield(double time, std::string why) {
        if (!yielding) return;
        yielding = false;
        run.yields.back().end = time;
        run.yields.back().why = std::move(why);
        if (trace) trace->yieldEnded(run.yields.back());
        // Where the robot now is came from no proposal of the script's; a planner's way no longer
        // starts here.
        interpreter.displaced();
        if (following) {
            following = false;
            searchAgain = true;
        }
    }

    // Tells the trace what became of a proposed robot step.
    void decided(Decision decision, Proposer by, const engine::MotionStep& step, const BoundCommand* command, double time,
                 const engine::StepVerdict* verdict = nullptr, std::string_view waitingFor = {}, double duration = 0.0) const {
        if (!trace) return;
        StepDecision d;
        d.phase = situation.phase;
        d.time = time;
        d.by = by;
        d.step = &step;
        d.command = command;
        d.decision = decision;
        d.verdict = verdict;
        d.waitingFor = waitingFor;
        d.duration = duration;
        if (decision == Decision::committed) d.configuration = world.configuration(robot);
        trace->decided(d);
    }

    // One step back while giving way.
    void yieldStep(double& time, std::vector<CommittedStep>& trajectory, const ExecutionHooks& hooks) {
        const std::optional<engine::MotionStep> back = stepBack();
        if (!back) {
            backedOffInVainFor.push_back(run.yields.back().toWhom);
            stopYield(time, "it had no more steps of its own to take back");
            return;
        }
        const engine::RobotModel& model = world.model(robot);
        engine::StepVerdict verdict = world.checkStep(robot, *back, engine::ContactPolicy{false});
        if (!verdict.valid()) {
            decided(Decision::refused, Proposer::giving_way, *back, nullptr, time, &verdict);
            stopYield(time, fmt::format("its way back was blocked: {}", engine::describe(model, *back, verdict)));
            return;
        }
        if (hooks.crossing)
            if (const auto other = hooks.crossing([&] { return world.sweptVolume(robot, *back); }, time)) {
                decided(Decision::waiting, Proposer::giving_way, *back, nullptr, time, nullptr, world.robotName(other->robot));
                run.waited += other->until - time;
                time = other->until;  // the other's step first; then this one is tried again
                return;
            }
        const double began = time;
        CommittedStep committed = commit(*back, verdict, false, time);
        decided(Decision::committed, Proposer::giving_way, *back, nullptr, began, nullptr, {}, committed.duration);
        ++run.yields.back().stepsBack;
        wayHere.pop_back();
        trajectory.push_back(std::move(committed));
        if (hooks.committed) hooks.committed(trajectory.back());
    }

    // Moves the robot over a step its verdict allowed, and advances time by the step's duration:
    // the committed step, for the caller to record once its own bookkeeping is done.
    CommittedStep commit(const engine::MotionStep& step, const engine::StepVerdict& verdict, bool restingStep, double& time) {
        CommittedStep committed;
        committed.step = step;
        committed.from.assign(world.configuration(robot).begin(), world.configuration(robot).end());
        committed.start = time;
        committed.duration = engine::stepDuration(world.model(robot), step);
        committed.resting = restingStep;
        committed.phase = situation.phase;
        time += committed.duration;
        world.setConfiguration(robot, verdict.values);
        ++run.committed;
        return committed;
    }

    bool step(double& time, std::vector<CommittedStep>& trajectory, const ExecutionHooks& hooks) {
        now = time;
        if (yielding) {
            yieldStep(time, trajectory, hooks);
            return true;
        }
        if (searchAgain) {
            searchAgain = false;
            if (searchAfterScript()) return true;
            return finish(false, fmt::format("{}; then, after giving way, {}", scriptReason, run.searches.back().summary), time, scriptWhy);
        }
        Proposal proposal;
        bool planned = false;
        if (pending) {
            proposal = *pending;
            planned = pendingPlanned;
        } else if (following) {
            if (nextOnWay >= way.size()) return finish(true, {}, time);
            proposal = Proposal{way[nextOnWay], nullptr};
            planned = true;
        } else {
            auto next = interpreter.next(world.configuration(robot));
            if (auto* finished = std::get_if<Finished>(&next)) {
                if (finished->success || !options.planner.enabled()) return finish(finished->success, finished->reason, time, finished->why);
                // The script is stuck: the planner searches from where it stopped.
                scriptReason = finished->reason;
                scriptWhy = finished->why;
                const auto here = world.configuration(robot);
                if (std::equal(here.begin(), here.end(), failedSearchAt.begin(), failedSearchAt.end()))
                    return finish(false, scriptReason, time, scriptWhy);
                if (searchAfterScript()) return true;
                return finish(false, fmt::format("{}; then {}", scriptReason, run.searches.back().summary), time, scriptWhy);
            }
            proposal = std::get<Proposal>(next);
            planned = proposal.command && proposal.command->kind == Command::Kind::search;
        }
        const engine::RobotModel& model = world.model(robot);
        // A step held back by a robot that has not moved since is held back still: it waits on
        // without a sweep. (Anything else that moved meanwhile could only block it sooner.)
        if (pending && heldBy && waitedThisWait + hooks.waitQuantum <= hooks.waitLimit && world.bodyChanges(*heldBy) == heldByChanges) {
            waitedThisWait += hooks.waitQuantum;
            run.waited += hooks.waitQuantum;
            time += hooks.waitQuantum;
            return true;
        }
        const bool restingStep = resting.allowsStep(proposal.step.parameter, tool());
        engine::StepVerdict verdict = world.checkStep(robot, proposal.step, engine::ContactPolicy{restingStep});
        if (verdict.valid() && !options.sectors.empty()) {
            if (const SlewSector* sector = sectorEntered(options.sectors, world, robot, verdict.values, world.load(robot) != nullptr)) {
                // Refused as a step into the site is: no waiting, the behaviour is told.
                verdict.outcome = engine::StepOutcome::contact;
                verdict.fraction = 1.0;
                verdict.movingBody = world.load(robot) ? "its load" : "its jib";
                verdict.obstacle = sector->name;
                verdict.hitKind = engine::HitKind::site;  // never waited for: it does not move
            }
        }
        // Free where the others stand, but another robot's step under way may pass where it goes.
        std::optional<StepInProgress> crossed;
        if (verdict.valid() && hooks.crossing) {
            crossed = hooks.crossing([&] { return world.sweptVolume(robot, proposal.step); }, time);
            if (crossed) {
                verdict.outcome = engine::StepOutcome::contact;
                verdict.fraction = 0.0;
                verdict.movingBody = "its moving parts";
                verdict.hitKind = engine::HitKind::robot;
                verdict.hitRobot = crossed->robot;
                verdict.obstacle = fmt::format("{}'s step under way", world.robotName(crossed->robot));
            }
        }
        if (!verdict.valid()) {
            const std::string blocker = verdict.hitRobot ? world.robotName(*verdict.hitRobot) : verdict.obstacle;
            const bool givenUpOn = std::find(gaveUpOn.begin(), gaveUpOn.end(), blocker) != gaveUpOn.end();
            if (!givenUpOn && waitedThisWait < hooks.waitLimit && (crossed || (hooks.transient && hooks.transient(verdict)))) {
                if (!waitingToTake) {
                    decided(Decision::waiting, planned ? Proposer::planner : Proposer::script, proposal.step, proposal.command, time, &verdict,
                            blocker);
                    waitingToTake = proposal.step;
                    Wait wait;
                    wait.start = time;
                    wait.forWhom = blocker;
                    wait.why = crossed
                        ? fmt::format("{} would cross where {}'s step under way passes", engine::describe(model, proposal.step), blocker)
                        : engine::describe(model, proposal.step, verdict);
                    run.waits.push_back(std::move(wait));
                }
                pending = proposal;
                pendingPlanned = planned;
                // A step under way ends by itself: it holds no robot in a cycle of waits. But one
                // giving way to this robot goes on giving way while this one waits for its steps.
                heldBy = crossed ? std::nullopt : verdict.hitRobot;
                if (heldBy) heldByChanges = world.bodyChanges(*heldBy);
                waitsForStepOf = crossed ? std::optional<engine::RobotId>(crossed->robot) : std::nullopt;
                const double waitFor = crossed ? crossed->until - time : hooks.waitQuantum;
                waitedThisWait += waitFor;
                run.waited += waitFor;
                time += waitFor;
                return true;
            }
            endWait(time, waitedThisWait >= hooks.waitLimit);  // the behaviour hears of it now
            pending.reset();
            heldBy.reset();
            waitsForStepOf.reset();
            ++run.refused;
            decided(Decision::refused, planned ? Proposer::planner : Proposer::script, proposal.step, proposal.command, time, &verdict);
            if (following) {
                // The world is not what the planner saw (another robot stands in its way for
                // good): search again from here.
                following = false;
                if (searchAfterScript()) return true;
                return finish(false,
                              fmt::format("{}; then the planner's way was blocked ({}), and {}", scriptReason,
                                          engine::describe(model, proposal.step, verdict), run.searches.back().summary),
                              time, scriptWhy);
            }
            interpreter.refused(std::move(verdict));
            return true;
        }
        pending.reset();
        heldBy.reset();
        waitsForStepOf.reset();
        endWait(time, false);  // the held step goes ahead
        const double began = time;
        CommittedStep committed = commit(proposal.step, verdict, restingStep, time);
        decided(Decision::committed, planned ? Proposer::planner : Proposer::script, proposal.step, proposal.command, began, nullptr, {},
                committed.duration);
        committed.command = proposal.command;
        committed.planned = planned;
        if (restingStep) wayHere.clear();  // never back down onto where a load was lifted from or set
        else wayHere.push_back(proposal.step);
        if (planned) ++run.planned;
        if (following) ++nextOnWay;
        else interpreter.committed();
        trajectory.push_back(std::move(committed));
        if (hooks.committed) hooks.committed(trajectory.back());
        return true;
    }
};

BehaviourRun runBehaviour(engine::CollisionWorld& world, engine::RobotId robot, const Program& program, std::span<const double> goals,
                          Situation situation, std::span<const Eigen::Vector3d> restingPoints, double startTime,
                          std::vector<CommittedStep>& trajectory, const RunOptions& options) {
    PhaseDriver driver(world, robot, program, goals, situation, {restingPoints.begin(), restingPoints.end()}, options, startTime, options.planSeed);
    double time = startTime;
    const ExecutionHooks none;
    if (options.trace) options.trace->phaseStarted(situation.phase, time, world.configuration(robot));
    while (driver.step(time, trajectory, none)) {}
    if (options.trace) options.trace->phaseEnded(PhaseRun{situation.phase, driver.run, startTime, time});
    return driver.run;
}

struct PickAndPlaceExecution::ActivePhase {
    PhaseRun record;
    PhaseDriver driver;
    ActivePhase(PhaseRun r, engine::CollisionWorld& w, engine::RobotId robot, const Program& program, std::span<const double> goals, Situation s,
                std::vector<Eigen::Vector3d> resting, const RunOptions& o, double startTime, std::uint64_t seed)
        : record(std::move(r)), driver(w, robot, program, goals, s, std::move(resting), o, startTime, seed) {}
};

PickAndPlaceExecution::PickAndPlaceExecution(engine::CollisionWorld& world, engine::RobotId robot, const Program& program, PickAndPlaceTask task,
                                             double startTime, RunOptions options, ExecutionHooks hooks)
    : world_(world), robot_(robot), program_(program), task_(std::move(task)), options_(options), hooks_(std::move(hooks)), time_(startTime) {
    result_.start = startTime;
    result_.time = startTime;
    const engine::Pose pickTool = task_.pickPose * task_.holdPoint;
    if (startPhase(Phase::to_pickup, pickTool, {pickTool.translation()})) stage_ = Stage::to_pickup;
}

PickAndPlaceExecution::~PickAndPlaceExecution() = default;

void PickAndPlaceExecution::fail(std::string reason, TaskFailure failure) {
    result_.success = false;
    result_.failure = failure;
    result_.reason = fmt::format("{}: {}", task_.component, reason);
    result_.time = time_;
    phase_.reset();
    stage_ = Stage::done;
}

bool PickAndPlaceExecution::startPhase(Phase p, const engine::Pose& toolTarget, std::vector<Eigen::Vector3d> resting) {
    const engine::RobotModel& model = world_.model(robot_);
    const engine::GoalSolution goal = engine::solveGoal(model, world_.placement(robot_), world_.configuration(robot_), toolTarget);
    if (!goal.reachable()) {
        PhaseRun record;
        record.phase = p;
        record.start = record.end = time_;
        record.run.success = false;
        record.run.reason = fmt::format("the {} target is out of reach: the tool can come no nearer than {:.3f} m", name(p), goal.positionError);
        result_.phases.push_back(record);
        if (options_.trace) options_.trace->phaseEnded(record);
        fail(fmt::format("{}: {}", name(p), record.run.reason), TaskFailure::out_of_reach);
        return false;
    }
    if (options_.trace) options_.trace->phaseStarted(p, time_, world_.configuration(robot_));
    const Situation situation{p, world_.load(robot_) != nullptr};
    phase_ = std::make_unique<ActivePhase>(PhaseRun{p, {}, time_, time_}, world_, robot_, program_, goal.values, situation, std::move(resting),
                                           options_, time_, mixed(options_.planSeed, static_cast<std::uint64_t>(p)));
    return true;
}

std::optional<engine::RobotId> PickAndPlaceExecution::heldBy() const {
    if (!phase_ || phase_->driver.yielding) return std::nullopt;
    return phase_->driver.heldBy;
}

std::optional<engine::RobotId> PickAndPlaceExecution::waitsFor() const {
    if (!phase_ || phase_->driver.yielding) return std::nullopt;
    return phase_->driver.heldBy ? phase_->driver.heldBy : phase_->driver.waitsForStepOf;
}

bool PickAndPlaceExecution::yieldTo(const std::string& other) { return phase_ && phase_->driver.startYield(other, time_); }

bool PickAndPlaceExecution::yielding() const { return phase_ && phase_->driver.yielding; }

void PickAndPlaceExecution::endYield(const std::string& why) {
    if (phase_) phase_->driver.stopYield(time_, why);
}

void PickAndPlaceExecution::stepPhase() {
    if (phase_->driver.step(time_, result_.trajectory, hooks_)) return;
    PhaseRun record = phase_->record;
    record.run = phase_->driver.run;
    record.end = time_;
    result_.waited += record.run.waited;
    result_.phases.push_back(record);
    if (options_.trace) options_.trace->phaseEnded(record);
    const std::string reason = record.run.reason;
    const Phase p = record.phase;
    phase_.reset();
    if (!record.run.success) {
        const char* what = p == Phase::to_pickup ? "to the pick-up"
            : p == Phase::transport              ? "transport"
            : p == Phase::placing                ? "placing"
                                                 : "return";
        fail(fmt::format("{}: {}", what, reason), record.run.cause == Cause::over_capacity ? TaskFailure::over_capacity : TaskFailure::no_motion);
        return;
    }
    next();
}

void PickAndPlaceExecution::next() {
    const engine::RobotModel& model = world_.model(robot_);
    (void)model;
    auto tool = [&]() { return world_.framePoses(robot_)[engine::RobotModel::toolFrame]; };
    switch (stage_) {
        case Stage::to_pickup: {
            // A script may end without getting there: the crew connects the load only at the pick-up.
            const double off = (tool().translation() - (task_.pickPose * task_.holdPoint).translation()).norm();
            if (off > kArrivalTolerance) {
                fail(
                    fmt::format("to the pick-up: {}: the script ended with the tool {:.3f} m from the pick-up; the crew can connect "
                                "the load only there",
                                program_.file, off));
                return;
            }
            stage_ = Stage::connect;
            return;
        }
        case Stage::connect: {
            // The crew connects the component where it is: T_O is what it is now, so nothing jumps.
            if (options_.trace) options_.trace->crewWorked("connect", time_, time_ + task_.connectTime);
            time_ += task_.connectTime;
            if (task_.standing) {
                world_.removeObstacle(*task_.standing);
                task_.standing.reset();
            }
            engine::CarriedLoad load{task_.component, task_.pieces, tool().inverse(Eigen::Isometry) * task_.pickPose, task_.mass + task_.riggingMass};
            world_.attachLoad(robot_, load);
            if (hooks_.attached) hooks_.attached(time_);
            // Transport: above the placement with the load as it hangs now; it lifts the load off
            // at the pick-up and may set it down (a forklift's pallet).
            const engine::Pose pickTool = task_.pickPose * task_.holdPoint;
            const engine::Pose placeTool = task_.placePose * load.toolToObject.inverse(Eigen::Isometry);
            if (startPhase(Phase::transport, placeTool, {pickTool.translation(), placeTool.translation()})) stage_ = Stage::transport;
            return;
        }
        case Stage::transport: {
            // The crew turns the hanging load about the hook to its final orientation, a step at a
            // time, each turn swept like any other motion.
            // The turn is about the hook, in the tool's frame: an off-centre load swings about the
            // hook with it, so the hook stays over the load's hold point and the placement's goal
            // is where transport took the hook.
            const Eigen::Matrix3d wanted = tool().linear().transpose() * task_.placePose.linear();
            const Eigen::Matrix3d turn = wanted * world_.load(robot_)->toolToObject.linear().transpose();
            if ((turn.col(2) - Eigen::Vector3d::UnitZ()).norm() > engine::tolerance::kSameDirection) {
                fail("the crew can only turn a hanging load about the hook's vertical axis, and its placement needs it tilted");
                return;
            }
            turnAngle_ = std::atan2(turn(1, 0), turn(0, 0));
            turnSteps_ = std::max(0, static_cast<int>(std::ceil(std::abs(turnAngle_) / task_.crewTurnStep - engine::tolerance::kWhole)));
            turnDone_ = 0;
            turnStart_ = world_.load(robot_)->toolToObject;
            stage_ = Stage::turn;
            if (turnSteps_ == 0) {  // nothing to turn (else each turn is a step the trace hears of)
                if (options_.trace) options_.trace->crewWorked("align", time_, time_ + task_.alignTime);
                time_ += task_.alignTime;
            }
            return;
        }
        case Stage::turn: {
            // Placing: down to the placement, aided by the crew (set-down is resting contact).
            const engine::Pose placeTool = task_.placePose * world_.load(robot_)->toolToObject.inverse(Eigen::Isometry);
            if (startPhase(Phase::placing, placeTool, {placeTool.translation()})) stage_ = Stage::placing;
            return;
        }
        case Stage::placing: {
            result_.finalPose = *world_.loadPose(robot_);
            result_.positionError = (result_.finalPose.translation() - task_.placePose.translation()).norm();
            result_.angleError = Eigen::AngleAxisd(result_.finalPose.linear().transpose() * task_.placePose.linear()).angle();
            // A script may end short of the placement: a component is set down only there.
            if (result_.positionError > kArrivalTolerance || result_.angleError > kArrivalAngleTolerance) {
                fail(
                    fmt::format("placing: {}: the script ended with the load {:.3f} m and {:.2f} deg from its placement; it is set "
                                "down only there",
                                program_.file, result_.positionError, result_.angleError / units::degree));
                return;
            }
            stage_ = Stage::disconnect;
            return;
        }
        case Stage::disconnect: {
            // The crew disconnects it; from now on it stands where it was set down.
            if (options_.trace) options_.trace->crewWorked("disconnect", time_, time_ + task_.disconnectTime);
            time_ += task_.disconnectTime;
            world_.detachLoad(robot_);
            engine::ObstacleSpec placed;
            placed.name = task_.component;
            placed.kind = engine::ObstacleKind::component;
            placed.pieces = task_.pieces;
            placed.pose = result_.finalPose;
            double volume = 0.0;
            for (const auto& piece : task_.pieces) volume += engine::volume(piece.shape);
            placed.density = volume > 0.0 ? task_.mass / volume : 0.0;
            result_.placed = world_.addObstacle(placed);
            if (hooks_.released) hooks_.released(time_);
            const engine::Pose placeTool = task_.placePose * task_.holdPoint;
            if (task_.returnTool) {
                if (startPhase(Phase::returning, *task_.returnTool, {placeTool.translation()})) stage_ = Stage::returning;
                return;
            }
            stage_ = Stage::done;
            result_.time = time_;
            return;
        }
        case Stage::returning:
            stage_ = Stage::done;
            result_.time = time_;
            return;
        case Stage::done: return;
    }
}

void PickAndPlaceExecution::advance() {
    switch (stage_) {
        case Stage::to_pickup:
        case Stage::transport:
        case Stage::placing:
        case Stage::returning:
            if (phase_) stepPhase();
            return;
        case Stage::connect:
        case Stage::disconnect: next(); return;
        case Stage::turn: {
            if (turnDone_ >= turnSteps_) {
                next();
                return;
            }
            ++turnDone_;
            const engine::Pose target = engine::Pose(Eigen::AngleAxisd(turnAngle_ * turnDone_ / turnSteps_, Eigen::Vector3d::UnitZ())) * turnStart_;
            engine::StepVerdict verdict = world_.checkLoadTurn(robot_, target, {});
            auto tell = [&](Decision decision, const engine::StepVerdict* why, std::string_view waitingFor, double duration) {
                if (!options_.trace) return;
                StepDecision d;
                d.phase = Phase::transport;
                d.time = time_;
                d.by = Proposer::crew;
                d.turn = turnAngle_ / turnSteps_;
                d.decision = decision;
                d.verdict = why;
                d.waitingFor = waitingFor;
                d.duration = duration;
                if (decision == Decision::committed) d.configuration = world_.configuration(robot_);
                options_.trace->decided(d);
            };
            if (!verdict.valid()) {
                tell(Decision::refused, &verdict, {}, 0.0);
                fail(fmt::format("the crew cannot turn it to its placement orientation here: {} would hit '{}'", verdict.movingBody,
                                 verdict.obstacle));
                return;
            }
            if (hooks_.crossing)
                if (const auto other = hooks_.crossing([&] { return world_.loadTurnVolume(robot_, target); }, time_)) {
                    tell(Decision::waiting, nullptr, world_.robotName(other->robot), 0.0);
                    --turnDone_;  // tried again once the other's step has ended
                    result_.waited += other->until - time_;
                    time_ = other->until;
                    return;
                }
            CommittedStep step;
            step.kind = CommittedStep::Kind::load_turn;
            step.from.assign(world_.configuration(robot_).begin(), world_.configuration(robot_).end());
            step.start = time_;
            step.duration = task_.alignTime / turnSteps_;
            step.phase = Phase::transport;
            step.turnFrom = world_.load(robot_)->toolToObject;
            step.turnTo = target;
            world_.setLoadOffset(robot_, target);
            tell(Decision::committed, nullptr, {}, step.duration);
            time_ += step.duration;
            result_.trajectory.push_back(step);
            if (hooks_.committed) hooks_.committed(result_.trajectory.back());
            return;
        }
        case Stage::done: return;
    }
}

TaskRun runPickAndPlace(engine::CollisionWorld& world, engine::RobotId robot, const Program& program, const PickAndPlaceTask& task, double startTime,
                        const RunOptions& options) {
    PickAndPlaceExecution execution(world, robot, program, task, startTime, options);
    while (!execution.finished()) execution.advance();
    return execution.result();
}

engine::AuditTrack auditTrack(const engine::CollisionWorld& world, engine::RobotId robot, const TaskRun& run, const PickAndPlaceTask& task) {
    engine::AuditTrack track{world.robotName(robot), nullptr, world.placement(robot), {}, {}};
    // The model is shared; the track keeps it alive on its own.
    struct NoDelete {
        void operator()(const engine::RobotModel*) const {}
    };
    track.model = std::shared_ptr<const engine::RobotModel>(&world.model(robot), NoDelete{});
    bool carrying = false;
    engine::Pose offset = engine::Pose::Identity();
    for (const CommittedStep& s : run.trajectory) {
        // The load is carried from the end of the to-pickup phase until the placing phase ends.
        const bool loaded = s.phase == Phase::transport || s.phase == Phase::placing;
        engine::AuditedStep a;
        a.from = s.from;
        a.step = s.step;
        a.start = s.start;
        a.duration = s.duration;
        if (loaded) {
            if (!carrying || s.kind == CommittedStep::Kind::load_turn) {
                if (s.kind == CommittedStep::Kind::load_turn) offset = s.turnTo;
                else if (!carrying) {
                    std::vector<engine::Pose> frames(world.model(robot).frames().size());
                    engine::computeFramePoses(world.model(robot), world.placement(robot), s.from, frames);
                    offset = frames[world.model(robot).load()->frame].inverse(Eigen::Isometry) * task.pickPose;
                }
                track.loads.push_back(engine::CarriedLoad{task.component, task.pieces, offset, task.mass + task.riggingMass});
            }
            carrying = true;
            a.load = static_cast<int>(track.loads.size()) - 1;
        }
        if (s.kind == CommittedStep::Kind::load_turn) {
            a.kind = engine::AuditedStep::Kind::load_turn;
            a.turnFrom = s.turnFrom;
            a.turnTo = s.turnTo;
            a.load = static_cast<int>(track.loads.size()) - 1;
        }
        track.steps.push_back(std::move(a));
    }
    return track;
}

}  // namespace rubicon::behaviours
