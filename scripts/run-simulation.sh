#!/usr/bin/env bash
# The README's run command: installs what is missing, builds, and starts the simulated robot:
# diddy-dbwriter on the whiteboard (./diddy-whiteboard.db) and a host with every component,
# configured by config/simulation.toml. Ctrl-C stops both cleanly.
# Extra arguments go to diddy-host (e.g. --log-level debug).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}

"$root/scripts/build.sh"

# LCM needs a multicast route, even on one machine. A machine with no network has none:
# then route multicast over loopback (nothing leaves the machine; ttl=0 keeps it so anyway).
if ! ip route get 239.255.76.67 >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "run-simulation: no multicast route; adding one on lo (ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo)"
    ip link set lo multicast on
    ip route add 224.0.0.0/4 dev lo
  else
    echo "run-simulation: no multicast route; as root run: ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo" >&2
    exit 1
  fi
fi

cd "$root"
# The whiteboard: diddy-dbwriter is its one writer; the pathfinder reads it (config/simulation.toml).
"$build/bin/diddy-dbwriter" --database "$root/diddy-whiteboard.db" &
dbwriter=$!
trap 'kill -TERM $dbwriter 2>/dev/null; wait $dbwriter 2>/dev/null || true' EXIT
sleep 0.5
kill -0 "$dbwriter" 2>/dev/null || { echo "run-simulation: diddy-dbwriter did not start (its message is above)" >&2; exit 1; }

shopt -s nullglob
load=()
for component in "$build"/components/*.so; do load+=(--load "$component"); done
"$build/bin/diddy-host" --config "$root/config/simulation.toml" "${load[@]}" "$@" &
host=$!
# Ctrl-C reaches the whole process group; a SIGINT or SIGTERM to this script alone is passed on.
trap 'kill -TERM $host 2>/dev/null' INT TERM
status=0
wait "$host" || status=$?
if kill -0 "$host" 2>/dev/null; then  # the wait was cut short by a signal: let the host finish
  status=0
  wait "$host" || status=$?
fi
exit "$status"
