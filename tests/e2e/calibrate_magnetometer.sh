#!/usr/bin/env bash
# diddy-ctl calibrate magnetometer on the simulated robot whose magnetometer has a hard-iron
# offset of [12, -7, 0] uT: it turns the robot a full turn with the robot component stopped,
# fits the offset within 0.5 uT, writes it into calibration.toml (keeping the file's other
# tables), starts the robot again and reloads the magnetometer, whose bearing then matches
# the simulator's truth. Run again, it rewrites the table and keeps z.
source "$(dirname "$0")/calibrate_lib.sh"

# The host and diddy-ctl share the working directory: calibration_file = "calibration.toml"
# and --file's default name the same file.
cd "$WORK"
calibrate_config "$WORK/sim.toml"
cat >calibration.toml <<'TOML'
[estimator]          # another calibration's table: the magnetometer's write must keep it
turn_dps_per_percent = 0.46
TOML
start_host sim --config "$WORK/sim.toml"
wait_for_list "uncalibrated"
expect_output "an uncalibrated magnetometer says so in its status" \
  "magnetometer: uncalibrated: no \[magnetometer\] table in the calibration file $WORK/calibration.toml" ctl list

trace_for 1 before.csv
read -r mean max count < <(bearing_errors before.csv)
python3 -c "import sys; sys.exit(0 if $mean > 30 else 1)" || fail "uncalibrated, the bearing is only $mean deg off: the test shows nothing"
echo "ok - uncalibrated, the bearing is $mean deg off the truth ($count samples)"

ctl --json calibrate magnetometer >calibrate.json 2>calibrate.txt ||
  fail "calibrate failed: $(cat calibrate.txt calibrate.json)"
cat calibrate.txt
python3 - calibrate.json <<'PY' || fail "the fitted offsets are not the simulator's bias: $(cat calibrate.json)"
import json, sys
fit = json.load(open(sys.argv[1]))
x, y, z = fit["offset_ut"]
assert abs(x - 12.0) <= 0.5 and abs(y + 7.0) <= 0.5 and z == 0.0, fit["offset_ut"]
assert fit["verdict"] == "good" and fit["written"] and fit["reloaded"] == "magnetometer", fit
assert fit["swept_deg"] >= 360 and fit["samples"] > 100, fit
assert abs(fit["radius_ut"] - 13.5) <= 0.3, fit["radius_ut"]  # the simulator's horizontal field
assert fit["check"]["applies_new_calibration"], fit["check"]
print(f"ok - fitted offset ({x:.3f}, {y:.3f}) uT, radius {fit['radius_ut']:.2f} uT, rms {fit['rms_ut']:.3f} uT")
PY
for line in "stopped robot on host sim" "turning in place \(left -30 %, right \+30 %\): 90 deg 180 deg 270 deg 360 deg" \
  "started robot on host sim again" "hard-iron offset  x \+1[12]\.[0-9]+ uT, y -[67]\.[0-9]+ uT; z stays \+0\.000 uT \(a turn on the flat cannot find it" \
  "RMS residual      0\.[0-9]+ uT, [0-9.]+ % of the radius" "verdict           good" "wrote \[magnetometer\] to $WORK/calibration.toml" \
  "reloaded magnetometer" "the magnetometer applies the new calibration"; do
  grep -Eq -- "$line" calibrate.txt || fail "calibrate did not say /$line/: $(cat calibrate.txt)"
done
echo "ok - calibrate says what it did to the robot, the fit and its quality, the file and the reload"

python3 - calibration.toml <<'PY' || fail "the calibration file is not as expected: $(cat calibration.toml)"
import sys, tomllib
text = open(sys.argv[1]).read()
assert text.startswith("# The robot's calibration, written by `diddy-ctl calibrate`"), text[:100]
cal = tomllib.loads(text)
assert cal["estimator"] == {"turn_dps_per_percent": 0.46}, cal  # another calibration's table, kept
mag = cal["magnetometer"]
assert abs(mag["offset_ut"][0] - 12.0) <= 0.5 and abs(mag["offset_ut"][1] + 7.0) <= 0.5, mag
assert len(mag["scale"]) == 3 and all(abs(s - 1.0) < 0.02 for s in mag["scale"]), mag
fit = mag["fit"]
assert fit["sensor"] == "sim_mag" and fit["verdict"] == "good" and fit["by"].startswith("diddy-ctl"), fit
assert "made" in fit and fit["samples"] > 100 and fit["swept_deg"] >= 360, fit
PY
echo "ok - calibration.toml holds the offsets, the scale and how they were made, and the other table"

for component in robot magnetometer simulator pathfinder; do expect_state sim $component ACTIVE; done
if ctl list | grep -q "uncalibrated"; then fail "the reloaded magnetometer still says it is uncalibrated: $(ctl list)"; fi
trace_for 1 after.csv
read -r mean max count < <(bearing_errors after.csv)
python3 -c "import sys; sys.exit(0 if $count > 20 and $mean <= 1.0 and $max <= 2.0 else 1)" ||
  fail "calibrated, the bearing is $mean deg off the truth on average, $max at most ($count samples)"
echo "ok - calibrated, the bearing is $mean deg off the truth on average, $max at most ($count samples)"

# The robot component drives again, with the calibrated compass.
ctl --json goto 2.0 2.0 --wait --within 60 >goto.json || fail "the robot did not drive after the calibration: $(cat goto.json)"
distance=$(json_field "$(cat goto.json)" truth_distance_m)
python3 -c "import sys; sys.exit(0 if $distance < 0.25 else 1)" || fail "the calibrated robot stopped $distance m from (2, 2)"
echo "ok - after the calibration the robot drives to (2, 2) and stops $distance m from it"

# Again: the table is rewritten (z kept from the file), the magnetometer follows.
python3 - calibration.toml <<'PY'
import re, sys
text = open(sys.argv[1]).read()
open(sys.argv[1], "w").write(re.sub(r"offset_ut = \[ ([^,]+), ([^,]+), [^\]]+\]", r"offset_ut = [ \1, \2, 0.25 ]", text))
PY
ctl reload magnetometer >/dev/null
ctl calibrate magnetometer --hard-iron-only --power 40 >again.txt 2>&1 || fail "the second calibration failed: $(cat again.txt)"
grep -q "z stays +0.250 uT" again.txt && grep -q "not fitted (--hard-iron-only)" again.txt &&
  grep -q "the magnetometer applies the new calibration" again.txt || fail "the second calibration: $(cat again.txt)"
python3 - calibration.toml <<'PY' || fail "the second calibration's file: $(cat calibration.toml)"
import sys, tomllib
cal = tomllib.loads(open(sys.argv[1]).read())
assert cal["magnetometer"]["offset_ut"][2] == 0.25 and cal["magnetometer"]["scale"] == [1.0, 1.0, 1.0], cal
assert "--power 40" in cal["magnetometer"]["fit"]["by"] and "estimator" in cal, cal
PY
echo "ok - calibrating again rewrites the table, keeps z and the other table, and the magnetometer follows"
expect_state sim robot ACTIVE
