"""First-picture benchmark: what one Apply shows on volumes nobody tuned the
defaults on, beside ParaView's own default volume rendering of the same data
in the same view, in one pvbatch run.

    xvfb-run -a -s "-screen 0 1280x1024x24" scripts/gve-launch pvbatch \\
        Testing/Benchmarks/benchmark_first_picture.py [OUT_DIR] [FRAMES] [VOLUME...]

With no VOLUME: the Cranium (Debian's invesalius-examples), the generated
phantoms (a thin-walled container with an object inside on a support, a
layered body) and every shared volume present in GVE_DATA_DIR (or
../shared/data beside the checkout). For each volume it prints:
- hidden: the share of the voxels above Otsu's threshold of the value
  histogram (the classic foreground) that sit in regions deleted at start;
- contrast: the standard deviation of the picture's luminance, ours / ParaView's;
- visible: the share of pixels whose luminance differs by more than 0.1 from
  the background's, ours / ParaView's;
- silhouette: the share of pixels whose rays cross a shown region at all,
  ours / ParaView's visible: the most clearly visible pixels any picture
  that hides the deleted regions can have;
- min share: the smallest share of the picture's accumulated opacity any
  visible region takes (front-to-back compositing of the region labels along
  the camera's rays with the opacities the rendering uses: Correa and Ma's
  visibility, counted per region), with its footprint (the share of the
  rays through anything shown that cross it) and, below 3 %, its share
  made opaque with the others as they are;
- frame: median time of a shaded frame, ours / ParaView's, interleaved.
Writes both pictures of every volume into OUT_DIR and a table (first-picture.md)."""
import os
import statistics
import sys
import tempfile
import time

import numpy
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

if "HistogramHierarchy" not in globals():  # (see scripts/demo_batch.py)
    LoadPlugin(os.environ["GVE_PLUGIN"], remote=False, ns=globals())
import graph_volume_explorer as gve

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "Python"))
import gve_phantoms
import gve_testing

out = sys.argv[1] if len(sys.argv) > 1 else "benchmark-first-picture"
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 3
os.makedirs(out, exist_ok=True)
SIZE = [800, 800]


def volumes():
    if len(sys.argv) > 3:
        return [(os.path.basename(p), p) for p in sys.argv[3:]]
    found = []
    cranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3"
    if os.path.exists(cranium):
        found.append(("Cranium CT", cranium))
    tmp = tempfile.mkdtemp(prefix="gve-first-picture-")
    values, _ = gve_phantoms.container()
    found.append(("container phantom", gve_testing.write_mha(values, directory=tmp, name="container")))
    values, _ = gve_phantoms.layered()
    found.append(("layered phantom", gve_testing.write_mha(values, directory=tmp, name="layered")))
    data = os.environ.get("GVE_DATA_DIR") or os.path.join(here, "..", "..", "..", "shared", "data")
    for name, label in (("headsq_ct.nhdr", "headsq CT"), ("engine_ct.nhdr", "engine CT"),
                        ("walnut_ct.mha", "walnut micro-CT"), ("chris_t1_mr.mha", "T1 MRI")):
        if os.path.exists(os.path.join(data, name)):
            found.append((label, os.path.join(data, name)))
    return found


def new_view():
    """ParaView's default render view, less the orientation axes."""
    view = CreateView("RenderView")
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    return view


def picture(view, path):
    SaveScreenshot(path, view, ImageResolution=SIZE)
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    w, hgt, _ = r.GetOutput().GetDimensions()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].reshape(hgt, w, 3) / 255.0


def luminance(rgb):
    return rgb @ numpy.array([0.2126, 0.7152, 0.0722])


def picture_measures(rgb, background):
    lum = luminance(rgb)
    back = float(luminance(numpy.asarray(background, dtype=float)))
    return float(lum.std()), float((numpy.abs(lum - back) > 0.1).mean())


def frame_times(views):
    """Interleaved frames of each view (a camera nudge each, so all are drawn)."""
    times = [[] for _ in views]
    for _ in range(frames):
        for i, view in enumerate(views):
            view.CameraPosition = [view.CameraPosition[0] + 1e-3] + list(view.CameraPosition[1:])
            start = time.perf_counter()
            Render(view)
            times[i].append(time.perf_counter() - start)
    return [statistics.median(t) for t in times]


