# libpng decodes a PNG before vtkPNGReader reads it: VTK's reader crashes on some corrupt files.
find_package(PNG REQUIRED)
add_executable(scanshade
  scanshade.cxx
  CommandLine.cxx
  CompareCommand.cxx
  ImageIO.cxx
  MeshIO.cxx
  RenderCommand.cxx
  VtkErrors.cxx)
target_link_libraries(scanshade PRIVATE
  ScanShade::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::ImagingCore
  VTK::IOImage VTK::IOXML VTK::IOLegacy VTK::IOGeometry VTK::IOPLY VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::CommonComputationalGeometry VTK::vtksys PNG::PNG)
# vtkRenderer (used for VTK's reset camera) comes from RenderingOpenGL2's object factory.
vtk_module_autoinit(TARGETS scanshade MODULES VTK::RenderingOpenGL2)
install(TARGETS scanshade RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
