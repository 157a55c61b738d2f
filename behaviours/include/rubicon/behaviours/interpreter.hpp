#pragma once
// The motion-language interpreter: the "generate" half of generate and test. It proposes one
// motion step at a time from the robot's current configuration; the caller tests it and says
// whether it was committed or refused. It never touches the collision world itself.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_set>
#include <variant>
#include <vector>

#include "rubicon/behaviours/program.hpp"
#include "rubicon/engine/collision_world.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/inverse_kinematics.hpp"
#include "rubicon/engine/motion.hpp"

namespace rubicon::behaviours {

// What a behaviour is doing: the phase of its task, and whether it carries a load. `which`
// modules are chosen from these (docs/motion-language.md).
enum class Phase : std::uint8_t { to_pickup, transport, placing, returning };
std::string_view name(Phase phase);

struct Situation {
    Phase phase = Phase::transport;
    bool loaded = false;
    bool holds(Label label) const;
};

struct Budget {
    std::size_t committedSteps = 100000;  // committed steps in one run of the script
    std::size_t proposals = 1000000;      // steps proposed (committed or refused)
};

// A proposed step and the command that proposed it.
struct Proposal {
    engine::MotionStep step;
    const BoundCommand* command = nullptr;
};

// What ended a run of a script that failed, as data: the sentence (Finished::reason) is made from
// the same facts, and nothing downstream reads the sentence to decide anything.
enum class Cause : std::uint8_t {
    none,           // it succeeded
    blocked,        // every command of a chain (or every member of an each) was blocked
    over_capacity,  // ... and the load chart refused one of them
    livelock,       // it came back to where it had been, at the same place in the script
    budget,         // its step budget ran out
    internal,       // the caller broke the protocol (a proposal neither committed nor refused)
};

std::string_view name(Cause cause);  // "blocked", "over_capacity", ...

// Why a command, a statement or a run of a script could not go on, as data: what stopped it and
// where in the script. The run's Cause (and so the task's reason code) and its sentence are both
// derived from it.
struct Reason {
    enum class What : std::uint8_t {
        obstacle,  // a sweep found the step would hit the ground, the site or a component
        robot,     // ... another robot or the load it carries
        zone,      // ... a keep-out zone
        limit,     // a parameter's limit (or the command had nothing left to do: at its target or its limit)
        capacity,  // the load chart
        no_way,    // no finite target here, no effect on its parameter, or the planner found no way
        blocked,   // a chain (every command was stopped) or an each (every member failed): see `parts`
        livelock,  // the behaviour came back to where it had been
        budget,    // the step budget ran out
        internal,  // the caller broke the protocol
    };
    // What it is the reason of: one command, a chain or an each (every part stopped), or the run.
    enum class Of : std::uint8_t { command, chain, each, run };
    Of of = Of::run;
    What what = What::blocked;
    SourceLocation where;       // the command, or the statement (chain, each) or the place in the script
    std::string command;        // the command's text, for a command's reason
    std::string parameter;      // the command's parameter ("tool.theta"), if it has one
    std::string blocker;        // what it would hit: the obstacle, the robot or the zone
    std::string detail;         // a command's own sentence; the whole sentence of a livelock, budget or internal reason
    std::vector<Reason> parts;  // blocked: a chain's, one per command; an each's, one per member
    Cause cause() const;
    std::string sentence() const;
};
std::string_view name(Reason::What what);  // "obstacle", "robot", ...

// A node's status as the interpreter ticks it (the BehaviorTree.CPP idea): running while it has a
// step out or a child to run, then done or failed (with its Reason).
enum class NodeStatus : std::uint8_t { running, done, failed };

struct Finished {
    bool success = true;
    std::string reason;         // why it failed: why.sentence()
    Cause cause = Cause::none;  // why.cause()
    Reason why;                 // what failed, and where
    static Finished done() { return {}; }
    static Finished failed(Reason why);
};

// Observes what the interpreter decides; it must not change anything (a logger, a trace).
class Observer {
public:
    virtual ~Observer() = default;
    virtual void committed(const Proposal&) {}
    virtual void refused(const Proposal&, const engine::StepVerdict&) {}
    virtual void fellBack(const BoundStatement& /*chain*/, std::size_t /*toCommand*/) {}
    virtual void replaced(const BoundStatement& /*each*/, std::size_t /*byMember*/) {}
    virtual void chose(const BoundStatement& /*which*/, const BoundModule&) {}
    // The run of the script has ended: done, or failed with its cause and sentence.
    virtual void finished(const Finished&) {}
};

// What answers a script's `search` command: the planner behind it (the runner's), which may look
// at the world as the interpreter never does.
class SearchProvider {
public:
    struct Answer {
        enum class Kind : std::uint8_t { step, done, cannot } kind = Kind::done;
        engine::MotionStep step;
        std::string why;  // cannot: what the planner tried
    };
    virtual ~SearchProvider() = default;
    // The next step of a way from `configuration` to the phase's goal; done at the goal.
    virtual Answer searchStep(std::span<const double> configuration) = 0;
};

class Interpreter {
public:
    // `goals` holds goal(p) for every parameter (NaN where there is none). `search` answers the
    // script's search commands (none: they cannot move).
    Interpreter(const Program& program, std::span<const double> goals, Situation situation, Budget budget = {}, Observer* observer = nullptr,
                SearchProvider* search = nullptr);

