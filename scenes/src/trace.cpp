// The behaviour trace (rubicon/scenes/trace.hpp, docs/trace-format.md). Lines are formatted by
// hand rather than through a JSON library: the demonstration building makes some 600,000 of them,
// and the trace must cost well under the run's own time.
#include "rubicon/scenes/trace.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"

namespace rubicon::scenes {

namespace {

using behaviours::Decision;
using behaviours::Phase;
using behaviours::Proposer;

constexpr std::size_t kFlushAt = 1 << 20;  // bytes buffered before they go to the stream

// A JSON string: quoted, with quotes, backslashes and control characters escaped (the text is
// UTF-8 already: plan names and scripts are read as such).
void appendString(std::string& out, std::string_view text) {
    out += '"';
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20) {
            fmt::format_to(std::back_inserter(out), "\\u{:04x}", u);
        } else {
            out += c;
        }
    }
    out += '"';
}

// A number as JSON has it: nine significant digits (a nanometre on a 1 km site), null if not finite.
void appendNumber(std::string& out, double value) {
    if (!std::isfinite(value)) {
        out += "null";
        return;
    }
    if (value == 0.0) value = 0.0;  // no "-0"
    fmt::format_to(std::back_inserter(out), "{:.9g}", value);
}

void appendNumbers(std::string& out, std::span<const double> values) {
    out += '[';
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) out += ',';
        appendNumber(out, values[i]);
    }
    out += ']';
}

// Builds one line: {"event":...,"key":value,...}.
class Line {
public:
    explicit Line(std::string_view event) {
        text_ = "{\"event\":";
        appendString(text_, event);
    }
    Line& str(std::string_view key, std::string_view value) {
        this->key(key);
        appendString(text_, value);
        return *this;
    }
    Line& num(std::string_view key, double value) {
        this->key(key);
        appendNumber(text_, value);
        return *this;
    }
    Line& count(std::string_view key, std::uint64_t value) {
        this->key(key);
        fmt::format_to(std::back_inserter(text_), "{}", value);
        return *this;
    }
    Line& flag(std::string_view key, bool value) {
        this->key(key);
        text_ += value ? "true" : "false";
        return *this;
    }
    Line& null(std::string_view key) {
        this->key(key);
        text_ += "null";
        return *this;
    }
    Line& numbers(std::string_view key, std::span<const double> values) {
        this->key(key);
        appendNumbers(text_, values);
        return *this;
    }
    Line& raw(std::string_view key, std::string_view json) {
        this->key(key);
        text_ += json;
        return *this;
    }
    std::string done() {
        text_ += "}\n";
        return std::move(text_);
    }

private:
    void key(std::string_view k) {
        text_ += ',';
        appendString(text_, k);
        text_ += ':';
    }
    std::string text_;
};

std::string located(const SourceLocation& where) { return fmt::format("{}:{}:{}", where.path(), where.line, where.column); }

// The chain a command belongs to, found in the program's statements.
const behaviours::BoundStatement* chainOf(const std::vector<behaviours::BoundStatement>& statements, const behaviours::BoundCommand& command) {
    for (const behaviours::BoundStatement& s : statements) {
        for (const behaviours::BoundCommand& c : s.commands)
            if (&c == &command) return &s;
        if (const auto* found = chainOf(s.members, command)) return found;
        for (const behaviours::BoundModule& m : s.modules)
            if (const auto* found = chainOf(m.body, command)) return found;
    }
    return nullptr;
}

}  // namespace

// One robot task's decisions. The interpreter's structural decisions come without a time: they
// happen within the action whose step the trace heard last.
class TraceWriter::TaskObserver final : public behaviours::ExecutionObserver {
public:
    TaskObserver(TraceWriter& writer, std::size_t task)
        : writer_(writer), task_(writer.plan_.tasks[task].id), robot_(writer.plan_.robots[writer.plan_.tasks[task].robot]) {}

    void phaseStarted(Phase phase, double time, std::span<const double> configuration) override {
        phase_ = phase;
        time_ = time;
        writer_.line(start("phase_started").num("time", time).numbers("configuration", configuration).done());
    }

