# rubicon_behaviours: the motion language (lexer shared with text/, parser, binder,
# interpreter), generate-and-test: running a behaviour and a pick-and-place in a collision world,
# and the motion planner (OMPL) behind the scripts. The shipped behaviour scripts live beside it in
# this folder.
add_library(rubicon_behaviours
  src/parser.cpp
  src/binder.cpp
  src/interpreter.cpp
  src/resting.cpp
  src/planner.cpp
  src/runner.cpp
)
add_library(rubicon::behaviours ALIAS rubicon_behaviours)
target_include_directories(rubicon_behaviours PUBLIC include PRIVATE src)
target_link_libraries(rubicon_behaviours PUBLIC rubicon::engine rubicon::text PRIVATE rubicon_ompl rubicon_warnings)
