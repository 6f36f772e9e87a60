"""Odd input that scripts and state files can give (the GUI's lists cannot):
every case ends within seconds with a message naming the cause, never a
crash, a hang or a silent substitute.

    pvpython TestInputMessages.py          # runs the cases in a child pvpython
                                           # and checks what it printed

ParaView prints filter messages through its logger, out of Python's
reach, so the parent reads the child's output: each case prints a marker,
then its update."""
import gzip
import io
import os
import subprocess
import sys
import tarfile
import tempfile
import time

import numpy

# Damaged and unusual InVesalius projects, made here.
work = tempfile.mkdtemp(prefix="gve-inv3-")


def plist(shape=(2, 3, 4), spacing=("0.5", "0.5", "1.5"), dtype="int16"):
    numbers = "".join("<integer>%s</integer>" % n for n in shape)
    reals = "".join("<real>%s</real>" % x for x in spacing)
    return ("<?xml version=\"1.0\"?><plist><dict><key>matrix</key><dict>"
            "<key>dtype</key><string>%s</string><key>filename</key><string>matrix.dat</string>"
            "<key>shape</key><array>%s</array></dict><key>spacing</key><array>%s</array>"
            "</dict></plist>" % (dtype, numbers, reals)).encode()


def project(name, members, compress=True):
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode="w", format=tarfile.USTAR_FORMAT) as tar:
        for member, data in members:
            info = tarfile.TarInfo(member)
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))
    data = buffer.getvalue()
    path = os.path.join(work, name)
    with open(path, "wb") as f:
        f.write(gzip.compress(data, 1) if compress else data)
    return path


voxels = numpy.arange(24, dtype="<i2").tobytes()
good_plain = project("plain.inv3", [("main.plist", plist()), ("matrix.dat", voxels)], compress=False)
mismatch = project("mismatch.inv3", [("main.plist", plist()), ("matrix.dat", voxels[:10])])
negative = project("negative.inv3", [("main.plist", plist(shape=(2, -3, 4))), ("matrix.dat", voxels)])
nan_spacing = project("nan.inv3", [("main.plist", plist(spacing=("0.5", "nan", "1"))), ("matrix.dat", voxels)])
no_plist = project("noplist.inv3", [("matrix.dat", voxels)])
# A bomb: a small declared shape and a 200 MB member of zeros (200 kB packed).
bomb = project("bomb.inv3", [("main.plist", plist()), ("matrix.dat", bytes(200 << 20))])
cranium_bytes = open(os.environ.get("GVE_CRANIUM", "/usr/share/doc/invesalius-examples/examples/Cranium.inv3"), "rb").read()
truncated = os.path.join(work, "truncated.inv3")
with open(truncated, "wb") as f:
    f.write(cranium_bytes[:len(cranium_bytes) // 3])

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
    ("vanishing smoothing", "h.SmoothingSigma = 1e-170",
     ["Smoothing Sigma 1e-170 is below 0.05 bins and has no effect; using 0"]),
    ("k below 1", "h.NumberOfRegions = -1",
     ["Number Of Regions -1 is below 1; using 1"]),
    ("negative noise fraction", "h.NoiseFraction = -0.5",
     ["Noise Fraction -0.5 is outside [0, 0.5]; using 0"]),
    ("control character in an operation", 'h.Operations = ["delete 3 # note\\f"]',
     ["U+000C", "a state file cannot hold"]),
    ("reader: a directory", "r = InVesaliusProjectReader(FileName=%r); r.UpdatePipeline()" % work,
     ["it is a directory, not an InVesalius project file"]),
    ("reader: truncated", "r = InVesaliusProjectReader(FileName=%r); r.UpdatePipeline()" % truncated,
     ["ends early (truncated"]),
    ("reader: size mismatch", "r = InVesaliusProjectReader(FileName=%r); r.UpdatePipeline()" % mismatch,
     ["matrix.dat holds 10 bytes, but the shape 2 x 3 x 4 of int16 needs 48"]),
    ("reader: negative shape", "r = InVesaliusProjectReader(FileName=%r); r.UpdatePipeline()" % negative,
     ["matrix shape entry y = -3"]),
    ("reader: NaN spacing", "r = InVesaliusProjectReader(FileName=%r); r.UpdatePipeline()" % nan_spacing,
     ["spacing entry 1"]),
    ("reader: no main.plist", "r = InVesaliusProjectReader(FileName=%r); r.UpdatePipeline()" % no_plist,
     ["the archive has no main.plist"]),
    ("reader: compression bomb", "r = InVesaliusProjectReader(FileName=%r); r.UpdatePipeline()" % bomb,
     ["matrix.dat holds 209715200 bytes"]),
    ("reader: plain tar and a comma locale",
     "import locale\ntry:\n    locale.setlocale(locale.LC_NUMERIC, 'de_DE.UTF-8')\nexcept locale.Error:\n    pass\n"
     "r = InVesaliusProjectReader(FileName=%r); r.UpdatePipeline()\n"
     "i = r.GetDataInformation()\n"
     "print('READ %%d %%s %%s' %% (i.GetNumberOfPoints(), r.PointData['HU'].GetRange(), i.GetBounds()), file=sys.stderr)" % good_plain,
     ["READ 24 (0.0, 23.0) (0.0, 1.5, 0.0, 1.0, 0.0, 1.5)"]),
    ("bad lines reported once", 'h.Scalars = ["POINTS", "Density"]; h.Operations = ["split 99999"]; h.UpdatePipeline(); h.HighlightRegions = [0]',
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
