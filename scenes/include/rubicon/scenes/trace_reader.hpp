#pragma once
// Reading a run's behaviour trace (docs/trace-format.md) back: every command that reads one
// (`rubicon explain`, the viewer, the HTML report) reads it through this. A task's decisions
// become rows as a person reads them: each run of committed steps of one command on one row
// (where the robot was, how many steps, what was refused on the way), and between them what else
// happened (the crew's work and turns, waits, giving way, the planner's searches, failures).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/scenes/run_folder.hpp"

namespace rubicon::scenes {

struct TraceRobot {
    std::string id;
    std::vector<std::string> parameters;  // "tool.theta", in the order of every configuration
    std::vector<bool> angular;            // per parameter: radians (else metres)
    std::string behaviour;                // the script's path
    std::string script;                   // its text
};

// Refused steps of one command (or of the planner's way) told together.
struct TraceRefusal {
    std::string what;  // "14:9 move_to (θ, goal(θ))", or "the planner's way"
    std::size_t count = 0;
    std::string why;  // the first one's sentence
};

struct TraceRow {
    enum class Kind : std::uint8_t {
        steps,      // a run of committed steps of one command (or of the planner's way, or backing off)
        crew_turn,  // the crew turning the load on the hook
        refused,    // refusals that led to no step
        note,       // something else that happened: `text`
    };
    Kind kind = Kind::note;
    std::string phase;                   // "" for the crew's work between phases
    double start = 0.0, end = 0.0;       // seconds
    std::string by;                      // steps: "script", "planner", "giving_way"
    std::uint32_t line = 0, column = 0;  // the command's place in the script (0: no command)
    std::string command;                 // its text
    std::string chain;                   // its chain's "file:line:column"
    std::vector<double> from;            // where the robot was (SI units)
    std::size_t steps = 0;
    double turn = 0.0;  // crew_turn: radians in all
    std::vector<TraceRefusal> refused;
    std::string text;  // note: the sentence
};

struct TaskTrace {
    std::string id, robot, component, crew;
    double start = 0.0, end = 0.0;
    bool ended = false, feasible = true;
    std::string reasonCode, reason;
    std::vector<TraceRow> rows;
};

struct RunTrace {
    std::vector<TraceRobot> robots;
    std::vector<TaskTrace> tasks;  // in the order they started (or ended, for those never started)
    const TraceRobot* robot(std::string_view id) const;
};

// Reads the trace of a run folder (opened, so its manifest is checked): every task, or only
// `task` (then only its lines are parsed; a task the trace does not have gives no TaskTrace).
// Throws InputError, located at the line at fault: no trace, a line that is not JSON, another
// format, a trace cut short (no end line) or one that names another run.
RunTrace readTrace(const RunFolder& run, std::optional<std::string_view> task = std::nullopt);
// The ids of the tasks a trace has, for suggestions (every task_started and task_ended line).
std::vector<std::string> traceTaskIds(const RunFolder& run);

// "146.3°, 18.03 m, 3.90 m": a configuration in degrees and metres.
std::string configurationText(const std::vector<double>& values, const TraceRobot& robot);

}  // namespace rubicon::scenes
