#!/usr/bin/env bash
# Runs ExploreInDock.xml in a real ParaView client under Xvfb, then reads what
# CheckNativeBehaviour.py (run by the playback) found.
#   run_gui_test.sh GUI_DIR
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dir="$1"
cranium="${GVE_CRANIUM:-/usr/share/doc/invesalius-examples/examples/Cranium.inv3}"
# A missing input fails at once (the file dialog would wait for it until
# the test times out).
[ -f "$cranium" ] || { echo "missing $cranium: install the Debian package invesalius-examples"; exit 1; }
mkdir -p "$dir"
cp "$here/CheckNativeBehaviour.py" "$dir/"
export GVE_GUI_DIR="$dir" GVE_GUI_CHECKS="$dir/checks.txt"
rm -f "$GVE_GUI_CHECKS"
PARAVIEW_DATA_ROOT="$(dirname "$cranium")" "$here/../run_with_xvfb.sh" \
  paraview --dr --test-script="$here/ExploreInDock.xml" --test-directory="$dir" --exit
[ -f "$GVE_GUI_CHECKS" ] || { echo "CheckNativeBehaviour.py did not run"; exit 1; }
cat "$GVE_GUI_CHECKS"
grep -qx "ok" "$GVE_GUI_CHECKS"
