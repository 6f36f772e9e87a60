"""Filter-level timings in ParaView (median of several runs):

    xvfb-run -a scripts/gve-launch pvbatch Testing/Benchmarks/benchmark_filter.py [RUNS]

For each volume: the first update (histogram, cells, hierarchy, labels),
an update after one more operation (relabel only), ParaView's data
information after it, and the render of the changed volume."""
import os
import statistics
import sys
import tempfile
import time

import numpy
from paraview.simple import *

LoadPlugin(os.environ["GVE_PLUGIN"], remote=False, ns=globals())
import graph_volume_explorer as gve

RUNS = int(sys.argv[1]) if len(sys.argv) > 1 else 5
shared = os.environ.get("GVE_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))


def synthetic(n):
    rng = numpy.random.default_rng(1)
    z, y, x = numpy.ogrid[0:n, 0:n, 0:n]
    c = (n - 1) / 2.0
    r = numpy.sqrt((x - c) ** 2 + (y - c) ** 2 + (z - c) ** 2) / n
    v = numpy.where(r < 0.12, 200.0, numpy.where(r < 0.30, 60.0, numpy.where(r < 0.42, 90.0, 20.0)))
    v = numpy.clip(v + rng.normal(0.0, 6.0, v.shape), 0, 255).astype(numpy.uint8)
    d = tempfile.mkdtemp(prefix="gve-bench-")
    v.tofile(os.path.join(d, "v.raw"))
    with open(os.path.join(d, "v.nhdr"), "w") as f:
        f.write("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\nendian: little\nencoding: raw\ndata file: v.raw\n" % (n, n, n))
    return os.path.join(d, "v.nhdr")


volumes = [("synthetic 256^3 uint8", synthetic(256))]
for name in ("engine_ct.mha", "headsq_ct.mha", "walnut_ct.mha", "chris_t1_mr.mha"):
    if os.path.exists(os.path.join(shared, name)):
        volumes.append((name, os.path.join(shared, name)))
cranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3"
if os.path.exists(cranium):
    volumes.append(("Cranium.inv3 (int16)", cranium))

view = CreateView("RenderView")
view.ViewSize = [800, 800]
print("median of %d runs; pvbatch, Debian ParaView 5.11 (Debug build), plugin Release" % RUNS)
print("%-24s %10s %10s %12s %10s %10s" % ("volume", "voxels", "first (s)", "op update", "data info", "render"))
for label, path in volumes:
    first, update, info, render = [], [], [], []
    for run in range(RUNS):
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
        h = HistogramHierarchy(Input=reader)
        t = time.perf_counter()
        h.UpdatePipeline()
        first.append(time.perf_counter() - t)
        display = gve.show_regions(h, view)
        view.ResetCamera()
        Render(view)
        regions = [r["RegionId"] for r in gve.region_table(h)]
        ops = []
        for step in range(3):
            ops = ops + ["delete %d" % regions[step % len(regions)]] if step % 2 == 0 else ops[:-1]
            gve.set_operations(h, ops)
            t = time.perf_counter()
            h.UpdatePipeline()
            update.append(time.perf_counter() - t)
            t = time.perf_counter()
            h.GetDataInformation(0).GetNumberOfPoints()
            info.append(time.perf_counter() - t)
            t = time.perf_counter()
            Render(view)
            render.append(time.perf_counter() - t)
        voxels = h.GetDataInformation(0).GetNumberOfPoints()
        Hide(h, view)
        Delete(h)
        Delete(reader)
    ms = lambda v: "%8.1f ms" % (1000 * statistics.median(v))
    print("%-24s %10d %10.3f %12s %10s %10s" % (label, voxels, statistics.median(first), ms(update), ms(info), ms(render)))
