# Tests of bump mapping (issue 4): the VTK-free core (Filters/Core/BumpMap.h) and vtkBumpNormals.
add_executable(TestBumpMap TestBumpMap.cxx)
target_link_libraries(TestBumpMap PRIVATE ScanShadeCore)
add_test(NAME Core.BumpMap COMMAND TestBumpMap)
set_tests_properties(Core.BumpMap PROPERTIES LABELS "unit")

add_executable(TestBumpNormals TestBumpNormals.cxx)
target_link_libraries(TestBumpNormals PRIVATE
  ScanShade::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersSources VTK::ImagingCore VTK::IOImage)
foreach(case IN ITEMS ImageConvergence ArrayConvergence ComputedNormals ConstantHeight ScaleZero
    Png BadInput Degenerate Sphere Pieces FieldData PrintSelf)
  add_test(NAME Bump.${case}
    COMMAND TestBumpNormals ${case} "${CMAKE_CURRENT_BINARY_DIR}")
endforeach()

# Bump mapping inside the renderer, against the displaced plane's analytic shading.
add_executable(TestBumpShading TestBumpShading.cxx)
target_link_libraries(TestBumpShading PRIVATE
  ScanShade::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::RenderingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS TestBumpShading MODULES VTK::RenderingOpenGL2)
add_test(NAME Bump.ShadingConvergence COMMAND TestBumpShading)
