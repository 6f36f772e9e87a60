"""Out of memory on one MPI rank (issue 25): pvbatch on 2 ranks, the
second under address-space limits from just above its share of the volume
to above its peak. Each run must end, never hang: an operation that does
not fit on one rank is refused on every rank (their collectives end
together, gve::collectively), and running out outside an operation ends the
job with a message naming the rank and the stage. Before, one rank's
std::bad_alloc left the other waiting in a collective for ever.

    pvpython TestMemoryLimitsMPI.py PVBATCH MPIEXEC [LIMITS]"""
import json
import os
import subprocess
import sys
import tempfile

import gve_testing as t

CHILD = r'''
import json, sys
from paraview.simple import *
from paraview import servermanager
import gve_testing as t
t.load_plugin(globals())
import graph_volume_explorer as gve
h = HistogramHierarchy(Input=OpenDataFile(sys.argv[1]))
h.UpdatePipeline()
rows = gve.region_table(h)
big = max((r for r in rows if r["Visible"]), key=lambda r: r["VoxelCount"])["RegionId"]
steps = []
for line in ["components %d 1" % big, "refine %d 3" % big]:
    h.Operations = list(h.Operations) + [line]
    h.UpdatePipeline()
    h.UpdatePropertyInformation()
    steps.append({"line": line, "regions": len(gve.region_table(h)),
                  "errors": list(h.GetProperty("OperationErrors"))})
# The other rank's peak address space (a satellite of this machine: its
# /proc entry is readable here), for the sweep's limits.
import os
peak = 0
for pid in os.listdir("/proc"):
    try:
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        with open("/proc/%s/cmdline" % pid, "rb") as f:
            command = f.read()
        if sys.argv[0].encode() not in command or b"pvbatch" not in command:
            continue
        for l in open("/proc/%s/status" % pid):
            if l.startswith("VmPeak"):
                peak = max(peak, int(l.split()[1]))
    except OSError:
        pass
print("RESULT " + json.dumps({"first": len(rows), "steps": steps, "peak_kb": peak}), flush=True)
'''

pvbatch, mpiexec = sys.argv[1], sys.argv[2]
limits = int(sys.argv[3]) if len(sys.argv) > 3 else 8
work = tempfile.mkdtemp(prefix="gve-memory-mpi-")
child = os.path.join(work, "child.py")
with open(child, "w") as f:
    f.write(CHILD)
volume = t.write_nrrd(t.phantom(256), directory=work, name="phantom")
# pvpython is an MPI singleton: its OMPI_*/PMIX_* variables would make the
# mpiexec it starts join its own job. Only the run-as-root switches stay.
env = {k: v for k, v in os.environ.items()
       if not (k.startswith("OMPI_") or k.startswith("PMIX_") or k.startswith("OPAL_"))
       or k.startswith("OMPI_ALLOW_RUN_AS_ROOT") or k == "OMPI_MCA_rmaps_base_oversubscribe"}


def run(limit_kb):
    second = ["prlimit", "--as=%d" % (limit_kb * 1024)] if limit_kb else []
    command = [mpiexec, "-n", "1", pvbatch, "--force-offscreen-rendering", child, volume, ":",
               "-n", "1"] + second + [pvbatch, "--force-offscreen-rendering", child, volume]
    try:
        p = subprocess.run(command, capture_output=True, text=True, timeout=240, env=env)
    except subprocess.TimeoutExpired:
        return None, None
    result = None
    for line in p.stdout.splitlines():
        if line.startswith("RESULT "):
            result = json.loads(line[len("RESULT "):])
    return p, result


p, free = run(None)
t.check(free is not None and all(not s["errors"] for s in free["steps"]),
        "unlimited, both operations apply on 2 ranks: %s" % (free or (p and p.stderr[-1500:])))
# The limits: from 100 MB below rank 1's unlimited peak (it holds half the
# volume; about 1 GB here, most of it ParaView's own) to just above it.
peak = free["peak_kb"]
t.check(peak > 0, "the other rank's peak address space was read")
low, high = peak - 100 * 1024, peak + 8 * 1024
ended = {"applied": 0, "refused": 0, "job ended": 0}
for i in range(limits):
    kb = low + (high - low) * i // (limits - 1)
    p, result = run(kb)
    tag = "rank 1 limited to %d MB" % (kb // 1024)
    t.check(p is not None, "%s: the job hung (no end within 240 s)" % tag)
    if p is None:
        continue
    if result is None:
        said = "Not enough memory on MPI rank 1 of 2" in p.stderr
        t.check(said, "%s: the job ended (code %d) without naming the rank out of memory:\n%s"
                % (tag, p.returncode, p.stderr[-1500:]))
        ended["job ended"] += 1
        print("%s: the job ended with the message" % tag)
        continue
    for s in result["steps"]:
        if s["errors"]:
            t.check(all("memory" in e for e in s["errors"]),
                    "%s: %s refused without naming memory: %s" % (tag, s["line"], s["errors"]))
    outcome = "refused" if any(s["errors"] for s in result["steps"]) else "applied"
    ended[outcome] += 1
    print("%s: %s" % (tag, ", ".join("%s -> %d regions%s" % (s["line"], s["regions"],
                                                            " (refused)" if s["errors"] else "")
                                      for s in result["steps"])))
# Which limits refuse an operation and which end the job varies with the
# address-space layout from run to run; core.Communicator's
# ARankOutOfMemoryEndsTheCollectiveSectionOnEveryRank pins the protocol.
print(ended)
t.finish()
