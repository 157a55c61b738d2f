# rubicon_text: the text front-end rubicon's small languages share, as robot files, behaviour
# scripts, site descriptions, step scripts and task plans use it: the lexer, expressions with units
# (parser, and the compiler that checks dimensions and makes engine::Expression programs), the
# transform language, built-in shapes written in YAML, and strict located YAML reading. It knows
# nothing of robot files, behaviours or scenes.
add_library(rubicon_text
  src/lexer.cpp
  src/expression_parser.cpp
  src/expression_compiler.cpp
  src/yaml_reader.cpp
  src/transform_text.cpp
  src/shape_text.cpp
)
add_library(rubicon::text ALIAS rubicon_text)
target_include_directories(rubicon_text PUBLIC include)
target_link_libraries(rubicon_text
  PUBLIC rubicon::engine yaml-cpp
  PRIVATE rubicon::io fmt::fmt rubicon_warnings)
