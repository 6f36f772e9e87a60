#!/usr/bin/env bash
# Click to image in the GUI: the Cranium in ParaView's client, 1600 x 1000
# window, software rendering (Mesa llvmpipe under Xvfb); 12 exploration
# clicks (Delete and Undo of the bone region) timed from the click to the
# end of the render view's first frame (the quick one) and of its
# full-quality frame (the dock logs them when GVE_CLICK_TIMING_LOG names a
# file), and the first Apply, from just before it to the region picture's
# first frame.
#   Testing/Benchmarks/benchmark_clicks.sh [BUILD_DIR]
# Prints the medians; needs xvfb, xdotool and the Debian Cranium.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../../build}"
cranium=/usr/share/doc/invesalius-examples/examples/Cranium.inv3
for tool in Xvfb xdotool paraview; do
  command -v "$tool" >/dev/null || { echo "benchmark_clicks.sh needs $tool" >&2; exit 1; }
done
work="$(mktemp -d)"
trap 'kill "${xvfb:-0}" 2>/dev/null || true; rm -rf "$work"' EXIT
cp "$here/clicks/Wait.py" "$here/clicks/Mark.py" "$here/clicks/ClickBenchmark.xml" "$work/"
display=":$((90 + RANDOM % 100))"
Xvfb "$display" -screen 0 1600x1000x24 >/dev/null 2>&1 &
xvfb=$!
sleep 2
log="$work/times.txt"
DISPLAY="$display" GVE_CLICK_TIMING_LOG="$log" \
  PV_PLUGIN_PATH="$build/lib/paraview-5.11/plugins/GraphVolumeExplorer" \
  PARAVIEW_DATA_ROOT="$(dirname "$cranium")" \
  paraview --dr --test-script="$work/ClickBenchmark.xml" --test-directory="$work" --exit \
  >"$work/paraview.log" 2>&1 &
client=$!
# While Wait.py holds the GUI: the window to 1600 x 1000.
DISPLAY="$display" xdotool search --sync --onlyvisible --name "ParaView" \
  windowmove 0 0 windowsize 1600 1000 >/dev/null 2>&1 || true
wait "$client" || { cat "$work/paraview.log"; exit 1; }
/usr/bin/python3 - "$log" <<'PY'
import statistics, sys
lines = [line.split() for line in open(sys.argv[1])]
marks = {r[0]: int(r[1]) for r in lines if r[0] in ("mark", "shown")}
if len(marks) == 2:
    print("first Apply to the first region picture: %d ms" % (marks["shown"] - marks["mark"]))
rows = [r for r in lines if r[0] in ("image", "full")]
first = [int(r[1]) for r in rows if r[0] == "image"]
# A click's full-quality frame: the "full" after a quick frame, or its only frame.
full, last = [], None
for r in rows:
    if r[0] == "image" and last is not None:
        full.append(last)
    last = int(r[1])
full.append(last)
print("%d clicks: click to first image median %d ms (min %d, max %d); to the full-quality image "
      "median %d ms (min %d, max %d); render view %s pixels"
      % (len(first), statistics.median(first), min(first), max(first), statistics.median(full),
         min(full), max(full), rows[-1][3]))
for r in rows:
    print(" ".join(r[:2]), end="; ")
print()
PY
