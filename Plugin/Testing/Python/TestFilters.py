"""ParaView.Filters: the plugin's filters on ParaView sources, checked numerically (pvbatch).

usage: pvbatch TestFilters.py PLUGIN.so
"""
import math
import sys

from paraview.simple import *
from paraview import servermanager as sm
from paraview.vtk.util.numpy_support import vtk_to_numpy
import numpy as np

from viewchecks import check, finish



LoadPlugin(sys.argv[1], ns=globals())

# --- Boundary-Aware Normals -------------------------------------------------------------------
# A smooth sphere: one normal per point (no splitting at 30 degrees), radial, unit length.
sphere = Sphere(ThetaResolution=48, PhiResolution=24, Radius=2.0)
normals = BoundaryAwareNormals(Input=sphere)
normals.FeatureAngle = 30.0
out = sm.Fetch(normals)
n = vtk_to_numpy(out.GetPointData().GetArray("Normals"))
p = vtk_to_numpy(out.GetPoints().GetData())
check(out.GetNumberOfPoints() == sm.Fetch(sphere).GetNumberOfPoints(),
      "sphere: no point split at feature angle 30 (%d points)" % out.GetNumberOfPoints())
check(np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-6), "sphere: unit normals")
radial = p / np.linalg.norm(p, axis=1)[:, None]
cosines = np.sum(n * radial, axis=1)
worst = math.degrees(math.acos(min(1.0, cosines.min())))
check(worst < 3.0, "sphere: normals radial within 3 degrees (worst %.3f)" % worst)

# A box with merged corners: every corner splits into 3 (one normal per face), axis-aligned.
box = Clean(Input=Box(XLength=1, YLength=2, ZLength=3))
box_normals = BoundaryAwareNormals(Input=box, FeatureAngle=30.0)
out = sm.Fetch(box_normals)
check(sm.Fetch(box).GetNumberOfPoints() == 8, "box: 8 merged corners in")
check(out.GetNumberOfPoints() == 24, "box: 24 points out (%d)" % out.GetNumberOfPoints())
n = vtk_to_numpy(out.GetPointData().GetArray("Normals"))
check(np.allclose(np.sort(np.abs(n), axis=1), [0, 0, 1], atol=1e-6), "box: axis-aligned normals")
# Without splitting the corners stay merged and the normals are diagonal.
box_normals.Splitting = 0
out = sm.Fetch(box_normals)
check(out.GetNumberOfPoints() == 8, "box, no splitting: 8 points (%d)" % out.GetNumberOfPoints())
n = vtk_to_numpy(out.GetPointData().GetArray("Normals"))
check(np.allclose(np.abs(n), 1 / math.sqrt(3), atol=1e-6), "box, no splitting: diagonal normals")

