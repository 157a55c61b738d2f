#include "rubicon/behaviours/interpreter.hpp"
#include "rubicon/engine/tolerances.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace rubicon::behaviours {

namespace {
constexpr double kDone = engine::tolerance::kAtTarget;  // a command is at its target within this (metres or radians)
// A step that moves its parameter by less than this (metres or radians) does not move it.
constexpr double kNoEffect = 1e-15;

void mix(std::uint64_t& h, std::uint64_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); }
}  // namespace

std::string_view name(Reason::What what) {
    switch (what) {
        case Reason::What::obstacle: return "obstacle";
        case Reason::What::robot: return "robot";
        case Reason::What::zone: return "zone";
        case Reason::What::limit: return "limit";
        case Reason::What::capacity: return "capacity";
        case Reason::What::no_way: return "no_way";
        case Reason::What::blocked: return "blocked";
        case Reason::What::livelock: return "livelock";
        case Reason::What::budget: return "budget";
        case Reason::What::internal: return "internal";
    }
    return "?";
}

Cause Reason::cause() const {
    switch (what) {
        case What::livelock: return Cause::livelock;
        case What::budget: return Cause::budget;
        case What::internal: return Cause::internal;
        case What::capacity: return Cause::over_capacity;
        case What::blocked:
            for (const Reason& part : parts)
                if (part.cause() == Cause::over_capacity) return Cause::over_capacity;
            return Cause::blocked;
        default: return Cause::blocked;
    }
}

std::string Reason::sentence() const {
    if (of == Of::command || of == Of::run) return detail.empty() ? std::string("blocked") : detail;
    const bool chain = of == Of::chain;
    std::string text =
        fmt::format("{}:{}: {}", where.path(), where.line, chain ? "chain failed: every command was blocked" : "each failed: every member failed");
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (chain) text += fmt::format("; {}: {}", parts[i].command, parts[i].sentence());
        else text += fmt::format("; member {}: {}", i + 1, parts[i].sentence());
    }
    return text;
}

Finished Finished::failed(Reason why) {
    Finished f;
    f.success = false;
    f.reason = why.sentence();
    f.cause = why.cause();
    f.why = std::move(why);
    return f;
}

std::string_view name(Phase phase) {
    switch (phase) {
        case Phase::to_pickup: return "to_pickup";
        case Phase::transport: return "transport";
        case Phase::placing: return "placing";
        case Phase::returning: return "returning";
    }
    return "?";
}

std::string_view name(Cause cause) {
    switch (cause) {
        case Cause::none: return "none";
        case Cause::blocked: return "blocked";
        case Cause::over_capacity: return "over_capacity";
        case Cause::livelock: return "livelock";
        case Cause::budget: return "budget";
        case Cause::internal: return "internal";
    }
    return "?";
}

bool Situation::holds(Label label) const {
    switch (label) {
        case Label::default_: return true;
        case Label::transport: return phase == Phase::transport;
        case Label::to_pickup: return phase == Phase::to_pickup;
        case Label::placing: return phase == Phase::placing;
        case Label::returning: return phase == Phase::returning;
        case Label::loaded: return loaded;
        case Label::empty: return !loaded;
    }
    return false;
}

Interpreter::Interpreter(const Program& program, std::span<const double> goals, Situation situation, Budget budget, Observer* observer,
                         SearchProvider* search)
    : program_(program), model_(*program.robot), situation_(situation), budget_(budget), observer_(observer), search_(search) {
    const ProgramSlots& s = program.slots;
    slots_.assign(s.size(), 0.0);
    for (std::size_t p = 0; p < model_.parameterCount(); ++p) {
        slots_[s.goal(p)] = p < goals.size() ? goals[p] : std::numeric_limits<double>::quiet_NaN();
        slots_[s.minimum(p)] = model_.parameter(p).minimum;
        slots_[s.maximum(p)] = model_.parameter(p).maximum;
    }
    stack_.push_back(Frame{Frame::Kind::sequence, &program.statements, nullptr, 0, false, {}, false});
}

