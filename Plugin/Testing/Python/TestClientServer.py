"""ParaView.ClientServer: the Scanline Surface and the Scanline Shade filter in a client-server
session (pvpython connected to a pvserver that loaded the plugin), or in the built-in session.

usage: pvpython TestClientServer.py PLUGIN.so OUTDIR PORT   (client-server)
       pvbatch TestClientServer.py PLUGIN.so OUTDIR         (built-in)

Saves client-server-<name>.png or builtin-<name>.png in OUTDIR: a coarse sphere as Scanline
Surface, flat and Phong; RunClientServer.sh requires the two sessions' screenshots to be
identical. Here, in either session: the representation is offered, the CPU image is drawn (grey
pixels, flat facets differ from Phong) and differs from the GPU's Surface, a cell selection
selects the GPU Surface's cells, and the filter's image comes back to the client with its arrays.
"""
import os
import sys

from paraview.simple import *
from paraview.vtk.util.numpy_support import vtk_to_numpy

import viewchecks
from viewchecks import finish, screenshot, select_cells, test_view

plugin, outdir = sys.argv[1], sys.argv[2]
session = "builtin"
if len(sys.argv) > 3:
    Connect("localhost", int(sys.argv[3]))
    LoadPlugin(plugin, remote=True, ns=globals())
    session = "client-server"
LoadPlugin(plugin, remote=False, ns=globals())


def check(condition, message):
    viewchecks.check(condition, "[%s] %s" % (session, message))


def shot(name):
    """Saves the view as <session>-<name>.png and returns its RGB pixels as ints."""
    return screenshot(view, os.path.join(outdir, "%s-%s.png" % (session, name))).astype(int)


view = test_view(300, 200)
if session == "client-server":
    # Below ParaView's 20 MB threshold the geometry is sent to the client and drawn there: render
    # on the server, as for real data, so that its representation draws and its image travels.
    view.RemoteRenderThreshold = 0
sphere = Sphere(ThetaResolution=8, PhiResolution=8)
display = Show(sphere, view)
ColorBy(display, ("POINTS", None))
Render(view)  # the first Render resets the camera: before the camera is set, in both sessions
view.CameraPosition = [0.5, 0.8, 3.0]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 30
gpu = shot("GpuSurface")

display.SetRepresentationType("Scanline Surface")
check(display.Representation == "Scanline Surface", "representation type is offered")
if session == "client-server":
    Render(view)
    check(view.GetClientSideObject().GetUseDistributedRenderingForRender(),
          "the server renders the view")
display.ScanlineShadingMode = "Flat"
flat = shot("ScanlineFlat")
grey = (flat[:, :, 0] == flat[:, :, 1]) & (flat[:, :, 1] == flat[:, :, 2]) & (flat[:, :, 0] > 20)
check(grey.sum() > 5000, "the CPU image is drawn (%d grey pixels)" % grey.sum())
check((flat != gpu).any(), "the Scanline Surface is not the GPU's Surface")
display.ScanlineShadingMode = "Phong"
phong = shot("ScanlinePhong")
check((phong != flat).any(), "Phong differs from flat")
# Cell selection, rendered where the data is: the GPU Surface's cells for the same camera.
whole = [0, 0, 299, 199]
scanline_cells = select_cells(sphere, view, whole)
display.SetRepresentationType("Surface")
gpu_cells = select_cells(sphere, view, whole)
display.SetRepresentationType("Scanline Surface")
check(0 < len(scanline_cells) < sphere.GetDataInformation().GetNumberOfCells() and
      scanline_cells == gpu_cells,
      "cell selection selects the GPU Surface's %d cells (%d; differ: %s)"
      % (len(gpu_cells), len(scanline_cells), sorted(scanline_cells ^ gpu_cells)))

shade = ScanlineShade(Input=sphere, ImageSize=[64, 48], Shading="Gouraud")
shade.UpdatePipeline()
info = shade.GetDataInformation()
arrays = [info.GetPointDataInformation().GetArrayInformation(i).GetName()
          for i in range(info.GetPointDataInformation().GetNumberOfArrays())]
check(info.GetNumberOfPoints() == 64 * 48, "the filter's image has 64 x 48 points")
check(all(name in arrays for name in ("Intensity", "Depth", "Mask")),
      "the filter's arrays reach the client (%s)" % ", ".join(arrays))
image = servermanager.Fetch(shade)
mask = vtk_to_numpy(image.GetPointData().GetArray("Mask"))
check(image.GetDimensions() == (64, 48, 1) and 200 < mask.sum() < 64 * 48,
      "the fetched image covers part of the frame (%d pixels)" % mask.sum())

finish()
