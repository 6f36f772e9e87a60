"""The filter on a real CT (Debian's Cranium): outputs, the k-cut, operations,
determinism, caching."""
import numpy
from paraview.simple import *
import gve_testing as t

t.load_plugin(globals())
import graph_volume_explorer as gve

reader = OpenDataFile(t.cranium())
h = HistogramHierarchy(Input=reader)
h.UpdatePipeline()
# The reader was not updated before the filter was made, so ParaView's array
# domain had nothing to offer (Scalars stays empty, as for ParaView's own
# filters); the filter reads the active scalars and says which.
h.UpdatePropertyInformation()
t.check_equal(h.GetProperty("ScalarsUsed").GetElement(0), "HU", "the active scalars are used")

# The defaults: the Materials start (the air hidden, every material kept
# out of it, the rest translucent) and no per-voxel RGBA (the shaded
# rendering reads the scalars and the 16-bit gradient magnitude instead).
default_rows = gve.region_table(h)
hidden = [r for r in default_rows if not r["Visible"]]
t.check_equal(len(hidden), 1, "one region starts hidden")
t.check(hidden and hidden[0]["MaxValue"][0] < -900, "the hidden one is the air: %r" % hidden)
t.check(len(default_rows) >= 6, "at least the k regions: %d" % len(default_rows))
shown = sorted((r for r in default_rows if r["Visible"]), key=lambda r: r["MaxValue"][0])
t.check(all(0 < r["Opacity"] < 1 for r in shown), "shown regions translucent")
# The landed rule one option away: the k-cut, depth cbrt(voxels).
h.InitialOpacities = "Suggested"
h.UpdatePipeline()
suggested_rows = gve.region_table(h)
t.check_equal(len(suggested_rows), 6, "Suggested: the k-cut")
t.check_equal(len([r for r in suggested_rows if not r["Visible"]]), 1, "Suggested: one region hidden")
shown = sorted((r for r in suggested_rows if r["Visible"]), key=lambda r: r["MaxValue"][0])
t.check(all(0 < r["Opacity"] < 1 for r in shown), "Suggested: shown regions translucent")
t.check(shown[-1]["Opacity"] > 5 * shown[0]["Opacity"], "Suggested: the densest region is the most opaque")
h.InitialOpacities = "Materials"
h.UpdatePipeline()
t.check_equal(gve.region_table(h), default_rows, "Materials again: the same start")

v0 = gve.fetch(h, 0)
t.check(v0.GetPointData().GetArray("RegionColor") is None, "no RegionColor unless asked for")
g = v0.GetPointData().GetArray("GradientMagnitude")
t.check(g is not None and g.GetDataTypeAsString() == "unsigned short", "16-bit GradientMagnitude")
grange = v0.GetFieldData().GetArray("GradientMagnitudeRange")
t.check(grange is not None and grange.GetNumberOfTuples() == 2, "GradientMagnitudeRange field array")
if g is not None:
    q = t.array(v0, "GradientMagnitude")
    # Real gradients fill 0..61439 (gve::RealGradientTop); the values above
    # are kept for the bands of regions components and refine make.
    t.check_equal((int(q.min()), int(q.max())), (0, 61439), "quantised over the real range")
    # The steepest at 0, the flattest next to the bands (a band's edge meets
    # flat air a few levels away, not the whole axis away).
    t.check(grange.GetValue(0) > grange.GetValue(1), "GradientMagnitudeRange runs from the steepest "
            "gradient down: %r" % [grange.GetValue(0), grange.GetValue(1)])
    flat = numpy.median(q[t.array(v0, "RegionId") == 0]) if (t.array(v0, "RegionId") == 0).any() else None
    t.check(flat is not None and flat > 0.8 * 61439, "the air's flat gradients lie near 61439: %r" % flat)

# The rest of this test checks the per-voxel colours, from the paper's start.
h.InitialOpacities = "Opaque"
h.OutputRegionColors = 1
h.UpdatePipeline()

