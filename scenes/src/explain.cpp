// `rubicon explain` (rubicon/scenes/explain.hpp): a task's trace as text.
#include "rubicon/scenes/explain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/scenes/trace_reader.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::scenes {

namespace {

std::string secondsText(double s) { return fmt::format("{:.1f} s", s); }

struct Row {
    std::string phase, at, command, from, steps, refused;
    std::string text;  // a row that is a sentence, not a run of steps
};

std::string refusedText(const std::vector<TraceRefusal>& refused) {
    std::string text;
    for (const TraceRefusal& r : refused) {
        if (!text.empty()) text += "; ";
        text += fmt::format("{} x {}: {}", r.count, r.what, r.why);
    }
    return text;
}

Row rowOf(const TraceRow& t, const TraceRobot& robot) {
    Row row;
    row.phase = t.phase;
    switch (t.kind) {
        case TraceRow::Kind::note: row.text = t.text; break;
        case TraceRow::Kind::refused: row.text = "refused: " + refusedText(t.refused); break;
        case TraceRow::Kind::crew_turn: {
            const std::string refused = refusedText(t.refused);
            row.text = fmt::format("the crew turns the load by {:.2f}° in {} swept turn{}{}", t.turn * 180.0 / std::numbers::pi, t.steps,
                                   t.steps == 1 ? "" : "s", refused.empty() ? "" : "; refused: " + refused);
            break;
        }
        case TraceRow::Kind::steps:
            if (t.line > 0) {
                row.at = fmt::format("{}:{}", t.line, t.column);
                row.command = t.command + (t.by == "planner" ? " (the planner's way)" : "");
            } else {
                row.at = t.by == "planner" ? "planner" : t.by == "giving_way" ? "back" : "";
                row.command = t.by == "planner" ? "the planner's way" : t.by == "giving_way" ? "a step back along its way" : "";
            }
            row.from = configurationText(t.from, robot);
            row.steps = fmt::format("{}", t.steps);
            row.refused = refusedText(t.refused);
            break;
    }
    return row;
}

std::string pad(const std::string& text, std::size_t width) {
    const std::size_t shown = codePointCount(text);
    return text + std::string(width > shown ? width - shown : 0, ' ');
}

std::string table(const std::vector<Row>& rows, const TraceRobot& robot) {
    std::string fromHeader = "from (";
    for (std::size_t i = 0; i < robot.parameters.size(); ++i) fromHeader += (i ? ", " : "") + robot.parameters[i];
    fromHeader += ")";
    const Row header{"phase", "at", "command", fromHeader, "steps", "refused on the way", {}};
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
    const RunTrace trace = readTrace(run, task);
    if (trace.tasks.empty()) {
        const auto best = text::closestMatch(task, traceTaskIds(run));
        throw InputError(SourceLocation{std::make_shared<SourceText>(SourceText{run.folder().string(), ""}), 0, 0, 1},
                         fmt::format("the run has no task '{}'{}", task, best ? fmt::format(" (did you mean '{}'?)", *best) : std::string()));
    }
    const TaskTrace& t = trace.tasks.front();
    std::string out = fmt::format("{}: ", task);
    if (!t.component.empty()) out += fmt::format("{} by {}{}", t.component, t.robot, t.crew.empty() ? "" : " with " + t.crew);
    else if (!t.crew.empty()) out += fmt::format("work of {}", t.crew);
    out += fmt::format(", {} to {}", secondsText(t.start), secondsText(t.end));
    if (t.ended) {
        if (t.feasible) out += t.component.empty() ? ": done" : ": placed";
        else out += fmt::format(": rejected, {}: {}", t.reasonCode, t.reason);
    }
    out += "\n";
    if (t.robot.empty()) return out;  // a crew's task: nothing moved
    const TraceRobot* robot = trace.robot(t.robot);
    if (!robot)
        throw InputError(SourceLocation{std::make_shared<SourceText>(SourceText{run.trace().string(), ""}), 0, 0, 1},
                         fmt::format("no robot line for '{}'", t.robot));
    std::vector<Row> rows;
    for (const TraceRow& r : t.rows) rows.push_back(rowOf(r, *robot));
    if (!rows.empty()) out += "\n" + table(rows, *robot);
    return out;
}

}  // namespace rubicon::scenes
