#include "explain_command.hpp"

#include "console.hpp"
#include "exit_codes.hpp"
#include "rubicon/scenes/explain.hpp"
#include "rubicon/scenes/run_folder.hpp"

namespace rubicon::cli {

int runExplain(const ExplainOptions& options) {
    const scenes::RunFolder run = scenes::RunFolder::open(options.run);
    out(scenes::explainTask(run, options.task));
    requireOutputDelivered();
    return kExitOk;
}

}  // namespace rubicon::cli
