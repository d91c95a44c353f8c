# A downstream project built against an installed ScanShade: links ScanShade::Filters, and
# adds a baseline image test with the installed scanshade_add_image_test().
cmake_minimum_required(VERSION 3.16)
project(ScanShadeDownstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
include(CTest)

find_package(ScanShade REQUIRED)

add_executable(RenderSphere RenderSphere.cxx)
target_link_libraries(RenderSphere PRIVATE ScanShade::Filters VTK::FiltersSources)
vtk_module_autoinit(TARGETS RenderSphere MODULES ScanShade::Filters)
add_test(NAME Downstream.RenderSphere COMMAND RenderSphere)

scanshade_add_image_test(NAME Downstream.BaselineSphere
  ARGS --source sphere --resolution 32 --size 128x128 --mode gouraud --light 1,2,3
  BASELINE "${CMAKE_CURRENT_SOURCE_DIR}/Baseline/Sphere.png")
