# Tests of the VTK module: filters and mapper in VTK pipelines, regression images, the command
# line's handling of bad input.
find_program(SCANSHADE_XVFB_RUN xvfb-run)

set(vtk_test_modules
  ScanShade::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersSources VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType)

foreach(test IN ITEMS TestScanlineShade TestScanlinePolyDataMapper TestScanlineSelection)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE ${vtk_test_modules})
  target_include_directories(${test} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core") # CoreTest.h
  vtk_module_autoinit(TARGETS ${test}
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
endforeach()
add_test(NAME Filters.ScanlineShade COMMAND TestScanlineShade)
add_test(NAME Filters.ScanlinePolyDataMapper COMMAND TestScanlinePolyDataMapper)
add_test(NAME Filters.ScanlinePolyDataMapperLiveWindow
  COMMAND ${SCANSHADE_XVFB_TEST} $<TARGET_FILE:TestScanlinePolyDataMapper> --live)
# Two xvfb-run -a started at once can pick the same display and one fails: tests that open a
# window take the lock "xvfb" in turn.
set_tests_properties(Filters.ScanlinePolyDataMapperLiveWindow PROPERTIES RESOURCE_LOCK xvfb)
add_test(NAME Filters.ScanlineSelection
  COMMAND ${SCANSHADE_XVFB_TEST} $<TARGET_FILE:TestScanlineSelection>)
set_tests_properties(Filters.ScanlineSelection PROPERTIES TIMEOUT 120 RESOURCE_LOCK xvfb)

include(${CMAKE_CURRENT_SOURCE_DIR}/CompositorTests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/NormalsTests.cmake)

include(${PROJECT_SOURCE_DIR}/cmake/ScanShadeImageTest.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ImageTests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/CommandLineTests.cmake)
