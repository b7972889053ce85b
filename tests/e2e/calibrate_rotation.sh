#!/usr/bin/env bash
# diddy-ctl calibrate rotation on a simulated robot that turns in place at 20 deg/s (the
# thesis's is 23): it stops the robot component, turns left and right at 100 %, fits the rate
# to the magnetometer's bearings within 0.1 deg/s, writes [pathfinder.rotation] into
# calibration.toml (keeping the speed part and the other tables), starts the robot again and
# reloads the pathfinder. Run again at 50 %, it merges the new point with the one there.
#
# The tolerance: the simulator turns at exactly rotation_dps from the first step of a turn, the
# fit leaves out the first second of each, and the compass's noise (0.1 uT on a 13.5 uT field,
# 0.4 deg a bearing) moves the slope of ~1900 bearings over 19 s by about 0.002 deg/s; 0.1 deg/s
# (0.5 %) is room for a measurement lost or late at a turn's ends, never for the thesis's 23.
source "$(dirname "$0")/calibrate_motion_lib.sh"

# The host and diddy-ctl share the working directory: --file's default and the pathfinder's
# calibration_file name the same file.
cd "$WORK"
motion_config "$WORK/sim.toml" "rotation_dps = 20.0"
cat >calibration.toml <<'TOML'
[magnetometer]       # another calibration's table: kept
offset_ut = [0.0, 0.0, 0.0]

[pathfinder.speed]   # the other part of the pathfinder's table: kept, fit and all
power_percent = [100.0]
mps = [0.0793]
[pathfinder.speed.fit]
by = "by hand"
TOML
start_motion_host

ctl --json calibrate rotation --powers 100 --seconds-per-power 4 >rotation.json 2>rotation.txt ||
  fail "calibrate rotation failed: $(cat rotation.txt rotation.json)"
cat rotation.txt
python3 - rotation.json <<'PY' || fail "the fitted rate is not the simulator's rotation_dps: $(cat rotation.json)"
import json, sys
fit = json.load(open(sys.argv[1]))
[power] = fit["powers"]
assert power["power_percent"] == 100, power
assert abs(power["dps"] - 20.0) <= 0.1, power["dps"]
assert abs(power["left"]["dps"] + 20.0) <= 0.1 and abs(power["right"]["dps"] - 20.0) <= 0.1, power
assert power["left"]["residual_deg"] < 1.0 and power["right"]["residual_deg"] < 1.0, power
assert power["left"]["bearings"] > 1000 and power["left"]["turned_deg"] < -300, power["left"]  # 19 s at 5x, round and past
assert fit["written"] and fit["reloaded"] == "pathfinder" and fit["magnetometer"] == "magnetometer", fit
assert fit["curve"]["power_percent"] == [100.0] and abs(fit["curve"]["dps"][0] - power["dps"]) <= 1e-4, fit["curve"]  # as the file has it: 6 digits
print(f"ok - fitted {power['dps']:.3f} deg/s (left {power['left']['dps']:+.3f}, right {power['right']['dps']:+.3f}), "
      f"residual {power['left']['residual_deg']:.2f} deg")
PY
for line in "calibrating the rotation of pathfinder \(table \[pathfinder.rotation\] of $WORK/calibration.toml\) from the bearings of magnetometer" \
  "stopped robot on host sim: diddy-ctl drives the motors" "turning left at 100 % \(-100 %, \+100 %\) for 4 s, deg so far: [0-9]+ [0-9]+" \
  "turning right at 100 % \(\+100 %, -100 %\)" "stopped turning; started robot on host sim again" \
  "rotation at 100 %: (19\.9[0-9]*|20(\.0[0-9]*)?) deg/s, the mean of left -[0-9.]+ and right \+[0-9.]+ deg/s \(they differ by [0-9.]+ deg/s" \
  "fit: left [0-9]+ bearings over [0-9.]+ s, residual 0\.[0-9]+ deg" "the file had" "wrote \[pathfinder.rotation\] to $WORK/calibration.toml: 100 % (19\.9[0-9]*|20(\.0[0-9]*)?) deg/s" \
  "reloaded pathfinder" "pathfinder reads \[pathfinder.rotation\] from $WORK/calibration.toml as it starts"; do
  if [ "$line" = "the file had" ]; then
    grep -q "$line" rotation.txt && fail "the file had no rotation part, yet calibrate says it had: $(cat rotation.txt)"
    continue
  fi
  grep -Eq -- "$line" rotation.txt || fail "calibrate rotation did not say /$line/: $(cat rotation.txt)"
