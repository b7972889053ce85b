#!/usr/bin/env bash
# The thesis's prototype run in lockstep: from (1, 1) facing east to (2.5, 3.5). The robot
# turns left first, arrives within the 0.10 m margin (true position), and a second run from
# the same config, with the pathfinder and the robot isolated in child hosts of their own,
# gives the same trajectory, bit for bit: isolation is invisible to the loop. (In lockstep sim time runs as fast
# as the loop goes until the goto arrives, so the runs are compared from the robot's first
# move on, in time since that move.)
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/lockstep_lib.sh"

sim_config "$WORK/lockstep.toml" 0.0

run_once() {  # run_once NAME [HOST ARGS]: one whole run, traced into $WORK/NAME.csv, result in $WORK/NAME.json
  start_host "$1" --config "$WORK/lockstep.toml" "${@:2}"
  trace_start "$WORK/$1.csv"
  ctl --json goto 2.5 3.5 --wait --within 60 >"$WORK/$1.json" || fail "$1: the robot did not arrive: $(cat "$WORK/$1.json")"
  sleep 0.5  # the trace goes on past the stop
  trace_stop
  kill -TERM "$(eval echo "\$PID_$1")"
  wait "$(eval echo "\$PID_$1")" || fail "$1: the host did not exit 0"
}

run_once first
result=$(cat "$WORK/first.json")
for axis in 0 1; do
  true_value=$(json_field "$result" truth $([ $axis -eq 0 ] && echo x || echo y))
  target=$([ $axis -eq 0 ] && echo 2.5 || echo 3.5)
  python3 -c "import sys; sys.exit(0 if abs($true_value - $target) <= 0.10 else 1)" ||
    fail "the true robot stopped at $true_value on axis $axis, more than 0.10 m from $target"
done
echo "ok - the true robot stopped within 0.10 m of (2.5, 3.5): $(json_field "$result" truth_distance_m) m away"

first_move=$(awk -F, '$1 == "DIDDY_PHYSICAL_STATE" && $7 != "STOPPED" { print $7; exit }' "$WORK/first.csv")
[ "$first_move" = ROTATE_LEFT ] || fail "the first movement state was $first_move, expected ROTATE_LEFT"
bearing_later=$(truth "$WORK/first.csv" | awk -F, 'NR == 100 { print $4 }')
python3 -c "import sys; sys.exit(0 if $bearing_later < 90.0 else 1)" || fail "the true bearing went from 90 to $bearing_later: not left"
echo "ok - the robot turns left first (ROTATE_LEFT, and the true bearing 90 -> $bearing_later after 1 s)"
grep -q "^DIDDY_ENGINE_POWER" "$WORK/first.csv" || fail "no engine power in the trace"
run_once second --isolate pathfinder --isolate robot
for isolated in pathfinder robot; do
  grep -q "installed $isolated from .* in a child host (pid [0-9]*)" "$WORK/second.log" ||
    fail "the second run's $isolated was not isolated"
done
# Compare the poses both traces hold, by time since the first move: every one must be equal
# to the last bit.
truth "$WORK/first.csv" >"$WORK/first.truth"
truth "$WORK/second.csv" >"$WORK/second.truth"
common=$(same_trajectory "$WORK/first.truth" "$WORK/second.truth") || exit 1
echo "ok - two lockstep runs give the same true trajectory, bit for bit ($common poses in both traces)"
