"""The volume in region colours, both renderings, serial or through a pvserver
(GVE_SERVER_URL): visible regions appear in their colours, deleted ones do
not; the shaded picture and the coloured histogram match their baselines.

    pvbatch TestRendering.py                  # serial, offscreen
    run_client_server.sh 1 TestRendering.py   # the same through a pvserver"""
import os

import numpy
from paraview.simple import *

import gve_testing as t

url = t.connect_from_environment()
t.load_plugin(globals())
import graph_volume_explorer as gve

MODES = os.environ.get("GVE_MODES", "shaded flat").split()
out = os.environ.get("GVE_TEST_OUTPUT", ".")
os.makedirs(out, exist_ok=True)
suffix = "-remote%s" % os.environ.get("GVE_SERVER_RANKS", "") if url else ""

# A phantom: air (20), a soft shell (90), an inner layer (60) and a dense
# core (200), noise 6; written as NRRD so a pvserver on this machine reads it.
h = HistogramHierarchy(Input=OpenDataFile(t.write_nrrd(t.phantom(48))))
# Enough regions that the small core has its own (this test is about the
# picture, not the hierarchy): every region is coloured by the material its
# peak value is nearest to.
h.NumberOfRegions = 12
h.UpdatePipeline()
rows = gve.region_table(h)
MATERIALS = {"air": 20, "shell": 90, "inner": 60, "core": 200}
group = {name: [] for name in MATERIALS}
for r in rows:
    nearest = min(MATERIALS, key=lambda m: abs(MATERIALS[m] - r["MaxValue"][0]))
    group[nearest].append(r["RegionId"])
t.check(all(group[m] for m in MATERIALS), "every material has a region: %r" % group)
t.check(all(not r["Visible"] for r in rows if r["RegionId"] == 0), "the air's main region starts deleted")


def lines(verb, regions, *args):
    return ["%s %d%s" % (verb, r, "".join(" %s" % a for a in args)) for r in regions]


BASE = (["restore 0"] + lines("delete", group["air"]) +
        lines("color", group["shell"], 1, 0, 0) + lines("opacity", group["shell"], 0.03) +
        lines("color", group["inner"], 0, 1, 0) + lines("opacity", group["inner"], 0.02) +
        lines("color", group["core"], 0, 0, 1) + lines("opacity", group["core"], 1))
NO_SHELL = BASE + lines("delete", group["shell"])
CORE_ONLY = NO_SHELL + lines("delete", group["inner"])

view = t.render_view()

# Showing the filter as ParaView's Apply does gives a cheap outline (no
# CellId-coloured volume drawn before the regions); show_regions makes it
# the region volume.
first = Show(h, view)
t.check_equal(first.Representation, "Outline", "the filter is first shown as an outline")


