#!/usr/bin/env bash
# Shared set-up for scripts/test.sh and scripts/demo.sh: installs the missing
# Debian packages, then configures and builds Release into build/.
# Source it; it defines GVE_ROOT, GVE_BUILD and GVE_PLUGIN.
set -euo pipefail

GVE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
GVE_BUILD="${GVE_BUILD:-$GVE_ROOT/build}"
GVE_PLUGIN="$GVE_BUILD/lib/paraview-5.11/plugins/GraphVolumeExplorer/GraphVolumeExplorer.so"

gve_log() { printf '[gve] %s\n' "$*" >&2; }

gve_install_packages() {
  local wanted missing=()
  wanted=$(grep -v '^#' "$GVE_ROOT/scripts/debian-packages.txt" | tr -s ' \n' '\n' | sed '/^$/d')
  for p in $wanted; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    gve_log "Debian packages: all present"
    return
  fi
  gve_log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

gve_build() {
  local generator=()
  if [ ! -f "$GVE_BUILD/CMakeCache.txt" ]; then
    generator=(-G Ninja)
  fi
  gve_log "configuring and building Release in $GVE_BUILD"
  cmake -S "$GVE_ROOT" -B "$GVE_BUILD" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DBUILD_SHARED_LIBS=ON "$@" >"$GVE_BUILD.configure.log" 2>&1 ||
    { cat "$GVE_BUILD.configure.log"; return 1; }
  cmake --build "$GVE_BUILD" --parallel "$(nproc)"
}

# The .deb of scripts/package.sh makes every ParaView program load the
# installed plugin at start, before the one built here.
gve_warn_installed_package() {
  if dpkg-query -W -f='${Status}' graph-volume-explorer 2>/dev/null | grep -q "install ok installed"; then
    gve_log "warning: the graph-volume-explorer package is installed; ParaView loads its plugin" \
      "before this build's (sudo apt remove graph-volume-explorer)"
  fi
}

gve_setup() {
  gve_install_packages
  gve_warn_installed_package
  gve_build "$@"
}
