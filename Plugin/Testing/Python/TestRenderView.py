"""ParaView.RenderView: a render view with the Scanline Surface representation (pvbatch, X).

usage: pvbatch TestRenderView.py PLUGIN.so SCANSHADE_EXE BASELINE.png OUTDIR

A coarse sphere shown as "Scanline Surface" (Gouraud: Mach bands on its 12 x 12 facets), with a
GPU-drawn Surface cone pushed through it, so the screenshot shows the CPU image depth-composited
with ParaView's own geometry. The screenshot is compared with BASELINE by `scanshade compare`
(vtkImageDifference semantics); SCANSHADE_REGENERATE_BASELINES=1 rewrites the baseline.
"""
import os
import shutil
import subprocess
import sys

from paraview.simple import *
from paraview.vtk.util.numpy_support import vtk_to_numpy
import numpy as np

from viewchecks import check, finish, screenshot, select_cells, select_point_ids, test_view

plugin, scanshade, baseline, outdir = sys.argv[1:5]
LoadPlugin(plugin, ns=globals())
view = test_view(400, 300)

sphere = Sphere(ThetaResolution=12, PhiResolution=12)
display = Show(sphere, view)
ColorBy(display, ("POINTS", None))
display.SetRepresentationType("Scanline Surface")
check(display.Representation == "Scanline Surface", "representation type is offered")
display.ScanlineShadingMode = "Gouraud"
display.Specular = 0.3
display.SpecularPower = 30.0
display.Ambient = 0.1
display.Diffuse = 0.7

cone = Cone(Center=[0.3, 0, 0], Height=2.0, Radius=0.2, Resolution=32)
cone_display = Show(cone, view)
ColorBy(cone_display, ("POINTS", None))
cone_display.DiffuseColor = [1.0, 0.4, 0.1]

