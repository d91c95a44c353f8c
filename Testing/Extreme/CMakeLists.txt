# The numerical stability suite (issue 7): every case a CTest test named Extreme.*, label
# "extreme". TestExtremeCore links the VTK-free core alone; TestExtremeFilters drives the VTK
# classes (bad input, double-precision points far from the origin, the mapper's actor matrix).
find_package(Threads REQUIRED)

add_executable(TestExtremeCore TestExtremeCore.cxx)
target_link_libraries(TestExtremeCore PRIVATE ScanShadeCore Threads::Threads)
target_include_directories(TestExtremeCore PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
set(extreme_core_cases
  Shininess LightOnSurface Degenerate Slivers EdgeOn Translation Scale BeyondFloatRange NearPlane CameraInside
  BehindCamera DepthRange OpposingNormals NonManifold Winding LongSpans)
# The two heavy cases: ~1 GB (ten million triangles) and ~5 GB (16384 x 16384) of memory.
set(extreme_heavy_cases ManyTriangles HugeTriangle)
foreach(case IN LISTS extreme_core_cases extreme_heavy_cases)
  add_test(NAME Extreme.${case} COMMAND TestExtremeCore ${case})
  set_tests_properties(Extreme.${case} PROPERTIES LABELS "extreme" TIMEOUT 600)
endforeach()
foreach(case IN LISTS extreme_heavy_cases)
  set_tests_properties(Extreme.${case} PROPERTIES LABELS "extreme;heavy" RUN_SERIAL ON)
endforeach()

if(TARGET ScanShade::Filters)
  add_executable(TestExtremeFilters TestExtremeFilters.cxx)
  target_include_directories(TestExtremeFilters PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
  target_link_libraries(TestExtremeFilters PRIVATE
    ScanShade::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
    VTK::CommonTransforms VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::ImagingCore)
  vtk_module_autoinit(TARGETS TestExtremeFilters MODULES VTK::RenderingOpenGL2)
  set(extreme_filter_cases
    ShadeBadInput ShadeNonPolyData ShadeEmpty ShadeBadParameters MapperBadInput
    NormalsBadInput NormalsExtremeGeometry FarFromOriginDouble ActorFarFromOrigin
    FloatPointsFarFromOrigin)
  foreach(case IN LISTS extreme_filter_cases)
    add_test(NAME Extreme.${case} COMMAND TestExtremeFilters ${case})
    set_tests_properties(Extreme.${case} PROPERTIES LABELS "extreme" TIMEOUT 300)
  endforeach()
endif()
