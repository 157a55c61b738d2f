# The rubicon command-line program.
add_executable(rubicon
  src/main.cpp
  src/console.cpp
  src/outputs.cpp
  src/validate_command.cpp
  src/steps_command.cpp
  src/plan_commands.cpp
  src/generate_command.cpp
  src/progress_bar.cpp
  src/render_command.cpp
  src/schedule_export.cpp
  src/view_command.cpp
  src/explain_command.cpp
  src/audit_command.cpp
  src/shipped_data.cpp
  src/choice_option.cpp
  src/usage_errors.cpp
  src/completion.cpp
  src/import_command.cpp
  src/study_command.cpp
  src/study_slurm.cpp
)
set_target_properties(rubicon PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(rubicon PRIVATE rubicon::engine rubicon::io rubicon::text rubicon::robots rubicon::behaviours rubicon::scenes rubicon::schedules rubicon::render rubicon::interchange rubicon::studies CLI11::CLI11 nlohmann_json::nlohmann_json rubicon_warnings)
target_compile_definitions(rubicon PRIVATE RUBICON_VERSION="${PROJECT_VERSION}")
# generate-building names the shipped robots and behaviours relative to the plan it writes; only the
# file that finds them knows the source tree, so that a clone elsewhere compiles the rest to the
# same objects (the compiler cache, docs/building.md).
set_property(SOURCE src/shipped_data.cpp APPEND PROPERTY COMPILE_DEFINITIONS RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
