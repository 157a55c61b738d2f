# rubicon_schedules: construction schedules in MS Project's XML interchange format (MSPDI, which
# MS Project, ProjectLibre and GanttProject write): reading one with its located errors, the rule
# that links its tasks to a plan's (predecessors, lags, durations), and writing a simulated
# schedule back out as MSPDI and CSV, from the run's report (docs/schedules.md). It knows nothing
# of robots or plans' files: the plan loader and the command line give it what it needs.
find_package(pugixml REQUIRED)
add_library(rubicon_schedules
  src/msproject_reader.cpp
  src/iso_duration.cpp
  src/schedule_link.cpp
  src/schedule_writer.cpp
  src/run_schedule.cpp
  src/schedule_resources.cpp
)
add_library(rubicon::schedules ALIAS rubicon_schedules)
target_include_directories(rubicon_schedules PUBLIC include)
target_link_libraries(rubicon_schedules
  PUBLIC rubicon::engine rubicon::runs
  PRIVATE rubicon::io pugixml::pugixml fmt::fmt rubicon_warnings)
