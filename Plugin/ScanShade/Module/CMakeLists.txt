# ScanShade::ParaView: the ParaView-side classes of the plugin. The shading itself stays in
# ScanShade::Filters (one VTK module, shared with the command line and the Python package).
set(classes
  vtkPScanlineShade
  vtkPVBoundaryAwareNormals
  vtkScanlineSurfaceRepresentation)
# Slot for the bump-normals filter: when Filters/ gains vtkBumpNormals, it needs no class here
# (it is wrapped with ScanShade::Filters); only its proxy in ../ScanShadeFilters.xml.

vtk_module_add_module(ScanShade::ParaView
  CLASSES ${classes})
