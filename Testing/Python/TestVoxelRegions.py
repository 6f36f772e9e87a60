"""components and refine on the Debian-packaged Cranium CT, through the
filter and the Python module: the regions they make (ids, voxels, the
statistics against numpy), how they render (the bands in GradientMagnitude,
restored when the operation is undone), the refusals (clear message, nothing
changed) and exact replay in a second filter; serial, or through a pvserver
(GVE_SERVER_URL) of one rank or of two, over which the reader splits the CT:

    pvpython TestVoxelRegions.py
    run_client_server.sh 1 TestVoxelRegions.py
    run_client_server.sh 2 TestVoxelRegions.py"""
import os

import numpy
from paraview.simple import *

import gve_testing as t

t.connect_from_environment()
t.load_plugin(globals())
import graph_volume_explorer as gve

RESERVED = 61439  # gve::RealGradientTop: real gradients quantise below it

reader = OpenDataFile(t.cranium())
values, spacing = t.cranium_values()
h = HistogramHierarchy(Input=reader)
h.UpdatePipeline()
rows = gve.region_table(h)
cells = gve.fetch(h, gve.REGIONS_PORT).GetNumberOfRows()
t.check(all(r["Origin"] == "histogram" and r["Parent"] == -1 for r in rows), "the k-cut has only histogram regions")
# Bone: the region with the highest mean among the large ones.
voxels = values.size
bone = max((r for r in rows if r["VoxelCount"] > 0.01 * voxels), key=lambda r: r["Mean"])
t.check(bone["Mean"] > 400, "a bone region of the Cranium (mean %.0f HU)" % bone["Mean"])
B = bone["RegionId"]


def labels():
    v = gve.fetch(h, gve.VOLUME_PORT)
    return t.array(v, "RegionId").reshape(values.shape), t.array(v, "GradientMagnitude").reshape(values.shape)


before, gradient_before = labels()
t.check(gradient_before.max() <= RESERVED, "no band values before any voxel operation")

# components B 2: the two largest pieces become regions cells and cells + 1.
t.check_equal(gve.components(h, B, 2), [], "components %d 2 applies" % B)
rows = {r["RegionId"]: r for r in gve.region_table(h)}
piece, second = cells, cells + 1
t.check(piece in rows and second in rows, "the pieces get ids %d and %d (after every cell)" % (piece, second))
t.check_equal(rows[piece]["Origin"], "components", "the piece's origin")
t.check_equal(rows[piece]["Parent"], B, "the piece's parent")
t.check(rows[piece]["VoxelCount"] >= rows[second]["VoxelCount"], "pieces ordered by size")
t.check_equal(rows[piece]["VoxelCount"] + rows[second]["VoxelCount"] + rows[B]["VoxelCount"],
              bone["VoxelCount"], "the bone's voxels are shared out, none lost")
ids, gradient = labels()
# Every region's statistics, the pieces, the region they came from and the
# regions they did not touch (whose moments come from their cells).
t.check(len(rows) > 3, "regions besides the pieces and the bone")
for rid in sorted(rows):
    mask = ids == rid
    v = values[mask].astype(numpy.float64)
    r = rows[rid]
    t.check_equal(r["VoxelCount"], int(mask.sum()), "region %d voxels in RegionId" % rid)
    if not mask.any():
        continue
    t.check_equal(r["Minimum"], v.min(), "region %d minimum" % rid)
    t.check_equal(r["Maximum"], v.max(), "region %d maximum" % rid)
    t.check(abs(r["Mean"] - v.mean()) < 1e-6 * max(1.0, abs(v.mean())), "region %d mean %r vs numpy %r" % (rid, r["Mean"], v.mean()))
    t.check(abs(r["StandardDeviation"] - v.std()) < 1e-6 * max(1.0, v.std()), "region %d std" % rid)
    # Median within the histogram's value bin (16 HU wide here).
    t.check(abs(r["Median"] - numpy.median(v)) <= 16.5, "region %d median %r vs numpy %r" % (rid, r["Median"], numpy.median(v)))
    k, j, i = numpy.nonzero(mask)
    t.check_equal(tuple(int(b) for b in r["IndexBounds"]),
                  (i.min(), i.max(), j.min(), j.max(), k.min(), k.max()), "region %d index bounds" % rid)
# The piece is one 6-connected piece and the parent no longer holds it.
t.check(not numpy.any(before[ids == piece] != B), "the piece's voxels were all region %d's" % B)
# Rendering: every voxel of a piece carries its band value, above the
# real gradients, and the band values are distinct per piece.
band = numpy.unique(gradient[ids == piece])
t.check(band.size == 1 and band[0] > RESERVED, "the piece's voxels carry one band value: %r" % band[:5])
band2 = numpy.unique(gradient[ids == second])
t.check(band2.size == 1 and band2[0] > RESERVED and band2[0] != band[0], "the second piece has its own band")
t.check(gradient[(ids != piece) & (ids != second)].max() > RESERVED, "the voxels around the pieces carry a band edge")
t.check(numpy.array_equal(gradient[gradient <= RESERVED], gradient_before[gradient <= RESERVED]),
        "real gradients untouched")


def row_centre(j):
    return int((j + 0.5) * 65535.0 / 1024.0 + 0.5)


def dilated(mask):
    """The 26-neighbour dilation of a boolean volume (no wrap at the edges)."""
    p = numpy.pad(mask, 1)
    out = numpy.zeros_like(mask)
    nz, ny, nx = mask.shape
    for dz in (0, 1, 2):
        for dy in (0, 1, 2):
            for dx in (0, 1, 2):
                out |= p[dz:dz + nz, dy:dy + ny, dx:dx + nx]
    return out


