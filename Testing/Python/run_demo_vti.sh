#!/usr/bin/env bash
# A .vti written by ParaView opens through the demo's launcher on Debian 12
# (whose expat breaks ParaView 5.11's XML readers without the shim), and the
# offscreen demo writes its pictures, CSV and operations for it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pvpython - "$work/phantom.vti" <<'PY'
import sys
import numpy
from paraview.simple import *
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
rng = numpy.random.default_rng(4)
n = 40
z, y, x = numpy.mgrid[0:n, 0:n, 0:n]
r = numpy.sqrt((x - 19.5) ** 2 + (y - 19.5) ** 2 + (z - 19.5) ** 2) / n
v = numpy.where(r < 0.15, 220.0, numpy.where(r < 0.38, 100.0, 15.0)) + rng.normal(0, 5, (n, n, n))
image = vtkImageData()
image.SetDimensions(n, n, n)
a = numpy_to_vtk(v.astype(numpy.float32).ravel(), deep=1)
a.SetName("density")
image.GetPointData().SetScalars(a)
source = TrivialProducer()
source.GetClientSideObject().SetOutput(image)
SaveData(sys.argv[1], proxy=source)
PY
[ -s "$work/phantom.vti" ] || { echo "ParaView wrote no .vti"; exit 1; }
# Without the shim ParaView 5.11 on this Debian reads nothing from it; through
# the launcher the demo must get the whole volume.
# (An offscreen ParaView, GVE_TEST_XVFB=0, renders without an X server.)
xvfb=("$root/Testing/run_with_xvfb.sh")
[ "${GVE_TEST_XVFB:-1}" = 1 ] || xvfb=()
"${xvfb[@]}" "$root/scripts/gve-launch" pvbatch --force-offscreen-rendering \
  "$root/scripts/demo_batch.py" "$work/phantom.vti" "$work/out" | tee "$work/log.txt"
grep -q "64000 voxels" "$work/log.txt" || { echo "the demo did not read the 40^3 .vti"; exit 1; }
for f in 01-initial-volume.png 02-noise-removed-volume.png 03-dense-structures-histogram.png regions.csv operations.txt; do
  [ -s "$work/out/$f" ] || { echo "missing demo output $f"; exit 1; }
done
echo "demo read the .vti and wrote its outputs"
