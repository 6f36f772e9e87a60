"""Odd input gets a clear message and a sensible result, never a crash."""
import numpy
from paraview.simple import *
import gve_testing as t

t.load_plugin(globals())
import graph_volume_explorer as gve


def regions_of(h):
    return gve.region_table(h)


# Not an image: the Input domain rejects it and an update fails cleanly.
sphere = Sphere()
h = HistogramHierarchy(Input=sphere)
domain = h.GetProperty("Input").FindDomain("vtkSMDataTypeDomain")
t.check(domain is not None and not domain.IsInDomain(sphere.SMProxy), "domain rejects polydata")
h.UpdatePipeline()
t.check_equal(h.GetDataInformation(0).GetNumberOfPoints(), 0, "no output for polydata")
Delete(h)

# An image without point scalars.
h = HistogramHierarchy(Input=t.image_source("None"))
h.UpdatePipeline()
t.check_equal(h.GetDataInformation(0).GetNumberOfPoints(), 0, "no output without scalars")
Delete(h)

# A constant volume: one bin, one cell, one region.
h = HistogramHierarchy(Input=t.image_source("np.full((8, 8, 8), 7, dtype=np.int16)"))
h.UpdatePipeline()
t.check_equal(len(regions_of(h)), 1, "constant volume: one region")
counts = t.array(gve.fetch(h, gve.HISTOGRAM_PORT), "Count")
t.check_equal(int(numpy.count_nonzero(counts)), 1, "constant volume: one bin")
t.check(numpy.all(t.array(gve.fetch(h, 0), "RegionId") == 0), "constant volume: every voxel in region 0")
Delete(h)

# All NaN: no regions, every voxel -1, nothing crashes downstream.
h = HistogramHierarchy(Input=t.image_source("np.full((6, 6, 6), np.nan, dtype=np.float32)"))
h.UpdatePipeline()
t.check_equal(len(regions_of(h)), 0, "all-NaN: no regions")
t.check(numpy.all(t.array(gve.fetch(h, 0), "RegionId") == -1), "all-NaN: RegionId -1")
h.Operations = ["split 0"]
h.UpdatePipeline()
t.check_equal(len(gve.operation_errors(h)), 1, "all-NaN: operation reported, not crashed")
Delete(h)

# Some NaN voxels: left out (-1), the rest labelled.
h = HistogramHierarchy(Input=t.image_source(
    "np.where(np.arange(1000).reshape(10, 10, 10) % 7 == 0, np.nan, np.arange(1000).reshape(10, 10, 10) % 50).astype(np.float64)"))
h.UpdatePipeline()
labels = t.array(gve.fetch(h, 0), "RegionId")
nan_voxels = (numpy.arange(1000) % 7 == 0)
t.check(numpy.all(labels[nan_voxels] == -1), "NaN voxels get RegionId -1")
t.check(numpy.all(labels[~nan_voxels] >= 0), "finite voxels get a region")
tally = gve.fetch(h, gve.REGIONS_PORT).GetFieldData().GetArray("VoxelTally")
t.check_equal(int(tally.GetComponent(0, 1)), int(nan_voxels.sum()), "NaN voxels counted")
Delete(h)

# A 2D image (one voxel thick): a real segmentation, every pixel labelled.
h = HistogramHierarchy(Input=t.image_source(
    "(np.add.outer(np.zeros(1), np.where(np.add.outer(np.arange(64), np.arange(64)) > 64, 200.0, 50.0))"
    " + np.random.default_rng(1).normal(0, 5, (1, 64, 64))).astype(np.float32)"))
h.UpdatePipeline()
t.check(len(regions_of(h)) >= 2, "2D image: several regions")
t.check(numpy.all(t.array(gve.fetch(h, 0), "RegionId") >= 0), "2D image: every pixel labelled")
Delete(h)

# Too many bins: clamped to 1024 per axis.
src = t.image_source("np.random.default_rng(2).normal(0, 1, (16, 16, 16)).astype(np.float64)")
h = HistogramHierarchy(Input=src)
h.NumberOfBins = [5000, 3000]
h.UpdatePipeline()
dims = gve.fetch(h, gve.HISTOGRAM_PORT).GetDimensions()
t.check_equal(dims[:2], (1024, 1024), "bins clamped to 1024")
Delete(h)

# A 3-component array: its magnitude, or one chosen component.
vec = t.image_source("np.stack([np.full((6,6,6), 3.0), np.full((6,6,6), 4.0), np.arange(216.).reshape(6,6,6)], axis=3)")
h = HistogramHierarchy(Input=vec)
h.UpdatePipeline()
t.check(len(regions_of(h)) >= 1, "vector scalars: magnitude used")
h.ScalarsComponent = 0
h.UpdatePipeline()
t.check_equal(len(regions_of(h)), 1, "vector scalars: constant component 0 gives one region")
Delete(h)

# A bit array (the one numeric VTK type the core has no view for): read as
# its 0 and 1 values, as ParaView's filters read it, for the histogram and for
# the voxel operations.
bits = t.image_source("None", extra="""
import vtk
b = vtk.vtkBitArray()
b.SetName("Bits")
b.SetNumberOfTuples(16 * 16 * 16)
for i in range(16 * 16 * 16):
    b.SetValue(i, 1 if i % 16 > 7 else 0)
image.SetDimensions(16, 16, 16)
image.GetPointData().SetScalars(b)
""")
bits.ScriptRequestInformation = bits.ScriptRequestInformation.replace("(4, 4, 4)", "(16, 16, 16)")
h = HistogramHierarchy(Input=bits)
h.UpdatePipeline()
bit_regions = regions_of(h)
t.check(len(bit_regions) >= 2, "bit array: both values get regions (%d)" % len(bit_regions))
values = sorted({round(r["Minimum"]) for r in bit_regions} | {round(r["Maximum"]) for r in bit_regions})
t.check_equal(values, [0, 1], "bit array: the regions hold its 0 and 1 values")
t.check_equal(int(numpy.sum([r["VoxelCount"] for r in bit_regions])), 16 ** 3, "bit array: every voxel has a region")
h.Operations = ["components %d 1" % bit_regions[0]["RegionId"]]
h.UpdatePipeline()
t.check(len(regions_of(h)) >= 2, "bit array: components runs on it (or says why not)")
Delete(h)

# A second point array instead of the gradient magnitude.
two = t.image_source("np.arange(512, dtype=np.float32).reshape(8, 8, 8) % 16", extra="""
b = numpy_to_vtk((np.arange(512) // 64).astype(np.uint8), deep=1)
b.SetName("Slab")
image.GetPointData().AddArray(b)
""")
h = HistogramHierarchy(Input=two)
h.SecondAxis = "Point Array"
h.SecondArray = ["POINTS", "Slab"]
h.UpdatePipeline()
hist = gve.fetch(h, gve.HISTOGRAM_PORT)
rows_used = numpy.nonzero(t.array(hist, "Count").reshape(256, 256).sum(axis=1))[0]
t.check_equal(rows_used.tolist(), list(range(8)), "second axis: one bin per slab value")
t.check_equal(int(t.array(hist, "Count").sum()), 512, "second axis: every voxel counted")

t.finish()
