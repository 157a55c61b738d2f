// `rubicon explain` (rubicon/scenes/explain.hpp): a task's trace as text.
#include "rubicon/scenes/explain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/scenes/trace.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::scenes {

namespace {

using nlohmann::json;

struct Parameter {
    std::string name;
    bool angular = false;
};

struct Command {
    std::string at;    // line:column in its script
    std::string text;
};

// One line of the table: a run of committed steps, or something else that happened (`text`).
struct Row {
    std::string phase, at, command, from, steps, refused;
    std::string text;  // a row that is a sentence, not a run of steps
};

class TraceFile {
public:
    explicit TraceFile(const std::filesystem::path& path) : path_(path), source_(std::make_shared<SourceText>(SourceText{path.string(), ""})) {
        in_.open(path, std::ios::binary);
        if (!in_) fail(0, "cannot be read");
    }
    // The next line (false at the end), and its number.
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
    std::filesystem::path path_;
    std::shared_ptr<const SourceText> source_;
    std::ifstream in_;
    std::uint32_t number_ = 0;
};

std::string quoted(std::string_view text) { return json(std::string(text)).dump(); }

std::string configurationText(const json& values, const std::vector<Parameter>& parameters) {
    std::string text;
    for (std::size_t i = 0; i < values.size() && i < parameters.size(); ++i) {
        if (i) text += ", ";
        const double v = values[i].get<double>();
        text += parameters[i].angular ? fmt::format("{:.1f}°", v * 180.0 / std::numbers::pi) : fmt::format("{:.2f} m", v);
    }
    return text;
}

std::string seconds(double s) { return fmt::format("{:.1f} s", s); }

std::string_view phaseWords(std::string_view phase) {
    if (phase == "to_pickup") return "to the pick-up";
    if (phase == "returning") return "return";
    return phase;
}

// Refused steps of one command (or of the planner's way) told together.
struct Refusal {
    std::string what;
    std::size_t count = 0;
    std::string why;  // the first one's
};

// Rows of one task, built as its events come.
class Explanation {
public:
    Explanation(std::vector<Parameter> parameters, const std::map<std::size_t, Command>& commands)
        : parameters_(std::move(parameters)), commands_(commands) {}

    void event(const json& e) {
        const std::string kind = e.value("event", "");
        const std::string phase = e.value("phase", "");
        if (kind == "phase_started") {
            close();
            configuration_ = e.at("configuration");
        } else if (kind == "step") {
            step(e, phase);
        } else if (kind == "crew") {
            close();
            const std::string activity = e.value("activity", "");
            const double took = e.value("end", 0.0) - e.value("time", 0.0);
            sentence("", fmt::format("the crew {} the load ({})", activity == "connect" ? "connects" : activity == "disconnect" ? "disconnects" : "aligns",
                                     seconds(took)));
        } else if (kind == "wait_ended") {
            close();
            sentence(phase, fmt::format("waited {} for {}{}: {}", seconds(e.value("time", 0.0) - e.value("started", 0.0)), e.value("for", ""),
                                        e.value("gave_up", false) ? " and gave up (the wait limit)" : "", e.value("why", "")));
        } else if (kind == "yield_started") {
            close();
        } else if (kind == "yield_ended") {
            close();
            const std::uint64_t back = e.value("steps_back", std::uint64_t{0});
            sentence(phase, fmt::format("gave way to {}: {} step{} back; {}", e.value("to", ""), back, back == 1 ? "" : "s", e.value("why", "")));
        } else if (kind == "search") {
            close();
            sentence(phase, fmt::format("the planner searched{}: {}", e.value("for_command", false) ? " (for a search command)" : "",
                                        e.value("summary", "")));
        } else if (kind == "script_ended" && !e.value("success", true)) {
            close();
            sentence(phase, fmt::format("the script failed ({}): {}", e.value("cause", ""), e.value("reason", "")));
        } else if (kind == "phase_ended" && !e.value("success", true)) {
            close();
            sentence(phase, fmt::format("the {} phase failed ({})", phaseWords(phase), e.value("cause", "")));
        }
    }

    void finish() { close(); }
    std::vector<Row>& rows() { return rows_; }

private:
    // What groups steps into one row: who proposed them and which command.
    struct Key {
        std::string phase, by;
        std::optional<std::size_t> command;
        bool operator==(const Key&) const = default;
    };

