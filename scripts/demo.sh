#!/usr/bin/env bash
# The main job: explore a real CT with Graph Volume Explorer.
#   scripts/demo.sh                 # the Cranium CT from Debian's invesalius-examples
#   scripts/demo.sh VOLUME          # any .inv3, .vti, .nrrd/.nhdr, .mha/.mhd file or DICOM folder
#   scripts/demo.sh --batch [VOLUME]  # offscreen: pictures, CSV and timings in demo-output/
# With a display (and no --batch) it opens the ParaView GUI with the plugin
# loaded, the filter applied and the Histogram Explorer dock ready.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

batch=0
volume=""
for arg in "$@"; do
  case "$arg" in
    --batch) batch=1 ;;
    -h|--help) sed -n '2,8p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) volume="$arg" ;;
  esac
done
gve_setup
volume="${volume:-/usr/share/doc/invesalius-examples/examples/Cranium.inv3}"
[ -e "$volume" ] || { echo "demo: no such volume: $volume" >&2; exit 1; }
volume="$(cd "$(dirname "$volume")" && pwd)/$(basename "$volume")"

launch="$GVE_ROOT/scripts/gve-launch"
if [ "$batch" -eq 0 ] && [ -n "${DISPLAY:-}" ] && xdpyinfo >/dev/null 2>&1; then
  gve_log "opening ParaView on $volume"
  GVE_DEMO_VOLUME="$volume" exec "$launch" paraview --script="$GVE_ROOT/scripts/demo_gui.py"
fi
out="${GVE_DEMO_OUTPUT:-$PWD/demo-output}"
gve_log "no display (or --batch): rendering offscreen into $out"
exec xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$launch" pvbatch --force-offscreen-rendering "$GVE_ROOT/scripts/demo_batch.py" "$volume" "$out"
