#!/usr/bin/env bash
# Two simulators on one bus (two simulations started without a bus of their own each): every
# host hears both clocks, follows one, and says plainly, in its log and in `diddy-ctl list`,
# what is wrong and the fix (each simulation on its own bus: the option), not once a tick.
source "$(dirname "$0")/lib.sh"

cat >"$WORK/sim.toml" <<TOML
[host]
sim_time = true
load = ["$DIDDY_COMPONENTS/simulator.so"]
[simulator]
rate = 1.0
TOML
start_host first --config "$WORK/sim.toml"
wait_for_list "first +simulator +ACTIVE"
start_host second --config "$WORK/sim.toml"
port=${LCM_DEFAULT_URL##*:}
port=${port%%\?*}
problem="two simulators publish DIDDY_CLOCK on udpm://[^ ]*: this host follows simulator \(pid [0-9]+ on [^)]*\) \(heard first\) and ignores simulator \(pid [0-9]+ on [^)]*\).*run each on a bus of its own, e.g. scripts/run-simulation.sh --name two --bus $((port + 1)) --panel-port 8081"
for host in first second; do
  wait_for_list "host $host: $problem"
  expect_output "host $host names both simulators and the fix in diddy-ctl list" "host $host: $problem" ctl list
done
grep -Eq "$problem" "$WORK/first.log" || fail "the first host did not log the second simulator"
echo "ok - and the first host logs it"
lines=$(grep -c "two simulators publish" "$WORK/first.log")
[ "$lines" -lt 5 ] || fail "the first host logged the second simulator $lines times: not throttled"
echo "ok - throttled: $lines log line(s) so far"
# A list request while both still tick; the host follows one clock, so its pid (followed) is the
# first host's own: the first host heard its simulator first.
first_pid=$(eval echo "\$PID_first")
grep -Eq "this host follows simulator \(pid $first_pid " <<<"$(ctl --host first list)" ||
  fail "the first host does not follow its own simulator, heard first: $(ctl --host first list)"
echo "ok - the first host keeps following its own simulator, the one it heard first"

kill -TERM "$(eval echo "\$PID_second")"
wait "$(eval echo "\$PID_second")" || fail "the second host did not exit 0"
wait_until_gone "host first: two simulators"
expect_output "the problem is over once the second simulator is gone" "first +simulator +ACTIVE" ctl list
grep -q "two simulators" <<<"$(ctl list)" && fail "the first host still names a second simulator: $(ctl list)"
echo "ok - and it is gone from the list"
