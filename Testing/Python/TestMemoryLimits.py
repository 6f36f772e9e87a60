"""An address-space sweep (issue 25): the same exploration (first update,
components, refine, the label map, the statistics, an exploration saved
and loaded) runs in pvpython children under address-space limits from just
above what the volume's reading takes to above the whole run's peak. Under
every limit each step either works or is refused with a message about
memory, a refused operation leaves the regions as they were (an update
that runs out after its operations leaves its output empty and says so),
and nothing aborts inside the plugin (VTK's arrays abort on a failed allocation, and an
exception escaping a worker thread ends the process: both once lost the
session here). An abort outside the plugin (ParaView's reader, Python) is
reported and not counted: no plugin change can prevent it.

    pvpython TestMemoryLimits.py [LIMITS [PVPYTHON]]"""
import json
import os
import resource
import subprocess
import sys
import tempfile

import gve_testing as t

CHILD = r'''
import json, os, sys
from paraview.simple import *
import gve_testing as t
t.load_plugin(globals())
import graph_volume_explorer as gve

def vm(key):
    for line in open("/proc/self/status"):
        if line.startswith(key):
            return int(line.split()[1]) * 1024

out, volume = sys.argv[1], sys.argv[2]
steps = []
def step(name, call):
    try:
        result = call()
        steps.append({"step": name, "ok": True, "result": result})
    except Exception as e:
        steps.append({"step": name, "ok": False, "error": "%s: %s" % (type(e).__name__, e)})
def regions():
    return [(r["RegionId"], r["VoxelCount"], r["Visible"]) for r in gve.region_table(h)]

reader = OpenDataFile(volume)
reader.UpdatePipeline()
after_reader = vm("VmSize")
h = HistogramHierarchy(Input=reader)
step("first update", lambda: (h.UpdatePipeline(), regions())[1])
largest = max((r for r in gve.region_table(h) if r["Visible"]), key=lambda r: r["VoxelCount"],
              default={"RegionId": 0})["RegionId"]
def operation(line):
    before = regions()
    h.Operations = list(h.Operations) + [line]
    h.UpdatePipeline()
    h.UpdatePropertyInformation()
    errors = list(h.GetProperty("OperationErrors"))
    return {"before": before, "after": regions(), "errors": errors}
step("components", lambda: operation("components %d 1" % largest))
step("refine", lambda: operation("refine %d 3" % largest))
step("label map", lambda: gve.export_segmentation(h, os.path.join(out, "regions.seg.nrrd")))
step("statistics", lambda: gve.save_statistics(h, os.path.join(out, "regions.csv")))
step("exploration", lambda: (gve.save_exploration(h, os.path.join(out, "e.json")),
                             gve.load_exploration(h, os.path.join(out, "e.json")))[1])
print("RESULT " + json.dumps({"steps": steps, "after_reader": after_reader, "peak": vm("VmPeak")}),
      flush=True)
'''

work = tempfile.mkdtemp(prefix="gve-memory-")
child = os.path.join(work, "child.py")
with open(child, "w") as f:
    f.write(CHILD)
volume = t.write_nrrd(t.phantom(256), directory=work, name="phantom")
limits_wanted = int(sys.argv[1]) if len(sys.argv) > 1 else 12
# The children's pvpython: the one the tests were configured with.
pvpython = sys.argv[2] if len(sys.argv) > 2 else "pvpython"


def run(limit):
    """One child under an address-space limit (None: none)."""
    def limited():
        if limit:
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    folder = tempfile.mkdtemp(dir=work)
    p = subprocess.run([pvpython, child, folder, volume], capture_output=True, text=True,
                       preexec_fn=limited, timeout=300)
    result = None
    for line in p.stdout.splitlines():
        if line.startswith("RESULT "):
            result = json.loads(line[len("RESULT "):])
    return p, result


def plugin_frames(stderr):
    """The stack trace's frames inside the plugin, if it printed one."""
    return [l.strip() for l in stderr.splitlines()
            if ("GraphVolumeExplorer" in l or "gve::" in l or "vtkHistogramHierarchy" in l
                or "vtkRegion" in l) and " 0x" in l]


p, free = run(None)
t.check(free is not None and all(s["ok"] for s in free["steps"]),
        "without a limit every step works: %s" % (free and free["steps"] or p.stderr[-2000:]))
low, high = free["after_reader"] + (24 << 20), free["peak"] + (24 << 20)
print("sweep from %.0f to %.0f MB of address space, %d limits" % (low / 2 ** 20, high / 2 ** 20, limits_wanted))
outside = 0
for i in range(limits_wanted):
    limit = low + (high - low) * i // (limits_wanted - 1)
    p, result = run(limit)
    tag = "%.0f MB" % (limit / 2 ** 20)
    if result is None:
        frames = plugin_frames(p.stderr)
        t.check(not frames, "%s: the process ended (code %d) inside the plugin:\n  %s"
                % (tag, p.returncode, "\n  ".join(frames[:12])))
        if not frames:
            outside += 1
            print("%s: ended outside the plugin (code %d); not counted" % (tag, p.returncode))
        continue
    summary = []
    empty = False  # an update ran out of memory and left the output empty
    for s in result["steps"]:
        name = s["step"]
        r = s.get("result")
        if not s["ok"]:
            summary.append("%s refused" % name)
            # With no regions left, an export has nothing to write.
            t.check("memory" in s["error"] or (empty and "no region is visible" in s["error"]),
                    "%s: %s failed without naming memory: %s" % (tag, name, s["error"]))
            continue
        if name == "first update":
            empty = not r
            summary.append("first update: output left empty" if empty else name)
        elif name in ("components", "refine"):
            if not r["after"]:
                empty = True
                summary.append("%s: output left empty" % name)
            elif r["errors"]:
                summary.append("%s refused" % name)
                t.check(any("memory" in e for e in r["errors"]),
                        "%s: %s refused without naming memory: %s" % (tag, name, r["errors"]))
                t.check(r["after"] == r["before"], "%s: a refused %s changed the regions" % (tag, name))
            else:
                empty = False
                summary.append(name)
        else:
            summary.append(name)
        if empty:
            t.check("Not enough memory for" in p.stderr,
                    "%s: an empty output after %s without a message about memory" % (tag, name))
    print("%s: %s" % (tag, ", ".join(summary)))
    if i == limits_wanted - 1:
        t.check(all(s["ok"] for s in result["steps"]) and not empty and not any(
            s["result"]["errors"] for s in result["steps"] if s["step"] in ("components", "refine")),
            "%s (above the peak): every step works" % tag)
t.check(outside < limits_wanted // 2, "most limits end inside the run (%d ended outside)" % outside)
t.finish()
