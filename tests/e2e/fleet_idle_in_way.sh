#!/usr/bin/env bash
# An idle robot in another's way, in the real simulator under traffic: r2 stands at shelf-1-low
# with nothing to do, and r1 is sent up aisle 1 past it. Once r1's stop line meets r2's space, and
# yield_after_ms later (r1 still driving up), traffic sends r2 on to park, and r1 arrives. No contact.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
traffic_world "r1 2.725 1.70 90.0" "r2 3.35 3.75 0.0"  # the road facing east; shelf-1-low facing north
move_and_wait r1 shelf-1-high
r1=$MOVE_PID
arrived "$r1" r1 3.35 7.75
grep -q "r2 stood idle in another robot's way for 2.0 s: sent to .*, out of the way" "$WORK/world.log" ||
  fail "traffic did not send the idle r2 out of r1's way"
no_contacts "an idle robot in the way"
echo "ok - the idle r2 was sent on, and r1 arrived; the longest hold: $(longest_hold) s"
trace_stop
