#!/usr/bin/env bash
# SIGKILL of the host leaves no child host behind (PR_SET_PDEATHSIG), checked by pid; nor does
# a host whose components are all isolated and that is stopped with SIGINT.
source "$(dirname "$0")/lib.sh"

start_host bars --load "$DIDDY_TEST_COMPONENTS/crasher.so" "$DIDDY_TEST_COMPONENTS/echo_v1.so" \
  --isolate crasher --isolate echo
wait_for_state bars crasher ACTIVE 5
wait_for_state bars echo ACTIVE 5
children=("$(component_field bars crasher child_pid)" "$(component_field bars echo child_pid)")
for child in "${children[@]}"; do
  [ "$child" -gt 0 ] && kill -0 "$child" || fail "no child host process $child"
  [ "$(ps -o ppid= -p "$child" | tr -d ' ')" = "$PID_bars" ] || fail "child $child is not the host's child"
done
echo "ok - two child hosts: ${children[*]}"

kill -KILL "$PID_bars"
for _ in $(seq 50); do
  alive=0
  for child in "${children[@]}"; do running "$child" && alive=1; done
  [ "$alive" = 0 ] && break
  sleep 0.02
done
for child in "${children[@]}"; do
  running "$child" && fail "child host $child outlived the SIGKILLed host"
done
pgrep -f "diddy-child-host.*$DIDDY_TEST_COMPONENTS" && fail "a diddy-child-host process is left"
echo "ok - SIGKILL of the host: no child host left"

start_host kiwi --load "$DIDDY_TEST_COMPONENTS/echo_v1.so" --isolate echo
wait_for_state kiwi echo ACTIVE 5
child=$(component_field kiwi echo child_pid)
kill -INT "$PID_kiwi"
wait "$PID_kiwi" || fail "the host did not exit 0 on SIGINT"
running "$child" && fail "child host $child outlived the host's SIGINT"
grep -q "echo is RESOLVED" "$WORK/kiwi.log" || fail "the isolated echo was not stopped in order"
echo "ok - SIGINT: the isolated component stopped in order, no child left"
