# rubicon's tests: GoogleTest suites run by ctest, command-line tests, and the benchmarks.
add_library(rubicon_test_support STATIC support/test_support.cpp support/scenes.cpp support/run_folders.cpp support/report_collector.cpp)
target_include_directories(rubicon_test_support PUBLIC support)
# Paths of this tree and build folder are given only to the sources that use them, so that a clone
# elsewhere compiles every other test source to the same object (the compiler cache, docs/building.md).
target_compile_definitions(rubicon_test_support PRIVATE RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
target_link_libraries(rubicon_test_support PUBLIC rubicon::engine rubicon::robots rubicon::behaviours rubicon::scenes GTest::gtest PRIVATE rubicon_warnings)

include(GoogleTest)
# Every test that may run rubicon keeps the report.json files it leaves in one folder, and
# schema_test_outputs checks them against docs/schemas/report.schema.json after the others
# (tests/schemas/test_outputs_test.py); the folder is emptied first.
set(RUBICON_TEST_REPORTS ${CMAKE_CURRENT_BINARY_DIR}/test-reports)
set(rubicon_test_reports_kept FIXTURES_REQUIRED test_reports ENVIRONMENT RUBICON_TEST_REPORTS=${RUBICON_TEST_REPORTS})
add_test(NAME test_reports_emptied COMMAND ${CMAKE_COMMAND} -E rm -rf ${RUBICON_TEST_REPORTS})
set_tests_properties(test_reports_emptied PROPERTIES FIXTURES_SETUP test_reports)
function(rubicon_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rubicon_test_support GTest::gtest_main rubicon_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ${rubicon_test_reports_kept})
endfunction()

rubicon_test(io_tests
  io/input_file_test.cpp
  io/output_transaction_test.cpp
)
target_link_libraries(io_tests PRIVATE rubicon::io)

rubicon_test(engine_tests
  engine/expression_test.cpp
  engine/frames_test.cpp
  engine/motion_rules_test.cpp
  engine/step_validation_test.cpp
  engine/audit_test.cpp
  engine/pose_audit_test.cpp
  engine/swept_volume_test.cpp
  engine/inverse_kinematics_test.cpp
  engine/markup_text_test.cpp
)
rubicon_test(text_tests
  text/lexer_test.cpp
  text/expression_compile_test.cpp
)
target_link_libraries(text_tests PRIVATE rubicon::text)
rubicon_test(robots_tests
  robots/robot_file_errors_test.cpp
  robots/robot_contract_test.cpp
  robots/mesh_test.cpp
)
rubicon_test(behaviours_tests
  behaviours/constructs_test.cpp
  behaviours/crane_paper_test.cpp
  behaviours/script_errors_test.cpp
  behaviours/search_command_test.cpp
  behaviours/tow_motor_test.cpp
)
rubicon_test(scenes_tests
  scenes/step_script_test.cpp
  scenes/task_plan_test.cpp
  scenes/simulation_test.cpp
  scenes/fixed_hash_test.cpp
  scenes/replay_test.cpp
  scenes/planner_scene_test.cpp
  scenes/trace_test.cpp
  scenes/replay_audit_test.cpp
  scenes/lift_test.cpp
  scenes/lift_utilisation_test.cpp
  scenes/calendar_test.cpp
  scenes/calendar_lag_test.cpp
)
# The audit's tests run the rubicon command on a doctored run folder too.
set_property(SOURCE scenes/replay_audit_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS RUBICON_PROGRAM="$<TARGET_FILE:rubicon>")
add_dependencies(scenes_tests rubicon)

rubicon_test(render_tests
  render/renderer_test.cpp
  render/video_test.cpp
  render/sequence_test.cpp
  render/gltf_test.cpp
  render/floors_test.cpp
  render/overlay_date_test.cpp
  render/run_fixture.cpp
)
target_link_libraries(render_tests PRIVATE rubicon::render assimp::assimp nlohmann_json::nlohmann_json)

rubicon_test(interchange_tests
  interchange/csv_reader_test.cpp
  interchange/csv_import_test.cpp
  interchange/csv_task_columns_test.cpp
)
target_link_libraries(interchange_tests PRIVATE rubicon::interchange)
rubicon_test(studies_tests studies/study_test.cpp)
target_link_libraries(studies_tests PRIVATE rubicon::studies fmt::fmt)

# `rubicon import ifc`: apart from interchange_tests so that it alone can be built with a sanitizer
# (IFC++ reads untrusted files); it reads the library's private ifc_model.hpp (no IFC++ in it).
rubicon_test(ifc_import_tests ifc/ifc_import_test.cpp)
target_include_directories(ifc_import_tests PRIVATE ${PROJECT_SOURCE_DIR}/interchange/src)
target_link_libraries(ifc_import_tests PRIVATE rubicon::interchange fmt::fmt)

rubicon_test(schedules_tests
  schedules/schedule_test.cpp
  schedules/schedule_resources_test.cpp
  schedules/lag_format_test.cpp
)
target_link_libraries(schedules_tests PRIVATE rubicon::schedules)

rubicon_test(building_tests
  scenes/building_test.cpp
)
target_link_libraries(building_tests PRIVATE rubicon::text)

# Reliability (docs/reliability.md): the bad-input catalogue, determinism, the audit of a whole
# building, limits; most of it runs the rubicon program itself.
rubicon_test(reliability_tests
  reliability/bad_input_test.cpp
  reliability/determinism_test.cpp
  reliability/safety_test.cpp
  reliability/limits_test.cpp
  reliability/output_safety_test.cpp
  reliability/bounds_test.cpp
  reliability/rubicon_process.cpp
)
set_property(SOURCE reliability/rubicon_process.cpp APPEND PROPERTY COMPILE_DEFINITIONS RUBICON_PROGRAM="$<TARGET_FILE:rubicon>"
  RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
set_property(SOURCE reliability/bad_input_test.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  RUBICON_RELIABILITY_CACHE="${CMAKE_CURRENT_BINARY_DIR}/reliability-cache")
add_dependencies(reliability_tests rubicon)

# The command-line program, run as a user would.
add_test(NAME code_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli_import_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/import_test.sh $<TARGET_FILE:rubicon> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_ifc_import_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/ifc_import_test.sh $<TARGET_FILE:rubicon> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:rubicon> ${PROJECT_SOURCE_DIR})
add_test(NAME schedule_cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/schedule_cli_test.sh $<TARGET_FILE:rubicon> ${PROJECT_SOURCE_DIR})
add_test(NAME render_cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_cli_test.sh $<TARGET_FILE:rubicon> ${PROJECT_SOURCE_DIR})
# `cmake --install` into a fresh prefix: the installed program on an installed plan, and a project
# of its own built against the CMake package (docs/building.md).
if(NOT RUBICON_SANITIZE AND NOT RUBICON_FUZZ)
  add_test(NAME install_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_tests PROPERTIES TIMEOUT 300)
endif()
# The viewer's npm packages from npm's cache without the registry, and the message without either.
add_test(NAME offline_npm_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/offline_npm_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(offline_npm_tests PROPERTIES TIMEOUT 120)
# rubicon study (docs/studies.md): here, and through a one-machine Slurm cluster the test starts
# (skipped, with the reason, only where its daemons cannot start).
add_test(NAME cli_study_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_test.sh $<TARGET_FILE:rubicon> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_study_slurm_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_slurm_test.sh $<TARGET_FILE:rubicon> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_study_slurm_tests PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME cli_usage_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/usage_test.sh $<TARGET_FILE:rubicon> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_tests render_cli_tests cli_usage_tests cli_import_tests cli_ifc_import_tests schedule_cli_tests cli_study_tests cli_study_slurm_tests PROPERTIES ${rubicon_test_reports_kept})

# The viewer and the HTML report (docs/viewer.md): the data writer and the report (GoogleTest);
# the page in headless Chromium and the glTF export against the Khronos validator (node scripts,
# with the npm packages the build installed for the viewer).
rubicon_test(viewer_tests viewer/viewer_test.cpp viewer/calendar_axis_test.cpp render/run_fixture.cpp)
target_include_directories(viewer_tests PRIVATE render)
# The charts' calendar axis is tested apart from the page (render/src/calendar_axis.hpp).
target_include_directories(viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
target_link_libraries(viewer_tests PRIVATE rubicon::render nlohmann_json::nlohmann_json fmt::fmt)
set(viewer_test_arguments --rubicon $<TARGET_FILE:rubicon> --root ${PROJECT_SOURCE_DIR} --node-modules ${RUBICON_VIEWER_NODE_MODULES})
add_test(NAME viewer_browser_tests COMMAND ${RUBICON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.js ${viewer_test_arguments})
add_test(NAME viewer_gltf_validator_tests
  COMMAND ${RUBICON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/gltf_validator_test.js ${viewer_test_arguments} --building yes)
add_test(NAME viewer_tools_browser_tests COMMAND ${RUBICON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/tools_test.js ${viewer_test_arguments})
add_test(NAME viewer_lift_colour_browser_tests COMMAND ${RUBICON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/lift_colour_test.js ${viewer_test_arguments})
add_test(NAME viewer_calendar_axis_browser_tests COMMAND ${RUBICON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/calendar_axis_test.js ${viewer_test_arguments})
set_tests_properties(viewer_lift_colour_browser_tests viewer_calendar_axis_browser_tests PROPERTIES TIMEOUT 300)
set_tests_properties(viewer_browser_tests viewer_gltf_validator_tests viewer_tools_browser_tests PROPERTIES TIMEOUT 600)

# The machine interfaces (docs/schemas/, docs/python.md): the JSON Schemas against the loaders and
# the reports of every shipped scene, and the Python package's own tests (python/tests), run by
# Debian's python3 with its python3-jsonschema and python3-yaml (.ci/packages.txt).
find_program(RUBICON_PYTHON NAMES python3 HINTS /usr/bin REQUIRED)
add_test(NAME schema_tests COMMAND ${RUBICON_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schemas/schema_test.py --rubicon $<TARGET_FILE:rubicon>
  --root ${PROJECT_SOURCE_DIR})
add_test(NAME schema_test_outputs COMMAND ${RUBICON_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schemas/test_outputs_test.py
  --root ${PROJECT_SOURCE_DIR} --kept ${RUBICON_TEST_REPORTS})
set_tests_properties(schema_test_outputs PROPERTIES FIXTURES_CLEANUP test_reports ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
add_test(NAME python_results_tests COMMAND ${RUBICON_PYTHON} -m unittest discover -s tests -t . WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/python)
set_tests_properties(schema_tests python_results_tests PROPERTIES TIMEOUT 600
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;RUBICON_PROGRAM=$<TARGET_FILE:rubicon>;RUBICON_SOURCE_ROOT=${PROJECT_SOURCE_DIR}")

if(RUBICON_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
