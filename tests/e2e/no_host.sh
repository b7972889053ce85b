#!/usr/bin/env bash
# With no host on the bus, diddy-ctl says so and exits non-zero within its timeout.
source "$(dirname "$0")/lib.sh"

for command in "list" "stop echo" "install $DIDDY_COMPONENTS/command_log.so"; do
  started=$(date +%s%N)
  # shellcheck disable=SC2086
  expect_refusal "diddy-ctl $command with no host" 3 "no diddy host answered on udpm://.* within 1 s" \
    ctl --timeout 1 $command
  elapsed_ms=$(( ($(date +%s%N) - started) / 1000000 ))
  [ "$elapsed_ms" -lt 3000 ] || fail "diddy-ctl $command took $elapsed_ms ms with a 1 s timeout"
done
expect_refusal "a named host that is not there" 3 "no diddy host named 'ghost'" ctl --host ghost --timeout 0.5 list
