#!/usr/bin/env bash
# Three robots in the warehouse under the traffic component, in lockstep (the shipped
# config/warehouse-fleet.toml): sent at once on routes that merge onto one lane, they follow each
# other and all arrive, with no contact. Then traffic is stopped while r1 drives: every robot
# holds still until it is back, and r1 then arrives. Then traffic is reloaded while r1 drives: it
# goes on from its saved state. Then a pathfinder stops: within 2 s of robot time traffic calls
# its robot failed. Mistakes get a message that says what to do.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"  # no_contacts

# A robot whose pathfinder stops misses one step's wait (lockstep_timeout_ms), then the world goes
# on without waiting for it.
sed 's/^rate = 1.0 .*/rate = 0.0\nlockstep_timeout_ms = 1000/' "$DIDDY_SOURCE_DIR/config/warehouse-fleet.toml" >"$WORK/world.toml"
grep -q "^rate = 0.0" "$WORK/world.toml" || fail "config/warehouse-fleet.toml has no 'rate = 1.0' line to put in lockstep"
cd "$DIDDY_SOURCE_DIR"  # the config names maps/ relative to here
start_host world --config "$WORK/world.toml"
wait_for_list "traffic +- +ACTIVE"
listed "traffic .*ACTIVE" || fail "traffic is not ACTIVE: $(ctl list)"
grep -q "3 robots (r1, r2, r3) on maps/warehouse.lanes.toml: [0-9]* nodes; up to 15 robots cannot deadlock" "$WORK/world.log" ||
  fail "traffic did not say what it drives and its deadlock bound"
trace_start "$WORK/world.csv" --all-robots

# 1. Three moves at once: r2 and r3 go west along the bottom and up the west lane, where r1 joins
# them from its bay; all follow each other.
ctl --robot r2 move bay-3 --wait --within 600 >"$WORK/r2.txt" 2>&1 &
r2=$!
ctl --robot r3 move bay-2 --wait --within 600 >"$WORK/r3.txt" 2>&1 &
r3=$!
ctl --robot r1 move shelf-1-low --wait --within 600 >"$WORK/r1.txt" 2>&1 || fail "r1 did not arrive: $(cat "$WORK/r1.txt")"
wait "$r2" || fail "r2 did not arrive: $(cat "$WORK/r2.txt")"
wait "$r3" || fail "r3 did not arrive: $(cat "$WORK/r3.txt")"
grep -q "r1 arrived at shelf-1-low" "$WORK/r1.txt" || fail "r1's move did not say it arrived: $(cat "$WORK/r1.txt")"
no_contacts "three robots sent at once on merging routes all arrive"
ctl traffic >"$WORK/traffic.txt" || fail "diddy-ctl traffic failed"
grep -Eq "^r1 +idle +shelf-1-low" "$WORK/traffic.txt" || fail "diddy-ctl traffic does not show r1 idle at its goal: $(cat "$WORK/traffic.txt")"
longest=$(ctl --json traffic | python3 -c 'import json,sys; print(max(r["longest_hold_s"] for r in json.load(sys.stdin)["robots"]))')
echo "ok - diddy-ctl traffic shows the robots; the longest any was held: $longest s"

# 2. Traffic away: the robot drives on to its stop line (at most lookahead_m and a box ahead,
# space it holds), and holds still there; back, traffic grants again and it drives on.
ctl --robot r1 move shelf-1-high >"$WORK/move.txt" 2>&1 || fail "r1's move was refused: $(cat "$WORK/move.txt")"
wait_for_sim_time world $(($(host_utime world) + 10000000))  # 10 s of driving
ctl stop traffic >/dev/null || fail "traffic did not stop"
r1_truth() {
  wait_until_read "$TRACE_PID"
  tail -n 300 "$WORK/world.csv" | grep "^DIDDY_GROUND_TRUTH,.*,r1$" | tail -n 1 | cut -d, -f3,4
}
at_stop=$(r1_truth)
wait_for_sim_time world $(($(host_utime world) + 25000000))  # time to reach its stop line and stand
before=$(r1_truth)
wait_for_sim_time world $(($(host_utime world) + 10000000))
after=$(r1_truth)
[ -n "$before" ] && [ "$before" = "$after" ] || fail "r1 moved while traffic was away: $before, then $after"
python3 -c 'import sys, math
(a, b), (c, d) = (map(float, p.split(",")) for p in sys.argv[1:3])
assert math.hypot(c - a, d - b) <= 1.2 + 0.9, (a, b, c, d)' "$at_stop" "$after" ||
  fail "r1 drove from $at_stop to $after with traffic away: beyond its stop line"
