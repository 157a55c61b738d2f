#include "rubicon/schedules/run_schedule.hpp"

namespace rubicon::schedules {

ExportedSchedule scheduleOfRun(const scenes::RunReport& report) {
    ExportedSchedule s;
    s.plan = report.plan;
    for (const auto& [agent, cost] : report.costByAgent) s.agents.push_back(agent);
    for (const scenes::RunTask& t : report.tasks) {
        ExportedTask task{t.id, t.kind, t.agent, t.crew, t.component, t.start, t.end, t.feasible, t.reasonCode, {}};
        for (const scenes::RunPredecessor& p : t.after) task.after.push_back({p.task, p.lag, p.elapsed});
        s.tasks.push_back(std::move(task));
    }
    return s;
}

}  // namespace rubicon::schedules
