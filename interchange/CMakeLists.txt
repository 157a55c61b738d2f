# rubicon_interchange: other programs' files in and out. `rubicon import csv`: a table of
# components (RFC 4180 CSV, every cell located) as the components and tasks of a task plan, whose
# site and agents come from a base plan (docs/import.md). The reading of CSV, the mapping of rows
# and the writing of the plan are apart; the plan written is checked by the plan loader.
add_library(rubicon_interchange
  src/csv_reader.cpp
  src/csv_columns.cpp
  src/component_rows.cpp
  src/row_places.cpp
  src/row_tasks.cpp
  src/plan_writer.cpp
  src/csv_import.cpp
  # `rubicon import ifc` (docs/import.md, "IFC"): IFC++ only in ifc_model.cpp.
  src/ifc_model.cpp
  src/ifc_step_text.cpp
  src/ifc_side_file.cpp
  src/ifc_densities.cpp
  src/ifc_units.cpp
  src/ifc_import.cpp
)
add_library(rubicon::interchange ALIAS rubicon_interchange)
target_include_directories(rubicon_interchange PUBLIC include)
target_link_libraries(rubicon_interchange
  PUBLIC rubicon::engine rubicon::text
  PRIVATE rubicon::scenes fmt::fmt yaml-cpp IFCPP::IFCPP rubicon_warnings)
# IFC++'s headers put shared_ptr, vec3 and every Ifc* class in the global namespace, and its
# geometry converter is header-only and slow: ifc_model.cpp is compiled alone in a unity build too.
set_source_files_properties(src/ifc_model.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
