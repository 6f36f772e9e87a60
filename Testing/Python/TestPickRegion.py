"""Picking a region in the 3D view (pick_region): on the Cranium's default
view the skull's pixel gives the bone region and the background -1; deleting
or highlighting changes what the ray sees; serial, or through a pvserver
with 1 or 2 ranks (GVE_SERVER_URL), where each rank samples its piece.

    pvbatch TestPickRegion.py
    run_client_server.sh 2 TestPickRegion.py"""
import math

import numpy
from paraview.simple import *

import gve_testing as t

url = t.connect_from_environment()
t.load_plugin(globals())
import graph_volume_explorer as gve

h = HistogramHierarchy(Input=OpenDataFile(t.cranium()))
h.UpdatePipeline()
view = CreateView("RenderView")
view.ViewSize = [800, 800]
view.OrientationAxesVisibility = 0
gve.show_regions(h, view)
view.ResetCamera()
Render(view)


def camera():
    """The view's perspective camera: position, forward, right and up unit
    vectors, and tan of half the view angle (written here, apart from the
    core's cameraRay, as the tests' oracle)."""
    pos, focal, up = (numpy.array(v, dtype=float) for v in
                      (view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp))
    forward = (focal - pos) / numpy.linalg.norm(focal - pos)
    right = numpy.cross(forward, up)
    right /= numpy.linalg.norm(right)
    return pos, forward, right, numpy.cross(right, forward), math.tan(math.radians(view.CameraViewAngle) / 2)


def project(point):
    """The display pixel (x from the left, y from the bottom) of a world point."""
    pos, forward, right, upward, half = camera()
    d = numpy.array(point, dtype=float) - pos
    width, height = view.ViewSize
    nx = d.dot(right) / (d.dot(forward) * half * width / height)
    ny = d.dot(upward) / (d.dot(forward) * half)
    return (nx + 1) / 2 * width - 0.5, (ny + 1) / 2 * height - 0.5


rows = gve.region_table(h)
visible = [r for r in rows if r["Visible"] and r["VoxelCount"] > 0.005 * sum(x["VoxelCount"] for x in rows)]
bone = max(visible, key=lambda r: r["Mean"])
t.check(bone["Mean"] > 500, "the densest visible region is bone (mean %.0f HU)" % bone["Mean"])
x, y = project(bone["Centroid"])
t.check(0 <= x < 800 and 0 <= y < 800, "the skull's centre is in the view: %.1f, %.1f" % (x, y))

picked = gve.pick_region(h, view, x, y)
t.check_equal(picked, bone["RegionId"], "the region picked at the skull's centre")
t.check_equal(gve.pick_region(h, view, 2, 2), -1, "the background's pixel picks nothing")
t.check_equal(gve.pick_region(h, view, 799, 400), -1, "nor the right edge's")

# What the ray sees follows the rendering's opacities: with the bone
# deleted the ray goes on to what lies behind it; highlighting the soft
# tissue makes it opaque and the rest faint, so the skin in front shows.
gve.set_operations(h, ["delete %d" % bone["RegionId"]])
h.UpdatePipeline()
behind = gve.pick_region(h, view, x, y)
t.check(behind != bone["RegionId"], "a deleted region is not picked (got %d)" % behind)
gve.set_operations(h, [])
soft = max(visible, key=lambda r: r["VoxelCount"])
h.HighlightRegions = [soft["RegionId"]]
h.UpdatePipeline()
t.check_equal(gve.pick_region(h, view, x, y), soft["RegionId"],
              "with the soft tissue highlighted, the skin in front of the skull")
h.HighlightRegions = []
h.UpdatePipeline()

# A piece of the bone (components) is a region of its own: the pick gives
# it, or the bone's remainder where the ray meets that first.
gve.components(h, bone["RegionId"], 1)
after = {r["RegionId"]: r for r in gve.region_table(h)}
piece = gve.pick_region(h, view, x, y)
t.check(piece == bone["RegionId"] or after.get(piece, {}).get("Parent") == bone["RegionId"],
        "after components the bone's piece or the bone (got %d)" % piece)
gve.set_operations(h, [])
h.UpdatePipeline()

# A pixel outside the view, or not a number, is refused with its reason.
for bad in ((-1, 5), (800, 5), (5, float("nan"))):
    try:
        gve.pick_region(h, view, bad[0], bad[1])
        t.check(False, "pixel %r refused" % (bad,))
    except ValueError as e:
        t.check("not in the view" in str(e), "the message names the pixel: %s" % e)

if not url:
    # Serial: the same picks against a compositing written here in numpy
    # over the fetched labels (nearest voxel, every half smallest spacing).
    from vtk.numpy_interface import dataset_adapter as dsa
    volume = servermanager.Fetch(h)
    dims = volume.GetDimensions()
    spacing = numpy.array(volume.GetSpacing())
    origin = numpy.array(volume.GetOrigin())
    labels = numpy.asarray(dsa.WrapDataObject(volume).PointData["RegionId"]).reshape(dims[::-1])
    ids = dsa.WrapDataObject(volume).FieldData["RegionLabelIds"]
    alphas = dsa.WrapDataObject(volume).FieldData["RegionLabelOpacities"]
    opacity = {int(i): float(a) for i, a in zip(ids, alphas)}
    unit = spacing.min()
    step = 0.5 * unit

    def oracle(px, py):
        pos, forward, right, upward, half = camera()
        nx, ny = 2 * (px + 0.5) / 800 - 1, 2 * (py + 0.5) / 800 - 1
        d = forward + right * nx * half + upward * ny * half
        d /= numpy.linalg.norm(d)
        seen, acc = {}, 0.0
        for k in range(int(numpy.linalg.norm(pos - origin) * 3 / step)):
            idx = numpy.rint((pos + d * k * step - origin) / spacing).astype(int)
            if not all(0 <= idx[a] < dims[a] for a in range(3)):
                continue
            a = opacity.get(int(labels[idx[2], idx[1], idx[0]]), 0.0)
            alpha = 1 - (1 - a) ** (step / unit)
            share = (1 - acc) * alpha
            acc += share
            r = int(labels[idx[2], idx[1], idx[0]])
            seen[r] = seen.get(r, 0.0) + share
        return max(seen, key=seen.get) if acc >= 0.02 else -1

    for px, py in ((x, y), (300, 300), (400, 250), (520, 420), (405, 600), (100, 100)):
        t.check_equal(gve.pick_region(h, view, px, py), oracle(px, py), "pick at %.0f, %.0f" % (px, py))

t.finish()
