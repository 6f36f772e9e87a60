"""Run inside the GUI by SkullInThreeActions.xml: the one region shown is
the skull (the largest 3D connected piece of the densest region, bone HU),
and the picture shows it. Writes GVE_GUI_CHECKS: "ok", or the problems."""
import os

from paraview.simple import *

import graph_volume_explorer as gve

problems = []
h = FindSource("HistogramHierarchy1")
rows = gve.region_table(h)
shown = [r for r in rows if r["Visible"]]
if len(shown) != 1:
    problems.append("regions shown: %r (expected the skull alone)" % [r["RegionId"] for r in shown])
else:
    skull = shown[0]
    parent = [r for r in rows if r["RegionId"] == skull["Parent"]]
    if skull["Origin"] != "components" or not parent:
        problems.append("the region shown (%d) is not a piece of a region" % skull["RegionId"])
    elif skull["Mean"] < 700 or parent[0]["Mean"] < 500:
        problems.append("the piece shown is not bone: mean %.0f HU (its region %.0f)"
                        % (skull["Mean"], parent[0]["Mean"]))
    elif skull["VoxelCount"] < 0.5 * parent[0]["VoxelCount"]:
        problems.append("the piece shown holds %d of its region's %d voxels: not the skull"
                        % (skull["VoxelCount"], parent[0]["VoxelCount"]))
    # The skull spans the head (about 14 x 19 cm, the scan 15 cm high),
    # where a piece of the headrest or a tooth would not.
    box = skull["Bounds"]
    if box[1] - box[0] < 120 or box[3] - box[2] < 150 or box[5] - box[4] < 100:
        problems.append("the piece's bounds %r are too small for a skull" % (box,))
views = GetViews()
# After each click the dock draws a quick unshaded frame on this software
# renderer, then the shaded one: the shading must be back.
display = GetDisplayProperties(h, views[0])
if display.Representation != "Volume" or display.Shade != 1:
    problems.append("the regions are drawn as %s with Shade %d after the clicks (expected a shaded "
                    "Volume)" % (display.Representation, display.Shade))
# A camera of the user's own (not the one Apply's reset gives), for the
# state file to keep: CheckRestoredSkull.py compares the restored picture.
camera = GetActiveCamera()
camera.Azimuth(35)
camera.Elevation(20)
camera.Dolly(1.3)
views[0].StillRender()
SaveState(os.path.join(os.environ.get("GVE_GUI_DIR", "."), "skull.pvsm"))
SaveScreenshot(os.path.join(os.environ.get("GVE_GUI_DIR", "."), "skull-alone.png"), views[0])
with open(os.environ["GVE_GUI_CHECKS"], "w") as f:
    f.write("ok\n" if not problems else "\n".join(problems) + "\n")
