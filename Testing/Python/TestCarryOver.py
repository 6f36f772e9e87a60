"""Explorations that carry over (issue 28): FollowRegions keeps an
exploration made at one time step on the same structure at every other
step, with one analysis per step; apply_exploration carries a saved
exploration to another volume and names what it cannot find."""

import builtins
import json
import os
import tempfile

import numpy

import gve_testing as t
from paraview import simple

t.load_plugin(globals())
import graph_volume_explorer as gve

N, STEPS = 64, 11


def step_volume(step, seed=None):
    """The phantom at one step: air, a soft body with a softer interior and
    a dense core that moves along x, grows and darkens; and the core's mask."""
    f = step / (STEPS - 1.0)
    rng = numpy.random.default_rng(100 + step if seed is None else seed)
    z, y, x = numpy.mgrid[0:N, 0:N, 0:N]
    c = (N - 1) / 2.0
    X, Y, Z = (x - c) / N, (y - c) / N, (z - c) / N
    r = numpy.sqrt(X ** 2 + Y ** 2 + Z ** 2)
    v = numpy.full((N, N, N), 20.0)
    v[r < 0.40] = 95.0
    v[r < 0.30] = 55.0
    core = numpy.sqrt((X - 0.08 + 0.14 * f) ** 2 + (Y + 0.04) ** 2 + Z ** 2) < 0.10 + 0.02 * f
    v[core] = 215.0 - 15.0 * f
    v += rng.normal(0.0, 4.0, v.shape)
    return numpy.clip(v, 0, 255).astype(numpy.uint8), core


SCRIPT = """
import numpy as np
import sys
sys.path.insert(0, %r)
import TestCarryOverVolume as tv
from vtkmodules.util.numpy_support import numpy_to_vtk
info = self.GetOutputInformation(0)
time = info.Get(vtk.vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) if info.Has(vtk.vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) else 0.0
step = int(round(time))
v, core = tv.step_volume(step)
image = self.GetOutput()
image.SetDimensions(v.shape[2], v.shape[1], v.shape[0])
a = numpy_to_vtk(v.ravel(), deep=1)
a.SetName("Scalars")
image.GetPointData().SetScalars(a)
image.GetInformation().Set(vtk.vtkDataObject.DATA_TIME_STEP(), float(step))
"""
INFO = """
info = self.GetOutputInformation(0)
info.Set(vtk.vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT(), 0, %d, 0, %d, 0, %d)
info.Set(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS(), [float(s) for s in range(%d)], %d)
info.Set(vtk.vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [0.0, %d.0], 2)
""" % (N - 1, N - 1, N - 1, STEPS, STEPS, STEPS - 1)

# The programmable source imports this file's step_volume (no plugin there).
here = os.path.dirname(os.path.abspath(__file__))
module_dir = tempfile.mkdtemp(prefix="gve-carry-")
with open(os.path.join(module_dir, "TestCarryOverVolume.py"), "w") as f:
    f.write("import numpy\nN, STEPS = %d, %d\n" % (N, STEPS))
    src = open(os.path.abspath(__file__)).read()
    start = src.index("def step_volume")
    f.write(src[start:src.index("\n\n\nSCRIPT")] + "\n")
source = simple.ProgrammableSource(OutputDataSetType="vtkImageData", Script=SCRIPT % module_dir,
                                   ScriptRequestInformation=INFO)
source.UpdatePipelineInformation()
t.check_equal(list(source.TimestepValues), [float(s) for s in range(STEPS)], "the source has time steps")

h = HistogramHierarchy(Input=source)
t.check_equal(h.FollowRegions, 1, "FollowRegions is on by default")


scene = simple.GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()


def region_ids(time, hierarchy=None):
    # The scene's time, which every update and fetch then uses.
    scene.AnimationTime = time
    image = gve.fetch(hierarchy or h, 0)
    return t.array(image, "RegionId").reshape((N, N, N))


def scored(mask):
    """Voxels more than one voxel from the mask's border (partial volume
    makes the border's truth ambiguous)."""
    inner, outer = mask.copy(), mask.copy()
    for axis in range(3):
        for shift in (-1, 1):
            moved = numpy.roll(mask, shift, axis)
            inner &= moved
            outer |= moved
    return inner | ~outer


def f1_of(ids, visible, mask):
    keep = scored(mask)
    shown = numpy.isin(ids, visible)[keep]
    truth = mask[keep]
    return 2.0 * numpy.logical_and(shown, truth).sum() / float(shown.sum() + truth.sum())


def visible_f1(time, mask, hierarchy=None):
    ids = region_ids(time, hierarchy)
    visible = [r["RegionId"] for r in gve.region_table(hierarchy or h) if r["Visible"]]
    return f1_of(ids, visible, mask)


