# rubicon_robots: robot description files (YAML): the robot-file loader (parameters, rules,
# frames, parts, load chart into an engine::RobotModel), and mesh import with convex splitting.
# It reads them with the shared text front-end (rubicon_text, text/). The shipped robot files
# live beside it in this folder.
add_library(rubicon_robots
  src/robot_file.cpp
  src/robot_parts.cpp
  src/mesh_import.cpp
)
add_library(rubicon::robots ALIAS rubicon_robots)
target_include_directories(rubicon_robots PUBLIC include)
target_link_libraries(rubicon_robots
  PUBLIC rubicon::text rubicon::engine yaml-cpp
  PRIVATE rubicon::io assimp::assimp ${BULLET_HACD_LIBRARY} rubicon_warnings)
target_include_directories(rubicon_robots SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
