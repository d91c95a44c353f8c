"""What the ParaView.* test scripts share: a log of checks, a test view and its screenshots.

Imported by the scripts in this directory (pvbatch and pvpython put a script's directory on
sys.path).
"""
import sys

from paraview import servermanager
from paraview.simple import (ClearSelection, CreateView, Delete, ExtractSelection,
                              SaveScreenshot, SelectSurfaceCells, SelectSurfacePoints,
                              SetActiveSource)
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


def _selected_ids(source, view, rectangle, select, attributes, name):
    """The sorted values of the name array in the attributes (cell or point data) of what
    select(Rectangle=rectangle, View=view) selects in source; the selection is cleared again."""
    SetActiveSource(source)
    ClearSelection(source)
    select(Rectangle=rectangle, View=view)
    selection = source.GetSelectionInput(0)
    values = []
    if selection is not None:
        extracted = ExtractSelection(Input=source, Selection=selection)
        data = servermanager.Fetch(extracted)
        Delete(extracted)
        ids = attributes(data).GetArray(name) if data else None
        values = sorted(int(v) for v in vtk_to_numpy(ids)) if ids is not None else []
    ClearSelection(source)
    return values


def select_cell_ids(source, view, rectangle):
    """The input cell ids (vtkOriginalCellIds, sorted, one per selected cell: under MPI each
    piece numbers its own cells) that a surface cell selection of the view's rectangle
    [x0, y0, x1, y1] selects in source."""
    return _selected_ids(source, view, rectangle, SelectSurfaceCells,
                         lambda data: data.GetCellData(), "vtkOriginalCellIds")


def select_point_ids(source, view, rectangle):
    """The input point ids (vtkOriginalPointIds, sorted, one per selected point) that a surface
    point selection (SelectSurfacePoints) of the view's rectangle [x0, y0, x1, y1] selects in
    source."""
    return _selected_ids(source, view, rectangle, SelectSurfacePoints,
                         lambda data: data.GetPointData(), "vtkOriginalPointIds")


def select_cells(source, view, rectangle):
    """select_cell_ids as a set."""
    return set(select_cell_ids(source, view, rectangle))
