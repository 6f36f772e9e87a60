"""Rendering benchmark: the region renderings against ParaView's own shaded
volume rendering of the same CT, same camera, same size, in one run.

    xvfb-run -a -s "-screen 0 1280x1024x24" scripts/gve-launch pvbatch \\
        Testing/Benchmarks/benchmark_rendering.py [VOLUME] [RUNS] [OUT_DIR]

Prints, as medians of RUNS: the still-render time of ParaView's shaded 1D
transfer function, of the shaded region rendering (2D transfer function)
and of the flat regions; the time from an operation to the next finished
frame in both region modes; and a speckle measure (mean absolute difference
between the picture and its 3x3 box blur, over the object's pixels) for
border smoothing 0, 1 and 2 bins. Writes the pictures into OUT_DIR."""
import os
import statistics
import sys
import time

import numpy
from paraview.simple import *

if "HistogramHierarchy" not in globals():  # (see scripts/demo_batch.py)
    LoadPlugin(os.environ["GVE_PLUGIN"], remote=False, ns=globals())
import graph_volume_explorer as gve

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import gve_testing

volume = sys.argv[1] if len(sys.argv) > 1 else "/usr/share/doc/invesalius-examples/examples/Cranium.inv3"
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
out = sys.argv[3] if len(sys.argv) > 3 else "benchmark-rendering"
os.makedirs(out, exist_ok=True)

reader = OpenDataFile(volume)
reader.UpdatePipeline()
scalars = reader.PointData.keys()[0]
lo, hi = reader.PointData[scalars].GetRange()
h = HistogramHierarchy(Input=reader)
h.UpdatePipeline()


def new_view():
    return gve_testing.render_view((800, 800), (1, 1, 1))


def place(view):
    view.CameraPosition = [0.0, -1.0, 0.35]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()


def still(view):
    times = []
    Render(view)
    for _ in range(runs):
        # A camera step, so every frame is really drawn.
        view.CameraPosition = [view.CameraPosition[0] + 1e-3] + list(view.CameraPosition[1:])
        start = time.perf_counter()
        Render(view)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def speckle(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    w, hgt, _ = r.GetOutput().GetDimensions()
    img = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].reshape(hgt, w, 3).astype(float)
    blur = sum(numpy.roll(numpy.roll(img, dy, 0), dx, 1) for dy in (-1, 0, 1) for dx in (-1, 0, 1)) / 9.0
    inside = img.sum(axis=2) < 3 * 250  # not the white background
    return float(numpy.abs(img - blur).sum(axis=2)[inside].mean() / 3.0)


results = []
# 1. ParaView's own default volume rendering (its default colour map and
# linear opacity ramp over the data range), with shading on.
view = new_view()
d = Show(reader, view)
d.SetRepresentationType("Volume")
ColorBy(d, ("POINTS", scalars))
d.Shade = 1
d.SetScalarBarVisibility(view, False)
lut = GetColorTransferFunction(scalars)
place(view)
pv_default = still(view)
SaveScreenshot(os.path.join(out, "paraview-1d-default.png"), view)

# The fair peer: ParaView's own 1D function with the regions' translucency,
# each value taking the colour and opacity (per unit distance) of the region
# of its lowest-gradient bin, where most voxels of a material sit.
from vtkmodules.util.numpy_support import vtk_to_numpy
histogram = gve.fetch(h, gve.HISTOGRAM_PORT)
nx, ny, _ = histogram.GetDimensions()
region_of_bin = vtk_to_numpy(histogram.GetPointData().GetArray("RegionId")).reshape(ny, nx)
looks = {r["RegionId"]: r for r in gve.region_table(h)}
x0, dx = histogram.GetOrigin()[0], histogram.GetSpacing()[0]
points, rgb, last = [], [], None
for i in range(nx):
    column = region_of_bin[:, i]
    region = next((int(c) for c in column if c >= 0), last)
    last = region
    if region is None:
        continue
    look = looks[region]
    value = x0 + i * dx
    alpha = look["Opacity"] if look["Visible"] else 0.0
    points += [value, alpha, 0.5, 0.0]
    rgb += [value] + list(look["Color"])
lut.RGBPoints = rgb
pwf = GetOpacityTransferFunction(scalars)
pwf.Points = points
d.ScalarOpacityUnitDistance = 2 * gve.voxel_size(h, smallest=True)
Render(view)
pv_same = still(view)
SaveScreenshot(os.path.join(out, "paraview-1d-region-opacities.png"), view)
Delete(d)
Delete(view)

# 2. and 3. The region renderings.
for mode in (gve.SHADED, gve.FLAT):
    view = new_view()
    gve.show_regions(h, view, mode=mode)
    place(view)
    t_still = still(view)
    SaveScreenshot(os.path.join(out, "regions-%s.png" % mode), view)
    rows = gve.region_table(h)
    target = [r["RegionId"] for r in rows if r["Visible"]][0]
    op_times = []
    for i in range(runs):
        lines = ["opacity %d %.4f" % (target, 0.01 + 0.002 * i)]
        start = time.perf_counter()
        gve.set_operations(h, lines)
        Render(view)
        op_times.append(time.perf_counter() - start)
    gve.set_operations(h, [])
    results.append((mode, t_still, statistics.median(op_times)))
    if mode == gve.SHADED:
        smooth = []
        for s in (0.0, 1.0, 2.0):
            gve.show_regions(h, view, mode=mode, border_smoothing=s)
            Render(view)
            path = os.path.join(out, "regions-shaded-smoothing-%g.png" % s)
            SaveScreenshot(path, view)
            smooth.append((s, speckle(path)))
    Delete(GetDisplayProperties(h, view))
    Delete(view)

print("volume: %s (%d voxels), 800 x 800, median of %d" % (volume, h.GetDataInformation(0).GetNumberOfPoints(), runs))
print("| rendering | still frame | operation to next frame |")
print("|---|---|---|")
print("| ParaView's own default volume rendering, shaded (opaque at the skin) | %.2f s | - |" % pv_default)
print("| ParaView's own shaded 1D function with the regions' opacities (the peer) | %.2f s | - |" % pv_same)
for mode, t_still, t_op in results:
    label = "regions, shaded 2D transfer function (default)" if mode == gve.SHADED else "flat regions (RegionColor RGBA)"
    print("| %s | %.2f s (%.2fx the peer) | %.2f s |" % (label, t_still, t_still / pv_same, t_op))
print("speckle (mean |picture - 3x3 blur| over the object, 0..255):")
for s, v in smooth:
    print("  border smoothing %g bins: %.2f" % (s, v))
