#!/usr/bin/env bash
# The robots' true routes of one fleet run on the warehouse map (docs/images/fleet-tasks.png):
# the end-to-end test fleet_tasks (two robots in lockstep, three transport tasks through traffic,
# the dispatcher and the whiteboard, the dispatcher killed and reloaded on the way), its trace
# kept and drawn by diddy-fleet-picture, each robot in a colour of its own.
#
#   bench/fleet/fleet-picture.sh [OUTPUT.png]     (default docs/images/fleet-tasks.png)
# From the build in $DIDDY_BUILD (default build/), with the benchmarks built.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${DIDDY_BUILD:-$root/build}
output=${1:-$root/docs/images/fleet-tasks.png}
[ -x "$build/bin/diddy-fleet-picture" ] ||
  { echo "fleet-picture: no $build/bin/diddy-fleet-picture: build the benchmarks first (cmake --build build)" >&2; exit 2; }
log=$(mktemp)
trap 'rm -f "$log"' EXIT
KEEP_WORK=1 ctest --test-dir "$build" -R '^e2e: fleet_tasks$' -V >"$log" 2>&1 ||
  { tail -30 "$log" >&2; echo "fleet-picture: the run failed (above)" >&2; exit 1; }
work=$(sed -n 's/.*kept \(\/.*diddy-e2e[^ ]*\).*/\1/p' "$log" | tail -1)
[ -n "$work" ] && [ -f "$work/world.csv" ] || { echo "fleet-picture: the run kept no trace (see $log)" >&2; exit 1; }
"$build/bin/diddy-fleet-picture" --map "$root/maps/warehouse.yaml" --trace "$work/world.csv" --output "$output"
rm -rf "$work"
