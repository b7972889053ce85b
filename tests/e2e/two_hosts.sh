#!/usr/bin/env bash
# Two hosts on one bus: diddy-ctl lists both, finds which host has a component, and asks
# for --host when a name is on both.
source "$(dirname "$0")/lib.sh"

start_host left --load "$DIDDY_TEST_COMPONENTS/echo_v1.so" "log_left=$DIDDY_COMPONENTS/command_log.so"
start_host right --load "$DIDDY_TEST_COMPONENTS/echo_v2.so"

expect_output "list shows the first host" 'left +log_left +ACTIVE' ctl list
expect_output "list shows the second host" 'right +echo +ACTIVE +1\.2' ctl list
expect_output "a component on one host is found there" '^stopped log_left$' ctl stop log_left
expect_state left log_left RESOLVED
expect_refusal "a name on both hosts needs --host" 1 "runs on several hosts \(left, right\); say which with --host" \
  ctl stop echo
expect_output "--host addresses one host" '^stopped echo$' ctl --host right stop echo
expect_state right echo RESOLVED
expect_state left echo ACTIVE
expect_refusal "install with two hosts needs --host" 1 "several hosts answer" \
  ctl install "$DIDDY_COMPONENTS/command_log.so"
expect_output "install on the named host" 'installed and started command_log' \
  ctl --host right install "$DIDDY_COMPONENTS/command_log.so"
expect_state right command_log ACTIVE

# A second host named left would get every request to left too: it refuses to start.
expect_refusal "a second host of the same name refuses to start, with the fix" 1 \
  "another host named left \(pid [0-9]+\) is on .* already: stop it, or give this one its own name with --name" \
  "$DIDDY_BIN/diddy-host" --name left --load "$DIDDY_TEST_COMPONENTS/echo_v2.so"
expect_state left echo ACTIVE
expect_output "the first host named left still answers alone" '^stopped echo$' ctl --host left stop echo
