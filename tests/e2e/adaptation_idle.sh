#!/usr/bin/env bash
# The adaptation without rules, as `diddy-host --load build/components/*.so` and
# scripts/run-simulation.sh load it (no [adaptation] table): it is ACTIVE and idle, logs that
# once with how to add rules, and diddy-ctl adaptation says "no rules configured", not "is it
# loaded?".
source "$(dirname "$0")/lib.sh"

start_host idle --load "$DIDDY_COMPONENTS/adaptation.so"
wait_for_list "adaptation +(ACTIVE|FAILED)"
expect_state idle adaptation ACTIVE
expect_output "diddy-ctl adaptation says it has no rules and how to add them" \
  "no rules configured \(idle\): add \[\[adaptation\.rule\]\] tables" ctl --timeout 3 adaptation
# By now it has reported on the bus at least once more (diddy-ctl waited for that): still one line.
count=$(grep -c "no rules configured: idle" "$WORK/idle.log" || true)
[ "$count" -eq 1 ] || fail "the host's log says 'no rules configured' $count times, expected once: $(cat "$WORK/idle.log")"
echo "ok - the log says once that it is idle, with the fix: $(grep -o 'no rules configured: idle.*' "$WORK/idle.log")"
