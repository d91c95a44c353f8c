# The ScanShade::Filters VTK module. Core/ (VTK-free) is linked in privately.
set(classes
  vtkBoundaryAwareNormals
  vtkBumpNormals
  vtkScanlineDepthCompositor
  vtkScanlinePolyDataMapper
  vtkScanlineShade)

set(private_sources
  vtkScanlineRenderBridge.cxx)
set(private_headers
  vtkScanlineRenderBridge.h)

vtk_module_add_module(ScanShade::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(ScanShade::Filters PRIVATE "$<BUILD_INTERFACE:ScanShadeCore>" OpenMeshCore)
vtk_module_include(ScanShade::Filters PRIVATE "$<BUILD_INTERFACE:${GLM_INCLUDE_DIR}>")