    // A refusal is told with the run of steps it led to (command A refused, so command B moved),
    // or, within a run of one command's steps, with that run.
    void step(const json& e, const std::string& phase) {
        const std::string decision = e.value("decision", "");
        Key key{phase, e.value("by", ""), e.contains("command") ? std::optional<std::size_t>(e["command"].get<std::size_t>()) : std::nullopt};
        if (decision == "committed") {
            if (!group_ || !(group_->key == key)) {
                close(false);
                group_ = Group{key, configuration_, 0, {}};
            }
            ++group_->steps;
            if (key.by == "crew") turn_ += e.value("turn", 0.0);
            for (Refusal& r : pending_) add(group_->refusals, std::move(r));
            pending_.clear();
            configuration_ = e.at("configuration");
            return;
        }
        if (decision == "refused") add(pending_, Refusal{commandName(key), 1, e.value("why", e.value("outcome", ""))});
        // A step waiting: its wait_ended says for whom, how long and why.
    }

    static void add(std::vector<Refusal>& into, Refusal r) {
        auto it = std::find_if(into.begin(), into.end(), [&](const Refusal& o) { return o.what == r.what; });
        if (it == into.end()) into.push_back(std::move(r));
        else it->count += r.count;
    }

    std::string commandName(const Key& key) const {
        if (key.command) {
            const auto it = commands_.find(*key.command);
            if (it != commands_.end()) return it->second.at + " " + it->second.text;
        }
        if (key.by == "planner") return "the planner's way";
        if (key.by == "giving_way") return "a step back (giving way)";
        if (key.by == "crew") return "the crew's turn";
        return key.by;
    }

    // Ends the run of steps in progress. `all`: refusals not yet told go with it too (the phase,
    // or a run of steps, is over), or stand on their own.
    void close(bool all = true) {
        if (all && !pending_.empty()) {
            if (group_) {
                for (Refusal& r : pending_) add(group_->refusals, std::move(r));
            } else {
                group_ = Group{Key{}, configuration_, 0, std::move(pending_)};
            }
            pending_.clear();
        }
        if (!group_) return;
        Group g = std::move(*group_);
        group_.reset();
        std::string refused;
        for (const Refusal& r : g.refusals) {
            if (!refused.empty()) refused += "; ";
            refused += fmt::format("{} x {}: {}", r.count, r.what, r.why);
        }
        if (g.key.by == "crew") {
            sentence(g.key.phase, fmt::format("the crew turns the load by {:.2f}° in {} swept turn{}{}", turn_ * 180.0 / std::numbers::pi, g.steps,
                                              g.steps == 1 ? "" : "s", refused.empty() ? "" : "; refused: " + refused));
            turn_ = 0.0;
            return;
        }
        if (g.steps == 0) {
            sentence(g.key.phase, "refused: " + refused);
            return;
        }
        Row row;
        row.phase = g.key.phase;
        if (g.key.command) {
            const auto it = commands_.find(*g.key.command);
            if (it != commands_.end()) {
                row.at = it->second.at;
                row.command = it->second.text;
            }
            if (g.key.by == "planner") row.command += " (the planner's way)";
        } else {
            row.at = g.key.by == "planner" ? "planner" : g.key.by == "giving_way" ? "back" : "";
            row.command = g.key.by == "planner" ? "the planner's way" : g.key.by == "giving_way" ? "a step back along its way" : "";
        }
        row.from = configurationText(g.from, parameters_);
        row.steps = fmt::format("{}", g.steps);
        row.refused = refused;
        rows_.push_back(std::move(row));
    }

    void sentence(const std::string& phase, std::string text) {
        Row row;
        row.phase = phase;
        row.text = std::move(text);
        rows_.push_back(std::move(row));
    }

    struct Group {
        Key key;
        json from;
        std::size_t steps = 0;
        std::vector<Refusal> refusals;
    };

