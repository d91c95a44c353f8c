# The ScanShade ParaView plugin. ScanShade::Filters (built once at the top level, shared with the
# command line and the Python package) is client-server wrapped here; ScanShade::ParaView holds
# the ParaView-side classes (distributed Scanline Shade, the representation).
paraview_add_plugin(ScanShade
  VERSION "${PROJECT_VERSION}"
  MODULES ScanShade::Filters ScanShade::ParaView
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module"
  # vtk_module_build's package would default to the plugin's name, which the top level already
  # uses for ScanShade::Filters; the last PACKAGE given wins.
  MODULE_ARGS PACKAGE ScanShadeParaView
  SERVER_MANAGER_XML
    ScanShadeFilters.xml
    ScanShadeRepresentations.xml
  # The Qt help (XML_DOCUMENTATION) needs Qt's help tools, which this SDK build does not ask
  # for; the proxies' <Documentation> still shows in the Properties panel tooltips.
  XML_DOCUMENTATION OFF)
