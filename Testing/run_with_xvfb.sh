#!/usr/bin/env bash
# Runs a command under its own Xvfb (Debian's ParaView needs X even
# offscreen). Now and then a ParaView process here fails to open its
# connection to a freshly started Xvfb ("bad X server connection", before
# any test code runs), or a pvserver on it reports that it cannot render
# (the view then says remote rendering is not available: seen three tries
# in a row on one server while the same test passed on the next servers);
# such a run, and only such a run, is tried again (3 tries) on a new server.
# Any other failure is the test's and is final.
#   run_with_xvfb.sh COMMAND [ARGS...]
set -uo pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
for try in 1 2 3; do
  xvfb-run -a -s "-screen 0 1280x1024x24" "$@" 2>&1 | tee "$log"
  status=${PIPESTATUS[0]}
  if [ "$status" -eq 0 ] ||
    ! grep -q "bad X server connection\|remote rendering which, however, is not available" "$log"; then
    exit "$status"
  fi
  echo "--- try $try failed on its X server (not the test): trying again on a new one ---"
  sleep 1
done
exit "$status"
