# Tests of vtkBoundaryAwareNormals (issue 3). Included from Testing/Cxx/CMakeLists.txt.
# The unit tests compare the filter with OpenMesh's own reference normals, so they link
# OpenMeshCore directly too.
add_executable(TestBoundaryAwareNormals
  "${CMAKE_CURRENT_LIST_DIR}/TestBoundaryAwareNormals.cxx")
target_link_libraries(TestBoundaryAwareNormals PRIVATE
  ScanShade::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersSources VTK::FiltersCore OpenMeshCore)
foreach(case IN ITEMS Cube Cylinder Regions NonManifold Consistency Robustness CellTypes
    FieldData NoPolygons EmptyPolygon Determinism OpenMeshReference Reuse PrintSelf)
  add_test(NAME Normals.${case} COMMAND TestBoundaryAwareNormals ${case})
endforeach()

add_executable(TestBoundaryAwareNormalsAccuracy
  "${CMAKE_CURRENT_LIST_DIR}/TestBoundaryAwareNormalsAccuracy.cxx")
target_link_libraries(TestBoundaryAwareNormalsAccuracy PRIVATE
  ScanShade::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore)
add_test(NAME Normals.Accuracy COMMAND TestBoundaryAwareNormalsAccuracy)
