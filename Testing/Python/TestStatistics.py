"""Region statistics of the Regions table against numpy, on a phantom with
anisotropic spacing and an origin, and their CSV export through ParaView's
own writer:

    pvpython TestStatistics.py"""
import csv
import os
import tempfile

import numpy
from paraview.simple import *

import gve_testing as t

t.load_plugin(globals())
import graph_volume_explorer as gve

SPACING = (0.5, 0.75, 1.25)
values = t.phantom(41, seed=11)
header = t.write_nrrd(values, SPACING, name="statistics")
reader = OpenDataFile(header)
h = HistogramHierarchy(Input=reader)
h.Operations = ["split 0"]
h.UpdatePipeline()

volume = gve.fetch(h, gve.VOLUME_PORT)
labels = t.array(volume, "RegionId").reshape(volume.GetDimensions()[::-1])
origin = volume.GetOrigin()
regions = gve.region_table(h)
t.check(len(regions) >= 3, "the phantom gives several regions (%d)" % len(regions))
for r in regions:
    rid = r["RegionId"]
    mask = labels == rid
    v = values[mask].astype(numpy.float64)
    t.check_equal(r["VoxelCount"], int(mask.sum()), "region %d voxels" % rid)
    if v.size == 0:
        t.check(numpy.isnan(r["Mean"]), "region %d: empty region has NaN statistics" % rid)
        continue
    t.check_equal(r["Minimum"], v.min(), "region %d minimum" % rid)
    t.check_equal(r["Maximum"], v.max(), "region %d maximum" % rid)
    t.check(abs(r["Mean"] - v.mean()) <= 1e-6 * max(1.0, abs(v.mean())), "region %d mean %r vs numpy %r" % (rid, r["Mean"], v.mean()))
    t.check(abs(r["StandardDeviation"] - v.std()) <= 1e-6 * max(1.0, v.std()),
            "region %d std %r vs numpy %r" % (rid, r["StandardDeviation"], v.std()))
    # uint8 at 256 bins: one value per bin, so the median is a data value
    # (the lower middle one; numpy averages the two middle ones).
    lower = numpy.sort(v)[(v.size - 1) // 2]
    t.check(abs(r["Median"] - lower) <= 1.0 and abs(r["Median"] - numpy.median(v)) <= 1.0,
            "region %d median %r vs numpy %r" % (rid, r["Median"], numpy.median(v)))
    volume_expected = mask.sum() * SPACING[0] * SPACING[1] * SPACING[2]
    t.check(abs(r["Volume"] - volume_expected) <= 1e-9 * volume_expected, "region %d volume" % rid)
    k, j, i = numpy.nonzero(mask)
    t.check_equal(tuple(r["IndexBounds"]), (i.min(), i.max(), j.min(), j.max(), k.min(), k.max()),
                  "region %d index bounds" % rid)
    world = [origin[a] + SPACING[a] * idx for a, idx in enumerate((i, j, k))]
    expected_bounds = (world[0].min(), world[0].max(), world[1].min(), world[1].max(), world[2].min(), world[2].max())
    t.check(numpy.allclose(r["Bounds"], expected_bounds, atol=1e-9), "region %d world bounds %r vs %r" % (rid, r["Bounds"], expected_bounds))
    centroid = tuple(w.mean() for w in world)
    t.check(numpy.allclose(r["Centroid"], centroid, atol=1e-6), "region %d centroid %r vs %r" % (rid, r["Centroid"], centroid))

# The statistics follow the exploration without a re-analysis: the two
# halves of a split merge back into the region they came from.
h.Operations = []
h.UpdatePipeline()
before = {r["RegionId"]: r for r in gve.region_table(h)}
after = {r["RegionId"]: r for r in regions}
halves = [after[i] for i in after if i not in before or after[i]["VoxelCount"] != before[i]["VoxelCount"]]
t.check_equal(len(halves), 2, "split 0 makes two regions out of one")
parent = before.get(0)
if parent and len(halves) == 2:
    n = [x["VoxelCount"] for x in halves]
    t.check_equal(sum(n), parent["VoxelCount"], "the halves' voxels add up")
    t.check_equal(min(x["Minimum"] for x in halves), parent["Minimum"], "the halves' minimum")
    t.check_equal(max(x["Maximum"] for x in halves), parent["Maximum"], "the halves' maximum")
    mean = sum(x["Mean"] * k for x, k in zip(halves, n)) / sum(n)
    t.check(abs(mean - parent["Mean"]) < 1e-6 * max(1.0, abs(mean)), "the halves' mean")

# CSV through ParaView's own writer, as the README says.
path = os.path.join(tempfile.mkdtemp(prefix="gve-stats-"), "regions.csv")
SaveData(path, proxy=OutputPort(h, 2), FieldAssociation="Row Data")
with open(path) as f:
    rows = list(csv.DictReader(f))
t.check(len(rows) > 0, "the CSV has rows")
for name in ("RegionId", "Active", "Volume", "Mean", "StandardDeviation", "Median", "Centroid:0", "Bounds:5"):
    t.check(name in rows[0], "CSV column %s (columns: %s)" % (name, ", ".join(rows[0].keys())[:300]))
active = [row for row in rows if row.get("Active") == "1"]
t.check_equal(len(active), len(gve.region_table(h)), "CSV active rows are the regions")
t.finish()
