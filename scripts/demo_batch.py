"""Offscreen demo: a short scripted exploration of a volume, with pictures.

    scripts/gve-launch pvbatch scripts/demo_batch.py VOLUME OUTPUT_DIR

Writes, for each step, OUTPUT_DIR/NN-step-volume.png and -histogram.png,
then what leaves the plugin: regions.csv (statistics, through ParaView's
CSV writer), regions.seg.nrrd (3D Slicer), regions-tf.vti (the regions as a
2D transfer function), exploration.json (replay with load_exploration) and
operations.txt; and prints the time of every stage."""
import os
import sys
import time

from paraview.simple import *

volume_path, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
# gve-launch puts the plugin on PV_PLUGIN_PATH, which ParaView loads at start:
# loading it again would make pvbatch print "Plugin load failed".
if "HistogramHierarchy" not in globals():
    LoadPlugin(os.environ["GVE_PLUGIN"], remote=False, ns=globals())
import graph_volume_explorer as gve

timings = []


def timed(label, fn):
    start = time.perf_counter()
    result = fn()
    timings.append((label, time.perf_counter() - start))
    return result


def open_volume(path):
    if os.path.isdir(path):
        return DICOMReaderdirectory(FileName=path)
    reader = OpenDataFile(path)
    if reader is None:
        sys.exit("ParaView cannot open %s" % path)
    return reader


reader = timed("open volume (reads the header, or all of an .inv3)", lambda: open_volume(volume_path))
timed("read volume", reader.UpdatePipeline)
info = reader.GetDataInformation()
print("volume: %s, %d voxels, extent %s" % (volume_path, info.GetNumberOfPoints(), info.GetExtent()))

hierarchy = HistogramHierarchy(Input=reader)
timed("histogram, cells and hierarchy", hierarchy.UpdatePipeline)

view = CreateView("RenderView")
view.ViewSize = [800, 800]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
view.UseColorPaletteForBackground = 0
display = gve.show_regions(hierarchy, view)
# A three-quarter front view. InVesalius projects store the head with y
# running down it and z from the back to the face; other volumes get the
# usual medical convention, z up.
if volume_path.lower().endswith(".inv3"):
    view.CameraPosition, view.CameraViewUp = [0.6, -0.3, -1.0], [0.0, -1.0, 0.0]
else:
    view.CameraPosition, view.CameraViewUp = [0.6, -1.0, 0.35], [0.0, 0.0, 1.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.ResetCamera()


def regions_by_value():
    return sorted(gve.region_table(hierarchy), key=lambda r: r["MaxValue"][0])


# The scripted exploration, decided from the regions rather than fixed ids,
# so it works on any volume: the background is the region with the most
# voxels; "noise" also takes regions whose peak lies within 10 % of the way
# from the background's peak to the data maximum; the dense structures are
# those whose peak lies above 30 % of that way.
rows = regions_by_value()
background = max(rows, key=lambda r: r["VoxelCount"])
scalars = reader.GetDataInformation().GetPointDataInformation().GetArrayInformation(0)
low, high = background["MaxValue"][0], scalars.GetComponentRange(0)[1]
# The suggested start has already hidden the background: delete only what
# is still visible.
visible = {r["RegionId"] for r in rows if r["Visible"]}
noise = [r["RegionId"] for r in rows
         if (r is background or r["MaxValue"][0] <= low + 0.10 * (high - low))
         and r["RegionId"] in visible]
light = [r["RegionId"] for r in rows
         if r["RegionId"] not in noise and r["RegionId"] in visible
         and r["MaxValue"][0] < low + 0.30 * (high - low)]
steps = [
    ("initial", []),
    ("noise-removed", ["delete %d" % r for r in noise]),
    ("dense-structures", ["delete %d" % r for r in light]),
]

operations = []
for index, (name, lines) in enumerate(steps):
    operations += lines
    gve.set_operations(hierarchy, operations)
    timed("step %s: relabel (%d operations)" % (name, len(operations)), hierarchy.UpdatePipeline)
    stem = os.path.join(out, "%02d-%s" % (index + 1, name))
    timed("step %s: render" % name, lambda: Render(view))
    SaveScreenshot(stem + "-volume.png", view)
    gve.save_histogram_png(hierarchy, stem + "-histogram.png")
    print("step %d %-17s operations: %s" % (index + 1, name, "; ".join(lines) or "(none)"))

timed("statistics CSV", lambda: gve.save_statistics(hierarchy, os.path.join(out, "regions.csv")))
timed("label map for 3D Slicer", lambda: gve.export_segmentation(hierarchy, os.path.join(out, "regions.seg.nrrd")))
timed("2D transfer function", lambda: gve.export_transfer_function(hierarchy, os.path.join(out, "regions-tf.vti")))
gve.save_exploration(hierarchy, os.path.join(out, "exploration.json"))
print("\nregions (statistics of the scalar):")
print("  %6s %7s %10s %12s %10s %10s %10s" % ("region", "visible", "voxels", "volume", "mean", "std", "median"))
for r in gve.region_table(hierarchy):
    print("  %6d %7s %10d %12.6g %10.5g %10.5g %10.5g" % (r["RegionId"], "yes" if r["Visible"] else "no",
          r["VoxelCount"], r["Volume"], r["Mean"], r["StandardDeviation"], r["Median"]))
with open(os.path.join(out, "operations.txt"), "w") as f:
    f.write("\n".join(operations) + "\n")

print("\nstage timings (pvbatch, this machine):")
for label, seconds in timings:
    print("  %-48s %8.3f s" % (label, seconds))
print("\nwrote %s" % out)
