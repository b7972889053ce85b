#!/usr/bin/env bash
# Run by in_private_network.sh --no-multicast-route, as root in the namespace: the prototype
# run adds the multicast route on lo as the run command does (saying so), and arrives.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)

! ip route get 239.255.76.67 >/dev/null 2>&1 || fail "the namespace has a multicast route already"
status=0
DIDDY_BUILD_DIR=$(cd "$DIDDY_BIN/.." && pwd) TMPDIR=$WORK "$root/scripts/run-prototype.sh" >"$WORK/run.log" 2>&1 || status=$?
[ "$status" -eq 0 ] || fail "scripts/run-prototype.sh exited $status without a multicast route"
grep -q "run-prototype: no multicast route; adding one on lo (ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo)" \
  "$WORK/run.log" || fail "the prototype run did not say it adds the route"
echo "ok - without a multicast route the prototype run adds one on lo, saying so, as run-simulation.sh does"
grep -q "^arrived at destination (2.500000, 3.500000)" "$WORK/run.log" || fail "the robot did not arrive"
echo "ok - and the robot arrives"
