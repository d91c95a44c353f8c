"""What the ParaView.* test scripts share: a log of checks, a test view and its screenshots.

Imported by the scripts in this directory (pvbatch and pvpython put a script's directory on
sys.path).
"""
import sys

from paraview.simple import CreateView, SaveScreenshot
from paraview.vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

failures = []


def check(condition, message):
    """Prints the check as ok or FAIL and remembers the failures for finish()."""
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


def finish():
    """Ends the script: exit status 1 when a check failed."""
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")


def test_view(width, height):
    """A render view of the given size, with no orientation axes and a fixed dark background."""
    view = CreateView("RenderView")
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.Background = [0.2, 0.2, 0.3]
    view.UseColorPaletteForBackground = 0
    return view


def screenshot(view, path):
    """Saves the view at its size to path and returns its RGB pixels, rows bottom up (uint8)."""
    width, height = view.ViewSize
    SaveScreenshot(path, view, ImageResolution=[width, height], TransparentBackground=0)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)[:, :, :3]
