#!/usr/bin/env bash
# Starts a pvserver (optionally under mpiexec with N ranks) on a free
# localhost port, runs a pvpython client script against it, stops the server.
#   run_client_server.sh RANKS client.py [args...]
set -euo pipefail
ranks="$1"; shift
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
log=$(mktemp)
if [ "$ranks" -gt 1 ]; then
  mpiexec -n "$ranks" pvserver --server-port="$port" --force-offscreen-rendering >"$log" 2>&1 &
else
  pvserver --server-port="$port" --force-offscreen-rendering >"$log" 2>&1 &
fi
server=$!
trap 'kill $server 2>/dev/null || true; wait $server 2>/dev/null || true; rm -f "$log"' EXIT
for _ in $(seq 1 120); do
  grep -q "Accepting connection" "$log" && break
  sleep 0.5
done
grep -q "Accepting connection" "$log" || { cat "$log"; echo "pvserver did not start"; exit 1; }
GVE_SERVER_URL="cs://localhost:$port" GVE_SERVER_RANKS="$ranks" pvpython "$@"
