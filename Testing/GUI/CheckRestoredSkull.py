# Run by SkullInThreeActions.xml after File > Load State of the state file
# CheckSkullAlone.py saved (with a camera of its own), once the GUI has
# gone on (the dock's reactions to the restored filter have run): the
# picture is the one the state was saved with (its camera, its region
# volume), and the restored region volume keeps the transparent-sample
# skipping (a helper proxy of its representation, which the state file
# holds): else a restored exploration renders at VTK's speed on a software
# renderer. The view is drawn with StillRender: simple.Render's first call
# after a session reset resets the camera, which File > Load State does not.
# Adds what is wrong to GVE_GUI_CHECKS.
import os

import numpy
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

problems = []
h = FindSource("HistogramHierarchy1")
view = GetActiveViewOrCreate("RenderView")
display = GetDisplayProperties(h, view) if h else None
if display is None or display.Representation != "Volume":
    problems.append("the state file restores no region volume")
else:
    view.StillRender()
    pxm = servermanager.ProxyManager().SMProxyManager
    count = servermanager._getPyProxy(pxm.NewProxy("graph_volume_explorer", "TransparentSampleSkipping"))
    count.Install = 0
    count.Representation = display
    count.UpdatePropertyInformation()
    if count.GetPropertyValue("RewrittenVolumes") != 1:
        problems.append("the restored region volume lacks the transparent-sample skipping")

    # The restored picture is the one the state was saved with.
    def pixels(path):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(int)

    folder = os.environ["GVE_GUI_DIR"]
    SaveScreenshot(os.path.join(folder, "skull-restored.png"), view)
    saved = pixels(os.path.join(folder, "skull-alone.png"))
    restored = pixels(os.path.join(folder, "skull-restored.png"))
    if saved.shape != restored.shape:
        problems.append("the restored picture is %r pixels, the saved %r" % (restored.shape, saved.shape))
    else:
        differing = int(numpy.count_nonzero(numpy.abs(saved - restored).max(axis=1) > 0))
        if differing:
            problems.append("the restored picture differs from the saved one in %d pixels" % differing)
if problems:
    checks = os.environ["GVE_GUI_CHECKS"]
    earlier = [line for line in open(checks).read().splitlines() if line != "ok"]
    with open(checks, "w") as f:
        f.write("\n".join(earlier + problems) + "\n")