void Interpreter::displaced() {
    visited_.clear();
    stack_.clear();
    finished_.reset();
    pending_.reset();
    stack_.push_back(Frame{Frame::Kind::sequence, &program_.statements, nullptr, 0, false, {}, false});
}

std::string Interpreter::where(const BoundStatement& s) const { return fmt::format("{}:{}", program_.file, s.where.line); }

double Interpreter::evaluate(const engine::Expression& e) { return e.evaluate(slots_); }

void Interpreter::refreshRelativeGoals(std::uint32_t mask) {
    if (mask == 0) return;
    const std::span<const double> now(slots_.data(), model_.parameterCount());
    const std::span<const double> goals(slots_.data() + program_.slots.goal(0), model_.parameterCount());
    for (std::size_t p = 0; p < model_.parameterCount(); ++p)
        if ((mask >> p) & 1u) slots_[program_.slots.relativeGoal(p)] = engine::relativeGoal(model_, now, goals, p);
}

Interpreter::Plan Interpreter::plan(const BoundCommand& command) {
    if (command.kind == Command::Kind::search) {
        if (!search_) return {Plan::Kind::cannot, {}, "no planner is behind this script (its agent's planner is none)"};
        const SearchProvider::Answer answer = search_->searchStep(std::span<const double>(slots_.data(), model_.parameterCount()));
        switch (answer.kind) {
            case SearchProvider::Answer::Kind::step: return {Plan::Kind::step, answer.step, {}};
            case SearchProvider::Answer::Kind::done: return {Plan::Kind::done, {}, {}};
            case SearchProvider::Answer::Kind::cannot: return {Plan::Kind::cannot, {}, answer.why};
        }
    }
    const std::size_t p = command.parameter;
    const engine::ParameterSpec& spec = model_.parameter(p);
    const double value = slots_[program_.slots.value(p)];
    refreshRelativeGoals(command.relativeGoals);
    const double argument = evaluate(command.argument);
    if (!std::isfinite(argument))
        return {Plan::Kind::cannot, {}, fmt::format("{} has no finite target here (a goal this task does not define)", command.text)};
    std::array<double, engine::kMaxParameters> to{};
    const std::span<double> after(to.data(), model_.parameterCount());
    std::span<const double> now(slots_.data(), model_.parameterCount());

    if (command.kind == Command::Kind::move_to) {
        // A target outside the limits is taken as the nearest limit.
        const double target = std::clamp(argument, spec.minimum, spec.maximum);
        const double remaining = target - value;
        if (std::abs(remaining) <= kDone) return {Plan::Kind::done, {}, {}};
        engine::MotionStep step = engine::fullStep(model_, p, +1);
        engine::applyStep(model_, now, step, after);
        const double rate = after[p] - value;  // how the parameter moves with a + step
        if (std::abs(rate) < kNoEffect)
            return {Plan::Kind::cannot, {}, fmt::format("{} does not change {} in this configuration", command.text, spec.qualifiedName())};
        step.direction = (remaining > 0) == (rate > 0) ? +1 : -1;
        step.magnitude = engine::landingMagnitude(model_, now, step, p, target);
        return {Plan::Kind::step, step, {}};
    }
    // move_dir: a direction, or an amount of the parameter's step still to go.
    if (std::abs(argument) <= (command.argumentIsAmount ? kDone : 0.0)) return {Plan::Kind::done, {}, {}};
    engine::MotionStep step = engine::fullStep(model_, p, argument > 0 ? +1 : -1);
    if (command.argumentIsAmount) step.magnitude = std::min(step.magnitude, std::abs(argument));
    // A step that would cross the parameter's limit stops on it.
    engine::applyStep(model_, now, step, after);
    if (after[p] > spec.maximum && value < spec.maximum) step.magnitude = engine::landingMagnitude(model_, now, step, p, spec.maximum);
    if (after[p] < spec.minimum && value > spec.minimum) step.magnitude = engine::landingMagnitude(model_, now, step, p, spec.minimum);
    return {Plan::Kind::step, step, {}};
}

