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

struct Finished {
    bool success = true;
    std::string reason;  // why it failed: names the file and line, the command, what blocked it
    Cause cause = Cause::none;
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
    Interpreter(const Program& program, std::span<const double> goals, Situation situation, Budget budget = {},
                Observer* observer = nullptr, SearchProvider* search = nullptr);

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
    // Why a command could not go: a refused step (formatted only if the chain fails), or a sentence.
    struct Note {
        std::string text;
        std::optional<engine::MotionStep> step;
        std::optional<engine::StepVerdict> verdict;
        Cause cause = Cause::blocked;  // each: why the member failed
        std::string describe(const engine::RobotModel& model) const;
    };
    struct Frame {
        enum class Kind : std::uint8_t { sequence, chain, each, which } kind = Kind::sequence;
        const std::vector<BoundStatement>* list = nullptr;  // sequence
        const BoundStatement* statement = nullptr;          // chain, each, which
        std::size_t index = 0;  // sequence: next statement; chain: current command; each: active member
        bool entered = false;   // each, which: the member or module frame is on the stack
        std::vector<Note> notes;  // chain: per command; each: per failed member
        bool searching = false;   // chain: its search command has taken a step and keeps the chain
    };
    struct Plan {
        enum class Kind : std::uint8_t { step, done, cannot } kind = Kind::done;
        engine::MotionStep step;
        std::string why;  // cannot
    };

    void push(const BoundStatement& statement);
    void finishTop(bool success, std::string reason, Cause cause = Cause::none);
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