    void decided(const behaviours::StepDecision& d) override {
        time_ = d.time;
        Line l = start("step");
        l.num("time", d.time).str("by", behaviours::name(d.by));
        if (d.command) l.count("command", writer_.commandId(*d.command, *robot_.behaviour));
        if (d.step) {
            const engine::ParameterSpec& spec = robot_.model->parameter(d.step->parameter);
            l.str("parameter", spec.qualifiedName()).num("direction", d.step->direction).num("magnitude", d.step->magnitude);
        } else {
            l.num("turn", d.turn);
        }
        l.str("decision", behaviours::name(d.decision));
        if (d.decision == Decision::committed) l.num("duration", d.duration).numbers("configuration", d.configuration);
        if (d.decision == Decision::waiting) l.str("for", d.waitingFor);
        if (const engine::StepVerdict* v = d.verdict) {
            l.str("outcome", engine::name(v->outcome));
            if (!v->movingBody.empty()) l.str("body", v->movingBody);
            if (!v->obstacle.empty()) l.str("hit", v->obstacle).str("hit_kind", engine::name(v->hitKind));
            if (v->outcome == engine::StepOutcome::contact || v->outcome == engine::StepOutcome::penetration) l.num("fraction", v->fraction);
            if (v->outcome == engine::StepOutcome::over_capacity) l.num("capacity_kg", v->capacity).num("radius_m", v->radius);
            if (d.step) l.str("why", engine::describe(*robot_.model, *d.step, *v));
        }
        writer_.line(l.done());
    }

    void fellBack(const behaviours::BoundStatement& chain, std::size_t toCommand) override {
        writer_.line(start("fell_back")
                         .num("time", time_)
                         .str("chain", located(chain.where))
                         .count("command", writer_.commandId(chain.commands[toCommand], *robot_.behaviour))
                         .done());
    }
    void replaced(const behaviours::BoundStatement& each, std::size_t byMember) override {
        writer_.line(start("replaced").num("time", time_).str("each", located(each.where)).count("member", byMember + 1).done());
    }
    void chose(const behaviours::BoundStatement& which, const behaviours::BoundModule& module) override {
        writer_.line(start("chose")
                         .num("time", time_)
                         .str("which", located(which.where))
                         .str("module", behaviours::name(module.label))
                         .str("module_at", located(module.where))
                         .done());
    }
    void finished(const behaviours::Finished& f) override {
        Line l = start("script_ended");
        l.num("time", time_).flag("success", f.success).str("cause", behaviours::name(f.cause));
        if (!f.success) {
            l.str("reason", f.reason).raw("stopped_by", stoppedByJson(f.why));
        }
        writer_.line(l.done());
    }

    void searched(const behaviours::PlannerAttempt& a, double time) override {
        writer_.line(start("search")
                         .num("time", time)
                         .flag("for_command", a.forCommand)
                         .flag("solved", a.solved)
                         .count("checks", a.checks)
                         .count("states", a.states)
                         .count("steps", a.steps)
                         .str("summary", a.summary)
                         .done());
    }
    void yieldStarted(const behaviours::Yield& y) override { writer_.line(start("yield_started").num("time", y.start).str("to", y.toWhom).done()); }
    void yieldEnded(const behaviours::Yield& y) override {
        writer_.line(start("yield_ended").num("time", y.end).str("to", y.toWhom).count("steps_back", y.stepsBack).str("why", y.why).done());
    }
    void waitEnded(const behaviours::Wait& w) override {
        writer_.line(
            start("wait_ended").num("time", w.end).str("for", w.forWhom).num("started", w.start).flag("gave_up", w.gaveUp).str("why", w.why).done());
    }
    void phaseEnded(const behaviours::PhaseRun& p) override {
        Line l = start("phase_ended");
        phase_ = p.phase;
        l.num("time", p.end).flag("success", p.run.success).str("moved_by", p.run.movedBy());
        l.count("committed", p.run.committed).count("refused", p.run.refused).count("planned", p.run.planned).num("waited", p.run.waited);
        if (!p.run.success) l.str("cause", behaviours::name(p.run.cause)).str("reason", p.run.reason);
        writer_.line(l.done());
    }
    void crewWorked(std::string_view activity, double start, double end) override {
        time_ = end;
        writer_.line(Line("crew").str("task", task_).str("activity", activity).num("time", start).num("end", end).done());
    }

private:
    Line start(std::string_view event) const {
        Line l(event);
        l.str("task", task_).str("phase", behaviours::name(phase_));
        return l;
    }