std::uint64_t Interpreter::stateHash() const {
    std::uint64_t h = 0;
    for (std::size_t i = 0; i < model_.parameterCount(); ++i) mix(h, static_cast<std::uint64_t>(std::llround(slots_[i] * 1e9)));
    for (std::size_t i = 5 * program_.slots.parameters; i < slots_.size(); ++i) mix(h, static_cast<std::uint64_t>(std::llround(slots_[i] * 1e9)));
    for (const Frame& f : stack_) {
        mix(h, static_cast<std::uint64_t>(f.kind));
        mix(h, reinterpret_cast<std::uintptr_t>(f.statement ? static_cast<const void*>(f.statement) : f.list));
        mix(h, f.index * 2 + (f.entered ? 1 : 0));
    }
    return h;
}

Reason Interpreter::commandReason(const BoundCommand& command, Reason::What what, std::string detail) const {
    Reason r;
    r.of = Reason::Of::command;
    r.what = what;
    r.where = command.where;
    r.command = command.text;
    if (command.kind != Command::Kind::search) r.parameter = model_.parameter(command.parameter).qualifiedName();
    r.detail = std::move(detail);
    return r;
}

Reason Interpreter::refusal(const BoundCommand& command, const engine::MotionStep& step, const engine::StepVerdict& verdict) const {
    Reason::What what = Reason::What::obstacle;
    if (verdict.outcome == engine::StepOutcome::over_capacity) what = Reason::What::capacity;
    else if (verdict.outcome == engine::StepOutcome::outside_limits) what = Reason::What::limit;
    else if (verdict.hitKind == engine::HitKind::robot) what = Reason::What::robot;
    else if (verdict.hitKind == engine::HitKind::keep_out) what = Reason::What::zone;
    Reason r = commandReason(command, what, engine::describe(model_, step, verdict));
    r.blocker = verdict.obstacle;
    return r;
}

Reason Interpreter::runReason(Reason::What what, std::string detail) const {
    Reason r;
    r.of = Reason::Of::run;
    r.what = what;
    if (!stack_.empty() && stack_.back().statement) r.where = stack_.back().statement->where;
    r.detail = std::move(detail);
    return r;
}

Finished& Interpreter::finishRun(Finished finished) {
    finished_ = std::move(finished);
    if (observer_) observer_->finished(*finished_);
    return *finished_;
}

void Interpreter::push(const BoundStatement& statement) {
    Frame f;
    f.statement = &statement;
    switch (statement.kind) {
        case Statement::Kind::chain: f.kind = Frame::Kind::chain; break;
        case Statement::Kind::each: f.kind = Frame::Kind::each; break;
        case Statement::Kind::which: f.kind = Frame::Kind::which; break;
        case Statement::Kind::assign: return;  // assignments run in their sequence
    }
    stack_.push_back(std::move(f));
}

void Interpreter::ended(NodeStatus status, Reason why) {
    stack_.pop_back();
    while (!stack_.empty()) {
        Frame& parent = stack_.back();
        bool goesOn = false;
        switch (parent.kind) {
            case Frame::Kind::sequence: goesOn = sequenceChildEnded(parent, status); break;
            case Frame::Kind::each: goesOn = eachChildEnded(parent, status, std::move(why)); break;
            case Frame::Kind::which: goesOn = false; break;  // a which ends as its module did
            case Frame::Kind::chain: goesOn = false; break;  // cannot happen: a chain holds no child
        }
        if (goesOn) return;
        stack_.pop_back();
    }
    finishRun(status == NodeStatus::done ? Finished::done() : Finished::failed(std::move(why)));
}

