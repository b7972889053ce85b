#!/usr/bin/env bash
# An isolated component that segfaults, aborts or lets an exception escape its own thread
# kills only its child host: the host marks it FAILED with the signal, restarts it in a new
# child with its last saved state, and the components beside it (a ticker at 1 kHz and a
# counter that checks the ticks' sequence) lose no message. How fast the restart is, is a
# benchmark's figure (bench/diddy-bench/isolation_scenario.cpp): shown here, not checked.
# Waits are for what is observed; their deadlines only bound a hang.
source "$(dirname "$0")/lib.sh"

cat >"$WORK/host.toml" <<TOML
[ticker]
tick_ms = 1
[crasher]
isolated = true
[crasher.isolation]
save_state_ms = 100
TOML
start_host bars --config "$WORK/host.toml" --load "ticker=$DIDDY_TEST_COMPONENTS/echo_v1.so" \
  "$DIDDY_TEST_COMPONENTS/sequence_counter.so" "$DIDDY_TEST_COMPONENTS/crasher.so"
wait_for_state bars crasher ACTIVE 5
host_pid=$PID_bars

[ "$(component_field bars crasher isolated)" = "True" ] || fail "crasher is not isolated: $(ctl list)"
[ "$(component_field bars ticker isolated)" = "False" ] || fail "ticker is isolated, but nothing asked for it"
child=$(component_field bars crasher child_pid)
[ "$child" -gt 0 ] && [ "$child" != "$host_pid" ] && kill -0 "$child" ||
  fail "crasher's child pid '$child' is no process of its own (host $host_pid)"
expect_output "list shows the isolated instance and its child's pid" "crasher .*pid $child" ctl list
echo "ok - crasher runs in child host $child"

# Commands that crash nothing are counted and saved (save_state_ms = 100). Every save says
# its count on TEST_CRASH_SAVED (as "heard N"); once it says 3, the host has that save.
for _ in 1 2 3; do probe crash 0; sleep 0.05; done
deadline=$((SECONDS + 10))
until saved=$(probe counted --channel TEST_CRASH_SAVED) && [[ $saved == "heard 3 "* ]]; do
  [ $SECONDS -lt $deadline ] || fail "the crasher did not save a count of 3 within 10 s of three commands (last save: '$saved')"
done
echo "ok - the crasher saved its count of three commands"
expect_output "the crasher counted three commands" '^heard 3 ' probe alive
before_crashes=$(probe counted) || fail "the sequence counter does not report"
heard_before=$(awk '{print $2}' <<<"$before_crashes")

restarts=0
for way in 1:SIGSEGV 2:SIGABRT 4:'SIGABRT.*escaped a thread'; do
  code=${way%%:*} pattern=${way#*:}
  before=$(component_field bars crasher child_pid)
  probe crash "$code"
  deadline=$((SECONDS + 10))
  until now=$(component_field bars crasher child_pid) && [ "$now" != "$before" ] && [ "$now" != 0 ] &&
    [ "$(state_of bars crasher)" = ACTIVE ]; do
    [ $SECONDS -lt $deadline ] || fail "crash $code: crasher is $(state_of bars crasher) (child $now, before $before) 10 s after the crash"
    sleep 0.05
  done
  # From the host's log: FAILED when the child died, then ACTIVE again (how soon: shown only).
  python3 - "$WORK/bars.log" "$before" <<'PY' || fail "crash $code: the host's log has no FAILED line for child $before followed by an ACTIVE one"
import re, sys
lines = open(sys.argv[1]).read().splitlines()
def seconds(line):
    h, m, s = line.split()[0].split(":")
    return int(h) * 3600 + int(m) * 60 + float(s)
failed = next(i for i, l in enumerate(lines) if f"crasher is FAILED: its child host (pid {sys.argv[2]})" in l)
active = next(i for i in range(failed, len(lines)) if "crasher is ACTIVE" in lines[i])
took = seconds(lines[active]) - seconds(lines[failed])
print(f"    FAILED to ACTIVE in {took * 1000:.0f} ms")
PY
  running "$before" && fail "crash $code: the old child $before still runs"
  restarts=$((restarts + 1))
  [ "$(component_field bars crasher restarts)" = "$restarts" ] || fail "crash $code: restarts is $(component_field bars crasher restarts), expected $restarts"
  grep -Eq "crasher is FAILED: its child host \(pid $before\) was killed by signal [0-9]+ \($pattern" "$WORK/bars.log" ||
    fail "crash $code: no FAILED line with /$pattern/ in the host's log"
  expect_output "crash $code: the warning reports the restart" "restarted $restarts time" component_field bars crasher warning
  echo "ok - crash $code ($pattern): FAILED with the signal, ACTIVE again in child $now"
  sleep 0.3
done

# The restarted crasher took its saved state: the three commands, and the three crashes' own.
expect_output "the state saved before a crash came back" '^heard 3 ' probe alive

kill -0 "$host_pid" || fail "the host died"
expect_output "the host's other components are still ACTIVE" 'ticker +ACTIVE' ctl list
report=$(probe counted) || fail "the sequence counter does not report"
heard=$(awk '{print $2}' <<<"$report") missed=$(awk '{print $4}' <<<"$report")
[ "$heard" -gt "$heard_before" ] || fail "the counter heard $heard ticks, no more than the $heard_before before the crashes"
[ "$missed" = 0 ] || fail "the counter missed $missed of $heard ticks during the crashes"
echo "ok - the survivor heard $heard ticks at 1 kHz and missed none across three crashes"

last_child=$(component_field bars crasher child_pid)
kill -TERM "$host_pid"
wait "$host_pid" || fail "the host did not exit 0 on SIGTERM"
running "$last_child" && fail "child host $last_child outlived the host"
grep -q "crasher is RESOLVED" "$WORK/bars.log" || fail "the isolated crasher was not stopped in order"
echo "ok - SIGTERM: the isolated crasher is stopped in order, the host exits 0 and leaves no child"
