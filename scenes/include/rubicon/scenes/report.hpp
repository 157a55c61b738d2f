#pragma once
// A simulation's outputs as the files a user reads: report.json, timeline.csv, the summary
// printed at the end, and the replay (docs/cli.md describes each). Same result, same bytes.

#include <memory>
#include <ostream>
#include <string>

#include "rubicon/scenes/simulation.hpp"

namespace rubicon::scenes {

// Every task (id, component, agents, start, end, duration, steps, distance, waiting, keep-out
// zones met, cost, feasible, reason) and the totals (makespan, cost by agent and crew, rejected).
// `runId` (32 hex digits) goes second, after "format", where readers look for it; "" leaves it out.
// What stopped a failed script, as report.json's "stopped_by" (and the trace's) has it: a JSON
// array, one object per command of the failed chain (an each's members' chains one after another).
std::string stoppedByJson(const behaviours::Reason& why);

std::string reportJson(const TaskPlan& plan, const SimulationResult& result, const std::string& runId = "");

// One row per activity of an agent: task,agent,activity,start_s,end_s,duration_s.
std::string timelineCsv(const SimulationResult& result);

// Makespan, cost, rejected tasks with their reasons, for people.
std::string summaryText(const TaskPlan& plan, const SimulationResult& result);

// A CSV text field: a field that starts with '=', '+', '-', '@', a tab or a carriage return gets a
// leading apostrophe, so that a spreadsheet does not take it for a formula; then it is quoted when
// it holds a comma, a quote or a line break. Every text field rubicon writes to CSV goes through
// this (numbers it formats itself are written bare).
std::string csvField(const std::string& text);

// The replay header's meta: the currency and the plan's tasks (id, agents, component).
std::string replayMeta(const TaskPlan& plan);

// The replay file (docs/replay-format.md) of a result that kept its frames.
void writeReplay(std::ostream& out, const TaskPlan& plan, const SimulationResult& result);

// Writes the replay file while the simulation runs (SimulationOptions::replaySink), so that its
// frames are never all in memory. finish() after the simulation.
class ReplayFileSink : public ReplaySink {
public:
    ReplayFileSink(std::ostream& out, const TaskPlan& plan);
    ~ReplayFileSink() override;
    void header(const ReplayHeader& header) override;
    void frame(const ReplayFrame& frame) override;
    void finish(const io::Digest& runId = {});

private:
    std::ostream& out_;
    std::string meta_;
    std::unique_ptr<ReplayWriter> writer_;
};

}  // namespace rubicon::scenes
