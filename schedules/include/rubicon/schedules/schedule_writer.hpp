#pragma once
// A simulated schedule written out for a scheduler's own tool (docs/schedules.md, "Export"): as
// MSPDI (MS Project, ProjectLibre, GanttProject open it) and as CSV. Times are continuous time
// from the start, on a calendar that works every hour, so that the other tool moves nothing.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rubicon::schedules {

struct ExportedLink {
    std::string task;      // the predecessor's id
    double lag = 0.0;      // seconds
    bool elapsed = false;  // continuous time (LagFormat eh), not working time (h)
};

struct ExportedTask {
    std::string id, kind;  // kind: "robot" or "crew"
    std::string agent, crew, component;
    double start = 0.0, end = 0.0;  // seconds from the start
    bool feasible = true;
    std::string reasonCode;  // a rejected task's
    std::vector<ExportedLink> after;
};

struct ExportedSchedule {
    std::string plan;
    std::vector<std::string> agents;  // robots and crews: the resources
    std::vector<ExportedTask> tasks;
};

// A start date and time, "YYYY-MM-DDThh:mm" (what --start takes); seconds since 1970-01-01T00:00
// of the same clock, none where the text is not one.
std::optional<long long> parseStartDate(const std::string& text);

// MSPDI: each task's UID its position (1, 2, ...), its name its plan id (and Text1 the plan id
// again, which `schedule: {link: {by: field, field: Text1}}` reads back), finish-to-start links
// with their lags, a Start No Earlier Than constraint at its simulated start, every agent a
// resource assigned to its tasks.
std::string writeMsProject(const ExportedSchedule& schedule, long long startEpochSeconds);
// CSV: one row a task (docs/schedules.md, "Export").
std::string writeScheduleCsv(const ExportedSchedule& schedule, long long startEpochSeconds);

inline constexpr std::string_view kScheduleCsvHeader =
    "id,kind,agent,crew,component,start_s,end_s,duration_s,start,finish,after,feasible,reason_code\n";
inline constexpr std::string_view kMsProjectComment = "<!-- rubicon schedule export (docs/schedules.md) -->";

}  // namespace rubicon::schedules
