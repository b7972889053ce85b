#!/usr/bin/env bash
# Two robots through one crossing of the cross aisle, in the real simulator under traffic: r1
# north up aisle 3 through (5.15, 5.80), r2 down aisle 4 and west along the cross aisle through
# it. The crossing is granted to one at a time, with room beyond it, and both arrive with no
# contact.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
traffic_world "r1 5.15 3.75 0.0" "r2 6.05 6.70 180.0"  # shelf-3-low facing north; aisle 4 facing south
move_and_wait r1 shelf-3-high
r1=$MOVE_PID
move_and_wait r2 4.70 5.80  # the cross aisle's node west of the crossing
r2=$MOVE_PID
arrived "$r1" r1 5.15 7.75
arrived "$r2" r2 4.70 5.80
no_contacts "a crossing taken in turns"
echo "ok - both arrived; the longest hold: $(longest_hold) s"
trace_stop
