"""ParaView.AutoLoad / ParaView.Install: the plugin found through PV_PLUGIN_PATH, no LoadPlugin().

usage: PV_PLUGIN_PATH=<plugin dir> pvbatch TestAutoLoad.py
"""
import paraview.simple as pvs

# (Not `from paraview.simple import *`: its __all__ lists only the names known at import time.)
missing = [name for name in ("ScanlineShade", "BoundaryAwareNormals") if not hasattr(pvs, name)]
if missing:
    raise RuntimeError("not auto-loaded from PV_PLUGIN_PATH: %s" % missing)
shade = pvs.ScanlineShade(Input=pvs.Sphere(), ImageSize=[64, 48])
shade.UpdatePipeline()
info = shade.GetDataInformation()
if info.GetExtent() != (0, 63, 0, 47, 0, 0) or shade.PointData["Intensity"].GetRange()[1] <= 0.5:
    raise RuntimeError("unexpected image: %s %s" % (info.GetExtent(), shade.PointData["Intensity"].GetRange()))
print("auto-loaded; image %s, Intensity %s" % (info.GetExtent(), shade.PointData["Intensity"].GetRange()))
