#!/usr/bin/env bash
# The simulator's deadman, the user's steps of issue 22: `diddy-ctl goto 1 5`, then `diddy-ctl
# stop pathfinder`. No engine power comes any more, and as the robot's motor board would, the
# simulator turns the motors off deadman_ms (the drivers' 250) of sim time after the last one:
# it says so in its log and its problem, and the true robot brakes to a standstill and stays.
source "$(dirname "$0")/lib.sh"

sim_config "$WORK/sim.toml" 20.0
start_host sim --config "$WORK/sim.toml"
# The trace on stdout, line-buffered: the test waits for what it shows.
stdbuf -oL "$DIDDY_BIN/diddy-trace" >"$WORK/run.csv" &
TRACE_PID=$!
HOST_PIDS+=($TRACE_PID)
wait_until_listening "$TRACE_PID" diddy-trace

# wait_for_truth WHAT AWK_CONDITION: until the trace holds a true pose ($2 utime, $3 x, $4 y,
# $6 velocity) that meets the condition; 30 s only bound a hang.
wait_for_truth() {
  local deadline=$((SECONDS + 30))
  until awk -F, "\$1 == \"DIDDY_GROUND_TRUTH\" && ($2) { found = 1; exit } END { exit !found }" "$WORK/run.csv"; do
    [ $SECONDS -lt $deadline ] || fail "$1: not in the trace; the last true pose: $(grep DIDDY_GROUND_TRUTH "$WORK/run.csv" | tail -1)"
    sleep 0.1
  done
}

ctl goto 1.0 5.0 >/dev/null
wait_for_truth "the robot drives north" '$6 >= 0.02'
ctl stop pathfinder >/dev/null
stopped_at=$(host_utime sim)
echo "ok - the robot drives to (1, 5) and the pathfinder is stopped"

wait_for_truth "the true robot stands after the pathfinder stopped" "\$2 > $stopped_at && \$6 == 0"
wait_for_list "simulator: deadman"
expect_output "the simulator's problem names the deadman" \
  "simulator: .*deadman: no DIDDY_ENGINE_POWER for 250 ms of sim time: motors off" ctl list
[ "$(grep -c "\[sim/simulator\] deadman: no DIDDY_ENGINE_POWER for 250 ms of sim time: motors off" "$WORK/sim.log")" -eq 1 ] ||
  fail "the simulator did not log the deadman's trip once: $(grep deadman "$WORK/sim.log")"
echo "ok - the deadman stopped the motors and the simulator said so once"

# It stays: a hundred more true poses (1 s of sim time) at the same place, at speed 0.
standing=$(awk -F, -v after="$stopped_at" '$1 == "DIDDY_GROUND_TRUTH" && $2 > after && $6 == 0 { print $2; exit }' "$WORK/run.csv")
wait_for_truth "a second of sim time after the standstill" "\$2 >= $standing + 1000000"
trace_stop
python3 - "$WORK/run.csv" "$standing" <<'PY' || fail "the true robot moved again after it stood"
import csv, sys
standing = int(sys.argv[2])
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["channel"] == "DIDDY_GROUND_TRUTH" and int(r["utime"]) >= standing]
assert len(rows) >= 100, len(rows)
assert len({(r["x"], r["y"]) for r in rows}) == 1, rows[-1]
assert all(float(r["velocity"]) == 0.0 for r in rows), rows[-1]
PY
echo "ok - the true robot stays where it stopped"