echo "ok - with traffic stopped r1 drives on to its stop line ($at_stop to $after) and holds still there"
ctl start traffic >/dev/null || fail "traffic did not start again"
wait_for_output "r1 +idle +shelf-1-high" ctl traffic
grep -Eq "^r1 +idle +shelf-1-high" <<<"$(ctl traffic)" || fail "r1 did not reach shelf-1-high after traffic came back: $(ctl traffic)"
echo "ok - traffic back from a stop (its state kept), r1 drives on and arrives"

# 3. Reloaded while r1 drives: it goes on from its saved state.
ctl --robot r1 move shelf-2-high --wait --within 600 >"$WORK/reloaded.txt" 2>&1 &
moving=$!
wait_for_sim_time world $(($(host_utime world) + 5000000))
ctl reload traffic >/dev/null || fail "traffic did not reload"
moves=$(ctl --json traffic | python3 -c 'import json,sys; print(json.load(sys.stdin)["moves"])')
[ "$moves" -eq 5 ] || fail "traffic counts $moves moves after its reload, not the 5 it took: $(ctl traffic)"
wait "$moving" || fail "r1 did not arrive after traffic's reload: $(cat "$WORK/reloaded.txt"); $(ctl traffic)"
no_contacts "traffic reloaded and stopped mid-move"

# 4. A pathfinder stops: its robot is failed within 2 s of robot time, and its place refused.
ctl stop r3-pathfinder >/dev/null || fail "r3-pathfinder did not stop"
wait_for_output "^r3 +failed" ctl traffic
# Its silence when traffic declared it failed, in robot time: traffic judges at every tick (0.1 s).
grep -Eq "^r3 +failed .*no state for 1\.[01] s: stopped answering" <<<"$(ctl traffic)" ||
  fail "traffic did not call r3 failed within 1.1 s of its silence: $(ctl traffic)"
status=0
ctl --robot r1 move bay-2 >"$WORK/refused.txt" 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q "bay-2 is where r3 stopped answering" "$WORK/refused.txt" ||
  fail "a move to the failed robot's place was not refused with the reason (exit $status): $(cat "$WORK/refused.txt")"
echo "ok - a robot whose pathfinder stopped is failed within 2 s, and its place refused"

# 5. Mistakes.
status=0
ctl move bay-4 >"$WORK/no-robot.txt" 2>&1 || status=$?
[ "$status" -eq 2 ] && grep -q "move needs --robot NAME" "$WORK/no-robot.txt" || fail "move without --robot: $(cat "$WORK/no-robot.txt")"
status=0
ctl --robot r1 move nowhere >"$WORK/nowhere.txt" 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q "the places are .*bay-1" "$WORK/nowhere.txt" || fail "move to no place: $(cat "$WORK/nowhere.txt")"
status=0
ctl --robot r9 move bay-4 >"$WORK/r9.txt" 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q "its robots are r1, r2, r3" "$WORK/r9.txt" || fail "move of an unknown robot: $(cat "$WORK/r9.txt")"
status=0
ctl --robot r1 goto 3.0 3.0 >"$WORK/goto.txt" 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q "driven by a traffic component" "$WORK/goto.txt" || fail "goto of a robot under traffic: $(cat "$WORK/goto.txt")"
echo "ok - a move without --robot, to no place, of an unknown robot, and a goto under traffic say what to do"
trace_stop
