"""Odd input that scripts and state files can give (the GUI's lists cannot):
every case ends within seconds with a message naming the cause, never a
crash, a hang or a silent substitute.

    pvpython TestInputMessages.py          # runs the cases in a child pvpython
                                           # and checks what it printed

ParaView prints filter messages through its logger, out of Python's
reach, so the parent reads the child's output: each case prints a marker,
then its update."""
import os
import subprocess
import sys
import time

CASES = [
    # (name, setup code run with h = the filter, expected message parts)
    ("cell array as Scalars", 'h.Scalars = ["CELLS", "Density"]',
     ["Scalars 'Density' is a cell array", "needs a point array"]),
    ("field array as Scalars", 'h.Scalars = ["FIELD", "Note"]',
     ["Scalars 'Note' is a field array"]),
    ("a name that does not exist", 'h.Scalars = ["POINTS", "Nope"]',
     ["Scalars 'Nope' is not a point array of the input", "numeric point arrays: 'Density'"]),
    ("cell array as Second Array", 'h.SecondAxis = "Point Array"; h.SecondArray = ["CELLS", "Density"]',
     ["Second Array 'Density' is a cell array"]),
    ("huge smoothing", "h.SmoothingSigma = 1e6",
     ["Smoothing Sigma 1e+06 is outside [0, 10]; using 10"]),
    ("NaN smoothing", 'h.SmoothingSigma = float("nan")',
     ["Smoothing Sigma nan is outside [0, 10]; using 0"]),
    ("k below 1", "h.NumberOfRegions = -1",
     ["Number Of Regions -1 is below 1; using 1"]),
    ("negative noise fraction", "h.NoiseFraction = -0.5",
     ["Noise Fraction -0.5 is outside [0, 0.5]; using 0"]),
    ("control character in an operation", 'h.Operations = ["delete 3 # note\\f"]',
     ["U+000C", "a state file cannot hold"]),
    ("bad lines reported once", 'h.Operations = ["split 99999"]; h.UpdatePipeline(); h.HighlightRegions = [0]',
     ["region 99999 is not a current region"]),
]

CHILD = r'''
import sys
sys.path.insert(0, %(path)r)
from paraview.simple import *
import gve_testing as t
t.load_plugin(globals())
src = t.image_source("(np.arange(4096, dtype=np.float32).reshape(16, 16, 16) %% 97)", name="Density", extra="""
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkStringArray
c = vtkFloatArray(); c.SetName("Density"); c.SetNumberOfTuples(15 * 15 * 15); c.Fill(1.0)
image.GetCellData().AddArray(c)
f = vtkFloatArray(); f.SetName("Note"); f.SetNumberOfTuples(1); f.SetValue(0, 3.0)
image.GetFieldData().AddArray(f)
""")
src.UpdatePipeline()
cases = %(cases)r
for name, setup, _ in cases:
    h = HistogramHierarchy(Input=src)
    print("@@CASE " + name, flush=True)
    sys.stderr.write("@@CASE " + name + "\n"); sys.stderr.flush()
    exec(setup)
    h.UpdatePipeline()
    sys.stdout.flush(); sys.stderr.flush()
    Delete(h)
print("@@END", flush=True)
'''

here = os.path.dirname(os.path.abspath(__file__))
script = CHILD % {"path": here, "cases": CASES}
pvpython = os.environ.get("GVE_PVPYTHON", "pvpython")
start = time.time()
child = subprocess.run([pvpython, "-c", script], capture_output=True, text=True, timeout=300)
elapsed = time.time() - start
output = child.stdout + child.stderr
failures = []
if "@@END" not in child.stdout:
    failures.append("the child did not finish (exit %d):\n%s" % (child.returncode, output[-3000:]))
# Group the messages by case, whichever stream they came on.
text = child.stderr
for i, (name, _, expected) in enumerate(CASES):
    begin = text.find("@@CASE " + name)
    end = text.find("@@CASE ", begin + 1) if begin >= 0 else -1
    chunk = text[begin:end if end >= 0 else len(text)] if begin >= 0 else ""
    for part in expected:
        if part not in chunk:
            failures.append("%s: expected %r in:\n%s" % (name, part, chunk[:1500]))
    if name == "bad lines reported once" and chunk.count("region 99999 is not a current region") != 1:
        failures.append("%s: printed %d times" % (name, chunk.count("region 99999 is not a current region")))
for f in failures:
    print("FAIL:", f)
print("%d cases in %.1f s" % (len(CASES), elapsed))
if failures:
    sys.exit(1)
print("all checks passed")
