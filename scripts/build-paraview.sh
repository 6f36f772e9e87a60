#!/usr/bin/env bash
# Builds ParaView 5.11 from Debian's source package for headless nodes:
# Release, no Qt and no X (offscreen rendering through OSMesa), Python and
# MPI, the RENDERING edition (what the plugin, its Python module and its
# tests use: image readers, volume rendering, RemotingViews), ccache.
#
#   scripts/build-paraview.sh [PREFIX]     build and install into PREFIX
#   scripts/build-paraview.sh --print-prefix
#   scripts/build-paraview.sh --rebuild [PREFIX]   from an empty build tree
#
# PREFIX defaults to $GVE_PARAVIEW_PREFIX or /opt/gve/paraview-5.11-osmesa.
# Source, build tree, ccache and logs live in $GVE_PARAVIEW_WORK (default
# /var/tmp/gve-paraview-5.11), outside the checkout. Re-running resumes: a
# stage that finished is skipped, and ninja continues an interrupted build
# (about 15,000 steps: 2.5 hours here on 2 cores, a second build from
# ccache under 5 minutes; run it under nohup and stop
# it with Ctrl+C or kill when the cores are needed). Prints the time each
# stage took. The Debian packages it needs are listed in
# scripts/paraview-build-packages.txt.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
prefix="${GVE_PARAVIEW_PREFIX:-/opt/gve/paraview-5.11-osmesa}"
if [ "${1:-}" = "--print-prefix" ]; then
  echo "$prefix"
  exit 0
fi
rebuild=0
if [ "${1:-}" = "--rebuild" ]; then
  # Configure and build from an empty build tree, keeping the source and
  # ccache's cache: what a second build costs (ccache's second run).
  rebuild=1
  shift
fi
if [ $# -gt 0 ]; then
  prefix="$1"
fi
work="${GVE_PARAVIEW_WORK:-/var/tmp/gve-paraview-5.11}"
mkdir -p "$work"
log="$work/build.log"
timings="$work/timings.txt"
say() { printf '[build-paraview] %s\n' "$*" | tee -a "$log" >&2; }
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"

# stage NAME COMMAND...: runs unless NAME finished before (a stamp file),
# and records how long it took.
stage() {
  local name="$1"
  shift
  if [ -f "$work/$name.done" ]; then
    say "$name: done before ($(cat "$work/$name.done"))"
    return
  fi
  say "$name: starting"
  local start=$SECONDS
  "$@" >>"$log" 2>&1 || {
    say "$name: failed after $((SECONDS - start)) s (see $log)"
    exit 1
  }
  local took=$((SECONDS - start))
  echo "${took} s on $(date -u +%Y-%m-%dT%H:%M:%SZ)" >"$work/$name.done"
  printf '%-10s %6d s\n' "$name" "$took" >>"$timings"
  say "$name: $took s"
}

packages() {
  local wanted missing=()
  wanted=$(grep -v '^#' "$root/scripts/paraview-build-packages.txt" | tr -s ' \n' '\n' | sed '/^$/d')
  for p in $wanted; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

source_package() {
  # Debian's source archive for bookworm (Debian's patches are applied on
  # unpacking): a deb-src entry beside the existing deb one.
  local list=/etc/apt/sources.list.d/gve-bookworm-src.sources
  if ! grep -rqs "deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/; then
    printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' |
      $sudo tee "$list" >/dev/null
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  fi
  mkdir -p "$work/src"
  (cd "$work/src" && apt-get source -qq paraview=5.11.0+dfsg-1)
}

source_dir() {
  find "$work/src" -maxdepth 1 -type d -name 'paraview-5.11.0*' | head -n 1
}

# The configuration. The RENDERING edition leaves out three modules the
# plugin's users and tests need (all of the CANONICAL edition): ParaView's
# NRRD and MetaImage reader proxies (ParaView::VTKExtensionsIOImage: without
# it OpenDataFile finds no reader for .nhdr/.mha), the animation scene and
# time keeper of time series (ParaView::RemotingAnimation: without it
# GetAnimationScene() is None) and VTK::FiltersVerdict.
configure_options=(
  -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_INSTALL_PREFIX="$prefix"
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
  -DPython3_EXECUTABLE=/usr/bin/python3
  -DPARAVIEW_BUILD_EDITION=RENDERING
  -DVTK_MODULE_ENABLE_ParaView_VTKExtensionsIOImage=YES
  -DVTK_MODULE_ENABLE_ParaView_RemotingAnimation=YES
  -DVTK_MODULE_ENABLE_VTK_FiltersVerdict=YES
  -DPARAVIEW_USE_QT=OFF -DPARAVIEW_USE_PYTHON=ON -DPARAVIEW_USE_MPI=ON
  -DVTK_USE_X=OFF -DVTK_OPENGL_HAS_OSMESA=ON -DVTK_DEFAULT_RENDER_WINDOW_OFFSCREEN=ON
  -DPARAVIEW_ENABLE_WEB=OFF -DPARAVIEW_BUILD_TESTING=OFF -DPARAVIEW_ENABLE_CATALYST=OFF
  -DVTK_SMP_IMPLEMENTATION_TYPE=STDThread
  -DVTK_MODULE_USE_EXTERNAL_VTK_expat=OFF
)

configure() {
  local src
  src="$(source_dir)"
  [ -n "$src" ] || { echo "no ParaView source in $work/src"; return 1; }
  export CCACHE_DIR="$work/ccache"
  cmake -S "$src" -B "$work/build" -G Ninja "${configure_options[@]}"
  printf '%s\n' "${configure_options[@]}" >"$work/configure.options"
}

build() {
  export CCACHE_DIR="$work/ccache"
  nice -n 10 ninja -C "$work/build" -j "$(nproc)"
}

install_tree() {
  $sudo ninja -C "$work/build" install
}

say "prefix $prefix, work folder $work"
if [ "$rebuild" -eq 1 ]; then
  say "rebuild: removing the build tree (the source and ccache stay)"
  rm -rf "$work/build" "$work/configure.done" "$work/build.done" "$work/install.done"
fi
# Always checked (cheap): the list may have grown since the last run.
packages >>"$log" 2>&1 || { say "packages: apt-get failed (see $log)"; exit 1; }
stage source source_package
# Options changed since the last configure (a newer checkout): configure
# again, then build (incrementally, ccache behind it) and install again.
if [ -f "$work/configure.done" ] &&
  ! printf '%s\n' "${configure_options[@]}" | cmp -s - "$work/configure.options"; then
  say "configure: the options changed, configuring, building and installing again"
  rm -f "$work/configure.done" "$work/build.done" "$work/install.done"
fi
stage configure configure
stage build build
stage install install_tree
say "stage timings (also in $timings):"
cat "$timings" >&2