volume = gve.fetch(h, gve.VOLUME_PORT)
voxels = volume.GetNumberOfPoints()
t.check_equal(voxels, t.CRANIUM_VOXELS, "voxels")
for name in ("HU", "RegionId", "CellId", "RegionColor"):
    t.check(volume.GetPointData().GetArray(name) is not None, "Volume has %s" % name)
t.check_equal(volume.GetPointData().GetArray("RegionColor").GetNumberOfComponents(), 4, "RGBA")

histogram = gve.fetch(h, gve.HISTOGRAM_PORT)
t.check_equal(histogram.GetDimensions(), (256, 256, 1), "histogram dims")
# int16 -1024..2986 (4011 values): 16 whole values per bin -> 251 bins in
# use, no empty stripes
used = numpy.nonzero(t.array(histogram, "Count").reshape(256, 256).sum(axis=0))[0]
t.check_equal((used.min(), used.max()), (0, 250), "int16 bins in use")
t.check_equal(histogram.GetSpacing()[0], 16.0, "16 values per bin")
for name in ("Count", "Height", "CellId", "RegionId", "Visible"):
    t.check(histogram.GetPointData().GetArray(name) is not None, "Histogram has %s" % name)
t.check_equal(int(t.array(histogram, "Count").sum()), voxels, "histogram counts every voxel")

regions = gve.fetch(h, gve.REGIONS_PORT)
for name in ("CellId", "RegionId", "Active", "Visible", "Color", "Opacity", "VoxelCount", "MaxBin", "MaxHeight", "Area"):
    t.check(regions.GetColumnByName(name) is not None, "Regions has %s" % name)
cells = regions.GetNumberOfRows()
joins = gve.fetch(h, gve.HIERARCHY_PORT)
for name in ("Step", "Kept", "Absorbed", "Weight", "Persistence", "W1", "W2", "W3", "SaddleBin"):
    t.check(joins.GetColumnByName(name) is not None, "Hierarchy has %s" % name)
t.check_equal(joins.GetNumberOfRows(), cells - 1, "one join per cell but the root")

rows = gve.region_table(h)
t.check_equal(len(rows), 6, "k = 6 regions at start")
t.check_equal(sum(r["VoxelCount"] for r in rows), voxels, "region voxel counts sum to the voxels")
labels = t.array(volume, "RegionId")
ids, counts = numpy.unique(labels, return_counts=True)
t.check_equal(sorted(ids.tolist()), sorted(r["RegionId"] for r in rows), "RegionId holds the active regions")
t.check_equal(dict(zip(ids.tolist(), counts.tolist())), {r["RegionId"]: r["VoxelCount"] for r in rows},
              "VoxelCount matches the labels")
initial = labels.copy()


def check_reported_ranges(label):
    """The ranges ParaView reports (seeded by the filter) equal the data's."""
    info = h.GetDataInformation(0).GetPointDataInformation()
    data = gve.fetch(h, 0)
    for name in ("RegionId", "CellId", "RegionColor"):
        values = t.array(data, name).reshape(data.GetNumberOfPoints(), -1)
        array_info = info.GetArrayInformation(name)
        for c in range(values.shape[1]):
            t.check_equal(tuple(array_info.GetComponentRange(c)),
                          (float(values[:, c].min()), float(values[:, c].max())),
                          "%s: %s component %d range" % (label, name, c))
        if values.shape[1] > 1:
            norms = numpy.sqrt((values.astype(float) ** 2).sum(axis=1))
            reported = array_info.GetComponentRange(-1)
            t.check(abs(reported[0] - norms.min()) < 1e-6 and abs(reported[1] - norms.max()) < 1e-6,
                    "%s: %s magnitude range %r vs %r" % (label, name, reported, (norms.min(), norms.max())))


check_reported_ranges("initial")

