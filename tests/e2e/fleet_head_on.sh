#!/usr/bin/env bash
# Two robots sent head to head through aisle 1, in the real simulator under traffic: the aisle runs
# north only, so r2 is routed round by aisle 2 and the road, and both arrive with no contact.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
traffic_world "r1 3.35 3.75 0.0" "r2 3.35 7.75 0.0"  # shelf-1-low and shelf-1-high, facing north
move_and_wait r1 shelf-1-high
r1=$MOVE_PID
move_and_wait r2 shelf-1-low
r2=$MOVE_PID
arrived "$r1" r1 3.35 7.75
arrived "$r2" r2 3.35 3.75
grep -Eq "r2 to shelf-1-low: (9|[1-9][0-9])\.[0-9]+ m along the lanes" "$WORK/move-r2.txt" ||
  fail "r2 was not routed round (the aisle is one-way): $(cat "$WORK/move-r2.txt")"
no_contacts "head to head through a one-way aisle, r2 routed round"
echo "ok - both arrived; the longest hold: $(longest_hold) s"
trace_stop
