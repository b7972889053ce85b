#!/usr/bin/env bash
# SIGKILL of the host leaves no child host behind (PR_SET_PDEATHSIG), checked by pid; nor does
# a host whose components are all isolated and that is stopped with SIGINT.
source "$(dirname "$0")/lib.sh"

# A host name no other test uses: the check for leftovers below looks at every process of the
# machine (ctest runs other isolation tests beside this one), so it must find only this host's.
start_host killed --load "$DIDDY_TEST_COMPONENTS/crasher.so" "$DIDDY_TEST_COMPONENTS/echo_v1.so" \
  --isolate crasher --isolate echo
wait_for_state killed crasher ACTIVE 5
wait_for_state killed echo ACTIVE 5
children=("$(component_field killed crasher child_pid)" "$(component_field killed echo child_pid)")
for child in "${children[@]}"; do
  [ "$child" -gt 0 ] && kill -0 "$child" || fail "no child host process $child"
  [ "$(ps -o ppid= -p "$child" | tr -d ' ')" = "$PID_killed" ] || fail "child $child is not the host's child"
done
echo "ok - two child hosts: ${children[*]}"

kill -KILL "$PID_killed"
for _ in $(seq 50); do
  alive=0
  for child in "${children[@]}"; do running "$child" && alive=1; done
  [ "$alive" = 0 ] && break
  sleep 0.02
done
for child in "${children[@]}"; do
  running "$child" && fail "child host $child outlived the SIGKILLed host"
done
pgrep -f "diddy-child-host .*--host-name killed " && fail "a diddy-child-host process of the killed host is left"
echo "ok - SIGKILL of the host: no child host left"

start_host kiwi --load "$DIDDY_TEST_COMPONENTS/echo_v1.so" --isolate echo
wait_for_state kiwi echo ACTIVE 5
child=$(component_field kiwi echo child_pid)
kill -INT "$PID_kiwi"
wait "$PID_kiwi" || fail "the host did not exit 0 on SIGINT"
running "$child" && fail "child host $child outlived the host's SIGINT"
grep -q "echo is RESOLVED" "$WORK/kiwi.log" || fail "the isolated echo was not stopped in order"
echo "ok - SIGINT: the isolated component stopped in order, no child left"
