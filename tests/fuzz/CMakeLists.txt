# The fuzz targets, one per input format: motion scripts, robot files, task plans, replays.
#
# With -DRUBICON_FUZZ=ON (clang; .ci/fuzz configures build-fuzz/) they are libFuzzer programs:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DRUBICON_FUZZ=ON
# and everything in that build is compiled with coverage and AddressSanitizer + UBSan.
#
# In the normal build (and the sanitizer build) the same targets are linked with run_inputs.cpp,
# a main that feeds files to LLVMFuzzerTestOneInput, and ctest runs each over its seed corpus and
# its regressions: tests/fuzz/regressions/<format>/, where every input a fuzzer ever failed on is
# kept (tests/fuzz/README.md).
# rubicon_fuzzer(<target> <format> LIBRARIES ... SEEDS <files the normal build also runs>)
function(rubicon_fuzzer name format)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "LIBRARIES;SEEDS")
  add_executable(${name} ${name}.cpp)
  target_compile_definitions(${name} PRIVATE RUBICON_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} rubicon_warnings)
  if(RUBICON_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name} PRIVATE run_inputs.cpp)
    add_test(NAME fuzz_regressions_${format}
      COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${format} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${format} ${arg_SEEDS})
    set_tests_properties(fuzz_regressions_${format} PROPERTIES TIMEOUT 300)
  endif()
endfunction()

set(root ${PROJECT_SOURCE_DIR})
file(GLOB motion_seeds ${root}/behaviours/*.motion)
file(GLOB robot_seeds ${root}/robots/*.robot.yaml ${root}/tests/data/*.robot.yaml)
file(GLOB_RECURSE plan_seeds ${root}/scenes/*.plan.yaml ${root}/tests/data/plans/*.yaml)
rubicon_fuzzer(motion_fuzzer motion LIBRARIES rubicon::behaviours rubicon::robots SEEDS ${motion_seeds})
rubicon_fuzzer(robot_fuzzer robot LIBRARIES rubicon::robots rubicon::engine SEEDS ${robot_seeds})
rubicon_fuzzer(plan_fuzzer plan LIBRARIES rubicon::scenes SEEDS ${plan_seeds})
rubicon_fuzzer(replay_fuzzer replay LIBRARIES rubicon::scenes)
