"""Python.RenderScene: a scene rendered through the wrapped classes (pvbatch), checked numerically
and against the command line, which shares the render path.

usage: pvbatch TestRenderScene.py SCANSHADE_EXE OUTDIR
"""
import math
import os
import subprocess
import sys

from scanshade import vtkScanlineShade, vtkBoundaryAwareNormals
from vtkmodules.vtkCommonCore import vtkObject
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.vtkRenderingCore import vtkCamera, vtkLight
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

scanshade_exe, outdir = sys.argv[1:3]
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


# The lecture's scene: a sphere lit by a positional light, ambient 0.1, kd 0.7, ks 0.3, t 30.
sphere = vtkSphereSource()
sphere.SetThetaResolution(64)
sphere.SetPhiResolution(64)
normals = vtkBoundaryAwareNormals()
normals.SetInputConnection(sphere.GetOutputPort())
normals.SetFeatureAngle(60.0)
camera = vtkCamera()
camera.SetPosition(1.2, -2.2, 1.0)
camera.SetFocalPoint(0, 0, 0)
camera.SetViewUp(0, 0, 1)
light = vtkLight()
light.SetPositional(True)
light.SetConeAngle(180)
light.SetPosition(-1.5, -2, 3)
light.SetFocalPoint(0, 0, 0)
shade = vtkScanlineShade()
shade.SetInputConnection(normals.GetOutputPort())
shade.SetImageSize(256, 256)
shade.SetCamera(camera)
shade.AddLight(light)
shade.SetAmbient(0.1)
shade.SetDiffuse(0.7)
shade.SetSpecular(0.3)
shade.SetSpecularPower(30)
shade.SetShadingModeToPhong()
shade.Update()
image = shade.GetOutput()
pd = image.GetPointData()
intensity = vtk_to_numpy(pd.GetArray("Intensity")).reshape(256, 256)
depth = vtk_to_numpy(pd.GetArray("Depth")).reshape(256, 256)
mask = vtk_to_numpy(pd.GetArray("Mask")).reshape(256, 256)

check(image.GetDimensions() == (256, 256, 1), "image 256 x 256")
check(shade.GetLastTerms() == "ambient,diffuse,specular", "terms: " + shade.GetLastTerms())
check(shade.GetLastNumberOfTriangles() == 64 * 62 * 2, "triangles %d" % shade.GetLastNumberOfTriangles())
check(0.0 <= intensity.min() and intensity.max() <= 1.0, "Intensity in [0, 1]")
# Coverage: the sphere's silhouette from distance D at 30 degrees is a disc of known area.
distance = math.sqrt(1.2 ** 2 + 2.2 ** 2 + 1.0 ** 2)
half_angle = math.asin(0.5 / distance)
radius_px = math.tan(half_angle) / math.tan(math.radians(15)) * 128
expected = math.pi * radius_px ** 2
check(abs(mask.sum() - expected) / expected < 0.02,
      "covered pixels %d ~ disc %.0f" % (mask.sum(), expected))
nearest = depth[mask == 1].min()
check(abs(nearest - (distance - 0.5)) < 0.005, "nearest depth %.4f ~ %.4f" % (nearest, distance - 0.5))
check(np.all(np.isinf(depth[mask == 0])) and np.all(intensity[mask == 0] == 0), "background")
# The brightest pixel: the specular highlight reaches ambient + kd + ks (clamped 1) almost.
check(intensity.max() > 0.95, "highlight %.4f" % intensity.max())
# Unlit side: only ambient where the light is behind the surface (Phong, n.s <= 0).
check(abs(intensity[mask == 1].min() - 0.1) < 1e-6, "ambient floor %.6f" % intensity[mask == 1].min())

# The same scene from the command line (one render path): bit for bit.
mine = os.path.join(outdir, "python-sphere.vti")
writer = vtkXMLImageDataWriter()
writer.SetFileName(mine)
writer.SetInputData(image)
writer.Write()
theirs = os.path.join(outdir, "cli-sphere.vti")
cli = [scanshade_exe, "render", "--source", "sphere", "--resolution", "64", "--mode", "phong",
       "--size", "256x256", "--camera-position", "1.2,-2.2,1.0", "--focal-point", "0,0,0",
       "--view-up", "0,0,1", "--light", "-1.5,-2,3", "--normals", "input", "-o", theirs]
# The command line's sphere carries vtkSphereSource's analytic normals; render the Python side
# with them too for the exact comparison.
shade.SetInputConnection(sphere.GetOutputPort())
shade.Update()
writer.SetInputData(shade.GetOutput())
writer.Write()
subprocess.run(cli, check=True)
result = subprocess.run([scanshade_exe, "compare", "--exact", mine, theirs],
                        capture_output=True, text=True)
print(result.stdout.strip())
check(result.returncode == 0, "Python image bit-identical to `scanshade render`")

if failures:
    raise RuntimeError("%d check(s) failed" % len(failures))
print("all checks passed")
