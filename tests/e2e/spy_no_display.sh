#!/usr/bin/env bash
# diddy-spy without a display (an ssh session without -X): not Java's HeadlessException, but
# that it opens a window, what to do over ssh, and the text tools instead; exit 2.
source "$(dirname "$0")/lib.sh"

status=0
output=$(env -u DISPLAY -u WAYLAND_DISPLAY "$DIDDY_BIN/diddy-spy" 2>&1) || status=$?
[ "$status" -eq 2 ] || fail "diddy-spy without a display exited $status, expected 2, with: $output"
for expected in "opens a window" "ssh -X" "a machine with a display" "$DIDDY_BIN/diddy-ctl list" "lcm-logger"; do
  grep -qF -- "$expected" <<<"$output" || fail "diddy-spy without a display does not say '$expected': $output"
done
! grep -q "Exception" <<<"$output" || fail "diddy-spy without a display still started Java: $output"
echo "ok - exit 2; it says it opens a window, names ssh -X, a machine with a display, diddy-ctl list and lcm-logger"
