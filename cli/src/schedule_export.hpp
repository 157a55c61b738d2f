#pragma once
// `rubicon export RUN --msproject OUT.xml --csv OUT.csv [--start YYYY-MM-DDThh:mm]`: a simulated
// run's schedule for a scheduler's own tool (docs/schedules.md, "Export").

#include <filesystem>
#include <string>

#include "rubicon/io/output.hpp"

namespace rubicon::cli {

struct ScheduleExportOptions {
    std::filesystem::path msproject, csv;  // empty: not asked for
    std::string start;                     // --start; empty: the default (kDefaultExportStart)
    bool wanted() const { return !msproject.empty() || !csv.empty(); }
};

// Where the exported schedule starts when --start is not given. When report.json carries the
// plan's calendar (its start date and time), that is to be the default instead: this is the one
// place to take it from.
inline constexpr const char* kDefaultExportStart = "2027-01-04T08:00";

// Checks the options (ArgumentError), declares the outputs to `outputs`, then reads the run's
// report and writes them staged; returns the lines to print. Call before outputs.commit().
std::string exportSchedule(const std::filesystem::path& run, const ScheduleExportOptions& options, io::OutputTransaction& outputs);

}  // namespace rubicon::cli
