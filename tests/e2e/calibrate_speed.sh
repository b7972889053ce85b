#!/usr/bin/env bash
# diddy-ctl calibrate speed on a simulated robot whose top speed is 0.1 m/s (the thesis's is
# 0.08): it stops the robot component, drives straight at 100 %, brakes until the accelerometer
# says it stands, says what the simulator says it drove, asks how far it drove (answered on
# standard input with that), finds 0.1 m/s within 1 %, writes [pathfinder.speed] into
# calibration.toml (keeping the rotation part and the other tables), starts the robot again and
# reloads the pathfinder. With --distance it does not ask.
#
# The tolerance: the simulator drives the estimator's model exactly (0.01 m/s^2 up, 0.04 down,
# its defaults and the command's), the distance is its own to 0.1 mm of about 2.6 m, and the
# time the power was on comes from the measurements' utime, which is the simulator's: off by
# a step or two (10 ms each) at either end and by what diddy-ctl hears late at 5x real time,
# some 0.1 s of 30 s at worst on a busy machine (0.4 % of the speed). 1 % is room for that,
# never for the thesis's 0.08.
source "$(dirname "$0")/calibrate_motion_lib.sh"

cd "$WORK"
motion_config "$WORK/sim.toml" "top_speed_mps = 0.1"
cat >calibration.toml <<'TOML'
[magnetometer]        # another calibration's table: kept
offset_ut = [0.0, 0.0, 0.0]

[pathfinder.rotation] # the other part of the pathfinder's table: kept
power_percent = [100.0]
dps = [22.7]
TOML
start_motion_host

status=0
calibrate_speed_answering speed.txt --seconds 6 || status=$?
cat speed.txt
[ "$status" -eq 0 ] || fail "calibrate speed exited $status: $(cat speed.txt)"
for line in "calibrating the speed of pathfinder at 100 % \(table \[pathfinder.speed\] of $WORK/calibration.toml\)" \
  "mark where the robot stands" "stopped robot on host sim: diddy-ctl drives the motors" \
  "driving straight at 100 % \(100 %, 100 %\) for 6 s, seconds so far: 1 2 3 4 5 6" \
  "braking: stood after [0-9.]+ s \(its accelerometer still within 0.01 m/s\^2 for 0.5 s\)" \
  "stopped driving; started robot on host sim again" "the simulator says: [0-9]+\.[0-9]{4} m" "How far did it drive, in metres\? " \
  "from [0-9]+\.[0-9]+ m with the power on for [0-9]+\.[0-9]+ s of the robot's clock" \
  "assuming the estimator's model: it accelerates at 0.01 m/s\^2 \(--acceleration-mps2\) to the speed, holds it, and brakes at 0.04 m/s\^2 \(--braking-mps2\): d = v\*T - v\^2/\(2A\) \+ v\^2/\(2B\)" \
  "wrote \[pathfinder.speed\] to $WORK/calibration.toml: 100 % 0\.(099|100)[0-9] m/s" "reloaded pathfinder"; do
  grep -Eq -- "$line" speed.txt || fail "calibrate speed did not say /$line/: $(cat speed.txt)"
done
speed=$(sed -nE 's/.*speed at 100 %: ([0-9.]+) m\/s.*/\1/p' speed.txt)
python3 -c "import sys; sys.exit(0 if abs($speed - 0.1) <= 0.001 else 1)" || fail "the speed found is $speed m/s, not the simulator's 0.1"
echo "ok - the speed at 100 % is $speed m/s, the simulator's top_speed_mps within 1 %"

python3 - calibration.toml <<'PY' || fail "the calibration file is not as expected: $(cat calibration.toml)"
import sys, tomllib
cal = tomllib.loads(open(sys.argv[1]).read())
assert cal["magnetometer"] == {"offset_ut": [0.0, 0.0, 0.0]}, cal
assert cal["pathfinder"]["rotation"] == {"power_percent": [100.0], "dps": [22.7]}, cal  # the other part, kept
speed = cal["pathfinder"]["speed"]
assert speed["power_percent"] == [100.0] and abs(speed["mps"][0] - 0.1) <= 0.001, speed
point = speed["fit"]["power_100"]
assert 2.0 < point["distance_m"] < 3.0 and abs(point["distance_m"] - point["simulator_m"]) < 1e-4, point
assert 12.0 < point["seconds"] < 31.0 and point["clock"] == "robot", point  # the robot's clock, not the 6 wall seconds
assert point["acceleration_mps2"] == 0.01 and point["braking_mps2"] == 0.04 and "calibrate speed" in point["by"], point
PY
echo "ok - calibration.toml holds the speed, the distance, the time and the command, the rotation part and the other table"

for component in robot magnetometer accelerometer simulator pathfinder; do expect_state sim $component ACTIVE; done
expect_pathfinder_reloaded
# The host writes the line as the new pathfinder starts, maybe a moment after the reload's answer.
wait_for_output "motor model: speed .*\[pathfinder\.speed\]: (0\.099|0\.1)[0-9]* m/s at 100 %" cat "$WORK/sim.log"
grep -Eq "motor model: speed .*\[pathfinder\.speed\]: (0\.099|0\.1)[0-9]* m/s at 100 %" "$WORK/sim.log" ||
  fail "the reloaded pathfinder did not say it took the speed from the file: $(grep 'motor model' "$WORK/sim.log")"
echo "ok - the pathfinder was reloaded and reads the file it was given"

# --distance: it does not ask. A dry run at 50 % writes nothing.
cp calibration.toml written.toml
ctl calibrate speed --power 50 --seconds 2 --distance 0.4 --dry-run </dev/null >given.txt 2>&1 ||
  fail "calibrate speed --distance failed: $(cat given.txt)"
grep -q "How far" given.txt && fail "with --distance it still asked: $(cat given.txt)"
grep -Eq "distance: 0.4 m \(--distance\)" given.txt && grep -Eq "speed at 50 %: 0\.[0-9]+ m/s" given.txt &&
  grep -q "the file had: 100 % 0\.[0-9]* m/s" given.txt && grep -q "dry run: nothing written, nothing reloaded" given.txt ||
  fail "calibrate speed --distance --dry-run: $(cat given.txt)"
cmp -s calibration.toml written.toml || fail "a dry run changed the file"
echo "ok - with --distance it does not ask, and a dry run writes nothing"
expect_state sim robot ACTIVE