view.CameraPosition = [0.4, 0.6, 3.2]
view.CameraFocalPoint = [0.1, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 30
Render(view)

shot = os.path.join(outdir, "RenderViewScanlineSurface.png")
rgb = screenshot(view, shot)
rgb = rgb.astype(int)
grey = (rgb[:, :, 0] == rgb[:, :, 1]) & (rgb[:, :, 1] == rgb[:, :, 2]) & (rgb[:, :, 0] > 20)
orange = (rgb[:, :, 0] > rgb[:, :, 2] + 60)
check(grey.sum() > 10000, "the CPU-shaded sphere is drawn, in grey (%d pixels)" % grey.sum())
check(orange.sum() > 500, "the GPU cone is drawn (%d pixels)" % orange.sum())
# Depth compositing: the cone pierces the sphere, so part of it is hidden. Its visible pixels
# in the sphere's disc must exist (in front) and be fewer than without the sphere.
Hide(sphere, view)
Render(view)
alone = os.path.join(outdir, "RenderViewConeAlone.png")
rgb2 = screenshot(view, alone)
orange_alone = (rgb2[:, :, 0].astype(int) > rgb2[:, :, 2].astype(int) + 60)
check(orange.sum() < orange_alone.sum(), "the sphere hides part of the cone (%d < %d pixels)"
      % (orange.sum(), orange_alone.sum()))

# Phong differs from Gouraud in the view.
Show(sphere, view)
display.ScanlineShadingMode = "Phong"
Render(view)
phong = os.path.join(outdir, "RenderViewPhong.png")
rgb3 = screenshot(view, phong)
check(np.any(rgb3 != rgb), "Phong and Gouraud differ in the view")

# Opacity is ignored, as documented: the sphere stays opaque and drawn (below 1 it went to the
# translucent passes and came out striped or vanished).
display.Opacity = 0.5
translucent = os.path.join(outdir, "RenderViewScanlineSurface-opacity.png")
rgb4 = screenshot(view, translucent)
check(np.array_equal(rgb4, rgb3), "Opacity 0.5 draws the Phong image unchanged")
display.Opacity = 1.0

# Surface selection visits every representation's mapper for its id arrays: with the plugin
# loaded it crashed pvbatch (ParaView 5.11 takes any geometry mapper for a composite one). It
# must not crash, and must select something: ParaView hands the selection to the sphere, which
# is hit too (the cone alone selected while the Scanline sphere drew no ids); which source gets
# it is compared with a GPU Surface sphere below.
SetActiveSource(cone)
SelectSurfaceCells(Rectangle=[0, 0, 399, 299], View=view)
holders = [s is not None for s in (cone.GetSelectionInput(0), sphere.GetSelectionInput(0))]
check(any(holders), "surface selection in a view with a Scanline Surface")
ClearSelection(cone)
ClearSelection(sphere)


def select_sphere(rectangle):
    return select_cells(sphere, view, rectangle)


def select_sphere_points(rectangle):
    return set(select_point_ids(sphere, view, rectangle))


# Surface cell selection on the Scanline sphere selects what ParaView's GPU Surface selects for
# the same sphere and camera: its front-facing cells over the whole view, the cells under a
# small rectangle. Both sample pixel centres, so the sets agree exactly here; a sliver whose
# footprint holds a pixel centre in one rasterizer and not the other (float rounding of its edge
# on the GPU) would be the only cause of a difference.
Hide(cone, view)
Render(view)
whole = [0, 0, 399, 299]
part = [180, 120, 230, 170]
scanline_whole = select_sphere(whole)
scanline_part = select_sphere(part)
scanline_points = select_sphere_points(whole)
scanline_points_part = select_sphere_points(part)
display.SetRepresentationType("Surface")
Render(view)
Show(cone, view)
Render(view)
SetActiveSource(cone)
SelectSurfaceCells(Rectangle=[0, 0, 399, 299], View=view)
gpu_holders = [s is not None for s in (cone.GetSelectionInput(0), sphere.GetSelectionInput(0))]
ClearSelection(cone)
ClearSelection(sphere)
check(holders == gpu_holders, "the selection goes where it goes with a GPU Surface sphere %s"
      % gpu_holders)
Hide(cone, view)
Render(view)
gpu_whole = select_sphere(whole)
gpu_part = select_sphere(part)
gpu_points = select_sphere_points(whole)
gpu_points_part = select_sphere_points(part)
display.SetRepresentationType("Scanline Surface")
Render(view)
cells = sphere.GetDataInformation().GetNumberOfCells()
print("Scanline selects %d of %d cells, GPU Surface %d; under the small rectangle %d and %d"
      % (len(scanline_whole), cells, len(gpu_whole), len(scanline_part), len(gpu_part)))
check(0 < len(scanline_whole) < cells, "Scanline Surface selection selects part of the sphere")
check(all(0 <= c < cells for c in scanline_whole), "the selected cell ids are the sphere's")
check(scanline_whole == gpu_whole,
      "the whole view selects the GPU Surface's cells (differ: %s)"
      % sorted(scanline_whole ^ gpu_whole))
check(0 < len(scanline_part) < len(scanline_whole) and scanline_part == gpu_part,
      "a small rectangle selects the GPU Surface's cells (differ: %s)"
      % sorted(scanline_part ^ gpu_part))
# Surface point selection ("Select Points On") likewise selects the GPU Surface's points: the
# mapper draws the point passes as VTK's OpenGL mappers do (6-pixel squares moved 2/65000 of the
# depth range forward, depth-tested against the surface, the last drawn winning a pixel), so
# the same points, those of the front and the few at the silhouette whose squares reach past it.
points = sphere.GetDataInformation().GetNumberOfPoints()
print("Scanline selects %d of %d points, GPU Surface %d; under the small rectangle %d and %d"
      % (len(scanline_points), points, len(gpu_points), len(scanline_points_part),
         len(gpu_points_part)))
check(0 < len(scanline_points) < points, "Scanline Surface point selection selects part of it")
check(scanline_points == gpu_points,
      "the whole view selects the GPU Surface's points (differ: %s)"
      % sorted(scanline_points ^ gpu_points))
check(0 < len(scanline_points_part) < len(scanline_points) and
      scanline_points_part == gpu_points_part,
      "a small rectangle selects the GPU Surface's points (differ: %s)"
      % sorted(scanline_points_part ^ gpu_points_part))
Show(cone, view)
Render(view)

# Block visibility (Properties > Blocks, BlockSelectors): a hidden block is not drawn. Until
# the representation handed the visibilities to its mapper, every block was drawn.
Hide(sphere, view)
Hide(cone, view)
left = Sphere(registrationName="Left", Center=[-0.6, 0, 0], Radius=0.4, ThetaResolution=24, PhiResolution=24)
right = Sphere(registrationName="Right", Center=[0.6, 0, 0], Radius=0.4, ThetaResolution=24, PhiResolution=24)
group = GroupDatasets(Input=[left, right])
group_display = Show(group, view)
ColorBy(group_display, ("POINTS", None))
group_display.SetRepresentationType("Scanline Surface")
view.CameraPosition = [0, 0, 4]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
Render(view)


def sphere_pixels(rgb):
    """Grey (CPU-shaded) pixels in the left and the right half of a screenshot."""
    rgb = rgb.astype(int)
    grey = (rgb[:, :, 0] == rgb[:, :, 1]) & (rgb[:, :, 1] == rgb[:, :, 2]) & (rgb[:, :, 0] > 20)
    return grey[:, :200].sum(), grey[:, 200:].sum()


both = sphere_pixels(screenshot(view, os.path.join(outdir, "RenderViewBlocks.png")))
check(both[0] > 2000 and both[1] > 2000, "both blocks drawn (%d, %d pixels)" % both)
group_display.BlockSelectors = ["/Root/Left"]  # blocks are named after the inputs
hidden = screenshot(view, os.path.join(outdir, "RenderViewBlocksHidden.png"))
check(sphere_pixels(hidden) == (both[0], 0),
      "the hidden block is not drawn (%d, %d pixels)" % sphere_pixels(hidden))
Hide(group, view)
alone_display = Show(left, view)
ColorBy(alone_display, ("POINTS", None))
alone_display.SetRepresentationType("Scanline Surface")
alone = screenshot(view, os.path.join(outdir, "RenderViewBlocksAlone.png"))
check(np.array_equal(hidden, alone), "the visible block is drawn as the dataset alone is")
Hide(left, view)
Show(group, view)
group_display.BlockSelectors = ["/Root"]
check(sphere_pixels(screenshot(view, os.path.join(outdir, "RenderViewBlocksShown.png"))) == both,
      "the block shown again is drawn again")

if os.environ.get("SCANSHADE_REGENERATE_BASELINES"):
    shutil.copyfile(shot, baseline)
    print("baseline regenerated: " + baseline)
else:
    result = subprocess.run([scanshade, "compare", shot, baseline, "--diff",
                             os.path.join(outdir, "RenderViewScanlineSurface-diff.png")],
                            capture_output=True, text=True)
    print(result.stdout.strip(), result.stderr.strip())
    check(result.returncode == 0, "screenshot matches " + baseline)

finish()
