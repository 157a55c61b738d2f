#pragma once
// A simulated run's schedule, as the writers take it (schedule_writer.hpp): the run's report read
// back (scenes::readRunReport) as its tasks, their simulated times and links.

#include "rubicon/scenes/run_report.hpp"
#include "rubicon/schedules/schedule_writer.hpp"

namespace rubicon::schedules {

ExportedSchedule scheduleOfRun(const scenes::RunReport& report);

}  // namespace rubicon::schedules