    std::vector<Parameter> parameters_;
    const std::map<std::size_t, Command>& commands_;
    json configuration_ = json::array();
    std::optional<Group> group_;
    std::vector<Refusal> pending_;  // refused since the last committed step
    double turn_ = 0.0;
    std::vector<Row> rows_;
};

std::string pad(const std::string& text, std::size_t width) {
    const std::size_t shown = codePointCount(text);
    return text + std::string(width > shown ? width - shown : 0, ' ');
}

std::string table(std::vector<Row>& rows, const std::vector<Parameter>& parameters) {
    std::string fromHeader = "from (";
    for (std::size_t i = 0; i < parameters.size(); ++i) fromHeader += (i ? ", " : "") + parameters[i].name;
    fromHeader += ")";
    Row header{"phase", "at", "command", fromHeader, "steps", "refused on the way", {}};
    std::size_t w[5] = {0, 0, 0, 0, 0};
    auto measure = [&](const Row& r) {
        w[0] = std::max<std::size_t>(w[0], codePointCount(r.phase));
        if (!r.text.empty()) return;
        w[1] = std::max<std::size_t>(w[1], codePointCount(r.at));
        w[2] = std::max<std::size_t>(w[2], codePointCount(r.command));
        w[3] = std::max<std::size_t>(w[3], codePointCount(r.from));
        w[4] = std::max<std::size_t>(w[4], codePointCount(r.steps));
    };
    measure(header);
    for (const Row& r : rows) measure(r);
    std::string out;
    auto write = [&](const Row& r) {
        std::string line = pad(r.phase, w[0]) + "  ";
        if (!r.text.empty()) line += r.text;
        else {
            line += pad(r.at, w[1]) + "  " + pad(r.command, w[2]) + "  " + pad(r.from, w[3]) + "  ";
            line += std::string(w[4] - codePointCount(r.steps), ' ') + r.steps;
            if (!r.refused.empty()) line += "  " + r.refused;
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out += line + "\n";
    };
    write(header);
    for (const Row& r : rows) write(r);
    return out;
}

}  // namespace

std::string explainTask(const RunFolder& run, std::string_view task) {
    TraceFile trace(run.trace());
    std::string line;
    if (!trace.next(line)) trace.fail(1, "empty: a trace starts with {\"format\":\"rubicon trace 1\", ...} (docs/trace-format.md)");
    const json header = trace.parse(line);
    if (header.value("format", "") != kTraceFormat)
        trace.fail(1, fmt::format("not a rubicon trace of this version: expected \"format\": \"{}\" (docs/trace-format.md)", kTraceFormat));

    // Only the lines of this task (and the declarations) are parsed: a building's trace has
    // hundreds of thousands of lines.
    const std::string mark = "\"task\":" + quoted(task);
    std::vector<std::string> taskIds;
    std::map<std::string, std::vector<Parameter>> robots;
    std::map<std::size_t, Command> commands;
    std::vector<json> events;
    std::string robot, component, crew;
    bool ended = false;
    while (trace.next(line)) {
        if (line.starts_with("{\"event\":\"end\"")) {
            const json end = trace.parse(line);
            if (end.value("run_id", "") != run.runId().hex())
                trace.fail(trace.number(), fmt::format("this trace belongs to run {}, not to the run of its folder ({})", end.value("run_id", ""),
                                                       run.runId().hex()));
            ended = true;
            continue;
        }
        if (ended) trace.fail(trace.number(), "a line after the end line");
        if (line.starts_with("{\"event\":\"command\"")) {
            const json c = trace.parse(line);
            commands[c.at("id").get<std::size_t>()] = {fmt::format("{}:{}", c.value("line", 0), c.value("column", 0)), c.value("text", "")};
            continue;
        }
        if (line.starts_with("{\"event\":\"robot\"")) {
            const json r = trace.parse(line);
            std::vector<Parameter> parameters;
            for (const json& p : r.at("parameters")) parameters.push_back({p.value("name", ""), p.value("unit", "") == "rad"});
            robots[r.value("robot", "")] = std::move(parameters);
            continue;
        }
        const bool started = line.starts_with("{\"event\":\"task_started\"");
        if (started) taskIds.push_back(trace.parse(line).value("task", ""));
        if (line.find(mark) == std::string::npos) continue;
        json e = trace.parse(line);
        if (e.value("task", "") != task) continue;
        if (started) {
            robot = e.value("robot", "");
            component = e.value("component", "");
            crew = e.value("crew", "");
        }
        events.push_back(std::move(e));
    }
    if (!ended) trace.fail(trace.number(), "cut short: the trace has no end line");
    if (events.empty()) {
        const auto best = text::closestMatch(task, taskIds);
        throw InputError(SourceLocation{std::make_shared<SourceText>(SourceText{run.folder().string(), ""}), 0, 0, 1},
                         fmt::format("the run has no task '{}'{}", task, best ? fmt::format(" (did you mean '{}'?)", *best) : std::string()));
    }

    std::string out;
    const json& last = events.back();
    out += fmt::format("{}: ", task);
    if (!component.empty()) out += fmt::format("{} by {}{}", component, robot, crew.empty() ? "" : " with " + crew);
    else if (!crew.empty()) out += fmt::format("work of {}", crew);
    const double start = events.front().value("time", 0.0);
    out += fmt::format(", {} to {}", seconds(start), seconds(last.value("time", 0.0)));
    if (last.value("event", "") == "task_ended") {
        if (last.value("feasible", false)) out += component.empty() ? ": done" : ": placed";
        else out += fmt::format(": rejected, {}: {}", last.value("reason_code", ""), last.value("reason", ""));
    }
    out += "\n";
    if (robot.empty()) return out;  // a crew's task: nothing moved
    const auto parameters = robots.find(robot);
    if (parameters == robots.end()) trace.fail(trace.number(), fmt::format("no robot line for '{}'", robot));
    Explanation explanation(parameters->second, commands);
    for (const json& e : events) explanation.event(e);
    explanation.finish();
    if (!explanation.rows().empty()) out += "\n" + table(explanation.rows(), parameters->second);
    return out;
}

}  // namespace rubicon::scenes
