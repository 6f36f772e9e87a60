"""Filter-level timings in ParaView, medians of several runs, with numpy's
gradient + 2D histogram timed in the same process as the peer:

    xvfb-run -a scripts/gve-launch pvbatch Testing/Benchmarks/benchmark_filter.py [RUNS] [SIZES]

SIZES is a comma list of synthetic cube edges (default 64,128,256,512).
For each volume (synthetic uint8 cubes, then the real volumes found in
GVE_DATA_DIR or ../shared/data, and Debian's Cranium):
  first     the first UpdatePipeline (ranges, histogram, cells, hierarchy, labels)
  freed     the same for a second filter created right after a first one was
            deleted, on the memory it freed: the code without the cost of
            memory the machine has to back again (this VM's balloon returns
            freed memory to its host within seconds; the next first write to
            it faults in the host, about 1.2 ms a MB)
  op 1      the update after the first operation
  op med    the median update over five further operations
  render    a render after an operation (shaded region transfer function)
  peak      peak resident memory the filter added beyond the loaded input,
            in bytes per voxel (VmHWM, reset before each run; the largest
            over the runs: later runs reuse memory earlier ones freed)
  numpy     np.gradient + np.histogram2d(256 x 256) on the same values
  ratio     first / numpy
Prints a Markdown table (the README's)."""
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

RUNS = int(sys.argv[1]) if len(sys.argv) > 1 else 5
SIZES = [int(s) for s in sys.argv[2].split(",")] if len(sys.argv) > 2 else [64, 128, 256, 512]
shared = os.environ.get("GVE_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))


def synthetic(n, directory):
    """Three nested noisy shells, uint8, written as NRRD + raw."""
    rng = numpy.random.default_rng(1)
    v = numpy.empty((n, n, n), numpy.uint8)
    c = (n - 1) / 2.0
    y, x = numpy.ogrid[0:n, 0:n]
    for z in range(n):  # slice by slice: 512^3 in float64 at once is 1 GiB
        r = numpy.sqrt((x - c) ** 2 + (y - c) ** 2 + (z - c) ** 2) / n
        s = numpy.where(r < 0.12, 200.0, numpy.where(r < 0.30, 60.0, numpy.where(r < 0.42, 90.0, 20.0)))
        v[z] = numpy.clip(s + rng.normal(0.0, 6.0, s.shape), 0, 255).astype(numpy.uint8)
    path = os.path.join(directory, "cube%d.nhdr" % n)
    v.tofile(path[:-5] + ".raw")
    with open(path, "w") as f:
        f.write("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\nendian: little\n"
                "encoding: raw\ndata file: cube%d.raw\n" % (n, n, n, n))
    return path


def peak_kib():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1])
    return 0


def reset_peak():
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")


def current_kib():
    for line in open("/proc/self/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def numpy_peer(reader, name):
    from paraview import servermanager as sm
    from vtkmodules.util.numpy_support import vtk_to_numpy
    data = sm.Fetch(reader)
    dims = data.GetDimensions()
    values = vtk_to_numpy(data.GetPointData().GetArray(name)).reshape(dims[2], dims[1], dims[0])
    t = time.perf_counter()
    f = values.astype(numpy.float32)
    g = numpy.gradient(f)
    m = numpy.sqrt(g[0] ** 2 + g[1] ** 2 + g[2] ** 2)
    numpy.histogram2d(f.ravel(), m.ravel(), bins=256)
    return time.perf_counter() - t


def timed_update(proxy):
    """Seconds one UpdatePipeline takes."""
    t = time.perf_counter()
    proxy.UpdatePipeline()
    return time.perf_counter() - t


def measure(label, path, view, runs):
    first, op1, ops, render, peak, peer = [], [], [], [], [], []
    voxels = 0
    for run in range(runs):
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
        voxels = reader.GetDataInformation().GetNumberOfPoints()
        reset_peak()
        base = current_kib()
        h = HistogramHierarchy(Input=reader)
        first.append(timed_update(h))
        table = gve.region_table(h)
        regions = [r["RegionId"] for r in table if r["Visible"]] or [r["RegionId"] for r in table]
        times = []
        for step in range(6):
            gve.set_operations(h, ["delete %d" % regions[step % len(regions)]] if step % 2 == 0 else [])
            times.append(timed_update(h))
        op1.append(times[0])
        ops.append(statistics.median(times[1:]))
        peak.append((peak_kib() - base) * 1024.0 / max(1, voxels))
        if view is not None:
            gve.show_regions(h, view)
            view.ResetCamera()
            Render(view)
            gve.set_operations(h, ["delete %d" % regions[0]])
            t = time.perf_counter()
            Render(view)
            render.append(time.perf_counter() - t)
            Hide(h, view)
        name = gve.scalars_name(h)
        Delete(h)
        if run < min(runs, 3) and voxels <= 64 * 1024 * 1024:
            peer.append(numpy_peer(reader, name))
        Delete(reader)
    freed = []
    for _ in range(min(runs, 3)):
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
        h = HistogramHierarchy(Input=reader)
        h.UpdatePipeline()
        Delete(h)
        h = HistogramHierarchy(Input=reader)
        freed.append(timed_update(h))
        Delete(h)
        Delete(reader)
    med = statistics.median
    row = "| %s | %d | %.3f s | %.3f s | %.1f ms | %.1f ms | %s | %.2f B | %s | %s |" % (
        label, voxels, med(first), med(freed), 1e3 * med(op1), 1e3 * med(ops),
        "%.2f s" % med(render) if render else "-", max(peak),
        "%.3f s" % med(peer) if peer else "-", "%.2f" % (med(first) / med(peer)) if peer else "-")
    print(row, flush=True)


def main():
    view = None
    if os.environ.get("DISPLAY"):
        view = CreateView("RenderView")
        view.ViewSize = [800, 800]
    print("medians of %d runs (numpy: of up to 3); pvbatch, Debian ParaView 5.11 (-O0), plugin Release" % RUNS)
    print("| volume | voxels | first update | first, freed memory | first op | median op | render after op | peak beyond input | numpy peer | first / numpy |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    directory = tempfile.mkdtemp(prefix="gve-bench-")
    for n in SIZES:
        measure("cube %d^3 uint8" % n, synthetic(n, directory), view, RUNS if n < 512 else max(1, min(RUNS, 3)))
    for name in ("engine_ct.nhdr", "headsq_ct.nhdr", "walnut_ct.mha", "chris_t1_mr.mha"):
        if os.path.exists(os.path.join(shared, name)):
            measure(name, os.path.join(shared, name), view, RUNS)
    cranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3"
    if os.path.exists(cranium):
        measure("Cranium.inv3 (int16)", cranium, view, RUNS)


if __name__ == "__main__":
    main()
