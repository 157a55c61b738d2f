# rubicon_engine: the immutable robot model, kinematics, motion rules, and the Bullet collision
# world with step validation and the independent audit. It parses no files.
add_library(rubicon_engine
  src/units.cpp
  src/diagnostics.cpp
  src/markup_text.cpp
  src/expression.cpp
  src/robot_model.cpp
  src/kinematics.cpp
  src/motion.cpp
  src/shapes.cpp
  src/collision_world.cpp
  src/step_check.cpp
  src/swept_volume.cpp
  src/audit.cpp
  src/audit_between.cpp
  src/pose_audit.cpp
  src/inverse_kinematics.cpp
  src/steering.cpp
)
add_library(rubicon::engine ALIAS rubicon_engine)
target_include_directories(rubicon_engine PUBLIC include)
target_link_libraries(rubicon_engine
  PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE PkgConfig::BULLET rubicon_warnings)