def check_bands(ids, gradient, slots, when):
    """GradientMagnitude exactly (TransferImage.h): slot i's voxels carry the
    centre of texel row 965 + 2i, the voxels around them (26-neighbours in
    no voxel region, the first region in slot order taking a voxel several
    reach) row 964 + 2i, and every other voxel its true gradient. Returns
    how many edge voxels more than one region reached."""
    claimed = numpy.isin(ids, slots)
    expected = gradient_before.copy()
    for slot, rid in enumerate(slots):
        expected[ids == rid] = row_centre(965 + 2 * slot)
    reached = numpy.zeros(ids.shape, dtype=numpy.int32)
    for slot, rid in enumerate(slots):
        near = dilated(ids == rid) & ~numpy.isin(ids, slots)
        reached += near
        edge = near & ~claimed
        t.check(edge.any() or not near.any(), "%s: region %d has an edge" % (when, rid))
        expected[edge] = row_centre(964 + 2 * slot)
        claimed |= edge
    t.check_equal(int(numpy.count_nonzero(gradient != expected)), 0,
                  "%s: GradientMagnitude (bands, their edges, true gradients), voxel for voxel" % when)
    return int((reached > 1).sum())


check_bands(ids, gradient, [piece, second], "after components")

# Refusals: a clear message, and nothing changes.
ops = list(h.Operations)
for line, words in (("components %d 1" % piece, "one connected piece"),
                    ("split %d" % piece, "not part of the histogram's hierarchy"),
                    ("join %d" % piece, "not part of the histogram's hierarchy"),
                    ("components 99999", "not a current region"),
                    ("components %d 0" % B, "from 1 to 30"),
                    ("refine %d 1" % B, "from 2 to 30"),
                    ("components %d 1 2" % B, "is not 6 or 26"),
                    ("components %d 1 26 2" % B, "an optional count")):
    errors = gve.apply_operations(h, line)
    t.check(len(errors) == 1 and words in errors[0], "'%s' refused naming the cause: %r" % (line, errors))
    h.Operations = ops
h.UpdatePipeline()
t.check(numpy.array_equal(labels()[0], ids), "refused lines changed nothing")

# Refine the soft tissue; appearance operations on voxel regions.
soft = max((r for r in gve.region_table(h) if r["Origin"] == "histogram"), key=lambda r: r["VoxelCount"] if r["Visible"] else 0)
t.check_equal(gve.refine(h, soft["RegionId"], 3), [], "refine the largest visible region")
made = [r for r in gve.region_table(h) if r["Origin"] == "refine"]
t.check(len(made) == 2 and all(r["Parent"] == soft["RegionId"] for r in made), "refine 3 makes two regions: %r" % made)
# Refine's groups interleave with each other and the pieces: edge voxels
# that several regions reach go to the first in slot order.
shared = check_bands(*labels(), [piece, second] + [r["RegionId"] for r in made], "after refine")
t.check(shared > 0, "some edge voxels are reached by several regions (%d)" % shared)
t.check_equal(gve.apply_operations(h, "color %d 0 0.5 1" % piece, "opacity %d 0.25" % piece, "delete %d" % second), [],
              "colour, opacity and delete apply to pieces")
rows = {r["RegionId"]: r for r in gve.region_table(h)}
t.check_equal(rows[piece]["Color"], (0.0, 0.5, 1.0), "the piece's colour")
t.check_equal(rows[piece]["Opacity"], 0.25, "the piece's opacity")
t.check(not rows[second]["Visible"], "the second piece is deleted")
# The histogram: cells the bone shares with its pieces are drawn in stripes
# of both colours (ShownRegionId); clicks see the region drawn.
hist = gve.fetch(h, gve.HISTOGRAM_PORT)
shown = t.array(hist, "ShownRegionId")
base = t.array(hist, "RegionId")
t.check(numpy.any(shown == piece) and numpy.any((shown == B) & (base == B)), "the bone's cells show the bone and the piece")
t.check(numpy.all((shown == base) | (shown >= cells)), "stripes only where voxel regions share a cell")

# Export: the label map numbers the visible regions, voxel regions
# included, in region_table order (label n = the n-th visible region).
import tempfile
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkMetaImageReader
path = os.path.join(tempfile.mkdtemp(prefix="gve-voxel-"), "regions.mha")
gve.export_segmentation(h, path)
mha = vtkMetaImageReader()
mha.SetFileName(path)
mha.Update()
exported = vtk_to_numpy(mha.GetOutput().GetPointData().GetScalars()).reshape(values.shape)
visible = [r["RegionId"] for r in gve.region_table(h) if r["Visible"]]
current = labels()[0]
t.check(piece in visible, "the piece is exported")
for n, rid in enumerate(visible, start=1):
    if rid in (piece,) + tuple(r["RegionId"] for r in made):
        t.check_equal(int((exported == n).sum()), int((current == rid).sum()), "label %d (region %d) voxels" % (n, rid))

# Replay: a second filter with the same lines labels every voxel alike.
final = list(h.Operations)
final_ids = labels()[0]
h2 = HistogramHierarchy(Input=reader)
h2.Operations = final
h2.UpdatePipeline()
v2 = gve.fetch(h2, gve.VOLUME_PORT)
t.check(numpy.array_equal(t.array(v2, "RegionId").reshape(values.shape), final_ids), "replay in a new filter is exact")
Delete(h2)

# Undo (the list without the voxel operations): the bands are gone and the
# labels are the k-cut's again.
h.Operations = []
h.UpdatePipeline()
ids, gradient = labels()
t.check(numpy.array_equal(ids, before), "undo restores the k-cut's labels")
t.check(numpy.array_equal(gradient, gradient_before), "undo restores every gradient value")
t.finish()
