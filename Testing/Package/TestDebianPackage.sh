#!/usr/bin/env bash
# The .deb of scripts/package.sh, installed and removed with dpkg in a scratch
# root (the machine is not touched): its files, its exact ParaView dependency,
# and that Debian's own paraview, pvpython, pvbatch and pvserver programs,
# copied into the scratch root's /usr/bin and started with no environment but
# HOME, PATH and the X display (DISPLAY, XAUTHORITY), load the plugin from the package, find it by name
# and run the filter; then `dpkg -r` leaves no file behind.
# ParaView finds the package's plugin list through "<program folder>/
# paraview.conf", so a copied program in <root>/usr/bin reads the scratch
# root's files exactly as /usr/bin/paraview reads the installed ones.
#   TestDebianPackage.sh BUILD_DIR      (run under Xvfb: DISPLAY is passed on)
set -euo pipefail
build="$1"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="$(cd "$here/../.." && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/gve-package-test.XXXXXX")"
server=""
gui=""
cleanup() {
  [ -z "$server" ] || kill -KILL "$server" 2>/dev/null || true
  [ -z "$gui" ] || kill -KILL "$gui" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAILED: $*"; exit 1; }
# ParaView's logger catches SIGTERM to print a stack trace and now and then
# hangs there under load (seen: a paraview asleep for minutes after it):
# a process that has not ended 5 s after SIGTERM gets SIGKILL.
stop() {
  kill "$1" 2>/dev/null || return 0
  for _ in $(seq 1 10); do
    kill -0 "$1" 2>/dev/null || break
    sleep 0.5
  done
  kill -KILL "$1" 2>/dev/null || true
  wait "$1" 2>/dev/null || true
}

GVE_BUILD="$build" "$src/scripts/package.sh" --no-build "$work" >"$work/package.log" 2>&1 ||
  { cat "$work/package.log"; fail "scripts/package.sh"; }
deb="$(tail -n 1 "$work/package.log")"
[ -f "$deb" ] || fail "no package written ($deb)"
echo "package: $deb"

# 1. What it holds and what it depends on.
multiarch="$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || gcc -print-multiarch)"
plugins="usr/lib/$multiarch/paraview-5.11/plugins"
dpkg-deb -c "$deb" | awk '$1 !~ /^d/ {print $NF}' | sed 's|^\./||' | sort >"$work/files"
cat >"$work/expected" <<EOF
$plugins/GraphVolumeExplorer.plugins.xml
$plugins/GraphVolumeExplorer/GraphVolumeExplorer.so
usr/bin/paraview.conf
usr/share/doc/graph-volume-explorer/README.md
usr/share/doc/graph-volume-explorer/copyright
EOF
sort -o "$work/expected" "$work/expected"
diff -u "$work/expected" "$work/files" || fail "the package's files differ from the expected list"
depends="$(dpkg-deb -f "$deb" Depends)"
for p in paraview python3-paraview; do
  want="$p (= $(dpkg-query -W -f='${Version}' "$p"))"
  case "$depends" in
    *"$want"*) ;;
    *) fail "Depends ($depends) lacks $want" ;;
  esac
done

# 2. Installed by dpkg into a scratch root (no maintainer scripts run; the
# ParaView it depends on is the machine's, hence --force-depends).
root="$work/root"
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates"
touch "$root/var/lib/dpkg/status" "$root/var/lib/dpkg/available"
dpkg --root="$root" --force-not-root --force-depends --log=/dev/null -i "$deb" >"$work/dpkg.log" 2>&1 ||
  { cat "$work/dpkg.log"; fail "dpkg -i"; }
[ -f "$root/$plugins/GraphVolumeExplorer/GraphVolumeExplorer.so" ] || fail "dpkg did not install the plugin"

bin="$root/usr/bin"
cp /usr/bin/pvpython3.11 "$bin/pvpython"
cp /usr/bin/pvbatch3.11 "$bin/pvbatch"
cp /usr/bin/pvserver "$bin/pvserver"
cp /usr/bin/paraview "$bin/paraview"
mkdir -p "$work/home"
# A program that hangs fails the test with its log instead of stalling it.
clean=(timeout 180 env -i "HOME=$work/home" "PATH=/usr/bin:/bin" "DISPLAY=${DISPLAY:-}" "XAUTHORITY=${XAUTHORITY:-}"
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
pdir="$root/$plugins/GraphVolumeExplorer"
check="$here/check_installed.py"
expect_ok() { # expect_ok WHAT OUTPUT_FILE
  grep -q "^ok " "$2" || { cat "$2"; fail "$1"; }
  grep "^ok " "$2"
}

(cd "$work" && "${clean[@]}" "$bin/pvpython" "$check" builtin "$pdir") >"$work/pvpython.log" 2>&1 || true
expect_ok "pvpython" "$work/pvpython.log"
(cd "$work" && "${clean[@]}" "$bin/pvbatch" "$check" builtin "$pdir") >"$work/pvbatch.log" 2>&1 || true
expect_ok "pvbatch" "$work/pvbatch.log"

port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
(cd "$work" && exec "${clean[@]:2}" "$bin/pvserver" --server-port="$port") >"$work/pvserver.log" 2>&1 &
server=$!
for _ in $(seq 1 120); do
  grep -q "Accepting connection" "$work/pvserver.log" && break
  sleep 0.5
done
grep -q "Accepting connection" "$work/pvserver.log" || { cat "$work/pvserver.log"; fail "pvserver did not start"; }
(cd "$work" && "${clean[@]}" "$bin/pvpython" "$check" client "$pdir" "localhost:$port") \
  >"$work/client.log" 2>&1 || true
expect_ok "pvpython against pvserver" "$work/client.log"
stop "$server"
server=""

# The GUI's --script does not pass arguments: a wrapper sets them.
result="$work/gui-result.txt"
# It ends the GUI once the result is written (nothing of the session is
# worth saving).
printf 'import os, sys\nsys.argv = ["check_installed.py", "gui", %s, %s]\nexec(open(%s).read())\nos._exit(0)\n' \
  "'$pdir'" "'$result'" "'$check'" >"$work/gui.py"
(cd "$work" && exec "${clean[@]:2}" "$bin/paraview" --script="$work/gui.py") >"$work/paraview.log" 2>&1 &
gui=$!
for _ in $(seq 1 240); do
  [ -f "$result" ] && break
  kill -0 "$gui" 2>/dev/null || break
  sleep 0.5
done
stop "$gui"
gui=""
[ -f "$result" ] || { cat "$work/paraview.log"; fail "paraview wrote no result"; }
expect_ok "paraview" "$result"

# 3. Removed: nothing of the package is left.
rm -f "$bin/pvpython" "$bin/pvbatch" "$bin/pvserver" "$bin/paraview"
dpkg --root="$root" --force-not-root --log=/dev/null -r graph-volume-explorer >"$work/dpkg.log" 2>&1 ||
  { cat "$work/dpkg.log"; fail "dpkg -r"; }
left="$(find "$root/usr" -type f 2>/dev/null || true)"
[ -z "$left" ] || fail "dpkg -r left: $left"
echo "removed: no file left"
