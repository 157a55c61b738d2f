# rubicon_studies: studies of many variants of one plan (docs/studies.md): the study file, its
# variants (the base plan with the axes' values applied to its YAML, loaded by the plan loader),
# the figures collected from each run, the results folder (a file per variant, so that a rerun
# does only what is missing), the table and page of all of them, and the Slurm job array that
# runs slices of them on a cluster.
add_library(rubicon_studies
  src/study_file.cpp
  src/variants.cpp
  src/figures.cpp
  src/study_folder.cpp
  src/study_table.cpp
  src/study_page.cpp
  src/slurm.cpp
)
add_library(rubicon::studies ALIAS rubicon_studies)
target_include_directories(rubicon_studies PUBLIC include)
target_link_libraries(rubicon_studies
  PUBLIC rubicon::engine rubicon::text rubicon::scenes rubicon::io
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt yaml-cpp rubicon_warnings)
