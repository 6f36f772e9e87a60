#!/usr/bin/env bash
# Starts a pvserver (optionally under mpiexec with N ranks) on a free
# localhost port, runs a pvpython client script against it, stops the server.
#   run_client_server.sh RANKS client.py [args...]
# Under Xvfb a server rank now and then fails to open its X connection
# ("bad X server connection", or the view then reports remote rendering as
# unavailable); such a run is tried again (3 tries). So is a client that
# has not returned after GVE_CLIENT_TIMEOUT seconds (240; seen once under
# ctest -j2: the script printed that its checks passed, then did not return):
# a real hang fails every try. The server is stopped with a bounded wait.
set -euo pipefail
ranks="$1"; shift
client_timeout="${GVE_CLIENT_TIMEOUT:-240}"

stop_server() {
  kill "$1" 2>/dev/null || true
  for _ in $(seq 1 30); do
    kill -0 "$1" 2>/dev/null || break
    sleep 0.5
  done
  if kill -0 "$1" 2>/dev/null; then
    echo "pvserver did not stop within 15 s of SIGTERM: killed"
    kill -9 "$1" 2>/dev/null || true
  fi
  wait "$1" 2>/dev/null || true
}

run_once() {
  local port log server status=0
  port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  log="$1"
  if [ "$ranks" -gt 1 ]; then
    mpiexec -n "$ranks" pvserver --server-port="$port" --force-offscreen-rendering >"$log" 2>&1 &
  else
    pvserver --server-port="$port" --force-offscreen-rendering >"$log" 2>&1 &
  fi
  server=$!
  for _ in $(seq 1 120); do
    grep -q "Accepting connection" "$log" && break
    sleep 0.5
  done
  if ! grep -q "Accepting connection" "$log"; then
    stop_server "$server"
    cat "$log"
    echo "pvserver did not start"
    return 1
  fi
  GVE_SERVER_URL="cs://localhost:$port" GVE_SERVER_RANKS="$ranks" \
    timeout --kill-after=10 "$client_timeout" pvpython "${args[@]}" || status=$?
  if [ "$status" -eq 124 ] || [ "$status" -eq 137 ]; then
    echo "the client did not return within $client_timeout s"
  fi
  stop_server "$server"
  if [ "$status" -ne 0 ] || [ -n "${GVE_SHOW_SERVER_LOG:-}" ]; then
    echo "--- pvserver output ---"
    cat "$log"
  fi
  return "$status"
}

args=("$@")
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for try in 1 2 3; do
  status=0
  run_once "$log" || status=$?
  if [ "$status" -eq 0 ]; then
    exit 0
  fi
  if [ "$status" -eq 124 ] || [ "$status" -eq 137 ]; then
    echo "--- try $try: the client hung (no answer within $client_timeout s) ---"
    continue
  fi
  if ! grep -q "bad X server connection\|remote rendering which, however, is not available" "$log"; then
    exit "$status"
  fi
  echo "--- try $try failed on the X display, not the test: trying again ---"
done
exit "$status"