// A sequence runs its statements in order (assignments in place); one that fails fails it.
NodeStatus Interpreter::tickSequence(Frame& f) {
    if (f.index >= f.list->size()) return NodeStatus::done;
    const BoundStatement& s = (*f.list)[f.index];
    if (s.kind == Statement::Kind::assign) {
        refreshRelativeGoals(s.relativeGoals);
        slots_[s.targetSlot] = evaluate(s.value);
        ++f.index;
        return NodeStatus::running;
    }
    push(s);
    return NodeStatus::running;
}

bool Interpreter::sequenceChildEnded(Frame& f, NodeStatus status) {
    if (status != NodeStatus::done) return false;
    ++f.index;
    return true;
}

// A chain is done when its first command is (at its target); otherwise it proposes the current
// command's step. A command that cannot go hands over to the next; after a committed step the
// previous command is tried again. Every command stopped: the chain fails.
NodeStatus Interpreter::tickChain(Frame& f, Reason& why) {
    const std::vector<BoundCommand>& commands = f.statement->commands;
    if (f.stopped.size() < commands.size()) f.stopped.resize(commands.size());
    if (f.index >= commands.size()) {
        why.of = Reason::Of::chain;
        why.what = Reason::What::blocked;
        why.where = f.statement->where;
        why.parts = std::move(f.stopped);
        return NodeStatus::failed;
    }
    const BoundCommand& command = commands[f.index];
    Plan p = plan(command);
    if (p.kind == Plan::Kind::done) {
        if (f.searching && f.index > 0) {  // its way has ended at the goal: back to the previous command
            f.searching = false;
            --f.index;
            if (observer_) observer_->fellBack(*f.statement, f.index);
            return NodeStatus::running;
        }
        if (f.index == 0) return NodeStatus::done;
        f.stopped[f.index] = commandReason(command, Reason::What::limit, "nothing left to do (at its target or its limit)");
        ++f.index;
        return NodeStatus::running;
    }
    if (p.kind == Plan::Kind::cannot) {
        f.stopped[f.index] = commandReason(command, Reason::What::no_way, std::move(p.why));
        ++f.index;
        return NodeStatus::running;
    }
    pending_ = Proposal{p.step, &command};
    ++proposals_;
    return NodeStatus::running;
}

void Interpreter::chainCommitted(Frame& f, Command::Kind kind) {
    // Whenever possible, try the previous command again; but a search, once it has taken a step,
    // keeps the chain until its way ends at the goal or is refused (a script retaking each step
    // would pull the robot off the way it found, and undo it).
    f.searching = kind == Command::Kind::search;
    if (f.index > 0 && !f.searching) {
        --f.index;
        if (observer_) observer_->fellBack(*f.statement, f.index);
    }
}

void Interpreter::chainRefused(Frame& f, engine::StepVerdict verdict) {
    if (f.stopped.size() < f.statement->commands.size()) f.stopped.resize(f.statement->commands.size());
    f.stopped[f.index] = refusal(*pending_->command, pending_->step, verdict);
    f.searching = false;
    ++f.index;
}

// An each runs its active member; only on failure is the member replaced, for good, by the
// next. Every member failed: the each fails.
NodeStatus Interpreter::tickEach(Frame& f, Reason& why) {
    if (f.index >= f.statement->members.size()) {
        why.of = Reason::Of::each;
        why.what = Reason::What::blocked;
        why.where = f.statement->where;
        why.parts = std::move(f.stopped);
        return NodeStatus::failed;
    }
    f.entered = true;
    push(f.statement->members[f.index]);
    return NodeStatus::running;
}

bool Interpreter::eachChildEnded(Frame& f, NodeStatus status, Reason why) {
    if (status == NodeStatus::done) return false;  // the each is done
    f.stopped.push_back(std::move(why));
    ++f.index;
    f.entered = false;
    if (observer_ && f.index < f.statement->members.size()) observer_->replaced(*f.statement, f.index);
    return true;
}

