#!/usr/bin/env bash
# The README's run command: installs what is missing, builds, and starts the simulated robot:
# diddy-dbwriter on the whiteboard and a host with every component in build/components/,
# configured by config/simulation.toml. Ctrl-C (or SIGINT or SIGTERM to this script) stops
# both cleanly. Extra arguments go to diddy-host (e.g. --log-level debug).
#
#   DIDDY_WHITEBOARD=FILE       the whiteboard (default ./diddy-whiteboard.db in the repository)
#   DIDDY_KEEP_SECONDS=S        keep the last S seconds of measurements (default 600; 0 keeps all)
#   DIDDY_BUILD_DIR=DIR         the build (default build/)
set -euo pipefail

# A script started in the background (`... &`) inherits SIGINT ignored, and bash cannot trap
# a signal that was ignored when it started: start again with SIGINT and SIGTERM at their
# defaults, so that `kill -INT` reaches the trap below however the script was started.
if [ -z "${DIDDY_SIGNALS_RESET:-}" ]; then
  export DIDDY_SIGNALS_RESET=1
  exec env --default-signal=INT,TERM "$0" "$@"
fi

root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}
whiteboard=${DIDDY_WHITEBOARD:-$root/diddy-whiteboard.db}
keep_seconds=${DIDDY_KEEP_SECONDS:-600}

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
config="$root/config/simulation.toml"
work=$(mktemp -d "${TMPDIR:-/tmp}/diddy-simulation.XXXXXX")
if [ -n "${DIDDY_WHITEBOARD:-}" ]; then
  # The pathfinder reads the whiteboard the writer writes: the config, with that database.
  sed "s|^database = .*|database = \"$whiteboard\"|" "$config" >"$work/simulation.toml"
  config="$work/simulation.toml"
fi
if [ "$keep_seconds" -gt 0 ]; then
  echo "run-simulation: the whiteboard $whiteboard keeps the last $keep_seconds s of measurements" \
       "(DIDDY_KEEP_SECONDS=0 keeps them all)"
fi
# The whiteboard: diddy-dbwriter is its one writer; the pathfinder reads it (config/simulation.toml).
"$build/bin/diddy-dbwriter" --database "$whiteboard" --keep-seconds "$keep_seconds" &
dbwriter=$!
host=""
stop_all() {
  [ -n "$host" ] && kill -TERM "$host" 2>/dev/null && wait "$host" 2>/dev/null
  kill -TERM "$dbwriter" 2>/dev/null
  wait "$dbwriter" 2>/dev/null || true
  rm -rf "$work"
}
trap stop_all EXIT
sleep 0.5
kill -0 "$dbwriter" 2>/dev/null || { echo "run-simulation: diddy-dbwriter did not start (its message is above)" >&2; exit 1; }

shopt -s nullglob
load=()
for component in "$build"/components/*.so; do load+=(--load "$component"); done
"$build/bin/diddy-host" --config "$config" \
  --component-dir "$build/components" "${load[@]}" "$@" &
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
