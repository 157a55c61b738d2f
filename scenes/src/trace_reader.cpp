// Reading a run's trace back (rubicon/scenes/trace_reader.hpp).
#include "rubicon/scenes/trace_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::scenes {

namespace {

using nlohmann::json;

class TraceFile {
public:
    explicit TraceFile(const std::filesystem::path& path) : source_(std::make_shared<SourceText>(SourceText{path.string(), ""})) {
        in_.open(path, std::ios::binary);
        if (!in_) fail(0, "cannot be read");
    }
    bool next(std::string& line) {
        if (!std::getline(in_, line)) return false;
        ++number_;
        return true;
    }
    std::uint32_t number() const { return number_; }
    json parse(const std::string& line) const {
        json j = json::parse(line, nullptr, false);
        if (j.is_discarded() || !j.is_object()) fail(number_, "not a JSON object (a trace has one per line: docs/trace-format.md)");
        return j;
    }
    [[noreturn]] void fail(std::uint32_t line, const std::string& message) const {
        throw InputError(SourceLocation{source_, line, line ? 1u : 0u, 1}, message);
    }

private:
    std::shared_ptr<const SourceText> source_;
    std::ifstream in_;
    std::uint32_t number_ = 0;
};

struct Command {
    std::uint32_t line = 0, column = 0;
    std::string text, chain;
};

std::string seconds(double s) { return fmt::format("{:.1f} s", s); }

std::vector<double> numbers(const json& values) {
    std::vector<double> out;
    if (values.is_array())
        for (const json& v : values) out.push_back(v.is_number() ? v.get<double>() : 0.0);
    return out;
}

// A task's rows, built as its lines come.
class Rows {
public:
    explicit Rows(const std::map<std::size_t, Command>& commands) : commands_(commands) {}

    void event(const json& e) {
        const std::string kind = e.value("event", "");
        const std::string phase = e.value("phase", "");
        const double time = e.value("time", 0.0);
        if (kind == "phase_started") {
            close();
            configuration_ = numbers(e.value("configuration", json::array()));
        } else if (kind == "step") {
            step(e, phase, time);
        } else if (kind == "crew") {
            close();
            const std::string activity = e.value("activity", "");
            const double end = e.value("end", time);
            note("", time, end,
                 fmt::format("the crew {} the load ({})",
                             activity == "connect"          ? "connects"
                                 : activity == "disconnect" ? "disconnects"
                                                            : "aligns",
                             seconds(end - time)));
        } else if (kind == "wait_ended") {
            close();
            const double started = e.value("started", time);
            note(phase, started, time,
                 fmt::format("waited {} for {}{}: {}", seconds(time - started), e.value("for", ""),
                             e.value("gave_up", false) ? " and gave up (the wait limit)" : "", e.value("why", "")));
        } else if (kind == "yield_started") {
            close();
        } else if (kind == "yield_ended") {
            close();
            const std::uint64_t back = e.value("steps_back", std::uint64_t{0});
            note(phase, time, time,
                 fmt::format("gave way to {}: {} step{} back; {}", e.value("to", ""), back, back == 1 ? "" : "s", e.value("why", "")));
        } else if (kind == "search") {
            close();
            note(phase, time, time,
                 fmt::format("the planner searched{}: {}", e.value("for_command", false) ? " (for a search command)" : "", e.value("summary", "")));
        } else if (kind == "script_ended" && !e.value("success", true)) {
            close();
            note(phase, time, time, fmt::format("the script failed ({}): {}", e.value("cause", ""), e.value("reason", "")));
        } else if (kind == "phase_ended") {
            close();
            if (!e.value("success", true))
                note(phase, time, time,
                     fmt::format("the {} phase failed ({})",
                                 phase == "to_pickup"       ? "to the pick-up"
                                     : phase == "returning" ? "return"
                                                            : phase,
                                 e.value("cause", "")));
        }
    }

    std::vector<TraceRow> finish() {
        close();
        return std::move(rows_);
    }

private:
    struct Key {
        std::string phase, by;
        std::optional<std::size_t> command;
        bool operator==(const Key&) const = default;
    };