# Region labels chosen from the input's cell arrays: every quad of a plane its own label.
plane = Plane(XResolution=4, YResolution=4)
ids = GenerateIds(Input=plane)
ids.PointIdsArrayName = "PointIds"
ids.CellIdsArrayName = "Label"
ids.UpdatePipeline()
labelled = BoundaryAwareNormals(Input=ids)
domain = labelled.GetProperty("RegionArray").SMProperty.GetDomain("array_list")
names = [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
check("Label" in names and "None" in names, "region array choices from cell arrays: %s" % names)
labelled.RegionLabels = ["CELLS", "None"]
check(sm.Fetch(labelled).GetNumberOfPoints() == 25, "plane, no labels: 25 points")
labelled.RegionLabels = ["CELLS", "Label"]
out = sm.Fetch(labelled)
check(out.GetNumberOfPoints() == 64, "plane, 16 labels: 64 points (%d)" % out.GetNumberOfPoints())
n = vtk_to_numpy(out.GetPointData().GetArray("Normals"))
check(np.allclose(np.abs(n[:, 2]), 1.0, atol=1e-6), "plane: normals along z")

# --- Scanline Shade ---------------------------------------------------------------------------
shade = ScanlineShade(Input=normals)
shade.ImageSize = [160, 120]
shade.Ambient = 0.1
shade.Diffuse = 0.7
shade.Specular = 0.3
shade.SpecularPower = 30.0
shade.Lights = [0, 0, 0, 1, 2]  # a headlight


def fetch_arrays(proxy):
    image = sm.Fetch(proxy)
    pd = image.GetPointData()
    return (image, vtk_to_numpy(pd.GetArray("Intensity")), vtk_to_numpy(pd.GetArray("Depth")),
            vtk_to_numpy(pd.GetArray("Mask")))


progress = []
algorithm = shade.GetClientSideObject()
algorithm.AddObserver("ProgressEvent", lambda o, e: progress.append(o.GetProgress()))
image, intensity, depth, mask = fetch_arrays(shade)
check(image.GetDimensions() == (160, 120, 1), "image size %s" % (image.GetDimensions(),))
check(0.0 <= intensity.min() and intensity.max() <= 1.0, "Intensity in [0,1]")
covered = mask == 1
# The sphere fills a disc: reset camera at 30 degrees puts radius 2 at distance 2/sin(15 deg).
area = covered.sum()
check(1000 < area < 160 * 120, "a disc is covered (%d pixels)" % area)
check(np.all(np.isinf(depth[~covered])) and np.all(np.isfinite(depth[covered])),
      "Depth +inf exactly on the background")
check(np.all(intensity[~covered] == 0.0), "background intensity 0")
# The headlight straight on the sphere's front: near ambient + kd + ks at the centre.
centre = intensity.reshape(120, 160)[60, 80]
check(abs(centre - 1.0) < 0.02, "centre intensity ~ 0.1 + 0.7 + 0.3 clamped (%.4f)" % centre)
check(0.8 in progress and progress[-1] == 1.0, "progress reported (%s)" % progress)

phong = intensity.copy()
shade.Shading = "Flat"
_, flat, _, _ = fetch_arrays(shade)
check(np.any(flat != phong), "Flat differs from Phong")
shade.Shading = "Gouraud"
_, gouraud, _, _ = fetch_arrays(shade)
check(np.any(gouraud != phong) and np.any(gouraud != flat), "Gouraud differs from both")

# The lecture's attenuation 1/(K+d) with a point light darkens the image against no attenuation.
shade.Shading = "Phong"
shade.Lights = [0, 0, 10, 1, 0]
shade.Attenuation = "None"
_, unattenuated, _, _ = fetch_arrays(shade)
shade.Attenuation = "Lecture 1/(K+d)"
shade.AttenuationK = 1.0
_, lecture, _, _ = fetch_arrays(shade)
ratio = (lecture[covered] - 0.1) / np.maximum(unattenuated[covered] - 0.1, 1e-9)
lit = unattenuated[covered] > 0.2
check(np.all(lecture[covered] <= unattenuated[covered] + 1e-7), "attenuation only darkens")
check(0.05 < np.median(ratio[lit]) < 0.15, "1/(1+d) with d ~ 8: ratio %.4f" % np.median(ratio[lit]))

# Two lights add up: a second, directional one brightens.
shade.Attenuation = "None"
shade.Lights = [0, 0, 10, 0.5, 0, 0, 10, 0, 0.5, 1]
_, two, _, _ = fetch_arrays(shade)
check(two.max() > 0 and np.any(two != unattenuated), "two lights (point + directional)")

# A custom camera: looking from +x, the image changes; parallel projection too.
shade.Lights = [0, 0, 0, 1, 2]
shade.CustomCamera = 1
shade.CameraPosition = [12, 0, 0]
shade.CameraFocalPoint = [0, 0, 0]
shade.CameraViewUp = [0, 0, 1]
_, side, side_depth, side_mask = fetch_arrays(shade)
check(side_mask.sum() > 1000, "custom camera sees the sphere")
check(abs(np.nanmin(np.where(side_mask == 1, side_depth, np.nan)) - 10.0) < 0.05,
      "custom camera: nearest depth 12 - 2 = 10 (%.4f)" % np.nanmin(np.where(side_mask == 1, side_depth, np.nan)))

# --- Bump Normals ------------------------------------------------------------------------------
# A plane with heights h = a sin(kx) as a point array: normals tilt to (-a k cos(kx), 0, 1)/|.|.
plane = Plane(XResolution=64, YResolution=4)  # x, y in [-0.5, 0.5], normals +z
heights = Calculator(Input=plane, ResultArrayName="h", Function="0.02*sin(12.566370614359172*coordsX)")
bumped = BumpNormals(Input=heights, HeightArray="h", BumpScale=1.0)
out = sm.Fetch(bumped)
n = vtk_to_numpy(out.GetPointData().GetArray("Normals"))
x = vtk_to_numpy(out.GetPoints().GetData())[:, 0]
expected = np.stack([-0.02 * 12.566370614359172 * np.cos(12.566370614359172 * x),
                     np.zeros_like(x), np.ones_like(x)], axis=1)
expected /= np.linalg.norm(expected, axis=1)[:, None]
interior = np.abs(x) < 0.49
worst = math.degrees(math.acos(min(1.0, np.sum(n[interior] * expected[interior], axis=1).min())))
check(np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-6), "bump: unit normals")
check(worst < 0.5, "bump: normals of the displaced plane within 0.5 degrees (worst %.3f)" % worst)
flat = BumpNormals(Input=heights, HeightArray="h", BumpScale=0.0)
check(np.array_equal(vtk_to_numpy(sm.Fetch(flat).GetPointData().GetArray("Normals")),
                     vtk_to_numpy(sm.Fetch(plane).GetPointData().GetArray("Normals"))),
      "bump: scale 0 leaves the normals bit-identical")

finish()
