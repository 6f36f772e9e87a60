"""Results that leave the plugin: the label map (.seg.nrrd for 3D Slicer,
.nrrd and .mha with their .regions.json), the exploration file, and what
bad input gets. Runs in pvpython, or as a client of the pvserver that
run_client_server.sh starts (GVE_SERVER_URL; the server is on this machine
and writes where the client reads):

    pvpython TestExport.py
    run_client_server.sh 2 TestExport.py"""
import gzip
import json
import os
import tempfile

import numpy
from paraview import servermanager
from paraview.simple import *

import gve_testing as t

if os.environ.get("GVE_SERVER_URL"):
    host, port = os.environ["GVE_SERVER_URL"][len("cs://"):].split(":")
    Connect(host, int(port))
t.load_plugin(globals())
import graph_volume_explorer as gve

out = tempfile.mkdtemp(prefix="gve-export-")
SPACING = (0.8, 0.6, 1.5)
values = t.phantom(37, seed=4)
header = t.write_nrrd(values, SPACING, out, "phantom")
h = HistogramHierarchy(Input=OpenDataFile(header))
h.Operations = ["split 0"]
h.UpdatePipeline()


def region_ids(hierarchy):
    """The whole RegionId volume, from every rank's piece."""
    shape = values.shape
    whole = numpy.full(shape, -2, dtype=numpy.int64)
    for rank in range(servermanager.ActiveConnection.GetNumberOfDataPartitions()):
        piece = servermanager.Fetch(hierarchy, rank, idx=0)
        if piece.GetNumberOfPoints() == 0:
            continue
        e = piece.GetExtent()
        whole[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1] = \
            t.array(piece, "RegionId").reshape(piece.GetDimensions()[::-1])
    return whole


