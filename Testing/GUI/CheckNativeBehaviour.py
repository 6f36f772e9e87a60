"""Run inside the GUI by ExploreInDock.xml (ParaView's Python shell): after
Apply, ParaView shows the filter the way a native one is shown. Writes
GVE_GUI_CHECKS (a file run_gui_test.sh reads): "ok", or the problems."""
import os

from paraview.simple import *

problems = []
views = GetViews()
kinds = sorted(v.GetXMLName() for v in views)
if kinds != ["RenderView"]:
    problems.append("views open: %r (expected one RenderView, no spreadsheet)" % kinds)
h = FindSource("HistogramHierarchy1")
if h is None:
    problems.append("no HistogramHierarchy1")
visible = []
for view in views:
    for rep in view.Representations:
        if rep.GetProperty("Input") is not None and rep.Visibility:
            producer = rep.Input
            visible.append((producer.GetXMLName(), producer.Port if hasattr(producer, "Port") else 0,
                            rep.Representation))
if len(visible) != 1 or visible[0][0] != "HistogramHierarchy" or visible[0][2] != "Volume":
    problems.append("visible representations: %r (expected the Volume output only)" % visible)
else:
    rep = GetDisplayProperties(h, views[0])
    if not rep.UseTransfer2D or rep.TransferFunction2D is None:
        problems.append("the volume is not shown through the region 2D transfer function")
    if rep.IsScalarBarVisible(views[0]):
        problems.append("a colour legend is shown for the scalars")
    legends = [r for r in views[0].Representations
               if r.GetXMLName() == "ScalarBarWidgetRepresentation" and r.Visibility]
    if legends:
        problems.append("%d colour legend(s) shown: %r" % (len(legends), [l.Title for l in legends]))
state = os.path.join(os.environ.get("GVE_GUI_DIR", "."), "exploration.pvsm")
SaveState(state)
size = os.path.getsize(state)
# ParaView 5.11 writes about 190 kB for a reader shown as a volume and about
# 170 kB more for any filter's representations, lookup tables and domains;
# what this plugin adds itself must stay small (its histogram summaries made
# the file 5.9 MB when they were information properties).
# The exploration itself is the user's: after Apply Exploration the filter's
# CarriedRegions holds the saved region map (about 13 kB here, and ParaView's
# markup of about 60 bytes a line), counted on top of each limit.
carried = sum(len(line) + 60 for line in h.CarriedRegions) if h is not None else 0
if size >= 400 * 1024 + carried:
    problems.append("state file is %d bytes (limit 400 kB + %d carried)" % (size, carried))
import re
text = open(state).read()
for kind, limit in (("HistogramHierarchy", 20000 + carried), ("RegionTransferFunction2D", 10000)):
    m = re.search(r'<Proxy group="[^"]+" type="%s".*?</Proxy>' % kind, text, re.S)
    if m is None:
        problems.append("no %s in the state file" % kind)
    elif len(m.group(0)) >= limit:
        problems.append("%s takes %d bytes of the state file (limit %d)" % (kind, len(m.group(0)), limit))
# The dock's Save Exploration and Export wrote files the Python module and
# 3D Slicer read: the replay gives the same labels.
directory = os.environ.get("GVE_GUI_DIR", ".")
exploration = os.path.join(directory, "exploration.json")
segmentation = os.path.join(directory, "regions.seg.nrrd")
if not os.path.exists(exploration):
    problems.append("the dock's Save Exploration wrote no %s" % exploration)
elif h is not None:
    import json
    import graph_volume_explorer as gve
    record = json.load(open(exploration))
    if record.get("operations") != ["restore 0"] or record.get("properties", {}).get("NumberOfRegions") != 7:
        problems.append("saved exploration: %r" % record)
    region_map = record.get("region_map") or []
    if not region_map or region_map[0] != "graph-volume-explorer-regions 1" or record.get("carried_regions") != []:
        problems.append("the dock's saved exploration has no region map: %r" % region_map[:2])
    # The dock's Apply Exploration carried it back onto the same volume.
    if list(h.CarriedRegions) != region_map or list(h.Operations) != []:
        problems.append("after Apply Exploration: CarriedRegions %d lines (file %d), Operations %r"
                        % (len(h.CarriedRegions), len(region_map), list(h.Operations)))
    replay = HistogramHierarchy(registrationName="Replay", Input=h.Input)
    notes = gve.load_exploration(replay, exploration)
    if notes:
        problems.append("replaying the dock's exploration in Python: %r" % notes)
    from vtkmodules.util.numpy_support import vtk_to_numpy
    a = vtk_to_numpy(gve.fetch(h, 0).GetPointData().GetArray("RegionId"))
    b = vtk_to_numpy(gve.fetch(replay, 0).GetPointData().GetArray("RegionId"))
    if a.shape != b.shape or (a != b).any():
        problems.append("the Python replay of the dock's exploration gives other RegionIds than "
                        "the dock's Apply Exploration of it on the same volume")
    Delete(replay)
if not os.path.exists(segmentation):
    problems.append("the dock's Export wrote no %s" % segmentation)
else:
    header = open(segmentation, "rb").read(4096).split(b"\n\n")[0].decode()
    for field in ("Segment0_LabelValue:=1", "Segment0_Layer:=0", "space: left-posterior-superior",
                  "encoding: gzip"):
        if field not in header:
            problems.append("%s lacks %s" % (segmentation, field))
with open(os.environ["GVE_GUI_CHECKS"], "w") as f:
    f.write("ok\n" if not problems else "\n".join(problems) + "\n")
