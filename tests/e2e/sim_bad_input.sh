#!/usr/bin/env bash
# Bad input over the bus: a destination outside the arena is refused and the robot keeps
# its route; stale sensors stop the robot and the pathfinder says why in its status.
source "$(dirname "$0")/lib.sh"

sim_config "$WORK/fast.toml" 10.0
start_host bad --config "$WORK/fast.toml"
expect_refusal "a NaN destination is refused by diddy-ctl" 2 "give finite coordinates" ctl goto nan 1.0
# A route long enough to outlast what follows however slowly it runs: 11 m, some 140 s of the
# robot's time (14 s here).
ctl goto 9.0 9.0 >/dev/null
expect_refusal "a destination outside the arena is not taken" 1 "outside the arena" ctl goto 50 50 --wait --within 5
grep -q "50" "$WORK/bad.log" || fail "the pathfinder logged no reason for refusing (50, 50)"
trace_start "$WORK/kept.csv"
sleep 0.5
trace_stop
awk -F, '$1 == "DIDDY_PHYSICAL_STATE" { last = $0 } END { split(last, f, ","); exit !(f[8] == 1) }' "$WORK/kept.csv" ||
  fail "the robot lost its route to (9, 9)"
echo "ok - the robot keeps its route to (9, 9)"

ctl stop magnetometer >/dev/null
ctl stop accelerometer >/dev/null
wait_for_list "pathfinder: no measurement for"
expect_output "a stale sensor shows in the pathfinder's status" "pathfinder: no measurement for [0-9]+ ms" ctl list
expect_state bad pathfinder ACTIVE
trace_start "$WORK/stale.csv"
sleep 0.5
trace_stop
awk -F, '$1 == "DIDDY_ENGINE_POWER" { last = $11 "," $12 } END { exit !(last == "0,0") }' "$WORK/stale.csv" ||
  fail "the engines were not stopped with stale sensors"
echo "ok - stale sensors stop the engines"
ctl start magnetometer >/dev/null
ctl start accelerometer >/dev/null
wait_until_gone "pathfinder: no measurement"
! listed "pathfinder: no measurement" || fail "the problem stayed after the sensors came back"
echo "ok - the problem clears when the sensors come back"
