#pragma once
// Writing a simulated run into a run folder (rubicon/scenes/run_folder.hpp): the replay streamed
// as the simulation goes, then report.json, timeline.csv and summary.txt, the run id computed over
// the inputs and all of them, written into report.json and the replay's end record, and the
// folder sealed with its manifest. Nothing is in place until the caller commits the folder.

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/io/output.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/run_folder.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/trace.hpp"

namespace rubicon::scenes {

struct RunWriterOptions {
    bool replay = true;
    // Also the behaviour trace (trace.jsonl). It names the run but takes no part in its id: a
    // traced run has the run id, and every other output, of the same run untraced.
    bool trace = false;
    std::string program = "rubicon";                            // its name and version, for the run id
    std::vector<std::pair<std::string, std::string>> settings;  // what else decided the outputs
};

struct WrittenRun {
    io::Digest runId;
    std::string report, timeline, summary;
};

class RunWriter {
public:
    // `inputs`: every file the plan was loaded from (TaskPlan's, or an InputLog's).
    RunWriter(io::StagedFolder& folder, const TaskPlan& plan, std::vector<std::filesystem::path> inputs, RunWriterOptions options = {});
    ~RunWriter();
    RunWriter(const RunWriter&) = delete;
    RunWriter& operator=(const RunWriter&) = delete;

    // Where the simulation streams its replay (null without one).
    ReplaySink* replaySink();
    // What the simulation tells every decision (null without a trace).
    TraceWriter* traceWriter();
    // Writes the rest and seals the folder. Throws io::OutputError when a file cannot be written.
    WrittenRun finish(const SimulationResult& result);

private:
    io::StagedFolder& folder_;
    const TaskPlan& plan_;
    std::vector<std::filesystem::path> inputs_;
    RunWriterOptions options_;
    std::filesystem::path replayPath_;
    std::ofstream replayFile_;
    std::optional<ReplayFileSink> replay_;
    std::filesystem::path tracePath_;
    std::ofstream traceFile_;
    std::unique_ptr<TraceWriter> trace_;
};

}  // namespace rubicon::scenes
