#include "schedule_export.hpp"

#include <fmt/format.h>

#include "render_command.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "rubicon/schedules/run_schedule.hpp"
#include "rubicon/schedules/schedule_writer.hpp"

namespace rubicon::cli {

namespace {

bool isExportedMsProject(std::string_view b) {
    const std::size_t end = b.find('\n');
    return end != std::string_view::npos && b.substr(end + 1).starts_with(schedules::kMsProjectComment);
}
bool isExportedCsv(std::string_view b) { return b.starts_with(schedules::kScheduleCsvHeader); }

}  // namespace

std::string exportSchedule(const std::filesystem::path& run, const ScheduleExportOptions& options, io::OutputTransaction& outputs) {
    const scenes::RunReport report = scenes::readRunReport(run / "report.json");
    // A run on a calendar starts at the calendar's start (to the minute), unless --start says otherwise.
    const std::string defaultStart = report.calendar ? report.calendar->start.substr(0, 16) : std::string(kDefaultExportStart);
    const std::string startText = options.start.empty() ? defaultStart : options.start;
    const std::optional<long long> start = schedules::parseStartDate(startText);
    if (!start)
        throw ArgumentError(
            fmt::format("--start is a date and time YYYY-MM-DDThh:mm from 1984 on, like 2027-01-04T08:00; got '{}'", printable(startText)));
    std::filesystem::path xml, csv;
    if (!options.msproject.empty()) xml = outputs.file({options.msproject, "the MS Project XML file (--msproject)", isExportedMsProject, true});
    if (!options.csv.empty()) csv = outputs.file({options.csv, "the schedule's CSV file (--csv)", isExportedCsv, true});
    const schedules::ExportedSchedule schedule = schedules::scheduleOfRun(report);
    std::string said;
    if (!xml.empty()) {
        outputs.write(xml, schedules::writeMsProject(schedule, *start));
        said += fmt::format("wrote {}: {} tasks from {}\n", printable(options.msproject.string()), schedule.tasks.size(), startText);
    }
    if (!csv.empty()) {
        outputs.write(csv, schedules::writeScheduleCsv(schedule, *start));
        said += fmt::format("wrote {}: {} tasks from {}\n", printable(options.csv.string()), schedule.tasks.size(), startText);
    }
    return said;
}

}  // namespace rubicon::cli
