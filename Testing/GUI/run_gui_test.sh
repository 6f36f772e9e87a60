#!/usr/bin/env bash
# Runs a playback (ExploreInDock.xml unless another is named) in a real
# ParaView client under Xvfb, then reads what its check script (run by the
# playback in ParaView's Python shell) found.
#   run_gui_test.sh GUI_DIR [PLAYBACK.xml]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dir="$1"
playback="${2:-ExploreInDock.xml}"
cranium="${GVE_CRANIUM:-/usr/share/doc/invesalius-examples/examples/Cranium.inv3}"
# A missing input fails at once (the file dialog would wait for it until
# the test times out).
[ -f "$cranium" ] || { echo "missing $cranium: install the Debian package invesalius-examples"; exit 1; }
mkdir -p "$dir"
cp "$here/CheckNativeBehaviour.py" "$here/CheckSkullAlone.py" "$here/CheckEngineInner.py" \
  "$here/CheckRestoredSkull.py" "$here/UseSuggestedStart.py" "$dir/"
# A colleague's exploration, as the Python module's save_exploration writes
# it (enumerations by name), for the dock's Load Exploration.
cat > "$dir/colleague.json" <<'JSON'
{
  "format": "graph-volume-explorer-exploration",
  "version": 1,
  "volume": {"extent": [0, 255, 0, 255, 0, 107], "voxels": 7077888, "scalars": "HU"},
  "properties": {"NumberOfRegions": 7, "HeightScale": "Log", "NumberOfBins": [256, 256],
                 "SmoothingSigma": 1.0, "Scalars": null},
  "operations": ["restore 0"]
}
JSON
rm -f "$dir/exploration.json" "$dir/regions.seg.nrrd"
export GVE_GUI_DIR="$dir" GVE_GUI_CHECKS="$dir/checks.txt"
# As ParaView's own GUI tests: its "Are you sure?" prompts (Edit > Delete
# All) answer yes by themselves instead of waiting for a click.
export DASHBOARD_TEST_FROM_CTEST=1
rm -f "$GVE_GUI_CHECKS"
# The player expands $PARAVIEW_TEST_ROOT in events only: checks of a path
# the dock reports name the folder as @GUI_DIR@, filled in here.
sed "s|@GUI_DIR@|$dir|g" "$here/$playback" >"$dir/$playback"
# The playback's volumes: the Cranium's folder, or GVE_GUI_DATA_ROOT (the
# shared volumes, for the playbacks registered only where they are).
PARAVIEW_DATA_ROOT="${GVE_GUI_DATA_ROOT:-$(dirname "$cranium")}" "$here/../run_with_xvfb.sh" \
  paraview --dr --test-script="$dir/$playback" --test-directory="$dir" --exit
[ -f "$GVE_GUI_CHECKS" ] || { echo "CheckNativeBehaviour.py did not run"; exit 1; }
cat "$GVE_GUI_CHECKS"
grep -qx "ok" "$GVE_GUI_CHECKS"
