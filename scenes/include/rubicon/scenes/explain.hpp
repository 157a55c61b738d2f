#pragma once
// `rubicon explain RUN TASK`: one task's behaviour trace (docs/trace-format.md) as readable text,
// in the manner of the worked trace in docs/motion-language.md: each run of committed steps of
// one command on one line (where in the script, the command, where the robot was, how many
// steps, and what was refused on the way), and between them the crew's work, the waits, the
// giving way, the planner's searches, and how the task ended.

#include <string>
#include <string_view>

#include "rubicon/scenes/run_folder.hpp"

namespace rubicon::scenes {

// Throws InputError, located: a run without a trace, a trace that is not one (or is cut short,
// or names another run), a task the run does not have (with the nearest id).
std::string explainTask(const RunFolder& run, std::string_view task);

}  // namespace rubicon::scenes
