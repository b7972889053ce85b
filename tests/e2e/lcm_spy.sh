#!/usr/bin/env bash
# diddy-spy (docs/running-a-host.md's lcm-spy command) starts under Xvfb on Java 17, finds every diddy
# type in the generated jar, and keeps running.
source "$(dirname "$0")/lib.sh"
: "${DIDDY_LCM_TYPE_COUNT:?set by CMake}"

display=":$((100 + RANDOM % 800))"
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >"$WORK/xvfb.log" 2>&1 &
HOST_PIDS+=($!)
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done

DISPLAY=$display "$DIDDY_BIN/diddy-spy" >"$WORK/spy.log" 2>&1 &
spy=$!
HOST_PIDS+=($spy)
for _ in $(seq 150); do
  grep -q "Found [0-9]* LCM types" "$WORK/spy.log" && break
  sleep 0.2
done
grep -q "Found $DIDDY_LCM_TYPE_COUNT LCM types" "$WORK/spy.log" ||
  fail "lcm-spy did not find the $DIDDY_LCM_TYPE_COUNT diddy types"
echo "ok - lcm-spy found all $DIDDY_LCM_TYPE_COUNT types"

start_host spied --load "$DIDDY_TEST_COMPONENTS/echo_v1.so"  # traffic for it to decode
sleep 2
kill -0 "$spy" 2>/dev/null || fail "lcm-spy exited"
! grep -qiE "exception|error" "$WORK/spy.log" || fail "lcm-spy reported an error"
echo "ok - lcm-spy runs and decodes host traffic without an error"