def visibility_shares(h, camera_direction):
    """Per visible region, its share of the accumulated opacity of rays
    along the camera's main axis (front to back), with the per-voxel
    opacities the shaded rendering uses (opacity per smallest spacing)."""
    volume = gve.fetch_image(h)
    nx, ny, nz = volume.GetDimensions()
    spacing = volume.GetSpacing()
    labels = vtk_to_numpy(volume.GetPointData().GetArray("RegionId")).reshape(nz, ny, nx)
    rows = gve.region_table(h)
    top = max([r["RegionId"] for r in rows] + [0]) + 2
    alpha = numpy.zeros(top)
    axis = int(numpy.argmax(numpy.abs(camera_direction)))  # 0 x, 1 y, 2 z
    step = spacing[axis] / min(s for s in spacing if s > 0)
    for r in rows:
        if r["Visible"]:
            alpha[r["RegionId"] + 1] = 1.0 - (1.0 - r["Opacity"]) ** step
    lab = labels.astype(numpy.int64) + 1
    lab[(lab < 0) | (lab >= top)] = 0
    # numpy axes are (z, y, x): the camera axis x is numpy axis 2.
    np_axis = 2 - axis
    forward = camera_direction[axis] > 0  # the ray runs towards +axis
    lab = numpy.moveaxis(lab, np_axis, 0)
    if not forward:
        lab = lab[::-1]

    def composite(alpha):
        transmit = numpy.ones(lab.shape[1:])
        share = numpy.zeros(top)
        for plane in lab:
            a = alpha[plane]
            contribution = transmit * a
            share += numpy.bincount(plane.ravel(), weights=contribution.ravel(), minlength=top)
            transmit *= 1.0 - a
        total = share.sum()
        return share / total if total > 0 else share

    share = composite(alpha)
    shares = {r["RegionId"]: share[r["RegionId"] + 1] for r in rows if r["Visible"]}
    # What a region below 3 % would take made opaque, the others as they are:
    # below 3 % even then, no opacity of its own can give it a visible share.
    opaque = {}
    for r in shares:
        if shares[r] < 0.03:
            raised = alpha.copy()
            raised[r + 1] = 1.0
            opaque[r] = composite(raised)[r + 1]
    # A region's footprint: the share of the rays through anything visible
    # that cross it at all. Its share of the accumulated opacity cannot
    # much exceed this, whatever the opacities: a small region's bound.
    seen = alpha[lab] > 0
    rays = max(1, int(seen.any(axis=0).sum()))
    footprint = {r: float((lab == r + 1).any(axis=0).sum()) / rays for r in shares}
    return shares, footprint, opaque, labels, rows


