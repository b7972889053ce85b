#!/usr/bin/env bash
# With no host on the bus, diddy-ctl says so and exits non-zero once its timeout is over.
source "$(dirname "$0")/lib.sh"

for command in "list" "stop echo" "install $DIDDY_COMPONENTS/command_log.so"; do
  started=$(date +%s%N)
  # shellcheck disable=SC2086
  expect_refusal "diddy-ctl $command with no host" 3 "no diddy host answered on udpm://.* within 1 s" \
    ctl --timeout 1 $command
  elapsed_ms=$(( ($(date +%s%N) - started) / 1000000 ))
  # It waits its timeout out (an answer may still come), then gives up rather than hang. The
  # upper bound only catches a hang: how long a busy machine takes to start and end the process
  # is no property of diddy-ctl.
  [ "$elapsed_ms" -ge 1000 ] || fail "diddy-ctl $command gave up after $elapsed_ms ms, before its 1 s timeout"
  [ "$elapsed_ms" -lt 10000 ] || fail "diddy-ctl $command took $elapsed_ms ms with a 1 s timeout"
done
expect_refusal "a named host that is not there" 3 "no diddy host named 'ghost'" ctl --host ghost --timeout 0.5 list
for command in "goto 2.5 3.5" "goto --append 2.0 2.0" "cancel"; do
  # shellcheck disable=SC2086
  expect_refusal "diddy-ctl $command with nobody to answer it" 3 \
    "no pathfinder answered .* on DIDDY_COMMAND_REPLY within 1 s .*is one running" ctl --timeout 1 $command
done
expect_output "--no-wait sends without waiting" "^sent destination \(2.500000, 3.500000\) \(not waiting" \
  ctl goto 2.5 3.5 --no-wait
expect_refusal "a command line missing an argument is bad usage: exit 2, with what is missing" 2 "y is required" \
  ctl goto 1 --wait
