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

root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/run-lib.sh"
with_default_signals "$@"  # SIGINT reaches the trap below also when started with `&`
build=${DIDDY_BUILD_DIR:-$root/build}
whiteboard=${DIDDY_WHITEBOARD:-$root/diddy-whiteboard.db}
keep_seconds=${DIDDY_KEEP_SECONDS:-600}

"$root/scripts/build.sh"

ensure_multicast_route run-simulation

cd "$root"
config="$root/config/simulation.toml"
work=$(mktemp -d "${TMPDIR:-/tmp}/diddy-simulation.XXXXXX")
if [ -n "${DIDDY_WHITEBOARD:-}" ]; then
  # The pathfinder reads the whiteboard the writer writes: the config, with that database.
  sed "s|^database = .*|database = \"$whiteboard\"|" "$config" >"$work/simulation.toml"
  config="$work/simulation.toml"
fi
shopt -s nullglob
load=()
for component in "$build"/components/*.so; do load+=(--load "$component"); done
# The whiteboard: diddy-dbwriter is its one writer; the pathfinder reads it (config/simulation.toml).
run_host_with_dbwriter run-simulation "$config" "$whiteboard" "$keep_seconds" \
  --component-dir "$build/components" "${load[@]}" "$@"
