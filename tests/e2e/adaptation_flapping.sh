#!/usr/bin/env bash
# A flapping condition fires at most once per hold plus cooldown, in lockstep: a spare compass
# (sim_mag, which no component reads) goes silent for 0.4 s and back for 0.4 s, nine times;
# the rule "silent 200 ms" with cooldown_ms = 1500 holds in every silence, but fires at most
# once per 1.5 s, and still more than once (it clears and fires again), and never after the
# last silence, however far behind the host's clock the component's queue is.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/adaptation_lib.sh"

faults=""
for k in $(seq 0 8); do
  faults+="[[simulator.fault]]
at_s = $(python3 -c "print(5.0 + 0.8 * $k)")
sensor = \"sim_mag\"
kind = \"silent\"
[[simulator.fault]]
at_s = $(python3 -c "print(5.4 + 0.8 * $k)")
sensor = \"sim_mag\"
kind = \"recover\"
"
done
cat >"$WORK/flapping.toml" <<TOML
[host]
sim_time = true
load = ["$DIDDY_COMPONENTS/magnetometer.so", "$DIDDY_COMPONENTS/accelerometer.so",
        "$DIDDY_COMPONENTS/pathfinder.so", "$DIDDY_COMPONENTS/robot.so",
        "$DIDDY_COMPONENTS/adaptation.so", "$DIDDY_COMPONENTS/simulator.so"]
[magnetometer]
input_sensor = "sim_mag_b"       # the robot's compass; sim_mag is the spare that flaps
[pathfinder]
source = "direct"
[[adaptation.rule]]
name = "flap"
when = "DIDDY_RAW_MAG[sim_mag] silent 200 ms"
cooldown_ms = 1500
do = "log the spare compass is silent"
[simulator]
rate = 0.0
magnetometers = ["sim_mag", "sim_mag_b"]
$faults
TOML
start_host flapping --config "$WORK/flapping.toml"
# Until the simulation is past the last silence (12.8 s + 1 s of start).
for _ in $(seq 150); do
  now=$(ctl --json --timeout 3 adaptation | python3 -c 'import json, sys; print(json.load(sys.stdin)[0]["utime"])' || echo 0)
  [ "$now" -gt 14500000 ] && break
  sleep 0.2
done
[ "$now" -gt 14500000 ] || fail "the simulation did not reach 14.5 s within 30 s (at $now)"
decisions >"$WORK/decisions"
python3 - "$WORK/decisions" <<'PY' || fail "the flapping rule fired too often or not again: $(cat "$WORK/decisions")"
import sys
fires = [int(line.split()[0]) for line in open(sys.argv[1]) if line.split()[1] == "flap:"]
gaps = [b - a for a, b in zip(fires, fires[1:])]
assert len(fires) >= 3, f"{len(fires)} fires in nine silences: it did not fire again after the cooldown"
assert all(gap >= 1_500_000 for gap in gaps), f"fires {gaps} us apart, less than hold + cooldown (1.5 s)"
assert len(fires) < 9, "it fired in every silence: the cooldown did nothing"
# The last silence ends at 12.8 s (11.8 s after the start): a fire later is a silence that
# never happened (judged by a clock ahead of what the component had handled).
assert all(f < 13_000_000 for f in fires), f"a fire at {max(fires)} us, after the last silence"
print(f"ok - nine silences, {len(fires)} fires, {[g // 1000 for g in gaps]} ms apart (hold + cooldown: 1500 ms)")
PY