def silhouette(labels, rows, volume, like, background):
    """The share of pixels whose rays cross a visible region at all, in the
    view `like`'s camera: the most any picture that hides the deleted
    regions can show clearly (a voxel-exact surface of the shown regions,
    white and unlit, on the view's background)."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    shown = [r["RegionId"] for r in rows if r["Visible"]]
    mask = numpy.isin(labels, shown).astype(numpy.float32)
    image = vtkImageData()
    image.SetDimensions(volume.GetDimensions())
    image.SetOrigin(volume.GetOrigin())
    image.SetSpacing(volume.GetSpacing())
    array = numpy_to_vtk(mask.ravel(), deep=1)
    array.SetName("Shown")
    image.GetPointData().SetScalars(array)
    source = PVTrivialProducer()
    source.GetClientSideObject().SetOutput(image)
    surface = Contour(Input=source, ContourBy=["POINTS", "Shown"], Isosurfaces=[0.5])
    view = new_view()
    d = Show(surface, view)
    ColorBy(d, None)
    d.AmbientColor = d.DiffuseColor = [1.0, 1.0, 1.0]
    d.Ambient, d.Diffuse = 1.0, 0.0
    for key in ("CameraPosition", "CameraFocalPoint", "CameraViewUp", "CameraParallelScale"):
        setattr(view, key, getattr(like, key))
    Render(view)
    rgb = picture(view, os.path.join(out, "silhouette.png"))
    os.remove(os.path.join(out, "silhouette.png"))
    share = picture_measures(rgb, background)[1]
    Delete(view)
    Delete(surface)
    Delete(source)
    return share


def hidden_foreground(values, labels, rows):
    threshold = gve_phantoms.otsu_threshold(values)
    shown = {r["RegionId"] for r in rows if r["Visible"]}
    fore = values > threshold
    hidden = fore & ~numpy.isin(labels, list(shown))
    return float(hidden.sum()) / max(1, int(fore.sum())), threshold


def measure(label, path, table):
    reader = OpenDataFile(path)
    reader.UpdatePipeline()
    scalars = reader.PointData.keys()[0]
    image = gve.fetch_image(reader)
    nx, ny, nz = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetArray(scalars)).reshape(nz, ny, nx)
    stem = label.replace(" ", "-").lower()

    # ParaView's default: Volume representation, its default colour map and
    # opacity ramp over the data range, Shade on, its default background.
    pv_view = new_view()
    d = Show(reader, pv_view)
    d.SetRepresentationType("Volume")
    ColorBy(d, ("POINTS", scalars))
    d.RescaleTransferFunctionToDataRange(False, True)
    d.Shade = 1
    d.SetScalarBarVisibility(pv_view, False)
    pv_view.ResetCamera()
    Render(pv_view)
    background = list(pv_view.Background)

    h = HistogramHierarchy(Input=reader)
    h.UpdatePipeline()
    ours_view = new_view()
    gve.show_regions(h, ours_view)
    Hide(reader, ours_view)
    ours_view.ResetCamera()
    Render(ours_view)
    ours_view.CameraPosition = pv_view.CameraPosition
    ours_view.CameraFocalPoint = pv_view.CameraFocalPoint
    ours_view.CameraViewUp = pv_view.CameraViewUp
    ours_view.CameraParallelScale = pv_view.CameraParallelScale

    pv_rgb = picture(pv_view, os.path.join(out, stem + "-paraview.png"))
    ours_rgb = picture(ours_view, os.path.join(out, stem + "-regions.png"))
    pv_contrast, pv_visible = picture_measures(pv_rgb, background)
    contrast, visible = picture_measures(ours_rgb, background)
    direction = numpy.array(pv_view.CameraFocalPoint) - numpy.array(pv_view.CameraPosition)
    shares, footprint, opaque, labels, rows = visibility_shares(h, direction)
    hidden, threshold = hidden_foreground(values, labels, rows)
    ceiling = silhouette(labels, rows, gve.fetch_image(h), pv_view, background)
    t_pv, t_ours = frame_times([pv_view, ours_view])
    smallest = min(shares.values()) if shares else 0.0
    weakest = min(shares, key=shares.get) if shares else None
    row = (label, hidden, contrast, pv_contrast, visible, pv_visible, ceiling, smallest,
           footprint[weakest] if weakest is not None else 0.0, opaque.get(weakest), len(shares), len(rows),
           t_ours, t_pv)
    table.append(row)
    print("%-18s hidden %5.1f %% (Otsu %.0f) | contrast %.3f / %.3f = %.2fx | visible %.3f / %.3f = %.2fx"
          " (silhouette %.3f = %.2fx) | min share %.1f %% of %d shown (%d regions) | frame %.2f / %.2f s = %.2fx"
          % (label, 100 * hidden, threshold, contrast, pv_contrast, contrast / max(pv_contrast, 1e-9),
             visible, pv_visible, visible / max(pv_visible, 1e-9), ceiling, ceiling / max(pv_visible, 1e-9),
             100 * smallest, len(shares),
             len(rows), t_ours, t_pv, t_ours / t_pv), flush=True)
    print("    shares (footprint; opaque, below 3 %): " + ", ".join(
        "%d: %.1f %% (%.1f %%%s)" % (r, 100 * s, 100 * footprint[r],
                                     "; %.1f %%" % (100 * opaque[r]) if r in opaque else "")
        for r, s in sorted(shares.items())), flush=True)
    for v in (pv_view, ours_view):
        Delete(v)
    Delete(h)
    Delete(reader)


table = []
for label, path in volumes():
    measure(label, path, table)
with open(os.path.join(out, "first-picture.md"), "w") as f:
    f.write("| volume | hidden above Otsu | contrast (ours / ParaView) | clearly visible pixels (ours / ParaView)"
            " | silhouette of the shown regions (its ceiling) | smallest visible region's share (its footprint;"
            " made opaque; regions shown) | frame (ours / ParaView) |\n"
            "|---|---|---|---|---|---|---|\n")
    for (label, hidden, c, pc, v, pv, ceiling, smallest, foot, opaque, shown, regions, t, tp) in table:
        made_opaque = "%.1f %%" % (100 * opaque) if opaque is not None else "-"
        f.write("| %s | %.1f %% | %.3f / %.3f = %.2fx | %.3f / %.3f = %.2fx | %.3f = %.2fx | %.1f %% (%.1f %%; %s; %d of %d) |"
                " %.2f / %.2f s = %.2fx |\n"
                % (label, 100 * hidden, c, pc, c / max(pc, 1e-9), v, pv, v / max(pv, 1e-9), ceiling,
                   ceiling / max(pv, 1e-9), 100 * smallest,
                   100 * foot, made_opaque, shown, regions, t, tp, t / tp))
print("table: " + os.path.join(out, "first-picture.md"))
