# `cmake --install build [--prefix DIR]` (docs/building.md): the program in bin/, the shipped robots,
# behaviours and plans in share/rubicon/ in the layout the plans name them by (a plan reaches its
# robot files as ../../robots/...), the documents in share/doc/rubicon/, and the libraries with
# their headers and a CMake package (find_package(rubicon)) for other projects.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RUBICON_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/rubicon CACHE STRING
  "where the shipped robots, behaviours and plans go, under the prefix")
set(RUBICON_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rubicon CACHE STRING
  "where the CMake package (rubiconConfig.cmake) goes, under the prefix")

# An installed rubicon finds the shipped robots and behaviours (generate-building names them in the
# plans it writes) from where it is, so that the prefix can still be chosen at install time.
if(IS_ABSOLUTE ${RUBICON_INSTALL_DATADIR})
  set(data_folder ${RUBICON_INSTALL_DATADIR})
else()
  set(data_folder ${CMAKE_INSTALL_PREFIX}/${RUBICON_INSTALL_DATADIR})
endif()
file(RELATIVE_PATH data_from_program ${CMAKE_INSTALL_FULL_BINDIR} ${data_folder})
set_property(SOURCE ${PROJECT_SOURCE_DIR}/cli/src/shipped_data.cpp TARGET_DIRECTORY rubicon APPEND PROPERTY
  COMPILE_DEFINITIONS RUBICON_INSTALLED_DATA_FROM_PROGRAM="${data_from_program}")
install(TARGETS rubicon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The shipped data, each file where the plans expect it relative to the others.
install(DIRECTORY robots/ DESTINATION ${RUBICON_INSTALL_DATADIR}/robots FILES_MATCHING PATTERN "*.robot.yaml"
  PATTERN include EXCLUDE PATTERN src EXCLUDE)
install(DIRECTORY behaviours/ DESTINATION ${RUBICON_INSTALL_DATADIR}/behaviours FILES_MATCHING PATTERN "*.motion"
  PATTERN include EXCLUDE PATTERN src EXCLUDE)
install(DIRECTORY scenes/ DESTINATION ${RUBICON_INSTALL_DATADIR}/scenes FILES_MATCHING PATTERN "*.yaml" PATTERN "*.csv"
  PATTERN include EXCLUDE PATTERN src EXCLUDE)

install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md third_party_notes.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL)

# Bash completion, where bash-completion looks for it: the script `rubicon completion bash` prints
# (docs/cli.md, "Shell completion"), made at install time by the program being installed, so it
# completes what that program accepts. A rubicon without the command installs no completion.
set(completion_script ${CMAKE_CURRENT_BINARY_DIR}/rubicon.bash-completion)
install(CODE "
  execute_process(COMMAND \"$<TARGET_FILE:rubicon>\" completion bash OUTPUT_FILE \"${completion_script}\"
    RESULT_VARIABLE completion_status ERROR_QUIET)
  if(completion_status EQUAL 0)
    file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/bash-completion/completions\"
      TYPE FILE RENAME rubicon FILES \"${completion_script}\")
  else()
    message(STATUS \"No bash completion: this rubicon has no 'completion bash' command\")
  endif()")

# The instrumented builds (.ci/sanitize, .ci/fuzz) link a source of the tree into every program
# and are not for installing: they export no package.
if(RUBICON_SANITIZE OR RUBICON_FUZZ)
  return()
endif()

set(rubicon_libraries rubicon_io rubicon_engine rubicon_text rubicon_robots rubicon_behaviours rubicon_runs
  rubicon_schedules rubicon_scenes rubicon_render rubicon_interchange rubicon_studies)

# The libraries name their headers by their source folder; an installed library must name the
# installed copy instead, or the export refuses a path inside the source tree.
foreach(library IN LISTS rubicon_libraries)
  get_target_property(folders ${library} INTERFACE_INCLUDE_DIRECTORIES)
  set(exported_folders "")
  foreach(folder IN LISTS folders)
    list(APPEND exported_folders "$<BUILD_INTERFACE:${folder}>")
  endforeach()
  list(APPEND exported_folders "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  set_target_properties(${library} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${exported_folders}")
  # The exported name is the one the build uses: rubicon::engine for rubicon_engine.
  string(REPLACE "rubicon_" "" short_name ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${short_name})
  get_target_property(source_dir ${library} SOURCE_DIR)
  install(DIRECTORY ${source_dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

# The libraries are static: what they link privately (the warnings' interface target, OMPL's) is
# part of what a consumer links, so it is exported with them.
install(TARGETS ${rubicon_libraries} rubicon_warnings rubicon_ompl EXPORT rubiconTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT rubiconTargets NAMESPACE rubicon:: DESTINATION ${RUBICON_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/rubiconConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rubiconConfig.cmake INSTALL_DESTINATION ${RUBICON_INSTALL_CMAKEDIR}
  PATH_VARS RUBICON_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rubiconConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rubiconConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rubiconConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/FindIFCPP.cmake DESTINATION ${RUBICON_INSTALL_CMAKEDIR})
