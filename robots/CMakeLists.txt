# rubicon_robots: robot description files (YAML) and the text front-end rubicon's languages
# share: the lexer, expressions with units, transforms, located YAML reading, mesh import.
# The shipped robot files live beside it in this folder.
add_library(rubicon_robots
  src/lexer.cpp
  src/expression_parser.cpp
  src/expression_compiler.cpp
  src/yaml_reader.cpp
  src/transform_text.cpp
  src/robot_file.cpp
  src/robot_parts.cpp
  src/shape_text.cpp
  src/mesh_import.cpp
)
add_library(rubicon::robots ALIAS rubicon_robots)
target_include_directories(rubicon_robots PUBLIC include)
target_link_libraries(rubicon_robots
  PUBLIC rubicon::engine rubicon::io yaml-cpp
  PRIVATE assimp::assimp ${BULLET_HACD_LIBRARY} rubicon_warnings)
target_include_directories(rubicon_robots SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
