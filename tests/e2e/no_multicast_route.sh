#!/usr/bin/env bash
# Run by in_private_network.sh --no-multicast-route: the host must say in one line what is
# wrong and how to fix it, and exit non-zero instead of hanging.
source "$(dirname "$0")/lib.sh"

status=0
output=$(timeout 10 "$DIDDY_BIN/diddy-host" --name lonely 2>&1) || status=$?
[ "$status" -ne 124 ] || fail "the host hung without a multicast route"
[ "$status" -ne 0 ] || fail "the host exited 0 without a multicast route"
grep -q "diddy-host: cannot open LCM at udpm://.*no multicast route.*ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo" \
  <<<"$output" || fail "no one-line fix in: $output"
[ "$(wc -l <<<"$output")" -eq 1 ] || fail "more than one line without a multicast route: $output"
echo "ok - no multicast route: exit $status with the fix, in one line"

status=0
output=$(timeout 10 "$DIDDY_BIN/diddy-host" --lcm-url "bogus://nowhere" 2>&1) || status=$?
[ "$status" -eq 1 ] || fail "a bad LCM URL exited $status"
grep -q "bad LCM URL" <<<"$output" || fail "no clear message for a bad URL in: $output"
echo "ok - a bad LCM URL: exit 1 with the fix"