    // A refusal is told with the run of steps it led to (command A refused, so command B moved),
    // or, within a run of one command's steps, with that run.
    void step(const json& e, const std::string& phase, double time) {
        const std::string decision = e.value("decision", "");
        Key key{phase, e.value("by", ""), e.contains("command") ? std::optional<std::size_t>(e["command"].get<std::size_t>()) : std::nullopt};
        if (decision == "committed") {
            if (!open_ || !(openKey_ == key)) {
                close(false);
                open_ = TraceRow{};
                openKey_ = key;
                open_->kind = key.by == "crew" ? TraceRow::Kind::crew_turn : TraceRow::Kind::steps;
                open_->phase = phase;
                open_->by = key.by;
                open_->start = time;
                open_->from = configuration_;
                if (key.command) {
                    const auto it = commands_.find(*key.command);
                    if (it != commands_.end()) {
                        open_->line = it->second.line;
                        open_->column = it->second.column;
                        open_->command = it->second.text;
                        open_->chain = it->second.chain;
                    }
                }
            }
            ++open_->steps;
            open_->end = time + e.value("duration", 0.0);
            if (key.by == "crew") open_->turn += e.value("turn", 0.0);
            for (TraceRefusal& r : pending_) add(open_->refused, std::move(r));
            pending_.clear();
            configuration_ = numbers(e.value("configuration", json::array()));
            return;
        }
        if (decision == "refused") {
            if (pending_.empty()) pendingSince_ = time;
            add(pending_, TraceRefusal{commandName(key), 1, e.value("why", e.value("outcome", ""))});
        }
        // A step waiting: its wait_ended line says for whom, how long and why.
    }

    static void add(std::vector<TraceRefusal>& into, TraceRefusal r) {
        auto it = std::find_if(into.begin(), into.end(), [&](const TraceRefusal& o) { return o.what == r.what; });
        if (it == into.end()) into.push_back(std::move(r));
        else it->count += r.count;
    }

    std::string commandName(const Key& key) const {
        if (key.command) {
            const auto it = commands_.find(*key.command);
            if (it != commands_.end()) return fmt::format("{}:{} {}", it->second.line, it->second.column, it->second.text);
        }
        if (key.by == "planner") return "the planner's way";
        if (key.by == "giving_way") return "a step back (giving way)";
        if (key.by == "crew") return "the crew's turn";
        return key.by;
    }

    // Ends the run of steps in progress. `all`: refusals not yet told go with it (the phase or
    // the run is over), or, with no run of steps to go with, stand on their own.
    void close(bool all = true) {
        if (all && !pending_.empty()) {
            if (open_) {
                for (TraceRefusal& r : pending_) add(open_->refused, std::move(r));
            } else {
                TraceRow row;
                row.kind = TraceRow::Kind::refused;
                row.phase = openKey_.phase;
                row.start = row.end = pendingSince_;
                row.from = configuration_;
                row.refused = std::move(pending_);
                rows_.push_back(std::move(row));
            }
            pending_.clear();
        }
        if (!open_) return;
        rows_.push_back(std::move(*open_));
        open_.reset();
    }

    void note(const std::string& phase, double start, double end, std::string text) {
        TraceRow row;
        row.phase = phase;
        row.start = start;
        row.end = end;
        row.text = std::move(text);
        rows_.push_back(std::move(row));
    }

    const std::map<std::size_t, Command>& commands_;
    std::vector<double> configuration_;
    std::optional<TraceRow> open_;
    Key openKey_;
    std::vector<TraceRefusal> pending_;  // refused since the last committed step
    double pendingSince_ = 0.0;
    std::vector<TraceRow> rows_;
};

std::string quoted(std::string_view text) { return json(std::string(text)).dump(); }

void checkHeader(TraceFile& trace) {
    std::string line;
    if (!trace.next(line)) trace.fail(1, fmt::format("empty: a trace starts with {{\"format\":\"{}\", ...}} (docs/trace-format.md)", kTraceFormat));
    const json header = trace.parse(line);
    if (header.value("format", "") != kTraceFormat)
        trace.fail(1, fmt::format("not a rubicon trace of this version: expected \"format\": \"{}\" (docs/trace-format.md)", kTraceFormat));
}

}  // namespace

const TraceRobot* RunTrace::robot(std::string_view id) const {
    for (const TraceRobot& r : robots)
        if (r.id == id) return &r;
    return nullptr;
}

