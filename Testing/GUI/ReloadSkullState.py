# Run by SkullInThreeActions.xml after Edit > Delete All: loads the state
# file CheckSkullAlone.py saved, as File > Load State would, so the dock
# must follow the filter the state file makes without a click on it. The
# restored region volume keeps the transparent-sample skipping (a helper
# proxy of its representation, which the state file holds): else a
# restored exploration renders at VTK's speed on a software renderer.
import os

from paraview import servermanager
from paraview.simple import *

LoadState(os.path.join(os.environ["GVE_GUI_DIR"], "skull.pvsm"))

problems = []
h = FindSource("HistogramHierarchy1")
view = GetActiveViewOrCreate("RenderView")
display = GetDisplayProperties(h, view) if h else None
if display is None or display.Representation != "Volume":
    problems.append("the state file restores no region volume")
else:
    Render(view)
    pxm = servermanager.ProxyManager().SMProxyManager
    count = servermanager._getPyProxy(pxm.NewProxy("graph_volume_explorer", "TransparentSampleSkipping"))
    count.Install = 0
    count.Representation = display
    count.UpdatePropertyInformation()
    if count.GetPropertyValue("RewrittenVolumes") != 1:
        problems.append("the restored region volume lacks the transparent-sample skipping")
if problems:
    checks = os.environ["GVE_GUI_CHECKS"]
    earlier = [line for line in open(checks).read().splitlines() if line != "ok"]
    with open(checks, "w") as f:
        f.write("\n".join(earlier + problems) + "\n")