done
grep -q "warning" rotation.txt && fail "a calibrated compass and even motors gave a warning: $(cat rotation.txt)"
echo "ok - calibrate rotation says what it did to the robot, the fit, the file and the reload"

python3 - calibration.toml <<'PY' || fail "the calibration file is not as expected: $(cat calibration.toml)"
import sys, tomllib
text = open(sys.argv[1]).read()
assert text.startswith("# The robot's calibration, written by `diddy-ctl calibrate`"), text[:100]
cal = tomllib.loads(text)
assert cal["magnetometer"] == {"offset_ut": [0.0, 0.0, 0.0]}, cal        # another table, kept
speed = cal["pathfinder"]["speed"]
assert speed == {"power_percent": [100.0], "mps": [0.0793], "fit": {"by": "by hand"}}, speed  # the other part, kept
rotation = cal["pathfinder"]["rotation"]
assert rotation["power_percent"] == [100.0] and abs(rotation["dps"][0] - 20.0) <= 0.1, rotation
fit = rotation["fit"]
assert fit["by"].startswith("diddy-ctl") and "--powers 100" in fit["by"] and "made" in fit, fit
point = fit["power_100"]
assert abs(point["left_dps"] + 20.0) <= 0.1 and abs(point["right_dps"] - 20.0) <= 0.1, point
assert point["magnetometer"] == "magnetometer" and point["settle_s"] == 1.0 and point["bearings"] > 2000, point
PY
echo "ok - calibration.toml holds the rotation rate and how it was found, the speed part and the other table"

for component in robot magnetometer simulator pathfinder; do expect_state sim $component ACTIVE; done
expect_pathfinder_reloaded
# The host writes the line as the new pathfinder starts, maybe a moment after the reload's answer.
wait_for_output "motor model: .*\[pathfinder\.rotation\]: (19\.9[0-9]*|20(\.0[0-9]*)?) deg/s at 100 %" cat "$WORK/sim.log"
grep -Eq "motor model: .*\[pathfinder\.rotation\]: (19\.9[0-9]*|20(\.0[0-9]*)?) deg/s at 100 %" "$WORK/sim.log" ||
  fail "the reloaded pathfinder did not say it took the rotation rate from the file: $(grep 'motor model' "$WORK/sim.log")"
echo "ok - the pathfinder was reloaded and reads the file it was given"

# Again at 50 %: the point is added beside the one at 100 %, which stays as it was.
ctl calibrate rotation --powers 50 --seconds-per-power 2 >again.txt 2>&1 || fail "the second calibration failed: $(cat again.txt)"
grep -Eq "the file had: 100 % (19\.9[0-9]*|20(\.0[0-9]*)?) deg/s" again.txt || fail "the second calibration did not say what the file had: $(cat again.txt)"
python3 - calibration.toml <<'PY' || fail "the second calibration's file: $(cat calibration.toml)"
import sys, tomllib
cal = tomllib.loads(open(sys.argv[1]).read())
rotation = cal["pathfinder"]["rotation"]
assert rotation["power_percent"] == [50.0, 100.0] and abs(rotation["dps"][1] - 20.0) <= 0.1 and rotation["dps"][0] > 0, rotation
assert "power_50" in rotation["fit"] and "power_100" in rotation["fit"] and "--powers 50" in rotation["fit"]["by"], rotation["fit"]
assert cal["pathfinder"]["speed"]["mps"] == [0.0793], cal
PY
echo "ok - calibrating at another power merges the point with the one there and keeps the speed part"
expect_state sim robot ACTIVE
expect_state sim pathfinder ACTIVE
