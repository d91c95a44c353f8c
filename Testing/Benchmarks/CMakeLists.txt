# Benchmarks: executables that print figures (medians of repeated runs, ratios against the peer
# measured in the same run). Not tests.
include(${CMAKE_CURRENT_SOURCE_DIR}/NormalsBenchmark.cmake)

add_executable(BenchRender BenchRender.cxx)
target_link_libraries(BenchRender PRIVATE ScanShade::Filters VTK::CommonCore VTK::FiltersSources
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS BenchRender
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
