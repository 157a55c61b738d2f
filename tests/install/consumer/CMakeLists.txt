# A project of someone else's that uses rubicon's libraries from an install (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(rubicon_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(rubicon 0.1 REQUIRED)
add_executable(load_robot load_robot.cpp)
target_link_libraries(load_robot PRIVATE rubicon::robots)
target_compile_definitions(load_robot PRIVATE RUBICON_DATA_DIR="${RUBICON_DATA_DIR}")
