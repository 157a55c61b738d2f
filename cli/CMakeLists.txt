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
  src/view_command.cpp
  src/explain_command.cpp
  src/audit_command.cpp
  src/choice_option.cpp
  src/usage_errors.cpp
  src/completion.cpp
)
set_target_properties(rubicon PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(rubicon PRIVATE rubicon::engine rubicon::io rubicon::text rubicon::robots rubicon::behaviours rubicon::scenes rubicon::render CLI11::CLI11 nlohmann_json::nlohmann_json rubicon_warnings)
# generate-building names the shipped robots and behaviours relative to the plan it writes.
target_compile_definitions(rubicon PRIVATE RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}" RUBICON_VERSION="${PROJECT_VERSION}")
