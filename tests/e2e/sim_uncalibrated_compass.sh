#!/usr/bin/env bash
# An uncalibrated compass (the simulator's sensors = "xloborg": a hard iron larger than the
# Earth's horizontal field) and no magnetometer calibration: the magnetometer says so as it
# starts, and `goto 2.5 3.5`, which turned the robot for thousands of seconds, stops within
# seconds of robot time with the pathfinder saying why: the bearing does not follow the turn,
# calibrate the magnetometer. In lockstep, bounded by the robot's time, not the wall clock.
source "$(dirname "$0")/lib.sh"

sim_config "$WORK/xloborg.toml" 0.0 'sensors = "xloborg"'
start_host compass --config "$WORK/xloborg.toml"

wait_for_list "magnetometer: uncalibrated"
expect_output "the uncalibrated magnetometer warns as it starts, with the fix" \
  "magnetometer: uncalibrated: no calibration_file and no offset_ut, and the raw horizontal field is [0-9.]+ uT.*diddy-ctl calibrate magnetometer" \
  ctl list

ctl goto 2.5 3.5 >/dev/null
limit=$(($(host_utime compass) + 60000000))  # a minute of robot time: it stops in seconds
deadline=$((SECONDS + 60))                   # only ends a hang of the loop itself
until listed "pathfinder: .*the bearing does not follow the turn"; do
  [ "$(host_utime compass)" -lt "$limit" ] || fail "still turning after 60 s of robot time: $(ctl list)"
  [ $SECONDS -lt $deadline ] || fail "the simulation did not run on: $(ctl list)"
  sleep 0.1
done
expect_output "the pathfinder stops the turn and says the magnetometer needs calibrating" \
  "pathfinder: .*the bearing does not follow the turn.*the magnetometer needs calibrating: diddy-ctl calibrate magnetometer" \
  ctl list

trace_start "$WORK/stopped.csv"
wait_for_sim_time compass $(($(host_utime compass) + 2000000))
wait_until_read "$TRACE_PID"
trace_stop
python3 - "$WORK/stopped.csv" <<'PY' || fail "the robot went on turning"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
truth = [float(r["bearing_deg"]) for r in rows if r["channel"] == "DIDDY_GROUND_TRUTH"]
power = [r for r in rows if r["channel"] == "DIDDY_ENGINE_POWER"]
assert len(truth) > 50, f"only {len(truth)} true poses in 2 s"
assert max(truth) - min(truth) < 0.01, f"the true bearing moved from {truth[0]} to {truth[-1]}"
assert power and all(r["left_power"] == "0" and r["right_power"] == "0" for r in power), "the engines were not off"
print("ok - the robot stands, its engines off")
PY
lines=$(grep -c "pathfinder.*the bearing does not follow the turn" "$WORK/compass.log" || true)
[ "$lines" -le 2 ] || fail "said $lines times in the log, not once (and once as the status)"
echo "ok - said once in the log: $(grep -m1 "the bearing does not follow the turn" "$WORK/compass.log" | cut -c1-160)..."
