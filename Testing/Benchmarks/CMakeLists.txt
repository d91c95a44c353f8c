# Benchmarks: executables that print figures (medians of repeated runs, ratios against the peer
# measured in the same run). Not tests.
include(${CMAKE_CURRENT_SOURCE_DIR}/NormalsBenchmark.cmake)