def pixels(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    rgb = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(float)
    # A pixel is of a colour when that channel dominates (lighting scales
    # the colour; white highlights and the black background count as none).
    counts = {}
    for name, c in (("red", 0), ("green", 1), ("blue", 2)):
        others = [rgb[:, k] for k in range(3) if k != c]
        counts[name] = int(numpy.count_nonzero(
            (rgb[:, c] > 25) & (rgb[:, c] > 1.6 * others[0]) & (rgb[:, c] > 1.6 * others[1])))
    # Blue seen through red: purple counts.
    counts["bluish"] = int(numpy.count_nonzero((rgb[:, 2] > 40) & (rgb[:, 2] > 1.3 * rgb[:, 1])))
    return counts


def render(name, operations, mode):
    gve.set_operations(h, operations)
    gve.show_regions(h, view, mode=mode)
    view.CameraPosition = [1, -1, 0.6]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    Render(view)
    path = os.path.join(out, "Phantom%s-%s%s.png" % (name, mode, suffix))
    SaveScreenshot(path, view)
    return path, pixels(path)


for mode in MODES:
    path, all_three = render("All", BASE, mode)
    print(mode, "all three:", all_three)
    t.check(all_three["red"] > 2000, "%s: the shell shows red: %r" % (mode, all_three))
    t.check(all_three["bluish"] > 300, "%s: the core shows blue through it: %r" % (mode, all_three))
    if mode == gve.SHADED:
        t.compare_image(path, "PhantomShaded.png", threshold=0.05)
    _, no_shell = render("NoShell", NO_SHELL, mode)
    print(mode, "shell deleted:", no_shell)
    t.check(no_shell["red"] < all_three["red"] / 50, "%s: a deleted shell leaves no red: %r" % (mode, no_shell))
    t.check(no_shell["green"] > 1000, "%s: the inner layer shows green: %r" % (mode, no_shell))
    t.check(no_shell["blue"] > 300, "%s: and the core blue: %r" % (mode, no_shell))
    _, core_only = render("CoreOnly", CORE_ONLY, mode)
    print(mode, "core only:", core_only)
    t.check(core_only["green"] < no_shell["green"] / 50, "%s: no green left: %r" % (mode, core_only))
    t.check(core_only["red"] < all_three["red"] / 50, "%s: no red left: %r" % (mode, core_only))
    t.check(core_only["blue"] > 300, "%s: the core alone: %r" % (mode, core_only))

# Pieces leave no ghost: the shaded rendering finds a piece's voxels by the
# band written into their gradient (and a shell band around them, so that
# interpolation between a piece and its surroundings crosses no other
# region's band). Refining the core's largest region and deleting the piece
# and what is left of the region must give the picture of deleting the
# region itself.
if gve.SHADED in MODES:
    def rows_of(origin):
        return [r for r in gve.region_table(h) if r["Origin"] == origin]

    gve.set_operations(h, BASE)
    largest = max((r for r in rows_of("histogram") if r["RegionId"] in group["core"]),
                  key=lambda r: r["VoxelCount"])["RegionId"]
    gve.set_operations(h, BASE + ["refine %d 2" % largest])
    pieces = [r["RegionId"] for r in rows_of("refine")]
    t.check(len(pieces) == 1, "refine of the core's region %d made a piece: %r" % (largest, pieces))
    region_gone, around = render("CoreRegionDeleted", BASE + ["delete %d" % largest], gve.SHADED)
    pieces_gone, _ = render("CorePiecesDeleted", BASE + ["refine %d 2" % largest] +
                            lines("delete", pieces + [largest]), gve.SHADED)

    def rgb(path):
        from vtkmodules.vtkIOImage import vtkPNGReader
        from vtkmodules.util.numpy_support import vtk_to_numpy
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(float)

    differing = numpy.count_nonzero(numpy.abs(rgb(region_gone) - rgb(pieces_gone)).max(axis=1) > 25)
    print("pieces deleted against the region deleted: %d pixels differ by > 25 levels, "
          "the core's other regions cover %d" % (differing, around["bluish"]))
    # The one-voxel layer around a piece renders as what its values are at
    # the layer's gradient; before, it was transparent, and the visible core
    # regions around the deleted piece had holes: 10-11 % of their pixels
    # differed (1-3 % now: the layer's own gradients vary about its mean).
    t.check(around["bluish"] > 300 and differing < 0.05 * around["bluish"],
            "deleting a piece and its region leaves no holes in the regions around: %d pixels "
            "differ from deleting the region, against the %d of the core's other regions"
            % (differing, around["bluish"]))

# A piece drawn as its region is drawn looks like it. On the Cranium, the
# soft tissue's largest piece (its band's edge in the air around the skin)
# in the soft tissue's look: a ray sample between that edge and the voxel
# beyond sweeps the gradient rows between their two levels. With the
# steepest gradient at 0 of the 16 bits and the flattest next to the bands,
# the flat air is a few rows away; with the steepest at the top the sweep
# crossed every row and the skin came out in the colours of bone's boundary
# cells. At the start's translucent looks, pixels that differ by more than
# 25 levels: 43 % of those drawn before, 12 % now (fine contour rings: the
# edge is drawn at its mean gradient); with the CT benchmark's opaque bone
# and soft tissue, 17 % before, 0.5 % now.
if gve.SHADED in MODES:
    head = HistogramHierarchy(Input=OpenDataFile(t.cranium()))
    head.UpdatePipeline()
    shown = [r for r in gve.region_table(head) if r["Visible"]]
    soft = max(shown, key=lambda r: r["VoxelCount"])
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = [0, 0, 1], [0, 0, 0], [0, 1, 0]

    def head_picture(name, operations):
        gve.set_operations(head, operations)
        gve.show_regions(head, view)
        view.ResetCamera()
        Render(view)
        path = os.path.join(out, "Cranium%s%s.png" % (name, suffix))
        SaveScreenshot(path, view)
        return path

    whole = head_picture("Whole", [])
    cut_line = ["components %d 1" % soft["RegionId"]]
    gve.set_operations(head, cut_line)
    piece = [r["RegionId"] for r in gve.region_table(head) if r["Origin"] == "components"]
    t.check(len(piece) == 1, "components of the Cranium's region %d made a piece: %r"
            % (soft["RegionId"], piece))
    cut = head_picture("PieceInItsLook", cut_line + lines("color", piece, *soft["Color"]) +
                       lines("opacity", piece, soft["Opacity"]))
    a, b = rgb(whole), rgb(cut)
    drawn = numpy.count_nonzero(numpy.abs(a - a[0]).max(axis=1) > 25)
    differing = numpy.count_nonzero(numpy.abs(a - b).max(axis=1) > 25)
    print("the Cranium's soft tissue piece in its region's look: %d pixels differ by > 25 levels, "
          "of the %d drawn" % (differing, drawn))
    t.check(drawn > 5000 and differing < 0.25 * drawn,
            "a piece in its region's look is drawn as the region: %d pixels differ, of the %d drawn"
            % (differing, drawn))
    Hide(head, view)
    Delete(head)

# Rays cross transparent samples with only their scalar and opacity reads on
# Mesa's llvmpipe (vtkTransparentSampleSkipping, which show_regions adds; the
# container phantom's shaded frame 1.62 -> 0.69 s): the region rendering has
# it, and adding it to a volume changes no pixel, with the regions' 2D
# transfer function, on the gradient VTK computes (a user's switch), with
# ParaView's own 1D one (another), and
# where it must not be compiled (cropping decides per sample) or does not
# apply (an isosurface blend).
if gve.SHADED in MODES:
    from paraview import servermanager

    def rewritten(representation, install):
        pxm = servermanager.ProxyManager().SMProxyManager
        proxy = servermanager._getPyProxy(pxm.NewProxy("graph_volume_explorer", "TransparentSampleSkipping"))
        proxy.Install = install
        proxy.Representation = representation
        proxy.UpdatePropertyInformation()
        return proxy.GetPropertyValue("RewrittenVolumes")

    gve.set_operations(h, BASE)
    shown = gve.show_regions(h, view)
    Render(view)
    t.check_equal(rewritten(shown, 0), 1, "show_regions leaves the rendered volume with the rewrite")

    def plain(name, **settings):
        """A volume representation of the filter set up by hand: before and
        after the rewrite is added, the same picture."""
        v = t.render_view()
        d = Show(h, v)
        d.SetRepresentationType("Volume")
        ColorBy(d, ("POINTS", gve.scalars_name(h)))
        d.Shade = 1
        for key, value in settings.items():
            setattr(d, key, value)
        v.CameraPosition, v.CameraFocalPoint, v.CameraViewUp = [1, -1, 0.6], [0, 0, 0], [0, 0, 1]
        v.ResetCamera()
        pictures = []
        for install in (False, True):
            if install:
                t.check_equal(rewritten(d, 1), 1, "%s: the rewrite is added" % name)
            Render(v)
            path = os.path.join(out, "Skipping%s-%s%s.png" % (name, "after" if install else "before", suffix))
            SaveScreenshot(path, v)
            pictures.append(rgb(path))
        differing = numpy.count_nonzero(numpy.abs(pictures[0] - pictures[1]).max(axis=1) > 0)
        drawn = numpy.count_nonzero(numpy.abs(pictures[0] - pictures[0][0]).max(axis=1) > 25)
        print("%s: %d pixels drawn, %d differ with the rewrite" % (name, drawn, differing))
        t.check(drawn > 1000, "%s: the volume is drawn (%d pixels)" % (name, drawn))
        t.check_equal(differing, 0, "%s: pixels the rewrite changes" % name)
        Delete(v)

    regions_2d = dict(UseTransfer2D=1, UseGradientForTransfer2D=0,
                      ColorArray2Name=["POINTS", "GradientMagnitude"],
                      TransferFunction2D=gve.region_transfer_function(h))
    plain("Regions2D", **regions_2d)
    plain("GradientAxis2D", UseTransfer2D=1, UseGradientForTransfer2D=1,
          TransferFunction2D=gve.region_transfer_function(h))
    plain("ParaView1D")
    plain("Cropped2D", UseCropping=1, CroppingOrigin=[0, 0, 0], CroppingScale=[0.7, 0.7, 0.7], **regions_2d)
    plain("Isosurface", BlendMode="Isosurface", IsosurfaceValues=[75])

# The set-up and the operation grammar are the dock's own C++ (client-only
# proxies, also through a pvserver): what they refuse is named.
def refusal(call):
    try:
        call()
    except ValueError as e:
        return str(e)
    return None


t.check("Histogram Hierarchy" in (refusal(lambda: gve.show_regions(h.Input, view)) or ""),
        "show_regions refuses a source that is no Histogram Hierarchy")
t.check("render view" in (refusal(lambda: gve.show_regions(h, CreateView("XYChartView"))) or ""),
        "show_regions refuses a chart view")
t.check(gve.operation_line("components", 4, 2) == "components 4 2", "components line")
t.check(gve.operation_line("components", 4, 2, 26) == "components 4 2 26", "components line, 26-neighbours")
t.check(gve.operation_line("components", 4, 2, 6) == "components 4 2", "components line, 6-neighbours the default")
t.check("6 or 26" in (refusal(lambda: gve.operation_line("components", 4, 2, 18)) or ""), "18-neighbours refused")
t.check(gve.operation_line("color", 3, 0.25, 0.5, 1) == "color 3 0.25 0.5 1", "color line")
t.check("region id" in (refusal(lambda: gve.operation_line("refine", 2.5, 2)) or ""), "refine 2.5 refused")
t.check("to 30" in (refusal(lambda: gve.components(h, 1, 31)) or ""), "components 1 31 refused by the grammar")
t.check("unknown operation" in (refusal(lambda: gve.operation_line("explode", 1)) or ""), "unknown verb refused")

# The coloured histogram: the same image as the Histogram Explorer draws.
if not url:
    histogram_png = os.path.join(out, "PhantomHistogram.png")
    gve.set_operations(h, BASE)
    gve.save_histogram_png(h, histogram_png)
    t.compare_image(histogram_png, "PhantomHistogram.png", threshold=0.01)

if gve.SHADED in MODES:
    # A state file keeps the rewrite: it is the representation's helper
    # proxy, so loading the state makes it again for the restored
    # representation (before, a restored exploration rendered at VTK's
    # speed: the container phantom's frame 0.68 -> 1.63 s), and the restored
    # picture is the saved one. Last: loading a state removes the views.
    import tempfile
    Render(view)
    saved_png = os.path.join(out, "StateSaved%s.png" % suffix)
    SaveScreenshot(saved_png, view)
    state = os.path.join(tempfile.mkdtemp(prefix="gve-state-"), "regions.pvsm")
    SaveState(state)
    views_before, size = set(GetRenderViews()), list(view.ViewSize)
    LoadState(state)
    restored_views = [v for v in GetRenderViews() if v not in views_before]
    t.check_equal(len(restored_views), 1, "the state restores one render view")
    restored = [d for v in restored_views for d in v.Representations
                if d.GetXMLName() == "UniformGridRepresentation" and d.Visibility and d.UseTransfer2D]
    t.check_equal(len(restored), 1, "the state restores the region volume")
    if restored_views and restored:
        restored_views[0].ViewSize = size
        Render(restored_views[0])
        t.check_equal(rewritten(restored[0], 0), 1, "the restored region volume has the rewrite")
        restored_png = os.path.join(out, "StateRestored%s.png" % suffix)
        SaveScreenshot(restored_png, restored_views[0])
        differing = numpy.count_nonzero(numpy.abs(rgb(saved_png) - rgb(restored_png)).max(axis=1) > 0)
        t.check_equal(differing, 0, "pixels the state's restored picture changes")
        for v in restored_views:
            Delete(v)

if url:
    Disconnect()
t.finish()
