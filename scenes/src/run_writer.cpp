// Writing a run folder (rubicon/scenes/run_writer.hpp).
#include "rubicon/scenes/run_writer.hpp"

#include <fmt/format.h>

namespace rubicon::scenes {

RunWriter::RunWriter(io::StagedFolder& folder, const TaskPlan& plan, std::vector<std::filesystem::path> inputs, RunWriterOptions options)
    : folder_(folder), plan_(plan), inputs_(std::move(inputs)), options_(std::move(options)) {
    if (options_.trace) {
        tracePath_ = folder_.stage(kTraceFile);
        traceFile_.open(tracePath_, std::ios::binary | std::ios::trunc);
        if (!traceFile_) throw io::OutputError(fmt::format("cannot write '{}'", (folder_.target() / kTraceFile).string()));
        trace_ = std::make_unique<TraceWriter>(traceFile_, plan_);
    }
    if (!options_.replay) return;
    replayPath_ = folder_.stage(kReplayFile);
    replayFile_.open(replayPath_, std::ios::binary | std::ios::trunc);
    if (!replayFile_) throw io::OutputError(fmt::format("cannot write '{}'", (folder_.target() / kReplayFile).string()));
    replay_.emplace(replayFile_, plan_);
}

RunWriter::~RunWriter() = default;

ReplaySink* RunWriter::replaySink() { return replay_ ? &*replay_ : nullptr; }

TraceWriter* RunWriter::traceWriter() { return trace_.get(); }

WrittenRun RunWriter::finish(const SimulationResult& result) {
    const auto cannot = [&](const char* name) { return io::OutputError(fmt::format("cannot write '{}'", (folder_.target() / name).string())); };
    RunIdBuilder id(options_.program);
    for (const auto& [name, value] : options_.settings) id.setting(name, value);
    for (const std::filesystem::path& input : inputs_) {
        try {
            id.inputFile(input);
        } catch (const std::exception&) {
            id.setting("unreadable input", input.filename().string());
        }
    }
    WrittenRun run;
    run.timeline = timelineCsv(result);
    run.summary = summaryText(plan_, result);
    id.output(kReportFile, reportJson(plan_, result));
    id.output(kTimelineFile, run.timeline);
    id.output(kSummaryFile, run.summary);
    if (replay_) {
        replayFile_.flush();
        if (!replayFile_) throw cannot(kReplayFile);
        id.outputHash(kReplayFile, io::hashFile(replayPath_));
    }
    run.runId = id.finish();
    if (replay_) {
        replay_->finish(run.runId);
        replayFile_.close();
        if (!replayFile_) throw cannot(kReplayFile);
    }
    if (trace_) {
        trace_->finish(run.runId);
        traceFile_.close();
        if (!traceFile_) throw cannot(kTraceFile);
    }
    run.report = reportJson(plan_, result, run.runId.hex());
    folder_.write(kReportFile, run.report);
    folder_.write(kTimelineFile, run.timeline);
    folder_.write(kSummaryFile, run.summary);
    folder_.setRunId(run.runId.hex());
    folder_.seal();
    return run;
}

}  // namespace rubicon::scenes
