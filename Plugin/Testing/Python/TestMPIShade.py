"""ParaView.MPI.*: Scanline Shade over N ranks (mpiexec -np N pvbatch), images written as .vti.

usage: [mpiexec -np N] pvbatch TestMPIShade.py PLUGIN.so OUTDIR TAG

Writes OUTDIR/TAG-<mode>.vti for flat, Gouraud and Phong (the sphere's own point normals),
from rank 0, which holds the whole composited image, and TAG-ghosts-<mode>.vti and
TAG-seams-<mode>.vti for Gouraud and Phong with averaged normals, with and without ghost cells. With N > 1 it also checks that rank 0 did
shade only its own piece. The driver compares the N-rank images with the 1-rank ones bit for bit.
"""
import os
import sys

from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
import scanshade  # noqa: F401 -- makes the client-side object a wrapped vtkScanlineShade

plugin, outdir, tag = sys.argv[1:4]
LoadPlugin(plugin, ns=globals())
ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print("ranks: %d" % ranks)

sphere = Sphere(ThetaResolution=64, PhiResolution=32)
# A second, overlapping object so that depth compositing across ranks decides pixels.
# A second, overlapping sphere: where they intersect, depth decides between pieces of different
# ranks. Both carry analytic point normals on every piece, so no normal depends on how the data
# was split (normals averaged inside the filter would differ at piece seams: see the report).
small = Sphere(Center=[0.3, 0.2, 0.25], Radius=0.3, ThetaResolution=32, PhiResolution=16)
scene = AppendGeometry(Input=[sphere, small])
shade = ScanlineShade(Input=scene, ImageSize=[240, 180], Ambient=0.1, Diffuse=0.7,
                      Specular=0.3, SpecularPower=30)
shade.Lights = [-3, 3, 5, 1, 0, 0, 0, 0, 0.4, 2]
shade.Attenuation = "Lecture 1/(K+d)"
total_triangles = 64 * 30 * 2 + 32 * 14 * 2  # two spheres, 64 x 32 and 32 x 16
failed = False
for mode in ("Flat", "Gouraud", "Phong"):
    shade.Shading = mode
    shade.UpdatePipeline()
    image = sm.Fetch(shade)
    local = shade.GetClientSideObject().GetLastNumberOfTriangles()
    print("%s: rank 0 shaded %d triangles; image %s" % (mode, local, image.GetDimensions()))
    if image.GetDimensions() != (240, 180, 1):
        print("FAIL: rank 0 does not hold the whole image")
        failed = True
    if ranks > 1 and not (0 < local < total_triangles - 100):
        print("FAIL: with %d ranks rank 0 should shade only its piece" % ranks)
        failed = True
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(os.path.join(outdir, "%s-%s.vti" % (tag, mode.lower())))
    writer.SetInputData(image)
    writer.SetDataModeToBinary()
    writer.Write()
# Averaged normals need the triangles of the neighbouring pieces around each seam point: the
# filter asks for one level of ghost cells, which the Ghost Cells Generator makes only when
# asked (BuildIfRequired); they shape the normals and are not drawn. The same sphere without
# them ("seams") shows where its normals lack the other pieces' triangles.
coarse = Sphere(ThetaResolution=24, PhiResolution=12)
# "normals": the same through Boundary-Aware Normals (whose output keeps the ghost cells it was
# given, marked, for the filter to leave undrawn) and the filter's Input normals.
ghosted = GhostCellsGenerator(Input=coarse, BuildIfRequired=1)
for name, source, normals in (("ghosts", ghosted, "Averaged"), ("seams", coarse, "Averaged"),
                              ("normals", BoundaryAwareNormals(Input=ghosted),
                               "Input (averaged where missing)")):
    averaged = ScanlineShade(Input=source, ImageSize=[240, 180], Ambient=0.1, Diffuse=0.7,
                             Specular=0.3, SpecularPower=30)
    averaged.VertexNormals = normals
    for mode in ("Gouraud", "Phong"):
        averaged.Shading = mode
        averaged.UpdatePipeline()
        writer = vtkXMLImageDataWriter()
        writer.SetFileName(os.path.join(outdir, "%s-%s-%s.vti" % (tag, name, mode.lower())))
        writer.SetInputData(sm.Fetch(averaged))
        writer.SetDataModeToBinary()
        writer.Write()
if failed:
    raise RuntimeError("Scanline Shade over %d ranks: checks failed" % ranks)
# (No sys.exit(0): under mpiexec it ends rank 0 before the others finalize MPI.)
