"""Timings of components and refine in ParaView, medians of several runs,
with ParaView's own Threshold + Connectivity filters and numpy's
histogram2d as peers timed in the same process:

    scripts/gve-launch pvpython Testing/Benchmarks/benchmark_voxel_operations.py [RUNS]

For a synthetic 256^3 uint8 cube (three nested noisy shells) and Debian's
Cranium CT, on the largest visible region R of the k-cut:
  components   the update after "components R 1" (labelling R's voxels,
               the new RegionId, the bands, the statistics; not cached)
  refine       the update after "refine R 2" (R's own histogram and
               hierarchy, then the same)
  replay       the update after an appearance change once both are in the
               list (what every later operation costs: cached)
  peer cc      ParaView's Threshold (R's value range) + Connectivity on the
               same volume: unstructured cells, so not the same work, but
               what a ParaView user would otherwise run
  peer hist    numpy histogram2d (256 x 256) of R's values and gradients
Prints a Markdown table."""
import os
import statistics
import sys
import tempfile
import time

import numpy
from paraview.simple import *

if "HistogramHierarchy" not in globals():  # (see scripts/demo_batch.py)
    LoadPlugin(os.environ["GVE_PLUGIN"], remote=False, ns=globals())
import graph_volume_explorer as gve
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_filter import synthetic  # noqa: E402

RUNS = int(sys.argv[1]) if len(sys.argv) > 1 else 5


def timed(h, lines):
    gve.set_operations(h, lines)
    t = time.perf_counter()
    h.UpdatePipeline()
    return time.perf_counter() - t


def measure(label, path):
    comp, ref, replay, cc, hist = [], [], [], [], []
    for run in range(RUNS):
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
        h = HistogramHierarchy(Input=reader)
        h.UpdatePipeline()
        rows = [r for r in gve.region_table(h) if r["Visible"]]
        region = max(rows, key=lambda r: r["VoxelCount"])
        R = region["RegionId"]
        comp.append(timed(h, ["components %d 1" % R]))
        ref.append(timed(h, ["components %d 1" % R, "refine %d 2" % R]))
        replay.append(timed(h, ["components %d 1" % R, "refine %d 2" % R, "opacity %d 0.5" % R]))
        errors = gve.operation_errors(h)
        if errors:
            print("  (%s: %s)" % (label, errors))
        if run < 3:
            name = gve.scalars_name(h)
            th = Threshold(Input=reader, Scalars=["POINTS", name])
            th.LowerThreshold, th.UpperThreshold = region["Minimum"], region["Maximum"]
            con = Connectivity(Input=th)
            t = time.perf_counter()
            con.UpdatePipeline()
            cc.append(time.perf_counter() - t)
            Delete(con)
            Delete(th)
            from paraview import servermanager as sm
            from vtkmodules.util.numpy_support import vtk_to_numpy
            v = sm.Fetch(h)
            ids = vtk_to_numpy(v.GetPointData().GetArray("RegionId"))
            x = vtk_to_numpy(v.GetPointData().GetArray(name)).astype(numpy.float32)
            y = vtk_to_numpy(v.GetPointData().GetArray("GradientMagnitude")).astype(numpy.float32)
            t = time.perf_counter()
            mask = ids == R
            numpy.histogram2d(x[mask], y[mask], bins=256)
            hist.append(time.perf_counter() - t)
        Delete(h)
        Delete(reader)
    med = statistics.median
    print("| %s | %d | %.1f ms | %.1f ms | %.1f ms | %.2f s | %.1f ms |" % (
        label, region["VoxelCount"], 1e3 * med(comp), 1e3 * med(ref), 1e3 * med(replay), med(cc),
        1e3 * med(hist)), flush=True)


print("medians of %d runs (peers: of 3); pvpython, Debian ParaView 5.11 (-O0), plugin Release" % RUNS)
print("| volume | voxels of R | components R 1 | refine R 2 | a later operation | peer: Threshold + Connectivity | peer: numpy histogram2d of R |")
print("|---|---|---|---|---|---|---|")
directory = tempfile.mkdtemp(prefix="gve-bench-")
measure("cube 256^3 uint8", synthetic(256, directory))
cranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3"
if os.path.exists(cranium):
    measure("Cranium.inv3 (int16, 256 x 256 x 108)", cranium)
