# rubicon_runs: what a simulation leaves for others to read: replay files, traces and run
# folders (checked against their manifests), and the audit of a run. Render needs only this of
# scenes.
add_library(rubicon_runs
  src/replay.cpp
  src/run_folder.cpp
  src/replay_audit.cpp
  src/trace_reader.cpp
  src/run_report.cpp
  src/floors.cpp
  src/calendar.cpp
)
add_library(rubicon::runs ALIAS rubicon_runs)
# Time zones (Howard Hinnant's date, the library C++20's <chrono> zones came from: g++ 12's
# libstdc++ has no std::chrono::locate_zone), read from the system's tzdata.
find_package(date CONFIG REQUIRED)
target_include_directories(rubicon_runs PUBLIC include)
target_link_libraries(rubicon_runs
  PUBLIC rubicon::engine rubicon::io
  PRIVATE nlohmann_json::nlohmann_json date::date-tz rubicon_warnings)

# rubicon_scenes: what is being built and where: site objects, step scripts, task plans, the
# demonstration building's generator, the simulation of a plan, and its reports. The shipped
# scenes live beside it in this folder.
add_library(rubicon_scenes
  src/site.cpp
  src/step_script.cpp
  src/task_plan.cpp
  src/component_source.cpp
  src/plan_schedule.cpp
  src/calendar_plan.cpp
  src/building.cpp
  src/building_robots.cpp
  src/simulation.cpp
  src/feasibility.cpp
  src/lift_thresholds.cpp
  src/lifts.cpp
  src/report.cpp
  src/calendar_report.cpp
  src/run_writer.cpp
  src/trace.cpp
  src/explain.cpp
)
add_library(rubicon::scenes ALIAS rubicon_scenes)
target_include_directories(rubicon_scenes PUBLIC include)
target_link_libraries(rubicon_scenes
  PUBLIC rubicon::engine rubicon::text rubicon::robots rubicon::behaviours rubicon::runs
  PRIVATE nlohmann_json::nlohmann_json rubicon::schedules rubicon_warnings)