# Split then join gives the same labels.
target = max(rows, key=lambda r: r["VoxelCount"])["RegionId"]
def analysis_count():
    h.UpdatePropertyInformation()
    return h.GetProperty("AnalysisCount")[0]


count_before = analysis_count()
h.Operations = ["split %d" % target]
h.UpdatePipeline()
t.check_equal(len(gve.region_table(h)), 7, "split adds a region")
split_labels = t.array(gve.fetch(h, 0), "RegionId")
t.check(not numpy.array_equal(split_labels, initial), "split changes labels")
h.Operations = ["split %d" % target, "join %d" % target]
h.UpdatePipeline()
t.check(numpy.array_equal(t.array(gve.fetch(h, 0), "RegionId"), initial), "split + join restores labels")

# Delete: invisible, transparent voxels; restore brings them back.
victim = rows[0]["RegionId"]
h.Operations = ["delete %d" % victim]
h.UpdatePipeline()
v = gve.fetch(h, 0)
alpha = t.array(v, "RegionColor")[:, 3]
t.check(numpy.all(alpha[initial == victim] == 0), "deleted region transparent")
t.check(numpy.all(alpha[initial != victim] > 0), "others opaque")
t.check(not [r for r in gve.region_table(h) if r["RegionId"] == victim][0]["Visible"], "deleted not visible")

check_reported_ranges("after delete")

# Colour and opacity reach the RGBA array.
other = rows[1]["RegionId"]
h.Operations = ["color %d 1 0 0" % other, "opacity %d 0.5" % other]
h.UpdatePipeline()
rgba = t.array(gve.fetch(h, 0), "RegionColor")[initial == other]
t.check(numpy.all(rgba == [255, 0, 0, 128]), "colour and opacity in RegionColor")

# Bad lines are reported by line number and the rest still applies.
h.Operations = ["split 999999", "delete %d" % victim, "frobnicate 3"]
h.UpdatePipeline()
errors = gve.operation_errors(h)
t.check_equal(len(errors), 2, "two bad lines")
t.check(errors and errors[0].startswith("line 1 ('split 999999')"), "error names line 1: %r" % errors)
t.check(len(errors) > 1 and errors[1].startswith("line 3"), "error names line 3")
t.check(not [r for r in gve.region_table(h) if r["RegionId"] == victim][0]["Visible"], "good line applied")
h.UpdatePropertyInformation()
t.check_equal(len(h.GetProperty("OperationErrors")), 2, "OperationErrors information property")
t.check_equal(list(h.GetProperty("OperationErrorLines")), [1, 3], "the bad lines' numbers, as data")

# apply_operations reports only the errors of the lines it adds.
h.Operations = ["split 999999"]
new_errors = gve.apply_operations(h, "delete 424242", "opacity %d 0.5" % victim)
t.check_equal(len(new_errors), 1, "errors of the appended lines only: %r" % new_errors)
t.check(new_errors and new_errors[0].startswith("line 2"), "appended error numbered in the whole list")

# Exploration changes never recompute the histogram or hierarchy.
h.NumberOfRegions = 9
h.UpdatePipeline()
t.check_equal(len(gve.region_table(h)), 9, "k = 9")
t.check_equal(analysis_count(), count_before, "no recomputation for k and operations")
h.NumberOfRegions = 100000
h.Operations = []
h.UpdatePipeline()
t.check_equal(len(gve.region_table(h)), cells, "k above the cell count gives every cell")
h.NumberOfBins = [128, 128]
h.UpdatePipeline()
t.check_equal(analysis_count(), count_before + 1, "bins change recomputes")

# Deterministic: a second filter gives the same labels.
h2 = HistogramHierarchy(Input=reader, InitialOpacities="Opaque")
h2.UpdatePipeline()
t.check(numpy.array_equal(t.array(gve.fetch(h2, 0), "RegionId"), initial), "deterministic labels")

t.finish()
