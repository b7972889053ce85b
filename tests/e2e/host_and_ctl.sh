#!/usr/bin/env bash
# diddy-host loads what it is given; diddy-ctl lists it and changes it while the host runs;
# SIGTERM stops the components, last started first, and the host exits 0.
source "$(dirname "$0")/lib.sh"

start_host bars --load "$DIDDY_TEST_COMPONENTS/echo_v1.so" "log_b=$DIDDY_COMPONENTS/command_log.so" \
  "$DIDDY_TEST_COMPONENTS/throws_in_start.so" /no/such/component.so "$DIDDY_TEST_COMPONENTS/missing.so"

expect_output "list shows every component with its state" \
  'bars +echo +ACTIVE +1\.1' ctl list
expect_output "list shows the second instance" 'bars +log_b +ACTIVE' ctl list
expect_output "a component whose start throws is FAILED with the reason" \
  'throws_in_start: on_start threw: the motors are on fire' ctl list
grep -q "cannot load /no/such/component.so: not in a component directory of this host" "$WORK/bars.log" ||
  fail "no error for a path outside the component directories"
grep -q "cannot load $DIDDY_TEST_COMPONENTS/missing.so: no such file" "$WORK/bars.log" || fail "no error for a missing file"
echo "ok - a missing file and a path outside the component directories are logged and the host keeps running"

expect_output "stop" '^stopped echo$' ctl stop echo
expect_state bars echo RESOLVED
expect_refusal "stopping a RESOLVED component is refused" 1 'echo is RESOLVED and not running' ctl stop echo
expect_state bars echo RESOLVED
expect_output "start" 'started echo' ctl start echo
expect_refusal "starting an ACTIVE component is refused" 1 'echo is ACTIVE already' ctl start echo
expect_output "reload" 'reloaded echo 1\.1 .* old library unmapped' ctl reload echo
expect_state bars echo ACTIVE
expect_output "status shows every field" 'path: +.*echo_v1\.so' ctl status echo
expect_output "uninstall" 'uninstalled log_b; library unmapped' ctl uninstall log_b
expect_state bars log_b ABSENT
expect_output "install a library under a new name" 'installed and started log_c' \
  ctl install "$DIDDY_COMPONENTS/command_log.so" --name log_c
expect_refusal "installing a second component of one name is refused" 1 "already installed" \
  ctl install "$DIDDY_TEST_COMPONENTS/echo_v2.so"
expect_refusal "a component built for another ABI is refused" 1 "built for diddy component ABI [0-9]+, this host speaks ABI [0-9]+" \
  ctl install "$DIDDY_TEST_COMPONENTS/wrong_abi.so"
expect_refusal "a library that is no component is refused" 1 "not a diddy component" \
  ctl install "$DIDDY_TEST_COMPONENTS/not_a_component.so"
expect_refusal "an unknown component name is refused" 1 "no host has a component named 'ghost'" ctl stop ghost
expect_output "the host is still there" 'bars +echo +ACTIVE' ctl list

ctl --json list | python3 -c '
import json, sys
hosts = json.load(sys.stdin)
assert [h["host"] for h in hosts] == ["bars"], hosts
names = sorted(c["name"] for c in hosts[0]["components"])
assert names == ["echo", "log_c", "throws_in_start"], names
' || fail "--json list is not what the host has"
echo "ok - --json list"

kill -TERM "$PID_bars"
status=0
wait "$PID_bars" || status=$?
[ "$status" -eq 0 ] || fail "the host exited $status after SIGTERM"
order=$(grep -oE '(echo|log_c) is STOPPING' "$WORK/bars.log" | tail -2 | cut -d' ' -f1 | tr '\n' ' ')
[ "$order" = "log_c echo " ] || fail "stop order was '$order', expected the last started (log_c) first"
echo "ok - SIGTERM stops the last started first and the host exits 0"
