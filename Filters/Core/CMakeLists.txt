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
