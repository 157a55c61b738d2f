cmake_minimum_required(VERSION 3.25)
project(rubicon VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RUBICON_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(RUBICON_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RUBICON_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RUBICON_FUZZ "Build the libFuzzer targets (clang; instruments everything)" OFF)
option(RUBICON_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (.ci/sanitize)" OFF)

if(RUBICON_SANITIZE)
  # Every report is fatal (-fno-sanitize-recover=all); .ci/sanitize sets ASAN_OPTIONS, UBSAN_OPTIONS
  # and the leak suppressions (docs/reliability.md). Third-party libraries are not instrumented.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Eigen takes its own aligned allocator when __SANITIZE_ADDRESS__ is defined; OMPL, built without
  # it, frees with plain free() what the instrumented program's Eigen templates (which the dynamic
  # linker shares with it) allocated: a bad free. glibc's and ASan's malloc align to 16 bytes on
  # x86-64, which is all Eigen needs here, so both sides keep to malloc and free.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # Libraries stay loaded until exit, so that LeakSanitizer can name the library a leak comes from
  # (tests/sanitizer/keep_libraries_loaded.cpp): one source in every program.
  add_library(rubicon_keep_libraries_loaded INTERFACE)
  target_sources(rubicon_keep_libraries_loaded INTERFACE
    $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${PROJECT_SOURCE_DIR}/tests/sanitizer/keep_libraries_loaded.cpp>)
  link_libraries(rubicon_keep_libraries_loaded)
  add_link_options(-Wl,--export-dynamic-symbol=dlclose)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # GCC's macro for "built with AddressSanitizer", which clang 14 does not define (it has
    # __has_feature); tests that scale their time and memory bounds under ASan look for it.
    # libstdc++ takes the same branch either way, Eigen the one it takes under gcc's ASan.
    add_compile_definitions(__SANITIZE_ADDRESS__=1)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's -Wmaybe-uninitialized is unreliable with -fsanitize (its manual says so): false
    # positives inside libstdc++'s std::function and std::regex. The normal build keeps it.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

if(RUBICON_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RUBICON_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every rubicon target gets the same warnings; third-party headers are included as SYSTEM.
add_library(rubicon_warnings INTERFACE)
target_compile_options(rubicon_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string (GCC bug 105651).
  target_compile_options(rubicon_warnings INTERFACE -Wno-restrict)
endif()
if(RUBICON_WERROR)
  target_compile_options(rubicon_warnings INTERFACE -Werror)
endif()

find_package(PkgConfig REQUIRED)
# Double-precision Bullet: single precision loses hits far from the origin (docs/collision.md).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp 5.2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# OMPL, the motion planner behind the behaviours (docs/motion-language.md, "Search"). Its own CMake
# and pkg-config files name Boost libraries and -std=c++14 that rubicon does not need; the library
# itself is all it takes.
find_path(OMPL_INCLUDE_DIR ompl/base/Planner.h PATH_SUFFIXES ompl-1.5 REQUIRED)
find_library(OMPL_LIBRARY NAMES ompl REQUIRED)
add_library(rubicon_ompl INTERFACE)
target_include_directories(rubicon_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(rubicon_ompl INTERFACE ${OMPL_LIBRARY})
# Content hashes of run folders' files and run ids (XXH3, 128 bits).
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# Offscreen GL: OSMesa, or EGL without a surface where Mesa has no OSMesa (Mesa 25.1 on). GL
# itself is reached only through the context's getProcAddress, never linked (libOpenGL and
# libOSMesa export the same symbols; docs/rendering.md).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# Text in the pictures' overlay, drawn from a font file.
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)

# IFC++ and Carve, the IFC reader behind `rubicon import ifc` (cmake/FindIFCPP.cmake).
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(IFCPP REQUIRED)

# Bullet's extras: HACD splits non-convex meshes into convex parts.
find_library(BULLET_HACD_LIBRARY NAMES HACD-float64 REQUIRED)

add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(text)
add_subdirectory(robots)
add_subdirectory(behaviours)
add_subdirectory(schedules)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(interchange)
add_subdirectory(studies)
add_subdirectory(cli)
include(cmake/install.cmake)

if(RUBICON_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# The fuzz targets: libFuzzer programs with RUBICON_FUZZ; otherwise ctest replays their corpora and
# regressions through them (tests/fuzz/CMakeLists.txt).
if(RUBICON_FUZZ OR RUBICON_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
