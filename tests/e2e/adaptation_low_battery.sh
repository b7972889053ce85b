#!/usr/bin/env bash
# Self-adaptation, docs/adaptation.md's second example (config/adaptation/low-battery.toml), in
# lockstep: the simulated battery drains below 10.8 V at 18 s; held 2 s, the rule caps the
# power at 50 % and stops command_log; above 11.2 V at 48 s (hysteresis: not at 10.8) both
# come back. The robot drives meanwhile, and its engine power shows the cap.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/adaptation_lib.sh"

adaptation_example low-battery "$WORK/battery.toml"
# The simulator starts after the goto: in lockstep sim time runs as fast as the host can step,
# and the robot must drive before the cap at 21 s, however soon that comes in wall time.
sed -i 's|^sim_time = true$|&\nnot_started = ["simulator"]|' "$WORK/battery.toml"
grep -q '^not_started = \["simulator"\]' "$WORK/battery.toml" || fail "the config does not hold the simulator back"
trace_start "$WORK/run.csv"
start_host battery --config "$WORK/battery.toml"
ctl goto 2.5 3.5 >/dev/null
ctl start simulator >/dev/null
wait_for_decision "start command_log@battery ok"
trace_stop
# The simulation starts at 1 s of robot time: below 10.8 V (10.7) at 18 s + 1 s, held 2 s;
# above 11.2 V (11.3) at 48 s + 1 s.
expected="21000000 low-battery: limit_power 50 ok
21000000 low-battery: stop command_log@battery ok
49000000 low-battery: limit_power 100 ok
49000000 low-battery: start command_log@battery ok"
actual=$(cut -d' ' -f1-5 "$WORK/decisions")
[ "$actual" = "$expected" ] || fail "the decisions were
$actual
expected
$expected"
echo "ok - capped at 21 s of robot time (2 s below 10.8 V), lifted at 49 s (above 11.2 V), command_log stopped and started"
expect_state battery command_log ACTIVE

python3 - "$WORK/run.csv" <<'PY' || fail "the engine power does not show the cap"
import csv, sys
power = [(int(r["utime"]), abs(int(r["left_power"])), abs(int(r["right_power"])))
         for r in csv.DictReader(open(sys.argv[1])) if r["channel"] == "DIDDY_ENGINE_POWER"]
before = [max(l, r) for u, l, r in power if u < 21_000_000]
capped = [max(l, r) for u, l, r in power if 22_000_000 <= u < 49_000_000]
assert before and max(before) == 100, f"before the cap the robot never drove at full power: {max(before, default=None)}"
assert capped, "no engine power recorded while capped"
assert max(capped) == 50, f"while capped the power reached {max(capped)} %, expected at most and at times 50"
print(f"ok - full power before the cap, at most 50 % in {len(capped)} powers while capped")
PY
