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
# Neither of the next two changes a result: -fno-math-errno (sqrt sets no errno) and
# -fno-trapping-math (no program here reads floating-point exception flags) only let the
# compiler vectorise the span loops, whose square roots and comparisons it must otherwise
# keep in branches.
add_compile_options(-ffp-contract=off -fno-fast-math -fno-math-errno -fno-trapping-math)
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

# Tests that open a window run under scripts/xvfb-test.sh (a virtual X server per test).
set(SCANSHADE_XVFB_TEST "${CMAKE_CURRENT_SOURCE_DIR}/scripts/xvfb-test.sh")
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

# --- Python: `from scanshade import vtkScanlineShade` in pvpython/pvbatch (or VTK's python) -----
option(SCANSHADE_WRAP_PYTHON "Wrap ScanShade::Filters for Python (the VTK that was found)" ${SCANSHADE_WITH_PARAVIEW})
if(SCANSHADE_WRAP_PYTHON)
  if(SCANSHADE_WITH_PARAVIEW)
    find_package(VTK REQUIRED COMPONENTS WrappingPythonCore Python PATHS "${ParaView_DIR}/vtk" NO_DEFAULT_PATH)
  else()
    find_package(VTK REQUIRED COMPONENTS WrappingPythonCore Python)
  endif()
  vtk_module_python_default_destination(SCANSHADE_PYTHON_DESTINATION)
  # The extension sits in <prefix>/<python dir>/scanshade and finds libScanShadeFilters in <libdir>.
  file(RELATIVE_PATH scanshade_python_rpath "/prefix/${SCANSHADE_PYTHON_DESTINATION}/scanshade"
    "/prefix/${CMAKE_INSTALL_LIBDIR}")
  list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/${scanshade_python_rpath}")
  vtk_module_wrap_python(
    MODULES ScanShade::Filters
    TARGET ScanShade::Python
    PYTHON_PACKAGE scanshade
    MODULE_DESTINATION "${SCANSHADE_PYTHON_DESTINATION}"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ScanShade"
    INSTALL_EXPORT ScanShadePython
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
  file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/${SCANSHADE_PYTHON_DESTINATION}/scanshade/__init__.py"
    CONTENT "\"\"\"ScanShade: the lecture's flat, Gouraud and Phong shading on the CPU (VTK classes).\n\nfrom scanshade import vtkScanlineShade, vtkBoundaryAwareNormals, vtkScanlinePolyDataMapper\n\"\"\"\nfrom .ScanShadeFilters import *\n")
  install(FILES "${CMAKE_BINARY_DIR}/${SCANSHADE_PYTHON_DESTINATION}/scanshade/__init__.py"
    DESTINATION "${SCANSHADE_PYTHON_DESTINATION}/scanshade")
endif()

# --- ParaView plugin (Plugin/) -----------------------------------------------------------------
if(SCANSHADE_BUILD_PLUGIN)
  add_subdirectory(Plugin)
endif()

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