// A which runs the first module whose label holds in the situation (none: nothing to do), and
// ends as it does.
NodeStatus Interpreter::tickWhich(Frame& f) {
    if (f.entered) return NodeStatus::done;
    f.entered = true;
    const BoundStatement& which = *f.statement;
    const BoundModule* chosen = nullptr;
    for (const BoundModule& m : which.modules)
        if (!chosen && situation_.holds(m.label)) chosen = &m;
    if (!chosen) return NodeStatus::done;
    if (observer_) observer_->chose(which, *chosen);
    stack_.push_back(Frame{Frame::Kind::sequence, &chosen->body, nullptr, 0, false, {}, false});
    return NodeStatus::running;
}

std::variant<Proposal, Finished> Interpreter::next(std::span<const double> configuration) {
    if (finished_) return *finished_;
    for (std::size_t i = 0; i < model_.parameterCount(); ++i) slots_[i] = configuration[i];

    const BoundStatement* current = stack_.empty() ? nullptr : stack_.back().statement;
    const std::string at = current ? where(*current) : program_.file;
    if (pending_) {  // the caller did not say what became of the last proposal
        return finishRun(
            Finished::failed(runReason(Reason::What::internal, fmt::format("{}: internal error: a proposal was neither committed nor refused", at))));
    }
    if (checkLivelock_) {
        checkLivelock_ = false;
        if (!visited_.insert(stateHash()).second)
            return finishRun(Finished::failed(runReason(Reason::What::livelock,
                                                        fmt::format("{}: livelock: the behaviour came back to a configuration it had been "
                                                                    "in, at the same place in the script, without getting any nearer its goal",
                                                                    at))));
    }
    if (committed_ >= budget_.committedSteps)
        return finishRun(Finished::failed(
            runReason(Reason::What::budget, fmt::format("{}: step budget exhausted: {} steps committed without finishing", at, committed_))));
    if (proposals_ >= budget_.proposals)
        return finishRun(Finished::failed(
            runReason(Reason::What::budget, fmt::format("{}: step budget exhausted: {} steps proposed without finishing", at, proposals_))));

    for (;;) {
        if (finished_) return *finished_;
        if (stack_.empty()) return finishRun(Finished::failed(runReason(Reason::What::internal, "internal error: empty interpreter stack")));
        Frame& f = stack_.back();
        Reason why;
        NodeStatus status = NodeStatus::running;
        switch (f.kind) {
            case Frame::Kind::sequence: status = tickSequence(f); break;
            case Frame::Kind::chain: status = tickChain(f, why); break;
            case Frame::Kind::each: status = tickEach(f, why); break;
            case Frame::Kind::which: status = tickWhich(f); break;
        }
        if (pending_) return *pending_;
        if (status != NodeStatus::running) ended(status, std::move(why));
    }
}

void Interpreter::committed() {
    if (!pending_ || stack_.empty() || stack_.back().kind != Frame::Kind::chain) return;
    ++committed_;
    if (observer_) observer_->committed(*pending_);
    const Command::Kind committedKind = pending_->command ? pending_->command->kind : Command::Kind::move_to;
    pending_.reset();
    chainCommitted(stack_.back(), committedKind);
    // The configuration it led to, at this place in the script, seen before means the behaviour
    // goes round in a circle (docs/motion-language.md). The next call hashes it. Not a search's:
    // the planner's way is of a length it knows, and may cross itself (a vehicle backing out of
    // a bay and driving past where it stood).
    checkLivelock_ = committedKind != Command::Kind::search;
}

void Interpreter::refused(engine::StepVerdict verdict) {
    if (!pending_ || stack_.empty() || stack_.back().kind != Frame::Kind::chain) return;
    if (observer_) observer_->refused(*pending_, verdict);
    chainRefused(stack_.back(), std::move(verdict));
    pending_.reset();
}

}  // namespace rubicon::behaviours
