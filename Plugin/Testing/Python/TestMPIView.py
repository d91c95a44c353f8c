"""ParaView.MPI.View: the Scanline Surface over N ranks (mpiexec -np N pvbatch), screenshots.

usage: [mpiexec -np N] pvbatch TestMPIView.py PLUGIN.so OUTDIR TAG

Writes OUTDIR/TAG-upstream.png: a coarse sphere through the Ghost Cells Generator and
Boundary-Aware Normals, shown as Scanline Surface (Gouraud) with the data's normals; and
OUTDIR/TAG-mapper.png: the same ghosted sphere with the mapper's own averaged normals, which
cannot see the ghost cells (ParaView's geometry filter drops them before delivery). The driver
requires the N-rank upstream screenshot to equal the 1-rank one bit for bit, and the mapper one
to differ (the seams the README describes). Here, a cell selection of the whole view must
select in the upstream sphere what it selects with the GPU's Surface representation.
"""
import os
import sys

from paraview.simple import *

from viewchecks import select_cell_ids, test_view

plugin, outdir, tag = sys.argv[1:4]
LoadPlugin(plugin, ns=globals())
view = test_view(300, 200)
view.CameraPosition = [0.2, 0.3, 3.5]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
ghosted = GhostCellsGenerator(Input=Sphere(ThetaResolution=24, PhiResolution=12),
                              BuildIfRequired=1)
for name, source, normals in (("upstream", BoundaryAwareNormals(Input=ghosted),
                               "Input (averaged where missing)"),
                              ("mapper", ghosted, "Averaged")):
    display = Show(source, view)
    ColorBy(display, ("POINTS", None))
    display.SetRepresentationType("Scanline Surface")
    display.ScanlineShadingMode = "Gouraud"
    display.ScanlineNormalsSource = normals
    Render(view)
    SaveScreenshot(os.path.join(outdir, "%s-%s.png" % (tag, name)), view,
                   ImageResolution=[300, 200], TransparentBackground=0)
    if name == "upstream":
        # Cell selection across the ranks' pieces selects the GPU Surface's cells.
        scanline_cells = select_cell_ids(source, view, [0, 0, 299, 199])
        display.SetRepresentationType("Surface")
        gpu_cells = select_cell_ids(source, view, [0, 0, 299, 199])
        display.SetRepresentationType("Scanline Surface")
        print("cell selection: %d cells, GPU Surface %d" % (len(scanline_cells), len(gpu_cells)))
        if not scanline_cells or scanline_cells != gpu_cells:
            raise RuntimeError("cell selection: the Scanline Surface's cells are not the GPU's")
    Hide(source, view)
# (No sys.exit(0): under mpiexec it ends rank 0 before the others finalize MPI.)