    TraceWriter& writer_;
    const std::string& task_;
    const RobotAgent& robot_;
    Phase phase_ = Phase::to_pickup;
    double time_ = 0.0;
};

TraceWriter::TraceWriter(std::ostream& out, const TaskPlan& plan) : out_(out), plan_(plan) {
    std::string header = "{\"format\":";
    appendString(header, kTraceFormat);
    header += ",\"plan\":";
    appendString(header, plan.name);
    header += "}\n";
    line(header);
    for (const RobotAgent& robot : plan.robots) {
        std::string parameters = "[";
        for (std::size_t p = 0; p < robot.model->parameterCount(); ++p) {
            const engine::ParameterSpec& spec = robot.model->parameter(p);
            if (p) parameters += ',';
            parameters += "{\"name\":";
            appendString(parameters, spec.qualifiedName());
            parameters += ",\"unit\":";
            appendString(parameters, spec.angular() ? "rad" : "m");
            parameters += '}';
        }
        parameters += ']';
        // The script's text too, so that a trace explains itself wherever it is read (the viewer
        // shows the line that moved a robot beside the script).
        const behaviours::Program& program = *robot.behaviour;
        const std::string_view script = !program.statements.empty() && program.statements.front().where.source
            ? std::string_view(program.statements.front().where.source->text)
            : "";
        line(Line("robot")
                 .str("robot", robot.id)
                 .str("behaviour", program.file)
                 .raw("parameters", parameters)
                 .numbers("configuration", robot.initial)
                 .str("script", script)
                 .done());
    }
}

TraceWriter::~TraceWriter() = default;

std::size_t TraceWriter::commandId(const behaviours::BoundCommand& command, const behaviours::Program& program) {
    const auto [it, added] = commands_.emplace(&command, commands_.size());
    if (!added) return it->second;
    Line l("command");
    l.count("id", it->second).str("behaviour", program.file).count("line", command.where.line).count("column", command.where.column);
    l.str("text", command.text);
    if (command.kind == behaviours::Command::Kind::search) l.str("kind", "search");
    else
        l.str("kind", command.kind == behaviours::Command::Kind::move_to ? "move_to" : "move_dir")
            .str("parameter", program.robot->parameter(command.parameter).qualifiedName());
    if (const behaviours::BoundStatement* chain = chainOf(program.statements, command)) l.str("chain", located(chain->where));
    line(l.done());
    return it->second;
}

void TraceWriter::taskStarted(std::size_t task, double time) {
    const TaskSpec& spec = plan_.tasks[task];
    Line l("task_started");
    l.str("task", spec.id).num("time", time);
    if (spec.kind == TaskSpec::Kind::robot) {
        l.str("robot", plan_.robots[spec.robot].id).str("component", plan_.components[spec.component].id);
    }
    if (spec.crew) l.str("crew", plan_.crews[*spec.crew].id);
    line(l.done());
}

std::unique_ptr<behaviours::ExecutionObserver> TraceWriter::observeTask(std::size_t task) { return std::make_unique<TaskObserver>(*this, task); }

void TraceWriter::taskEnded(const TaskOutcome& outcome) {
    Line l("task_ended");
    l.str("task", outcome.id).num("time", outcome.end).flag("feasible", outcome.feasible);
    if (outcome.feasible) l.null("reason_code").null("reason");
    else l.str("reason_code", code(outcome.rejection)).str("reason", outcome.reason);
    line(l.done());
}

void TraceWriter::finish(const io::Digest& runId) {
    line(Line("end").str("run_id", runId.hex()).done());
    flush();
    out_.flush();
}

void TraceWriter::line(const std::string& text) {
    buffer_ += text;
    if (buffer_.size() >= kFlushAt) flush();
}

void TraceWriter::flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    written_ += buffer_.size();
    buffer_.clear();
}

}  // namespace rubicon::scenes
