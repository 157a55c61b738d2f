#include "rubicon/behaviours/interpreter.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace rubicon::behaviours {

namespace {
constexpr double kDone = 1e-9;  // a command is at its target within this (metres or radians)

void mix(std::uint64_t& h, std::uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
}
}  // namespace

std::string Interpreter::Note::describe(const engine::RobotModel& model) const {
    if (verdict && step) return engine::describe(model, *step, *verdict);
    return text.empty() ? std::string("blocked") : text;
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

Interpreter::Interpreter(const Program& program, std::span<const double> goals, Situation situation, Budget budget,
                         Observer* observer, SearchProvider* search)
    : program_(program), model_(*program.robot), situation_(situation), budget_(budget), observer_(observer), search_(search) {
    const ProgramSlots& s = program.slots;
    slots_.assign(s.size(), 0.0);
    for (std::size_t p = 0; p < model_.parameterCount(); ++p) {
        slots_[s.goal(p)] = p < goals.size() ? goals[p] : std::numeric_limits<double>::quiet_NaN();
        slots_[s.minimum(p)] = model_.parameter(p).minimum;
        slots_[s.maximum(p)] = model_.parameter(p).maximum;
    }
    stack_.push_back(Frame{Frame::Kind::sequence, &program.statements, nullptr, 0, false, {}});
}

void Interpreter::displaced() {
    visited_.clear();
    stack_.clear();
    finished_.reset();
    pending_.reset();
    stack_.push_back(Frame{Frame::Kind::sequence, &program_.statements, nullptr, 0, false, {}});
}

std::string Interpreter::where(const BoundStatement& s) const {
    return fmt::format("{}:{}", program_.file, s.where.line);
}

double Interpreter::evaluate(const engine::Expression& e) { return e.evaluate(slots_); }

void Interpreter::refreshRelativeGoals(std::uint32_t mask) {
    if (mask == 0) return;
    const std::span<const double> now(slots_.data(), model_.parameterCount());
    const std::span<const double> goals(slots_.data() + program_.slots.goal(0), model_.parameterCount());
    for (std::size_t p = 0; p < model_.parameterCount(); ++p)
        if ((mask >> p) & 1u) slots_[program_.slots.relativeGoal(p)] = engine::relativeGoal(model_, now, goals, p);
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

void Interpreter::finishTop(bool success, std::string reason, Cause cause) {
    stack_.pop_back();
    for (;;) {
        if (stack_.empty()) {
            finished_ = Finished{success, std::move(reason), success ? Cause::none : cause};
            if (observer_) observer_->finished(*finished_);
            return;
        }
        Frame& parent = stack_.back();
        switch (parent.kind) {
            case Frame::Kind::sequence:
                if (success) {
                    ++parent.index;
                    return;
                }
                stack_.pop_back();  // a statement that fails fails its sequence
                continue;
            case Frame::Kind::each:
                if (success) {
                    stack_.pop_back();
                    continue;
                }
                // Only on failure is the active member replaced, for good, by the next.
                parent.notes.push_back(Note{std::move(reason), {}, {}, cause});
                reason.clear();
                ++parent.index;
                parent.entered = false;
                if (observer_ && parent.index < parent.statement->members.size()) observer_->replaced(*parent.statement, parent.index);
                return;
            case Frame::Kind::which:
                stack_.pop_back();
                continue;
            case Frame::Kind::chain:
                stack_.pop_back();  // cannot happen: a chain holds no frames above it
                continue;
        }
    }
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
        if (std::abs(rate) < 1e-15)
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
    for (std::size_t i = 0; i < model_.parameterCount(); ++i)
        mix(h, static_cast<std::uint64_t>(std::llround(slots_[i] * 1e9)));
    for (std::size_t i = 5 * program_.slots.parameters; i < slots_.size(); ++i)
        mix(h, static_cast<std::uint64_t>(std::llround(slots_[i] * 1e9)));
    for (const Frame& f : stack_) {
        mix(h, static_cast<std::uint64_t>(f.kind));
        mix(h, reinterpret_cast<std::uintptr_t>(f.statement ? static_cast<const void*>(f.statement) : f.list));
        mix(h, f.index * 2 + (f.entered ? 1 : 0));
    }
    return h;
}

std::variant<Proposal, Finished> Interpreter::next(std::span<const double> configuration) {
    if (finished_) return *finished_;
    for (std::size_t i = 0; i < model_.parameterCount(); ++i) slots_[i] = configuration[i];

    auto failAt = [&](std::string reason, Cause cause) {
        finished_ = Finished{false, std::move(reason), cause};
        if (observer_) observer_->finished(*finished_);
        return *finished_;
    };
    const BoundStatement* current = stack_.empty() ? nullptr : stack_.back().statement;
    const std::string at = current ? where(*current) : program_.file;
    if (pending_) {  // the caller did not say what became of the last proposal
        return failAt(fmt::format("{}: internal error: a proposal was neither committed nor refused", at), Cause::internal);
    }
    if (checkLivelock_) {
        checkLivelock_ = false;
        if (!visited_.insert(stateHash()).second)
            return failAt(fmt::format("{}: livelock: the behaviour came back to a configuration it had been in, at the "
                                      "same place in the script, without getting any nearer its goal",
                                      at),
                          Cause::livelock);
    }
    if (committed_ >= budget_.committedSteps)
        return failAt(fmt::format("{}: step budget exhausted: {} steps committed without finishing", at, committed_), Cause::budget);
    if (proposals_ >= budget_.proposals)
        return failAt(fmt::format("{}: step budget exhausted: {} steps proposed without finishing", at, proposals_), Cause::budget);

    for (;;) {
        if (finished_) return *finished_;
        if (stack_.empty()) return failAt("internal error: empty interpreter stack", Cause::internal);
        Frame& f = stack_.back();
        switch (f.kind) {
            case Frame::Kind::sequence: {
                if (f.index >= f.list->size()) {
                    finishTop(true, {});
                    continue;
                }
                const BoundStatement& s = (*f.list)[f.index];
                if (s.kind == Statement::Kind::assign) {
                    refreshRelativeGoals(s.relativeGoals);
                    slots_[s.targetSlot] = evaluate(s.value);
                    ++f.index;
                    continue;
                }
                push(s);
                continue;
            }
            case Frame::Kind::chain: {
                const std::vector<BoundCommand>& commands = f.statement->commands;
                if (f.notes.size() < commands.size()) f.notes.resize(commands.size());
                if (f.index >= commands.size()) {
                    std::string reason = fmt::format("{}: chain failed: every command was blocked", where(*f.statement));
                    Cause cause = Cause::blocked;
                    for (std::size_t i = 0; i < commands.size(); ++i) {
                        reason += fmt::format("; {}: {}", commands[i].text, f.notes[i].describe(model_));
                        if (f.notes[i].verdict && f.notes[i].verdict->outcome == engine::StepOutcome::over_capacity) cause = Cause::over_capacity;
                    }
                    finishTop(false, std::move(reason), cause);
                    continue;
                }
                const BoundCommand& command = commands[f.index];
                Plan p = plan(command);
                if (p.kind == Plan::Kind::done) {
                    if (f.searching && f.index > 0) {  // its way has ended at the goal: back to the previous command
                        f.searching = false;
                        --f.index;
                        if (observer_) observer_->fellBack(*f.statement, f.index);
                        continue;
                    }
                    if (f.index == 0) {
                        finishTop(true, {});
                        continue;
                    }
                    f.notes[f.index] = Note{"nothing left to do (at its target or its limit)", {}, {}, Cause::blocked};
                    ++f.index;
                    continue;
                }
                if (p.kind == Plan::Kind::cannot) {
                    f.notes[f.index] = Note{std::move(p.why), {}, {}, Cause::blocked};
                    ++f.index;
                    continue;
                }
                pending_ = Proposal{p.step, &command};
                ++proposals_;
                return *pending_;
            }
            case Frame::Kind::each: {
                if (f.index >= f.statement->members.size()) {
                    std::string reason = fmt::format("{}: each failed: every member failed", where(*f.statement));
                    Cause cause = Cause::blocked;
                    for (std::size_t i = 0; i < f.notes.size(); ++i) {
                        reason += fmt::format("; member {}: {}", i + 1, f.notes[i].text);
                        if (f.notes[i].cause == Cause::over_capacity) cause = Cause::over_capacity;
                    }
                    finishTop(false, std::move(reason), cause);
                    continue;
                }
                f.entered = true;
                push(f.statement->members[f.index]);
                continue;
            }
            case Frame::Kind::which: {
                if (f.entered) {  // its module has finished (finishTop pops the which)
                    finishTop(true, {});
                    continue;
                }
                f.entered = true;
                const BoundStatement& which = *f.statement;
                const BoundModule* chosen = nullptr;
                for (const BoundModule& m : which.modules)
                    if (!chosen && situation_.holds(m.label)) chosen = &m;
                if (!chosen) {  // no module for this situation: nothing to do
                    finishTop(true, {});
                    continue;
                }
                if (observer_) observer_->chose(which, *chosen);
                stack_.push_back(Frame{Frame::Kind::sequence, &chosen->body, nullptr, 0, false, {}});
                continue;
            }
        }
    }
}

void Interpreter::committed() {
    if (!pending_ || stack_.empty() || stack_.back().kind != Frame::Kind::chain) return;
    ++committed_;
    if (observer_) observer_->committed(*pending_);
    const Command::Kind committedKind = pending_->command ? pending_->command->kind : Command::Kind::move_to;
    pending_.reset();
    Frame& f = stack_.back();
    // Whenever possible, try the previous command again; but a search, once it has taken a step,
    // keeps the chain until its way ends at the goal or is refused (a script retaking each step
    // would pull the robot off the way it found, and undo it).
    f.searching = committedKind == Command::Kind::search;
    if (f.index > 0 && !f.searching) {
        --f.index;
        if (observer_) observer_->fellBack(*f.statement, f.index);
    }
    // The configuration it led to, at this place in the script, seen before means the behaviour
    // goes round in a circle (docs/motion-language.md). The next call hashes it. Not a search's:
    // the planner's way is of a length it knows, and may cross itself (a vehicle backing out of
    // a bay and driving past where it stood).
    checkLivelock_ = committedKind != Command::Kind::search;
}

void Interpreter::refused(engine::StepVerdict verdict) {
    if (!pending_ || stack_.empty() || stack_.back().kind != Frame::Kind::chain) return;
    if (observer_) observer_->refused(*pending_, verdict);
    Frame& f = stack_.back();
    if (f.notes.size() < f.statement->commands.size()) f.notes.resize(f.statement->commands.size());
    f.notes[f.index] = Note{{}, pending_->step, std::move(verdict), Cause::blocked};
    pending_.reset();
    f.searching = false;
    ++f.index;
}

}  // namespace rubicon::behaviours
