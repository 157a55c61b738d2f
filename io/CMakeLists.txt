# rubicon_io: files in and out, safely (docs/cli.md, "Outputs"; docs/reliability.md, "Bounds"):
# inputs read with a limit from any kind of file, outputs staged and committed all at once under
# one policy for every command that writes, run folders' manifests, content hashes, and the
# interruption flag that SIGINT and SIGTERM set. It knows nothing of robots or plans.
add_library(rubicon_io
  src/interrupt.cpp
  src/input_file.cpp
  src/hash.cpp
  src/manifest.cpp
  src/output_transaction.cpp
)
add_library(rubicon::io ALIAS rubicon_io)
target_include_directories(rubicon_io PUBLIC include PRIVATE src)
target_link_libraries(rubicon_io
  PUBLIC fmt::fmt
  PRIVATE PkgConfig::XXHASH nlohmann_json::nlohmann_json rubicon_warnings)
