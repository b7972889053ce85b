#!/usr/bin/env bash
# The mistakes a user makes with isolation, and what they are told.
source "$(dirname "$0")/lib.sh"

expect_host_refusal() {
  local what=$1 pattern=$2
  shift 2
  local output status=0
  output=$("$DIDDY_BIN/diddy-host" --name mistaken --component-dir "$DIDDY_TEST_COMPONENTS" "$@" 2>&1) || status=$?
  [ "$status" -ne 0 ] || fail "$what: the host started"
  grep -Eq -- "$pattern" <<<"$output" || fail "$what: expected /$pattern/ in: $output"
  echo "ok - $what"
}

expect_host_refusal "--isolate of an instance that is not loaded" \
  '--isolate names "ehco", which is not one of the loaded instances \(echo\)' \
  --load "$DIDDY_TEST_COMPONENTS/echo_v1.so" --isolate ehco

cat >"$WORK/typo.toml" <<TOML
[echo]
isolated = true
[echo.isolation]
watchdog_msec = 500
TOML
start_host bars --config "$WORK/typo.toml" --load "echo=$DIDDY_TEST_COMPONENTS/echo_v1.so"
expect_output "a typo in the isolation table fails the instance, naming the key" \
  "unknown key 'watchdog_msec' at .*typo.toml:4 \(did you mean watchdog_ms\?\)" component_field bars echo error

for bad in 'watchdog_ms = 5:busy machine.s scheduling delays for hangs; use 0 \(no watchdog\) or at least 20' \
  'memory_limit_mb = 10:too little to start .*use 0 \(no limit\) or at least 64' \
  'restart_delay_ms = 500\nrestart_delay_max_ms = 100:restart_delay_max_ms \(100\) is below restart_delay_ms \(500\)'; do
  printf '[echo]\nisolated = true\n[echo.isolation]\n%b\n' "${bad%%:*}" >"$WORK/typo.toml"
  expect_refusal "reload with ${bad%%:*}: FAILED with the fix" 1 "${bad#*:}" ctl reload echo
  expect_state bars echo FAILED
done
printf '[echo]\nisolated = "yes"\n' >"$WORK/typo.toml"
expect_refusal "isolated must be a boolean" 1 'isolated must be true or false' ctl reload echo

rm -f "$WORK/typo.toml"
touch "$WORK/typo.toml"
expect_output "a fixed config loads again" 'reloaded echo' ctl reload echo
ctl uninstall echo >/dev/null

cp "$DIDDY_TEST_COMPONENTS/echo_v1.so" "$WORK/outside.so"
expect_refusal "install --isolated of a library outside the component directories" 1 \
  'not in a component directory of this host' ctl install --isolated "$WORK/outside.so"
expect_refusal "install --isolated of something that is no component" 1 'not a diddy component' \
  ctl install --isolated "$DIDDY_TEST_COMPONENTS/not_a_component.so"
expect_output "the host is still there" 'bars' ctl list

output=$("$DIDDY_BIN/diddy-child-host" --socket-fd 0 --library x.so --private-dir /tmp 2>&1 </dev/null) && fail "diddy-child-host ran by hand"
grep -q "it is not for running by hand" <<<"$output" || fail "diddy-child-host by hand says: $output"
echo "ok - diddy-child-host run by hand says what it is for"
