# find_package(ScanShade) from an installed tree, in a project of its own.
add_test(NAME Install.DownstreamProject
  COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Project"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDownstream.cmake")
set_tests_properties(Install.DownstreamProject PROPERTIES TIMEOUT 600 LABELS install)
