#!/usr/bin/env bash
# The watchdog finds an isolated component whose thread hangs and the host kills and restarts
# its child; past restart_limit crashes in a row it stays FAILED with the reason, until a
# user starts it again.
source "$(dirname "$0")/lib.sh"

cat >"$WORK/host.toml" <<TOML
[crasher]
isolated = true
[crasher.isolation]
watchdog_ms = 200
restart_limit = 2
restart_delay_ms = 20
TOML
start_host bars --config "$WORK/host.toml" --load "$DIDDY_TEST_COMPONENTS/crasher.so"
wait_for_state bars crasher ACTIVE 5

hung=$(component_field bars crasher child_pid)
probe crash 3
deadline=$((SECONDS + 5))
until [ "$(component_field bars crasher restarts)" = 1 ] && [ "$(state_of bars crasher)" = ACTIVE ]; do
  [ $SECONDS -lt $deadline ] || fail "the hung crasher was not restarted within 5 s: $(ctl status crasher)"
  sleep 0.05
done
grep -q "crasher is FAILED: hung: its thread did not answer the watchdog within 200 ms (watchdog_ms), so the host killed its child host (pid $hung)" \
  "$WORK/bars.log" || fail "no FAILED line naming the hang and the watchdog"
running "$hung" && fail "the hung child $hung still runs"
echo "ok - a hang past watchdog_ms: its child killed, the crasher ACTIVE again"

# The hang was crash 1 of the row; two more reach restart_limit = 2.
probe crash 1
wait_for_state bars crasher ACTIVE 5
sleep 0.3
probe crash 1
deadline=$((SECONDS + 5))
until [[ "$(component_field bars crasher error)" == *restart_limit* ]]; do
  [ $SECONDS -lt $deadline ] || fail "crasher did not give up after the limit: $(ctl status crasher)"
  sleep 0.05
done
sleep 0.5  # no restart comes any more
expect_state bars crasher FAILED
expect_output "the reason names the crash and the limit" \
  'was killed by signal 11 .*3 times in a row, past its restart_limit of 2: it stays FAILED .*diddy-ctl start crasher' \
  component_field bars crasher error
[ "$(component_field bars crasher child_pid)" = 0 ] || fail "a FAILED crasher still has a child"

expect_output "a user's start brings it back" 'started crasher' ctl start crasher
expect_state bars crasher ACTIVE
probe crash 1
deadline=$((SECONDS + 5))
until [ "$(state_of bars crasher)" = ACTIVE ] && [ "$(component_field bars crasher restarts)" = 3 ]; do
  [ $SECONDS -lt $deadline ] || fail "after the user's start a crash was not restarted: $(ctl status crasher)"
  sleep 0.05
done
echo "ok - the user's start began a new row: the next crash is restarted again"
