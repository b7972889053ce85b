#!/usr/bin/env bash
# The traffic scenarios of docs/traffic.md in the real simulator, in lockstep (the e2e tests
# tests/e2e/fleet_{head_on,swap,same_goal,crossing,idle_in_way,failed_in_way}.sh, each a world
# of two robots on the warehouse's lanes): for each, whether it passed, the longest any robot
# waited at a stop line (robot seconds; the issue's goal: no robot held more than 10 s) and the
# wall time. The holds come from the seeded lockstep runs, the same on every machine.
#
#   bench/fleet/traffic-scenarios.sh        (after a build: the tests run from build/)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${DIDDY_BUILD:-$root/build}
[ -f "$build/CTestTestfile.cmake" ] || { echo "traffic-scenarios: no tests in $build: build first (cmake --build build)" >&2; exit 2; }
printf '| scenario | result | longest hold, robot s | wall s |\n|---|---|---|---|\n'
for scenario in head_on swap same_goal crossing idle_in_way failed_in_way; do
  log=$(mktemp)
  start=$(date +%s.%N)
  result=passed
  ctest --test-dir "$build" -R "^e2e: fleet_${scenario}\$" -V >"$log" 2>&1 || result=FAILED
  wall=$(python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
  hold=$(grep -o "the longest hold: [0-9.]* s" "$log" | tail -n 1 | grep -o "[0-9.]*" | head -n 1 || true)
  printf '| %s | %s | %s | %.1f |\n' "$scenario" "$result" "${hold:--}" "$wall"
  if [ "$result" = FAILED ]; then
    echo "  $(grep -m 1 "FAIL" "$log" || echo "see $log")" >&2
  else
    rm -f "$log"
  fi
done
