"""Python.Import*: `from scanshade import ...` works in pvpython and pvbatch."""
from scanshade import vtkScanlineShade, vtkBoundaryAwareNormals, vtkScanlinePolyDataMapper

for cls in (vtkScanlineShade, vtkBoundaryAwareNormals, vtkScanlinePolyDataMapper):
    instance = cls()
    assert instance.GetClassName() == cls.__name__, instance.GetClassName()
shade = vtkScanlineShade()
shade.SetShadingModeToGouraud()
assert shade.GetShadingMode() == 1
assert vtkScanlineShade.ATTENUATION_LECTURE == 2
print("import ok:", vtkScanlineShade.__module__)
