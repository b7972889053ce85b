#!/usr/bin/env bash
# Two robots swapping places between aisles 1 and 2, in the real simulator under traffic: each
# drives the loop up aisle 1, east, down aisle 2 and west along the cross aisle its own way round
# the one-way lanes, and both arrive with no contact.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
traffic_world "r1 3.35 7.75 0.0" "r2 4.25 7.75 180.0"  # shelf-1-high facing north, shelf-2-high facing south
move_and_wait r1 shelf-2-high
r1=$MOVE_PID
move_and_wait r2 shelf-1-high
r2=$MOVE_PID
arrived "$r1" r1 4.25 7.75
arrived "$r2" r2 3.35 7.75
no_contacts "two robots swapping places"
echo "ok - both arrived; the longest hold: $(longest_hold) s"
trace_stop
