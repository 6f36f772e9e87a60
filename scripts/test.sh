#!/usr/bin/env bash
# Runs every test: installs what is missing, builds Release, then CTest
# (core unit tests, pvpython/pvbatch tests, MPI and client-server tests, GUI
# tests under Xvfb). Extra arguments go to ctest, e.g. scripts/test.sh -R core
#
#   scripts/test.sh --paraview PREFIX [ctest args]
# builds the plugin against the ParaView installed in PREFIX (e.g. the
# headless one of scripts/build-paraview.sh) in build-paraview-<name of
# PREFIX>/, without the Qt dock, and runs every test that does not need the
# GUI with no X server: DISPLAY is unset, no test is wrapped in Xvfb, and the
# run fails if an Xvfb process appears while it lasts.
set -euo pipefail
paraview_prefix=""
if [ "${1:-}" = "--paraview" ]; then
  [ $# -ge 2 ] || { echo "usage: scripts/test.sh --paraview PREFIX [ctest args]" >&2; exit 2; }
  paraview_prefix="$(cd "$2" && pwd)"
  shift 2
  [ -f "$paraview_prefix/lib/cmake/paraview-5.11/paraview-config.cmake" ] ||
    { echo "no ParaView 5.11 in $paraview_prefix (lib/cmake/paraview-5.11 missing)" >&2; exit 1; }
  GVE_BUILD="${GVE_BUILD:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build-paraview-$(basename "$paraview_prefix")}"
fi
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

if [ -z "$paraview_prefix" ]; then
  gve_setup
  cd "$GVE_BUILD"
  ctest --output-on-failure --timeout 600 "$@"
  exit
fi

export PATH="$paraview_prefix/bin:$PATH"
unset DISPLAY XAUTHORITY
gve_install_packages
gve_build -DParaView_DIR="$paraview_prefix/lib/cmake/paraview-5.11" \
  -DGVE_BUILD_WIDGETS=OFF -DGVE_TEST_XVFB=OFF
cd "$GVE_BUILD"
if ctest -N -V | grep -q "xvfb"; then
  echo "a test would run under Xvfb against $paraview_prefix" >&2
  exit 1
fi
# Any Xvfb that starts while the tests run (none should) fails the run.
before="$(pgrep -x Xvfb | sort || true)"
seen="$(mktemp)"
trap 'rm -f "$seen"' EXIT
(
  while true; do
    comm -13 <(echo "$before") <(pgrep -x Xvfb | sort || true) >>"$seen"
    sleep 1
  done
) &
watcher=$!
status=0
ctest --output-on-failure --timeout 600 "$@" || status=$?
kill "$watcher" 2>/dev/null || true
wait "$watcher" 2>/dev/null || true
if [ -s "$seen" ]; then
  gve_log "an Xvfb process ran during the tests against $paraview_prefix: $(sort -u "$seen" | paste -sd' ')"
  status=1
else
  gve_log "no Xvfb process ran during the tests against $paraview_prefix"
fi
exit "$status"
