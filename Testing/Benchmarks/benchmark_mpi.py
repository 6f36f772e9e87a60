"""The filter under MPI against the same script in one process, medians of
several runs (NRRD + raw volumes: ParaView reads them in pieces):

    xvfb-run -a scripts/gve-launch pvbatch --force-offscreen-rendering \\
        Testing/Benchmarks/benchmark_mpi.py [RUNS] [VOLUME.nhdr ...]
    xvfb-run -a mpiexec -n 2 scripts/gve-launch pvbatch --force-offscreen-rendering \\
        Testing/Benchmarks/benchmark_mpi.py [RUNS] [VOLUME.nhdr ...]

(as root, mpiexec needs OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1). Without
volumes: the shared engine CT when GVE_DATA_DIR or ../shared/data has it, and a generated
256^3 uint8 cube. For each volume:
  after reader   the filter's first UpdatePipeline after its reader has run (as in the GUI:
                 the reader is applied, then the filter)
  with reader    the first UpdatePipeline of a fresh reader and filter together
  op med         the median update over four operations
  components     the update after "components R 1" on the largest visible region R
                 (not cached: under MPI the ranks gather R's runs and label them)
  refine         the update after "refine R 2" (R's own histogram, reduced)
Each rank runs its share of the worker threads (cores / ranks)."""
import os
import statistics
import sys
import tempfile
import time

import numpy
from paraview import servermanager
from paraview.simple import *

if "HistogramHierarchy" not in globals():  # (see scripts/demo_batch.py)
    LoadPlugin(os.environ["GVE_PLUGIN"], remote=False, ns=globals())
import graph_volume_explorer as gve

RUNS = int(sys.argv[1]) if len(sys.argv) > 1 else 5
shared = os.environ.get("GVE_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))


def cube(n, directory):
    """Nested noisy shells, uint8 (the filter benchmark's synthetic volume)."""
    rng = numpy.random.default_rng(1)
    c = (n - 1) / 2.0
    z, y, x = numpy.ogrid[0:n, 0:n, 0:n]
    r = numpy.sqrt((x - c) ** 2 + (y - c) ** 2 + (z - c) ** 2) / n
    s = numpy.where(r < 0.12, 200.0, numpy.where(r < 0.30, 60.0, numpy.where(r < 0.42, 90.0, 20.0)))
    v = numpy.clip(s + rng.normal(0.0, 6.0, s.shape), 0, 255).astype(numpy.uint8)
    v.tofile(os.path.join(directory, "cube%d.raw" % n))
    path = os.path.join(directory, "cube%d.nhdr" % n)
    with open(path, "w") as f:
        f.write("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\nendian: little\n"
                "encoding: raw\ndata file: cube%d.raw\n" % (n, n, n, n))
    return path


def timed(proxy):
    t = time.perf_counter()
    proxy.UpdatePipeline()
    return time.perf_counter() - t


def measure(path):
    after, together, ops, comp, ref = [], [], [], [], []
    for _ in range(RUNS):
        reader = OpenDataFile(path)
        reader.UpdatePipeline()
        h = HistogramHierarchy(Input=reader)
        after.append(timed(h))
        regions = [row["RegionId"] for row in gve.region_table(h) if row["Visible"]]
        times = []
        for step in range(4):
            gve.set_operations(h, ["delete %d" % regions[step % len(regions)]] if step % 2 == 0 else [])
            times.append(timed(h))
        ops.append(statistics.median(times))
        rows = [r for r in gve.region_table(h) if r["Visible"]]
        R = max(rows, key=lambda r: r["VoxelCount"])["RegionId"]
        gve.set_operations(h, ["components %d 1" % R])
        comp.append(timed(h))
        gve.set_operations(h, ["components %d 1" % R, "refine %d 2" % R])
        ref.append(timed(h))
        if gve.operation_errors(h):
            print("  (%s: %s)" % (os.path.basename(path), gve.operation_errors(h)))
        Delete(h)
        Delete(reader)
        reader = OpenDataFile(path)
        h = HistogramHierarchy(Input=reader)
        together.append(timed(h))
        Delete(h)
        Delete(reader)
    med = statistics.median
    return med(after), med(together), med(ops), med(comp), med(ref)


volumes = sys.argv[2:]
scratch = None
if not volumes:
    engine = os.path.join(shared, "engine_ct.nhdr")
    volumes = [engine] if os.path.exists(engine) else []
    # pvbatch runs this script on rank 0 only (the other ranks serve its
    # pipeline), so one process writes the cube.
    scratch = tempfile.mkdtemp(prefix="gve-mpi-bench-")
    volumes.append(cube(256, scratch))
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
print("| volume | ranks | after reader | with reader | op med | components R 1 | refine R 2 |")
print("|---|---|---|---|---|---|---|")
for path in volumes:
    a, w, o, c, r = measure(path)
    print("| %s | %d | %.3f s | %.3f s | %.1f ms | %.1f ms | %.1f ms |"
          % (os.path.basename(path), ranks, a, w, 1000 * o, 1000 * c, 1000 * r))
    sys.stdout.flush()
