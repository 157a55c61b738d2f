#include "steps_command.hpp"

#include <fmt/format.h>

#include <string>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/motion.hpp"
#include "rubicon/io/output.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/step_script.hpp"

namespace rubicon::cli {

using scenes::csvField;

namespace {

// A valid step is committed in the table.
std::string_view outcomeName(engine::StepOutcome o) { return o == engine::StepOutcome::valid ? "committed" : engine::name(o); }

}  // namespace

int runSteps(const StepsOptions& options) {
    io::InputLog read;
    const scenes::StepScript script = scenes::loadStepScript(options.script);
    io::OutputTransaction outputs(inputSet(read.paths()), options.force);
    io::StagedFolder& folder = outputs.folder({options.outputDirectory, "the output folder (-o)", "steps"});
    const scenes::StepRun run = scenes::runStepScript(script);

    std::string csv = "try,entry,time_s,robot,step,outcome,detail,configuration\n";
    for (std::size_t i = 0; i < run.records.size(); ++i) {
        const scenes::StepRecord& r = run.records[i];
        std::string values;
        for (std::size_t v = 0; v < r.values.size(); ++v) values += fmt::format("{}{:.9g}", v ? " " : "", r.values[v]);
        csv += fmt::format("{},{},{:.3f},{},{},{},{},{}\n", i + 1, r.entry + 1, r.time, csvField(r.robot), csvField(r.step), outcomeName(r.outcome),
                           csvField(r.detail), values);
    }
    std::string summary = fmt::format("step script: {}\nsteps tried: {}\ncommitted: {}\nrefused: {}\nprocess time: {:.2f} s\n",
                                      printable(options.script.string()), run.records.size(), run.committed, run.refused, run.time);
    for (const scenes::StepRecord& r : run.records)
        if (r.outcome != engine::StepOutcome::valid)
            summary += fmt::format("refused at {:.2f} s: {}: {}\n", r.time, printable(r.robot), printable(r.detail));

    folder.write("steps.csv", csv);
    folder.write("summary.txt", summary);
    outputs.commit();
    if (!options.quiet) say("{}wrote {}/steps.csv and summary.txt\n", summary, printable(options.outputDirectory.string()));
    return kExitOk;
}

}  // namespace rubicon::cli
