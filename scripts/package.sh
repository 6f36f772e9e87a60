#!/usr/bin/env bash
# Builds a Debian package of the plugin for the ParaView it is built against
# (Debian 12's paraview 5.11), so that a stock paraview, pvpython, pvbatch and
# pvserver load it with no environment variables:
#
#   scripts/package.sh [--no-build] [OUT_DIR]   (default OUT_DIR: the build folder)
#   sudo apt install ./graph-volume-explorer_*.deb
#
# It builds Release into build/ as scripts/test.sh does (GVE_BUILD picks
# another folder; --no-build packages that folder as it is), installs into a staging folder and assembles the .deb with
# dpkg-deb. The package holds:
#   /usr/lib/<multiarch>/paraview-5.11/plugins/GraphVolumeExplorer/GraphVolumeExplorer.so
#     where Debian's own plugins live, so LoadDistributedPlugin finds it by
#     name; its Python module (graph_volume_explorer) is inside the plugin;
#   .../plugins/GraphVolumeExplorer.plugins.xml, the plugin marked auto_load;
#   /usr/bin/paraview.conf, the one file ParaView 5.11 reads without an
#     environment variable to find plugin lists: every ParaView program reads
#     "<its folder>/paraview.conf" and loads the lists it names. Debian's
#     paraview package does not ship one (debian/not-installed), so there is
#     no conflict; it names only this plugin's list, so Debian's plugins stay
#     as they are.
# Depends on the exact paraview and python3-paraview versions it was built
# against (the plugin links ParaView's libraries, which change ABI between
# Debian rebuilds), plus what dpkg-shlibdeps finds.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

build=1
if [ "${1:-}" = "--no-build" ]; then
  build=0
  shift
fi
out="${1:-$GVE_BUILD}"
if [ "$build" -eq 1 ]; then
  gve_setup
fi
[ -f "$GVE_PLUGIN" ] || { gve_log "no plugin built in $GVE_BUILD"; exit 1; }
mkdir -p "$out"
out="$(cd "$out" && pwd)"

package=graph-volume-explorer
multiarch="$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || gcc -print-multiarch)"
arch="$(dpkg --print-architecture)"
project_version="$(sed -n 's/^project(GraphVolumeExplorer VERSION \([0-9.]*\).*/\1/p' "$GVE_ROOT/CMakeLists.txt")"
pv_version="$(dpkg-query -W -f='${Version}' paraview)"
pypv_version="$(dpkg-query -W -f='${Version}' python3-paraview)"
pv_series="$(dpkg-query -W -f='${Version}' paraview | sed 's/^\([0-9]*\.[0-9]*\).*/\1/')"
# A package version that sorts after earlier builds of the same checkout.
revision="$(git -C "$GVE_ROOT" rev-list --count HEAD 2>/dev/null || echo 0)"
version="${project_version}+git${revision}-1"

work="$(mktemp -d "${TMPDIR:-/tmp}/gve-package.XXXXXX")"
trap 'rm -rf "$work"' EXIT
stage="$work/stage"
root="$work/root"

gve_log "installing the build into a staging folder"
DESTDIR="$stage" cmake --install "$GVE_BUILD" --prefix /usr >"$work/install.log" 2>&1 ||
  { cat "$work/install.log"; exit 1; }
built="$(find "$stage" -path "*/paraview-$pv_series/plugins/GraphVolumeExplorer/GraphVolumeExplorer.so" | head -n 1)"
[ -n "$built" ] || { gve_log "the install has no GraphVolumeExplorer.so"; exit 1; }

plugins="usr/lib/$multiarch/paraview-$pv_series/plugins"
mkdir -p "$root/$plugins/GraphVolumeExplorer" "$root/usr/bin" "$root/DEBIAN" \
  "$root/usr/share/doc/$package"
install -m 0644 "$built" "$root/$plugins/GraphVolumeExplorer/GraphVolumeExplorer.so"
# The plugin's modules are static libraries linked into it: it needs only
# ParaView's own libraries, found through its RPATH ($ORIGIN/../../..).
strip --strip-unneeded "$root/$plugins/GraphVolumeExplorer/GraphVolumeExplorer.so"
# By name, as Debian's own list: ParaView looks for <name>/<name>.so beside
# the list. (A relative filename= is refused when the list's path holds
# "..", as paraview.conf's relative lines make it.)
cat >"$root/$plugins/GraphVolumeExplorer.plugins.xml" <<EOF
<?xml version="1.0"?>
<Plugins>
  <Plugin name="GraphVolumeExplorer" auto_load="1"/>
</Plugins>
EOF
# Relative to the program's folder, as ParaView's own paraview.conf is.
echo "../lib/$multiarch/paraview-$pv_series/plugins/GraphVolumeExplorer.plugins.xml" \
  >"$root/usr/bin/paraview.conf"
install -m 0644 "$GVE_ROOT/README.md" "$root/usr/share/doc/$package/README.md"
cat >"$root/usr/share/doc/$package/copyright" <<EOF
Graph Volume Explorer, a ParaView plugin.
Source: the Graph Volume Explorer repository (built from commit
$(git -C "$GVE_ROOT" rev-parse HEAD 2>/dev/null || echo unknown)).
EOF
chmod 0644 "$root/usr/bin/paraview.conf" "$root/$plugins/GraphVolumeExplorer.plugins.xml" \
  "$root/usr/share/doc/$package/copyright"

# Shared-library dependencies other than ParaView's (libc, libstdc++, ...).
shlibs=""
if command -v dpkg-shlibdeps >/dev/null; then
  mkdir -p "$work/shlibs/debian"
  printf 'Source: %s\n\nPackage: %s\nArchitecture: any\n' "$package" "$package" \
    >"$work/shlibs/debian/control"
  shlibs="$(cd "$work/shlibs" && dpkg-shlibdeps -O --ignore-missing-info \
    -l"$root/$plugins/GraphVolumeExplorer" \
    "$root/$plugins/GraphVolumeExplorer/GraphVolumeExplorer.so" 2>"$work/shlibdeps.log" |
    sed -n 's/^shlibs:Depends=//p' | tr ',' '\n' | sed 's/^ *//' |
    grep -v -e '^paraview' -e '^python3-paraview' -e '^$' | paste -sd, | sed 's/,/, /g')" || shlibs=""
fi
depends="paraview (= $pv_version), python3-paraview (= $pypv_version)"
[ -z "$shlibs" ] || depends="$depends, $shlibs"

size_kb="$(du -sk --exclude=DEBIAN "$root" | cut -f1)"
cat >"$root/DEBIAN/control" <<EOF
Package: $package
Version: $version
Architecture: $arch
Maintainer: Graph Volume Explorer maintainers <graph-volume-explorer@localhost>
Installed-Size: $size_kb
Depends: $depends
Section: science
Priority: optional
Description: ParaView plugin: explore a volume through its 2D histogram
 Graph Volume Explorer cuts the value x gradient-magnitude histogram of a
 volume into one cell per peak, joins the cells into a hierarchy and lets
 you split, join and delete regions with the same colours in the histogram
 and in the volume rendering. Loaded automatically by paraview, pvpython,
 pvbatch and pvserver; its Python module is graph_volume_explorer.
EOF
(cd "$root" && find usr -type f -exec md5sum {} + | sort -k 2) >"$root/DEBIAN/md5sums"

deb="$out/${package}_${version}_${arch}.deb"
dpkg-deb --root-owner-group --build "$root" "$deb.tmp" >/dev/null
mv -f "$deb.tmp" "$deb"
gve_log "wrote $deb (depends: $depends)"
echo "$deb"
