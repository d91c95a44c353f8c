"""ParaView.GUI: run by the real `paraview --script=` with the plugin auto-loaded (PV_PLUGIN_PATH).

Builds the README's scene from the ScanShade menu's filters and the Scanline Surface
representation, saves the render view, and writes $SCANSHADE_GUI_OUT/done ("ok" or the problem).
"""
import os

from paraview.simple import *

out = os.environ["SCANSHADE_GUI_OUT"]
problems = []
try:
    for name in ("ScanlineShade", "BoundaryAwareNormals"):
        if name not in dir():
            problems.append("filter %s not auto-loaded" % name)
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 1
    torus = Superquadric(Toroidal=1, ThetaResolution=48, PhiResolution=24, Thickness=0.35,
                               Size=1.0)
    RenameSource("Torus", torus)
    normals = BoundaryAwareNormals(Input=torus, FeatureAngle=40.0)
    display = Show(normals, view)
    ColorBy(display, ("POINTS", None))
    display.SetRepresentationType("Scanline Surface")
    display.ScanlineShadingMode = "Phong"
    display.Ambient = 0.1
    display.Diffuse = 0.7
    display.Specular = 0.4
    display.SpecularPower = 40.0
    # A GPU-drawn object through the torus hole: composited by depth with the CPU image.
    cone = Cone(Direction=[0, 1, 0], Height=2.2, Radius=0.18, Resolution=32)
    cone_display = Show(cone, view)
    ColorBy(cone_display, ("POINTS", None))
    cone_display.DiffuseColor = [1.0, 0.45, 0.1]
    # The Scanline Shade filter's image, for the pipeline browser.
    shade = ScanlineShade(Input=normals, ImageSize=[256, 256], Specular=0.4, SpecularPower=40)
    SetActiveSource(normals)
    view.CameraPosition = [2.2, 2.6, 3.4]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    Render(view)
    SaveScreenshot(os.path.join(out, "view.png"), view, ImageResolution=[600, 450])
    if display.Representation != "Scanline Surface":
        problems.append("representation is %s" % display.Representation)
except Exception as error:  # report, then let the driver fail the test
    problems.append(repr(error))
with open(os.path.join(out, "done"), "w") as f:
    f.write("ok\n" if not problems else "\n".join(problems) + "\n")