    // From the current configuration, the next step to test, or the end of the script.
    std::variant<Proposal, Finished> next(std::span<const double> configuration);
    // The last proposal was committed (the robot is now where it led).
    void committed();
    // The last proposal was refused; the verdict says why.
    void refused(engine::StepVerdict verdict);
    // Something other than the script moved the robot (it gave way to another): the script starts
    // again from its first statement, from where the robot now is (a chain it had finished may
    // be undone: the robot may have backed off the very slew it made), and configurations seen
    // before no longer mean it goes round in a circle. Its budget goes on counting.
    void displaced();

    std::size_t committedSteps() const { return committed_; }
    std::size_t proposals() const { return proposals_; }

private:
    struct Frame {
        enum class Kind : std::uint8_t { sequence, chain, each, which } kind = Kind::sequence;
        const std::vector<BoundStatement>* list = nullptr;  // sequence
        const BoundStatement* statement = nullptr;          // chain, each, which
        std::size_t index = 0;                              // sequence: next statement; chain: current command; each: active member
        bool entered = false;                               // each, which: the member or module frame is on the stack
        std::vector<Reason> stopped;                        // chain: why each command could not go; each: why each member failed
        bool searching = false;                             // chain: its search command has taken a step and keeps the chain
    };
    struct Plan {
        enum class Kind : std::uint8_t { step, done, cannot } kind = Kind::done;
        engine::MotionStep step;
        std::string why;  // cannot
    };

    // Each kind of node's rules, in one place each: a tick (which proposes a step, pushes a
    // child, or ends the node), and what the node does when its child ends.
    NodeStatus tickSequence(Frame& f);
    NodeStatus tickChain(Frame& f, Reason& why);
    NodeStatus tickEach(Frame& f, Reason& why);
    NodeStatus tickWhich(Frame& f);
    // Whether the parent goes on (true) or ends with its child's status (false).
    bool sequenceChildEnded(Frame& f, NodeStatus status);
    bool eachChildEnded(Frame& f, NodeStatus status, Reason why);
    void chainCommitted(Frame& f, Command::Kind kind);
    void chainRefused(Frame& f, engine::StepVerdict verdict);

    void push(const BoundStatement& statement);
    // The node on top ended: its parents' rules decide, up the stack.
    void ended(NodeStatus status, Reason why = {});
    Finished& finishRun(Finished finished);
    Reason refusal(const BoundCommand& command, const engine::MotionStep& step, const engine::StepVerdict& verdict) const;
    Reason commandReason(const BoundCommand& command, Reason::What what, std::string detail) const;
    Reason runReason(Reason::What what, std::string detail) const;
    Plan plan(const BoundCommand& command);
    double evaluate(const engine::Expression& e);
    // r_goal(p) for the parameters in the mask, from the current configuration.
    void refreshRelativeGoals(std::uint32_t mask);
    std::uint64_t stateHash() const;
    std::string where(const BoundStatement& s) const;

    const Program& program_;
    const engine::RobotModel& model_;
    Situation situation_;
    Budget budget_;
    Observer* observer_;
    SearchProvider* search_;
    std::vector<double> slots_;
    std::vector<Frame> stack_;
    std::optional<Finished> finished_;
    std::optional<Proposal> pending_;
    std::unordered_set<std::uint64_t> visited_;
    std::size_t committed_ = 0;
    std::size_t proposals_ = 0;
    bool checkLivelock_ = false;
};

}  // namespace rubicon::behaviours
