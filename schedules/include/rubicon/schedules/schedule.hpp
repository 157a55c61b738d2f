#pragma once
// A schedule as MS Project's XML interchange format (MSPDI) states it (docs/schedules.md): its
// tasks, with their durations and links, its resources and their assignments, and each task's
// custom fields. Read by readMsProject; durations and lags are seconds.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::schedules {

// MSPDI's PredecessorLink Type: 0 finish-to-finish, 1 finish-to-start, 2 start-to-finish,
// 3 start-to-start.
enum class LinkType : std::uint8_t { finish_finish = 0, finish_start = 1, start_finish = 2, start_start = 3 };
const char* describe(LinkType type);  // "finish-to-start"

// MSPDI's LagFormat codes that rubicon writes: hours of working time, and elapsed hours.
inline constexpr int kLagFormatHours = 5, kLagFormatElapsedHours = 6;
// Whether a LagFormat is elapsed time: em 4, eh 6, ed 8, ew 10, emo 12 (and their estimated forms
// 36 to 44, even); the working formats are m 3, h 5, d 7, w 9, mo 11 (35 to 43, odd).
bool elapsedLagFormat(long long format);

struct ScheduleLink {
    long long predecessorUid = 0;
    LinkType type = LinkType::finish_start;
    double lag = 0.0;      // seconds (LinkLag is tenths of a minute); negative: a lead
    bool elapsed = false;  // LagFormat elapsed (ed, eh, em, ew, emo): continuous time, not working time
    SourceLocation where;
};

struct ScheduleTask {
    long long uid = 0, id = 0;
    std::string name;
    double duration = 0.0;  // seconds
    bool summary = false, milestone = false;
    int outlineLevel = 1;
    std::vector<ScheduleLink> predecessors;
    // Custom fields (ExtendedAttribute) by the field's name ("Text1") and, where the project
    // declares one, by its alias too.
    std::map<std::string, std::string> fields;
    std::vector<long long> resources;              // UIDs of the resources assigned to it
    std::vector<SourceLocation> assignmentsWhere;  // each one's <Assignment>, in the order of `resources`
    SourceLocation where;                          // its <Task> element
    SourceLocation durationWhere;                  // its <Duration>, or the task where it has none
    // "task UID 12 'Place W-1'": how messages name it.
    std::string label() const;
};

struct ScheduleResource {
    long long uid = 0;
    std::string name;
};

struct Schedule {
    std::filesystem::path file;
    std::string name;
    std::optional<std::string> startDate;  // the project's StartDate as written, if it has one
    std::vector<ScheduleTask> tasks;       // the file's order (a summary before the tasks under it)
    std::vector<ScheduleResource> resources;
    std::size_t assignments = 0;
    std::size_t links() const;
    // The task with this UID, or null.
    const ScheduleTask* task(long long uid) const;
    // The resource with this UID, or null.
    const ScheduleResource* resource(long long uid) const;
};

// Reads an MSPDI file (at most 64 MiB); throws InputError with every problem found, each at its
// file:line:column and naming the task's UID and field: not XML (a truncated file), not MSPDI, a
// duration that is not ISO 8601, a link to a task the file does not have, a duplicate UID.
Schedule readMsProject(const std::filesystem::path& path);
// The same of text already read; `path` names it in messages.
Schedule parseMsProject(const std::string& text, const std::filesystem::path& path);

// An ISO 8601 duration as MSPDI writes one ("PT8H0M0S", "PT0.5H", "P1DT2H"; a day is 24 hours)
// in seconds; none where the text is not one.
std::optional<double> parseIsoDuration(const std::string& text);

}  // namespace rubicon::schedules
