"""One run of the side-by-side benchmark of two ParaView builds (issue 26),
run by compare_paraview_builds.sh under each ParaView in turn:

    pvbatch benchmark_paraview_builds.py VOLUME RUNS   (GVE_PLUGIN: the plugin)

Prints one line "RESULT {json}" with the medians over RUNS of: the filter's
first update on the loaded volume (a new filter each time), one operation
(a delete, then its undo, each with its update), the shaded region frame
(2D transfer function, 800 x 800, a camera step before each frame) and
ParaView's own shaded default volume rendering of the same data and view."""
import json
import os
import statistics
import sys
import time

from paraview.simple import *

if "HistogramHierarchy" not in globals():
    LoadPlugin(os.environ["GVE_PLUGIN"], remote=False, ns=globals())
import graph_volume_explorer as gve

volume = sys.argv[1]
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
reader = OpenDataFile(volume)
reader.UpdatePipeline()


def timed(action):
    start = time.perf_counter()
    action()
    return time.perf_counter() - start


first = []
h = None
for i in range(runs):
    if h is not None:
        Delete(h)
    h = HistogramHierarchy(Input=reader)
    first.append(timed(h.UpdatePipeline))

visible = [r["RegionId"] for r in gve.region_table(h) if r["Visible"]]
operation = []
for i in range(runs):
    target = visible[i % len(visible)]
    operation.append(timed(lambda: (gve.set_operations(h, ["delete %d" % target]), h.UpdatePipeline())))
    operation.append(timed(lambda: (gve.set_operations(h, []), h.UpdatePipeline())))


def frames(view):
    Render(view)
    times = []
    for _ in range(runs):
        view.CameraPosition = [view.CameraPosition[0] + 1e-3] + list(view.CameraPosition[1:])
        times.append(timed(lambda: Render(view)))
    return statistics.median(times)


def new_view():
    view = CreateView("RenderView")
    view.ViewSize = [800, 800]
    view.OrientationAxesVisibility = 0
    return view


view = new_view()
gve.show_regions(h, view)
view.ResetCamera()
region_frame = frames(view)
Delete(view)

view = new_view()
display = Show(reader, view)
display.SetRepresentationType("Volume")
ColorBy(display, ("POINTS", reader.PointData.keys()[0]))
display.Shade = 1
view.ResetCamera()
paraview_frame = frames(view)

print("RESULT " + json.dumps({
    "first_update_s": statistics.median(first),
    "operation_s": statistics.median(operation),
    "region_frame_s": region_frame,
    "paraview_frame_s": paraview_frame,
    "voxels": reader.GetDataInformation().GetNumberOfPoints(),
}))
