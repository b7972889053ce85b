#!/usr/bin/env bash
# Two robots sent to the same goal, in the real simulator under traffic: r1 gets there first and
# stands idle; once r2's stop line meets its space, and yield_after_ms later, traffic sends r1 out
# of the way to park, and r2 arrives. No contact.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
traffic_world "r1 3.35 3.75 0.0" "r2 2.725 1.70 90.0"  # shelf-1-low facing north; the road, facing east
move_and_wait r1 shelf-1-high
r1=$MOVE_PID
arrived "$r1" r1 3.35 7.75
move_and_wait r2 shelf-1-high
r2=$MOVE_PID
arrived "$r2" r2 3.35 7.75
grep -q "r1 stood idle in another robot's way for 2.0 s: sent to bay-[0-9], out of the way" "$WORK/world.log" ||
  fail "traffic did not send r1 out of r2's way"
no_contacts "two robots, one goal"
echo "ok - r1 yielded the goal to r2, and both arrived; the longest hold: $(longest_hold) s"
trace_stop
