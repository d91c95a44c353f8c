cmake_minimum_required(VERSION 3.16)
project(ScanShade VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CTest)
# Installed programs find the installed library beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

option(SCANSHADE_NATIVE "Tune for this CPU (-march=native); images stay bit-identical only between builds with the same flags" OFF)

# Determinism (DESIGN.md §2): no fused multiply-add contraction, no fast-math,
# so each pixel's arithmetic is fixed by the source and not by the compiler's mood.
add_compile_options(-ffp-contract=off -fno-fast-math)
if(SCANSHADE_NATIVE)
  add_compile_options(-march=native)
endif()

# Prefer ParaView 5.11's SDK and its bundled VTK; fall back to a plain VTK >= 9.1.
set(scanshade_vtk_components
  CommonCore CommonComputationalGeometry CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersSources FiltersGeneral ImagingCore RenderingCore RenderingOpenGL2
  IOImage IOXML IOLegacy IOGeometry IOPLY InteractionStyle RenderingFreeType)
find_package(ParaView 5.11 QUIET COMPONENTS RemotingViews)
if(ParaView_FOUND)
  set(SCANSHADE_WITH_PARAVIEW ON)
  message(STATUS "ScanShade: building against ParaView ${ParaView_VERSION} and its VTK")
  find_package(VTK REQUIRED COMPONENTS ${scanshade_vtk_components}
    PATHS "${ParaView_DIR}/vtk" NO_DEFAULT_PATH)
else()
  set(SCANSHADE_WITH_PARAVIEW OFF)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${scanshade_vtk_components})
  message(STATUS "ScanShade: building against VTK ${VTK_VERSION} (plugin off)")
endif()
option(SCANSHADE_BUILD_PLUGIN "Build the ParaView plugin" ${SCANSHADE_WITH_PARAVIEW})
if(SCANSHADE_BUILD_PLUGIN AND NOT SCANSHADE_WITH_PARAVIEW)
  message(FATAL_ERROR "SCANSHADE_BUILD_PLUGIN needs ParaView 5.11")
endif()

# vtk_module_build builds shared libraries when BUILD_SHARED_LIBS is on.
set(BUILD_SHARED_LIBS ON)

find_package(OpenMesh REQUIRED)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

# The VTK-free core (GLM only): illumination model, clipping, scanline rasterizer.
add_subdirectory(Filters/Core)

# The VTK module.
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES ScanShade::Filters
  PROVIDES_MODULES scanshade_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${scanshade_modules}
  PACKAGE ScanShade
  INSTALL_EXPORT ScanShade
  INSTALL_HEADERS ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/scanshade"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ScanShade"
  LIBRARY_NAME_SUFFIX ""
  VERSION "${PROJECT_VERSION}"
  SOVERSION "0")

add_subdirectory(Apps)

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/ScanShadeConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/ScanShadeConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ScanShade"
  PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/ScanShadeConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/ScanShadeConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/ScanShadeConfigVersion.cmake"
  cmake/ScanShadeImageTest.cmake
  cmake/ScanShadeRunImageTest.cmake
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ScanShade")

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
