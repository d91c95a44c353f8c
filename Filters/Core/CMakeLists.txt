# VTK-free core: GLM only. A static library of position-independent code, linked
# privately into the VTK module and directly into the core unit tests.
add_library(ScanShadeCore STATIC
  BumpMap.cxx
  Clipping.cxx
  FrameBuffer.cxx
  Illumination.cxx
  MeshNormals.cxx
  Renderer.cxx)
set_target_properties(ScanShadeCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(ScanShadeCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<BUILD_INTERFACE:${GLM_INCLUDE_DIR}>")
target_compile_features(ScanShadeCore PUBLIC cxx_std_17)
target_compile_options(ScanShadeCore PRIVATE -Wall -Wextra)
# GCC's code sinking moves the positional light's division into the branch that uses the
# quotient; the AVX2 build of the lighting loops (Renderer.cxx) then has control flow the
# vectoriser will not convert, and stays scalar, 30% slower than SSE2. The SSE2 build converts
# it either way. Sinking only moves code: no result changes.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(ScanShadeCore PRIVATE -fno-tree-sink)
endif()
