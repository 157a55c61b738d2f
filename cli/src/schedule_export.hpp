#pragma once
// `rubicon export RUN --msproject OUT.xml --csv OUT.csv [--start YYYY-MM-DDThh:mm]`: a simulated
// run's schedule for a scheduler's own tool (docs/schedules.md, "Export").

#include <filesystem>
#include <string>

#include "rubicon/io/output.hpp"

namespace rubicon::cli {

struct ScheduleExportOptions {
    std::filesystem::path msproject, csv;  // empty: not asked for
    std::string start;                     // --start; empty: the calendar's start, or kDefaultExportStart
    bool wanted() const { return !msproject.empty() || !csv.empty(); }
};

// Where the exported schedule starts when --start is not given and the run has no calendar (one
// that has starts at its calendar's start).
inline constexpr const char* kDefaultExportStart = "2027-01-04T08:00";

// Checks the options (ArgumentError), declares the outputs to `outputs`, then reads the run's
// report and writes them staged; returns the lines to print. Call before outputs.commit().
std::string exportSchedule(const std::filesystem::path& run, const ScheduleExportOptions& options, io::OutputTransaction& outputs);

}  // namespace rubicon::cli
