#pragma once
// rubicon explain RUN TASK (docs/cli.md, docs/trace-format.md).
#include <filesystem>
#include <string>

namespace rubicon::cli {

struct ExplainOptions {
    std::filesystem::path run;  // the folder `rubicon simulate --trace` wrote
    std::string task;           // a task id of its plan
};

// Prints the task's trace as readable text; writes nothing.
int runExplain(const ExplainOptions& options);

}  // namespace rubicon::cli
