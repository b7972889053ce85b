#!/usr/bin/env bash
# Isolation is invisible to a component's peers: the same component gives the same messages
# on the bus in-process and isolated. diddy-ctl install --isolated and diddy-ctl isolate put
# it in a child host; a reload there runs new code in a new process.
source "$(dirname "$0")/lib.sh"

start_host bars --load "$DIDDY_TEST_COMPONENTS/echo_v1.so"
wait_for_state bars echo ACTIVE 5
probe pings 20 >"$WORK/in-process.txt" || fail "echo in-process did not answer 20 pings"
expect_output "uninstall the in-process echo" 'uninstalled echo' ctl uninstall echo
expect_output "install --isolated" "installed and started echo 1\.1 from .*echo_v1\.so in a child host \(pid [0-9]+\)" \
  ctl install --isolated "$DIDDY_TEST_COMPONENTS/echo_v1.so"
[ "$(component_field bars echo isolated)" = True ] || fail "install --isolated did not isolate echo"
probe pings 20 >"$WORK/isolated.txt" || fail "the isolated echo did not answer 20 pings"
diff "$WORK/in-process.txt" "$WORK/isolated.txt" || fail "the isolated echo's pongs differ from the in-process one's"
echo "ok - the same 20 pongs, field for field, in-process and isolated"

first=$(component_field bars echo child_pid)
expect_output "reload runs new code in a new child" \
  "reloaded echo 1\.1 .* in a child host \(pid [0-9]+\) .*state handed over.*the old code left with its process" ctl reload echo
[ "$(component_field bars echo child_pid)" != "$first" ] || fail "reload kept child $first"
running "$first" && fail "the old child $first still runs after the reload"
expect_output "the count went on across the reload" '^1 1 21$' probe pings 1

# The library that can never be unloaded: its reload says so and offers isolation.
expect_output "install the pinned echo" 'installed and started pinned' \
  ctl install --name pinned "$DIDDY_TEST_COMPONENTS/echo_pinned.so"
expect_output "its reload warns and points at diddy-ctl isolate" \
  'WARNING: .*diddy-ctl isolate pinned runs it in a child host' ctl reload pinned
expect_output "isolate restarts it in a child host" 'restarted pinned isolated .* in a child host \(pid [0-9]+\)' \
  ctl isolate pinned
[ "$(component_field bars pinned isolated)" = True ] || fail "pinned is not isolated after diddy-ctl isolate"
[[ "$(component_field bars pinned warning)" != *"diddy-ctl isolate"* ]] ||
  fail "pinned still offers isolation: $(component_field bars pinned warning)"
expect_refusal "isolating it again is refused" 1 'runs isolated already' ctl isolate pinned
