# Test of vtkScanlineDepthCompositor: depth compositing of a CPU image with ordinary actors in a
# live OpenGL render window. Included from Testing/Cxx/CMakeLists.txt.
find_package(OpenGL REQUIRED)
add_executable(TestScanlineDepthCompositor
  "${CMAKE_CURRENT_LIST_DIR}/TestScanlineDepthCompositor.cxx")
target_link_libraries(TestScanlineDepthCompositor
  PRIVATE
    ScanShade::Filters
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonMath
    VTK::FiltersSources
    VTK::InteractionStyle
    VTK::RenderingCore
    VTK::RenderingFreeType
    VTK::RenderingOpenGL2
    VTK::glew
    OpenGL::GL) # the test queries GL state directly
vtk_module_autoinit(
  TARGETS TestScanlineDepthCompositor
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

find_program(SCANSHADE_XVFB_RUN xvfb-run)
if (SCANSHADE_XVFB_RUN)
  add_test(NAME Compositor.DepthComposite
    COMMAND "${SCANSHADE_XVFB_TEST}" $<TARGET_FILE:TestScanlineDepthCompositor>)
else ()
  # No virtual X server available: rely on the ambient display.
  add_test(NAME Compositor.DepthComposite COMMAND TestScanlineDepthCompositor)
endif ()
set_tests_properties(Compositor.DepthComposite PROPERTIES TIMEOUT 120 RESOURCE_LOCK xvfb)
