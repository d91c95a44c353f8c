# ParaView 5.11 plugin: Scanline Shade and Boundary-Aware Normals filters ("ScanShade" menu) and
# the "Scanline Surface" representation. Installed under
# <prefix>/<libdir>/paraview-5.11/plugins/ScanShade/ScanShade.so.
set(scanshade_plugin_subdir "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ScanShade/paraview.plugin"
  PROVIDES_PLUGINS scanshade_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

paraview_plugin_build(
  PLUGINS ${scanshade_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${scanshade_plugin_subdir}"
  PLUGINS_FILE_NAME "scanshade.plugins.xml"
  AUTOLOAD ScanShade
  INSTALL_HEADERS OFF)

# Where the build tree's plugin is (PV_PLUGIN_PATH for the tests and for users of the build).
set(SCANSHADE_PLUGIN_BUILD_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${scanshade_plugin_subdir}/ScanShade"
  CACHE INTERNAL "Directory of the built ScanShade ParaView plugin")

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