def keep_densest(hierarchy):
    """The exploration, made at step 0: keep the region with the densest
    values, delete every other one."""
    region_ids(0.0, hierarchy)
    rows = gve.region_table(hierarchy)
    core_region = builtins.max(rows, key=lambda r: r["Mean"] if r["VoxelCount"] > 50 else -1)["RegionId"]
    gve.set_operations(hierarchy, ["delete %d" % r["RegionId"] for r in rows
                                   if r["RegionId"] != core_region and r["Visible"]])


keep_densest(h)
_, core0 = step_volume(0)
f1 = visible_f1(0.0, core0)
t.check(f1 >= 0.9, "step 0: the kept region is the core (F1 %.3f)" % f1)
h.UpdatePropertyInformation()
analyses = h.GetPropertyValue("AnalysisCount")

for step in (3, 6, 10):
    _, core = step_volume(step)
    f1 = visible_f1(float(step), core)
    t.check(f1 >= 0.9, "step %d: the exploration made at step 0 shows the moved core (F1 %.3f)" % (step, f1))
    t.check_equal(gve._information_lines(h, "CarryOverReport"), [], "step %d: every region found" % step)
    t.check_equal(gve.operation_errors(h), [], "step %d: no operation refused" % step)
h.UpdatePropertyInformation()
t.check_equal(h.GetPropertyValue("AnalysisCount") - analyses, 3, "one analysis per step visited")

# Back at step 0: the operations as written, the same region kept.
f1 = visible_f1(0.0, core0)
t.check(f1 >= 0.9, "back at step 0: the core again (F1 %.3f)" % f1)

# The same series as MetaImage files, which ParaView reads as a file series
# with time steps: followed the same way.
series_dir = tempfile.mkdtemp(prefix="gve-series-")
files = [t.write_mha(step_volume(s)[0], directory=series_dir, name="phantom_%02d" % s) for s in range(STEPS)]
series = simple.OpenDataFile(files)
t.check_equal(list(series.TimestepValues), [float(s) for s in range(STEPS)], "the file series has time steps")
from_files = HistogramHierarchy(Input=series)
keep_densest(from_files)
for step in (0, 5, 10):
    f1 = visible_f1(float(step), step_volume(step)[1], from_files)
    t.check(f1 >= 0.9, "file series, step %d: the core kept at step 0 (F1 %.3f)" % (step, f1))
simple.Delete(from_files)
simple.Delete(series)

# Not following: at step 10 the lines apply to step 10's own ids.
h.FollowRegions = 0
_, core10 = step_volume(10)
region_ids(10.0)
t.check_equal(gve._information_lines(h, "CarryOverReport"), [], "not following: no carry-over")
h.FollowRegions = 1

# Save at step 0, carry to another scan (step 6 of the series, another noise
# seed) as a static volume.
region_ids(0.0)
folder = tempfile.mkdtemp(prefix="gve-carry-")
saved = os.path.join(folder, "core.gve.json")
gve.save_exploration(h, saved)
record = json.load(open(saved))
t.check(record["region_map"][0] == "graph-volume-explorer-regions 1", "the file keeps the region map")
other, other_core = step_volume(6, seed=7)
header = t.write_nrrd(other, directory=folder, name="other")
reader = simple.OpenDataFile(header)
h2 = HistogramHierarchy(Input=reader)
h2.UpdatePipeline()
messages = gve.apply_exploration(h2, saved)
t.check_equal(messages, [], "apply_exploration finds every saved region")
t.check_equal(list(h2.Operations), [], "apply_exploration replays no region ids")
ids = t.array(gve.fetch(h2, 0), "RegionId").reshape((N, N, N))
visible = [r["RegionId"] for r in gve.region_table(h2) if r["Visible"]]
f1 = f1_of(ids, visible, other_core)
t.check(f1 >= 0.9, "the other scan shows its core (F1 %.3f)" % f1)
# Saved after the carry-over: loading it back keeps the map it was made on.
resaved = os.path.join(folder, "carried.gve.json")
gve.save_exploration(h2, resaved)
t.check(json.load(open(resaved))["carried_regions"] == record["region_map"], "the carried map is saved")

# Refusals: a file without a region map, a malformed map.
old = dict(record)
del old["region_map"]
old_path = os.path.join(folder, "old.gve.json")
json.dump(old, open(old_path, "w"))
try:
    gve.apply_exploration(h2, old_path)
    t.check(False, "a file without a region map is refused")
except ValueError as e:
    t.check("no region map" in str(e), "refusal names the missing map: %s" % e)
bad = dict(record)
bad["region_map"] = record["region_map"][:3]
bad_path = os.path.join(folder, "bad.gve.json")
json.dump(bad, open(bad_path, "w"))
messages = gve.apply_exploration(h2, bad_path)
t.check(any("not used" in m and "incomplete" in m for m in messages), "a broken map is reported: %s" % messages)
t.finish()
