# BenchNormals (issue 3): vtkBoundaryAwareNormals against vtkPolyDataNormals and
# vtkTriangleMeshPointNormals on 1M-triangle meshes. A program to run by hand, not a CTest test.
# Included from Testing/Benchmarks/CMakeLists.txt.
add_executable(BenchNormals "${CMAKE_CURRENT_LIST_DIR}/BenchNormals.cxx")
target_link_libraries(BenchNormals PRIVATE
  ScanShade::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::CommonSystem VTK::FiltersSources VTK::FiltersCore)
