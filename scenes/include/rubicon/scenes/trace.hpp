#pragma once
// The behaviour trace: every decision of every behaviour of a simulation, in the order the
// simulation made them, as JSON Lines (docs/trace-format.md): the task and phase, the script's
// file:line:column and command, the step proposed, and what became of it (committed; refused,
// with what it would hit and where in the step; waiting, for whom). The writer only observes:
// a simulation traced and one not traced give the same results byte for byte.

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <unordered_map>

#include "rubicon/behaviours/runner.hpp"
#include "rubicon/io/hash.hpp"
#include "rubicon/scenes/run_folder.hpp"
#include "rubicon/scenes/task_plan.hpp"

namespace rubicon::scenes {

struct TaskOutcome;

class TraceWriter {
public:
    // Writes the header and one line per robot (its parameters and where it starts).
    TraceWriter(std::ostream& out, const TaskPlan& plan);
    ~TraceWriter();
    TraceWriter(const TraceWriter&) = delete;
    TraceWriter& operator=(const TraceWriter&) = delete;

    void taskStarted(std::size_t task, double time);
    // What hears a robot task's execution; it must outlive the execution.
    std::unique_ptr<behaviours::ExecutionObserver> observeTask(std::size_t task);
    // A task has ended or was rejected.
    void taskEnded(const TaskOutcome& outcome);
    // Writes the end line, which names the run; a trace without it reads back as truncated.
    void finish(const io::Digest& runId);
    std::uint64_t bytesWritten() const { return written_ + buffer_.size(); }

private:
    class TaskObserver;
    friend class TaskObserver;
    // The id of a script command in this trace, declared by a "command" line the first time.
    std::size_t commandId(const behaviours::BoundCommand& command, const behaviours::Program& program);
    void line(const std::string& text);
    void flush();

    std::ostream& out_;
    const TaskPlan& plan_;
    std::string buffer_;
    std::uint64_t written_ = 0;
    std::unordered_map<const behaviours::BoundCommand*, std::size_t> commands_;
};

}  // namespace rubicon::scenes