def read_nrrd(path):
    """Header fields (key: value and key:=value) and the voxels (z, y, x)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"\n\n")
    fields = {}
    for line in data[:end].decode().splitlines()[1:]:
        if line.startswith("#"):
            continue
        key, sep, value = line.partition(":=") if ":=" in line else line.partition(": ")
        fields[key] = value
    dtype = {"unsigned char": numpy.uint8, "short": "<i2"}[fields["type"]]
    sizes = [int(s) for s in fields["sizes"].split()]
    body = data[end + 2:]
    if fields["encoding"] == "gzip":
        body = gzip.decompress(body)  # Python's zlib, not the plugin's writer
    else:
        t.check_equal(fields["encoding"], "raw", "NRRD encoding")
    voxels = numpy.frombuffer(body, dtype=dtype).reshape(sizes[::-1])
    return fields, voxels


regions = gve.region_table(h)
visible = [r for r in regions if r["Visible"]]
ids = region_ids(h)
expected = numpy.zeros(ids.shape, dtype=numpy.int64)
for label, r in enumerate(visible, start=1):
    expected[ids == r["RegionId"]] = label
t.check(len(visible) >= 2 and len(visible) < len(regions), "some regions visible, the background deleted")

# 3D Slicer segmentation.
seg = os.path.join(out, "regions.seg.nrrd")
gve.export_segmentation(h, seg)
fields, voxels = read_nrrd(seg)
t.check_equal(fields["encoding"], "gzip", "seg.nrrd is gzip-encoded by default, as 3D Slicer writes it")
t.check_equal(fields["space"], "left-posterior-superior", "seg.nrrd space")
t.check_equal(fields["space directions"], "(0.8,0,0) (0,0.6,0) (0,0,1.5)",
              "seg.nrrd space directions carry the spacing")
t.check_equal(fields["space origin"], "(0,0,0)", "seg.nrrd origin")
t.check_equal(fields["Segmentation_MasterRepresentation"], "Binary labelmap", "Slicer master representation")
t.check(numpy.array_equal(voxels, expected), "seg.nrrd voxels are the visible regions' labels (%d differ)"
        % int(numpy.count_nonzero(voxels != expected)))
for n, r in enumerate(visible):
    p = "Segment%d_" % n
    t.check_equal(fields[p + "LabelValue"], str(n + 1), p + "LabelValue")
    t.check_equal(fields[p + "Layer"], "0", p + "Layer")
    t.check_equal(fields[p + "Name"], "Region %d" % r["RegionId"], p + "Name")
    t.check_equal(fields[p + "ID"], "Segment_%d" % (n + 1), p + "ID")
    color = [float(c) for c in fields[p + "Color"].split()]
    t.check(numpy.allclose(color, r["Color"], atol=1e-5), p + "Color is the region's")
    k, j, i = numpy.nonzero(expected == n + 1)
    box = "%d %d %d %d %d %d" % (i.min(), i.max(), j.min(), j.max(), k.min(), k.max())
    t.check_equal(fields[p + "Extent"], box, p + "Extent")
t.check("Segment%d_Name" % len(visible) not in fields, "one segment per visible region")
# An independent reader (VTK's NRRD reader, not this test's parser) sees the
# same voxels and geometry.
from vtkmodules.vtkIOImage import vtkNrrdReader
nrrd_reader = vtkNrrdReader()
nrrd_reader.SetFileName(seg)
nrrd_reader.Update()
read_back = nrrd_reader.GetOutput()
t.check(numpy.allclose(read_back.GetSpacing(), SPACING), "VTK's NRRD reader: spacing %r" % (read_back.GetSpacing(),))
t.check(numpy.array_equal(t.array(read_back, read_back.GetPointData().GetArrayName(0)).reshape(values.shape), expected),
        "VTK's NRRD reader: the same labels")

# Raw on request: the same voxels, the data uncompressed.
raw_seg = os.path.join(out, "regions-raw.seg.nrrd")
gve.export_segmentation(h, raw_seg, compress=False)
raw_fields, raw_voxels = read_nrrd(raw_seg)
t.check_equal(raw_fields["encoding"], "raw", "compress=False writes raw")
t.check(numpy.array_equal(raw_voxels, voxels), "raw and gzip label maps hold the same voxels")
t.check(os.path.getsize(raw_seg) > os.path.getsize(seg), "the gzip file is the smaller")

# Plain NRRD and MetaImage with their sidecar.
for name in ("labels.nrrd", "labels.mha"):
    path = os.path.join(out, name)
    gve.export_segmentation(h, path)
    if name.endswith(".nrrd"):
        fields, voxels = read_nrrd(path)
        t.check("Segment0_Name" not in fields, "plain nrrd has no Slicer fields")
    else:
        from vtkmodules.vtkIOImage import vtkMetaImageReader
        reader = vtkMetaImageReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        t.check(numpy.allclose(image.GetSpacing(), SPACING), "mha spacing")
        voxels = t.array(image, image.GetPointData().GetArrayName(0)).reshape(values.shape)
    t.check(numpy.array_equal(voxels, expected), "%s voxels" % name)
    with open(os.path.join(out, "labels.regions.json")) as f:
        sidecar = json.load(f)
    t.check_equal([s["label"] for s in sidecar["segments"]], list(range(1, len(visible) + 1)), "%s sidecar labels" % name)
    t.check_equal([s["name"] for s in sidecar["segments"]], ["Region %d" % r["RegionId"] for r in visible], "sidecar names")

# The regions as a 2D transfer function over (value, gradient magnitude).
from vtkmodules.vtkIOImage import vtkMetaImageReader
tf_path = os.path.join(out, "regions-tf.mha")
gve.export_transfer_function(h, tf_path)
gve.export_transfer_function(h, os.path.join(out, "regions-tf.vti"))
t.check(os.path.getsize(os.path.join(out, "regions-tf.vti")) > 0, "the .vti transfer function is written")
reader = vtkMetaImageReader()
reader.SetFileName(tf_path)
reader.Update()
tf = reader.GetOutput()
histogram = gve.fetch(h, gve.HISTOGRAM_PORT)
t.check_equal(tf.GetDimensions(), histogram.GetDimensions(), "transfer function at the histogram's bins")
t.check(numpy.allclose(tf.GetOrigin()[:2], histogram.GetOrigin()[:2]) and
        numpy.allclose(tf.GetSpacing()[:2], histogram.GetSpacing()[:2]), "axes in data units")
# To the digit, also under MPI (the fetched histogram's axes came rounded to
# 6 digits there): the filter's HistogramAxes, first bin centres and widths.
h.UpdatePropertyInformation()
axes = list(h.GetProperty("HistogramAxes"))
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
vti = vtkXMLImageDataReader()
vti.SetFileName(os.path.join(out, "regions-tf.vti"))
vti.Update()
exact = (axes[2] + 0.5 * axes[3], axes[4] + 0.5 * axes[5], axes[3], axes[5])
for name, image in (("mha", tf), ("vti", vti.GetOutput())):
    got = (image.GetOrigin()[0], image.GetOrigin()[1], image.GetSpacing()[0], image.GetSpacing()[1])
    t.check(all(abs(g - e) <= 1e-12 * max(1.0, abs(e)) for g, e in zip(got, exact)),
            "%s transfer function axes exact: %r against %r" % (name, got, exact))
rgba = t.array(tf, tf.GetPointData().GetArrayName(0))
bin_region = t.array(histogram, "RegionId")
counts = t.array(histogram, "Count")
t.check_equal(rgba.shape[1], 4, "RGBA")
for r in regions:
    bins = (bin_region == r["RegionId"]) & (counts > 0)
    if not bins.any():
        continue
    alpha = rgba[bins, 3]
    if r["Visible"]:
        t.check(numpy.allclose(alpha, r["Opacity"], atol=1e-6), "region %d: alpha is its opacity" % r["RegionId"])
        t.check(numpy.allclose(rgba[bins, :3], r["Color"], atol=1e-6), "region %d: its colour" % r["RegionId"])
    else:
        t.check(numpy.all(alpha == 0), "deleted region %d is transparent" % r["RegionId"])

# The exploration as a file: replayed on a fresh filter, identical labels.
exploration = os.path.join(out, "exploration.json")
h.NumberOfRegions = 5
h.SmoothingSigma = 1.5
h.Operations = ["split 0", "delete 1"]
gve.save_exploration(h, exploration)
saved = region_ids(h)
with open(exploration) as f:
    record = json.load(f)
t.check_equal(record["operations"], ["split 0", "delete 1"], "operations in the file")
t.check_equal(record["properties"]["NumberOfRegions"], 5, "k in the file")
fresh = HistogramHierarchy(Input=OpenDataFile(header))
messages = gve.load_exploration(fresh, exploration)
t.check_equal(messages, [], "nothing to report on the same volume")
t.check_equal(fresh.NumberOfRegions, 5, "k restored")
t.check(numpy.array_equal(region_ids(fresh), saved), "the replayed exploration gives identical RegionId")

# On another volume: what no longer applies is reported, nothing breaks.
other = HistogramHierarchy(Input=OpenDataFile(t.write_nrrd(t.phantom(30, seed=9), (1, 1, 1), out, "other")))
messages = gve.load_exploration(other, exploration)
t.check(any("extent" in m for m in messages), "a different volume is reported: %r" % messages)

# Bad input: clear messages, nothing written or changed.
for bad, why in (("no-format.json", "{\"operations\": []}"), ("not-json.json", "NRRD0004\n")):
    path = os.path.join(out, bad)
    with open(path, "w") as f:
        f.write(why)
    before = list(fresh.Operations)
    try:
        gve.load_exploration(fresh, path)
        t.check(False, "%s is refused" % bad)
    except ValueError as e:
        t.check("exploration" in str(e), "%s: message names the problem: %s" % (bad, e))
    t.check_equal(list(fresh.Operations), before, "%s: the filter is unchanged" % bad)
try:
    gve.export_segmentation(h, os.path.join(out, "labels.png"))
    t.check(False, "an unknown extension is refused")
except ValueError as e:
    t.check(".seg.nrrd" in str(e), "the message lists the formats: %s" % e)
try:
    gve.export_segmentation(h, os.path.join(out, "no-such-folder", "x.seg.nrrd"))
    t.check(False, "an unwritable path is refused")
except OSError as e:
    t.check("no folder" in str(e) and "no-such-folder" in str(e), "the message names the path problem: %s" % e)
h.Operations = ["delete %d" % r["RegionId"] for r in gve.region_table(h)]
h.UpdatePipeline()
try:
    gve.export_segmentation(h, os.path.join(out, "none.seg.nrrd"))
    t.check(False, "exporting with nothing visible is refused")
except ValueError as e:
    t.check("visible" in str(e), "message: %s" % e)
t.check(not os.path.exists(os.path.join(out, "none.seg.nrrd")), "nothing written when nothing is visible")
t.finish()
