# Google Benchmark programs (not run by ctest; docs/performance.md says how to run them).
add_executable(step_validation_bench step_validation_bench.cpp)
target_compile_definitions(step_validation_bench PRIVATE RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
target_include_directories(step_validation_bench PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(step_validation_bench PRIVATE rubicon::engine rubicon::robots PkgConfig::BULLET benchmark::benchmark rubicon_warnings)

add_executable(behaviour_bench behaviour_bench.cpp)
target_compile_definitions(behaviour_bench PRIVATE RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
target_link_libraries(behaviour_bench PRIVATE rubicon::behaviours rubicon::robots benchmark::benchmark rubicon_warnings)

# VideoWriter's frames a second at 1280x720 per libx264 preset and thread count (docs/rendering.md).
add_executable(encode_bench encode_bench.cpp)
target_link_libraries(encode_bench PRIVATE rubicon::render benchmark::benchmark rubicon_warnings)

# The renderer's frames a second on the 40-unit building at 1280x720, without encoding.
add_executable(render_bench render_bench.cpp)
target_compile_definitions(render_bench PRIVATE RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
target_link_libraries(render_bench PRIVATE rubicon::render rubicon::scenes rubicon_test_support fmt::fmt benchmark::benchmark rubicon_warnings)

# The planner behind the scripts on seeded obstacle courses (docs/performance.md).
add_executable(planner_bench planner_bench.cpp)
target_compile_definitions(planner_bench PRIVATE RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
target_link_libraries(planner_bench PRIVATE rubicon::scenes rubicon::behaviours fmt::fmt rubicon_warnings)
# A few courses of each kind, so that the benchmark cannot rot between its runs: it must run them
# all and print both tables.
add_test(NAME planner_bench_runs COMMAND planner_bench --crane 3 --tow 3)
set_tests_properties(planner_bench_runs PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "### crane: 3 courses.*### tow: 3 courses")
