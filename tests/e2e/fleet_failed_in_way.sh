#!/usr/bin/env bash
# A failed robot in the way, in the real simulator under traffic: r2's pathfinder is stopped where
# r2 stands in aisle 3. Within 1.1 s of its silence traffic calls it failed, an obstacle; r1, sent
# up aisle 3 past it, is routed round by aisle 5 and the cross aisle, and arrives. No contact.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
traffic_world "r1 2.725 1.70 90.0" "r2 5.15 3.75 0.0"  # the road facing east; shelf-3-low facing north
wait_for_output "^r2 +idle" ctl traffic  # it has reported where it stands
ctl stop r2-pathfinder >/dev/null || fail "r2-pathfinder did not stop"
wait_for_output "^r2 +failed" ctl traffic
grep -Eq "^r2 +failed .*no state for 1\.[01] s: stopped answering" <<<"$(ctl traffic)" ||
  fail "traffic did not call r2 failed within 1.1 s of its silence: $(ctl traffic)"
move_and_wait r1 shelf-3-high
r1=$MOVE_PID
arrived "$r1" r1 5.15 7.75
grep -Eq "r1 to shelf-3-high: (1[0-9]|[2-9][0-9])\.[0-9]+ m along the lanes" "$WORK/move-r1.txt" ||
  fail "r1's route does not go round r2: $(cat "$WORK/move-r1.txt")"
no_contacts "a failed robot in the way"
echo "ok - r2 failed, r1 was routed round it and arrived; the longest hold: $(longest_hold) s"
trace_stop