RunTrace readTrace(const RunFolder& run, std::optional<std::string_view> only) {
    TraceFile trace(run.trace());
    checkHeader(trace);
    // With one task wanted, only its lines (and the declarations) are parsed: a building's trace
    // has hundreds of thousands of lines.
    const std::string mark = only ? "\"task\":" + quoted(*only) : std::string();
    RunTrace out;
    std::map<std::size_t, Command> commands;
    std::map<std::string, std::size_t> taskIndex;
    // Each task's rows are built as its lines come: a building's trace is not held in memory.
    std::vector<std::unique_ptr<Rows>> rows;
    bool ended = false;
    std::string line;
    while (trace.next(line)) {
        if (line.starts_with("{\"event\":\"end\"")) {
            const json end = trace.parse(line);
            if (end.value("run_id", "") != run.runId().hex())
                trace.fail(
                    trace.number(),
                    fmt::format("this trace belongs to run {}, not to the run of its folder ({})", end.value("run_id", ""), run.runId().hex()));
            ended = true;
            continue;
        }
        if (ended) trace.fail(trace.number(), "a line after the end line");
        if (line.starts_with("{\"event\":\"command\"")) {
            const json c = trace.parse(line);
            commands[c.value("id", std::size_t{0})] = {c.value("line", 0u), c.value("column", 0u), c.value("text", ""), c.value("chain", "")};
            continue;
        }
        if (line.starts_with("{\"event\":\"robot\"")) {
            const json r = trace.parse(line);
            TraceRobot robot{r.value("robot", ""), {}, {}, r.value("behaviour", ""), r.value("script", "")};
            for (const json& p : r.value("parameters", json::array())) {
                robot.parameters.push_back(p.value("name", ""));
                robot.angular.push_back(p.value("unit", "") == "rad");
            }
            out.robots.push_back(std::move(robot));
            continue;
        }
        if (only && line.find(mark) == std::string::npos) continue;
        json e = trace.parse(line);
        const std::string id = e.value("task", "");
        if (id.empty() || (only && id != *only)) continue;
        auto [it, added] = taskIndex.emplace(id, out.tasks.size());
        if (added) {
            out.tasks.push_back(TaskTrace{id, {}, {}, {}, e.value("time", 0.0), e.value("time", 0.0), false, true, {}, {}, {}});
            rows.push_back(std::make_unique<Rows>(commands));
        }
        TaskTrace& task = out.tasks[it->second];
        const std::string kind = e.value("event", "");
        if (kind == "task_started") {
            task.robot = e.value("robot", "");
            task.component = e.value("component", "");
            task.crew = e.value("crew", "");
            task.start = e.value("time", 0.0);
        } else if (kind == "task_ended") {
            task.ended = true;
            task.end = e.value("time", task.start);
            task.feasible = e.value("feasible", true);
            if (!task.feasible) {
                task.reasonCode = e["reason_code"].is_string() ? e["reason_code"].get<std::string>() : "";
                task.reason = e["reason"].is_string() ? e["reason"].get<std::string>() : "";
            }
        } else {
            rows[it->second]->event(e);
        }
    }
    if (!ended) trace.fail(trace.number(), "cut short: the trace has no end line");
    for (std::size_t t = 0; t < out.tasks.size(); ++t) out.tasks[t].rows = rows[t]->finish();
    return out;
}

std::vector<std::string> traceTaskIds(const RunFolder& run) {
    TraceFile trace(run.trace());
    checkHeader(trace);
    std::vector<std::string> ids;
    std::string line;
    while (trace.next(line))
        if (line.starts_with("{\"event\":\"task_started\"") || line.starts_with("{\"event\":\"task_ended\"")) {
            std::string id = trace.parse(line).value("task", "");
            if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(std::move(id));
        }
    return ids;
}

std::string configurationText(const std::vector<double>& values, const TraceRobot& robot) {
    std::string text;
    for (std::size_t i = 0; i < values.size() && i < robot.angular.size(); ++i) {
        if (i) text += ", ";
        text += robot.angular[i] ? fmt::format("{:.1f}°", values[i] * 180.0 / std::numbers::pi) : fmt::format("{:.2f} m", values[i]);
    }
    return text;
}

}  // namespace rubicon::scenes
