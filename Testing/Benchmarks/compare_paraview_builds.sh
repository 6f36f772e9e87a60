#!/usr/bin/env bash
# Side by side on one machine, runs alternated: the plugin under Debian's
# ParaView 5.11 (-O0 Debug, rendering through Xvfb and Mesa's GLX) and under
# the headless Release ParaView of scripts/build-paraview.sh (OSMesa, no X).
#
#   Testing/Benchmarks/compare_paraview_builds.sh PREFIX [RUNS] [VOLUME]
#
# Needs both plugin builds: build/ (scripts/test.sh) and
# build-paraview-<name of PREFIX>/ (scripts/test.sh --paraview PREFIX).
# Prints, per ParaView, the medians over RUNS processes of each process's
# medians (benchmark_paraview_builds.py): the filter's first update, one
# operation, the shaded region frame and ParaView's own shaded frame, 800 x 800.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
prefix="$(cd "$1" && pwd)"
runs="${2:-5}"
volume="${3:-/usr/share/doc/invesalius-examples/examples/Cranium.inv3}"
script="$root/Testing/Benchmarks/benchmark_paraview_builds.py"
debian_plugin="$root/build/lib/paraview-5.11/plugins/GraphVolumeExplorer/GraphVolumeExplorer.so"
own_plugin="$root/build-paraview-$(basename "$prefix")/lib/paraview-5.11/plugins/GraphVolumeExplorer/GraphVolumeExplorer.so"
for p in "$debian_plugin" "$own_plugin"; do
  [ -f "$p" ] || { echo "missing $p (build it first)" >&2; exit 1; }
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for r in $(seq 1 "$runs"); do
  xvfb-run -a -s "-screen 0 1280x1024x24" env GVE_PLUGIN="$debian_plugin" \
    /usr/bin/pvbatch "$script" "$volume" 5 2>/dev/null | sed -n 's/^RESULT //p' >>"$out/debian"
  (unset DISPLAY; GVE_PLUGIN="$own_plugin" "$prefix/bin/pvbatch" "$script" "$volume" 5 2>/dev/null) |
    sed -n 's/^RESULT //p' >>"$out/own"
done
/usr/bin/python3 - "$out/debian" "$out/own" "$runs" "$volume" <<'PY'
import json, statistics, sys
names = [("first_update_s", "filter first update"), ("operation_s", "one operation"),
         ("region_frame_s", "shaded region frame (2D TF)"), ("paraview_frame_s", "ParaView's shaded frame")]
rows = [[json.loads(l) for l in open(p) if l.strip()] for p in sys.argv[1:3]]
print("%d alternated runs each, %s" % (int(sys.argv[3]), sys.argv[4]))
print("| | Debian's ParaView (-O0, Xvfb + GLX) | Release, OSMesa, no X | ratio |")
print("|---|---|---|---|")
for key, label in names:
    a = statistics.median(r[key] for r in rows[0])
    b = statistics.median(r[key] for r in rows[1])
    unit = 1000.0 if a < 1 else 1.0
    fmt = "%.1f ms" if unit > 1 else "%.2f s"
    print("| %s | %s | %s | %.2fx |" % (label, fmt % (a * unit), fmt % (b * unit), b / a))
PY
