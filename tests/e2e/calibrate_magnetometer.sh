#!/usr/bin/env bash
# diddy-ctl calibrate magnetometer on the simulated robot whose magnetometer has a hard-iron
# offset of [12, -7, 0] uT and whose motors bend the field it sees (motor_field_ut): it turns
# the robot a full turn counter-clockwise and one clockwise with the robot component stopped,
# fits the offset to both turns together within 0.1 uT of the hard iron, where the motors'
# field cancels (one way it is off by that field, 0.9 uT, as each turn's own centre and
# --one-way show), measures that field, writes the fit into calibration.toml (keeping the
# file's other tables), starts the robot again and reloads the magnetometer, whose bearing
# then matches the simulator's truth. Run again, it rewrites the table and keeps z.
source "$(dirname "$0")/calibrate_lib.sh"

# The host and diddy-ctl share the working directory: calibration_file = "calibration.toml"
# and --file's default name the same file.
cd "$WORK"
calibrate_config "$WORK/sim.toml" 'calibration_file = "calibration.toml"' "motor_field_ut = 2.0"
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

trace_start calibrate.csv
ctl --json calibrate magnetometer >calibrate.json 2>calibrate.txt ||
  fail "calibrate failed: $(cat calibrate.txt calibrate.json)"
trace_stop
cat calibrate.txt
# Both turns happened: the engine power diddy-ctl published, and the robot's true bearing.
python3 - calibrate.csv <<'PY' || fail "the robot did not turn a full turn each way"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
powers = [(int(r["left_power"]), int(r["right_power"])) for r in rows if r["channel"] == "DIDDY_ENGINE_POWER"]
turning = [p for i, p in enumerate(powers) if p != (0, 0) and (i == 0 or p != powers[i - 1])]
assert turning[:2] == [(-30, 30), (30, -30)], turning[:5]
first = next(int(r["utime"]) for r in rows if r["channel"] == "DIDDY_ENGINE_POWER" and r["left_power"] == "-30")
bearings = [float(r["bearing_deg"]) for r in rows if r["channel"] == "DIDDY_GROUND_TRUTH" and int(r["utime"]) >= first]
turned, lowest = 0.0, 0.0  # compass degrees: counter-clockwise is down
for before, after in zip(bearings, bearings[1:]):
    turned += (after - before + 180.0) % 360.0 - 180.0
    lowest = min(lowest, turned)
assert lowest <= -360.0 and turned - lowest >= 360.0, (lowest, turned)
print(f"ok - the robot turned {-lowest:.0f} deg counter-clockwise, then {turned - lowest:.0f} deg clockwise")
PY
for line in "stopped robot on host sim" \
  "turning in place counter-clockwise \(left -30 %, right \+30 %\): 90 deg 180 deg 270 deg 360 deg, [0-9.]+ s" \
  "turning in place clockwise \(left \+30 %, right -30 %\): 90 deg 180 deg 270 deg 360 deg, [0-9.]+ s" \
  "started robot on host sim again" "a full turn each way, each swept at least 3[6-9][0-9] deg around the centre" \
  "hard-iron offset  x \+1[12]\.[0-9]+ uT, y -[67]\.[0-9]+ uT; z stays \+0\.000 uT \(a turn on the flat cannot find it" \
  "RMS residual      0\.[0-9]+ uT, [0-9.]+ % of the radius; about each turn's own centre 0\.[0-9]+ uT" \
  "turns' centres    counter-clockwise x \+[0-9.]+, y -[0-9.]+ uT; clockwise x \+[0-9.]+, y -[0-9.]+ uT" \
  "their difference  x [-+][0-9.]+, y [-+][0-9.]+ uT: twice the motors' field" \
  "the motors' field at 30 %: \([-+][0-9.]+, [-+][0-9.]+\) uT turning counter-clockwise, the opposite clockwise" \
  "verdict           good" "wrote \[magnetometer\] to $WORK/calibration.toml" \
  "reloaded magnetometer" "the magnetometer applies the new calibration"; do
  grep -Eq -- "$line" calibrate.txt || fail "calibrate did not say /$line/: $(cat calibrate.txt)"
done
echo "ok - calibrate says what it did to the robot, both turns, the fit and its quality, the motors' field, the file and the reload"

# The simulator's motors' field (motor_field_ut = 2.0 uT per side at full power, 4 times the
# XLoBorg profile's assumption, in directions drawn for seed 3): at 30 % turning
# counter-clockwise (-0.69, -0.63) uT, 0.93 uT, 4 deg of bearing on the 13.5 uT field. A
# turn's own centre is the hard iron plus that turn's field; both turns fitted together it
# cancels. What is left: the noise (0.1 uT per sample over some 5000 samples, 0.003 uT), the
# one sample each revolution has twice (1/360 of the field) and the samples at a standstill
# before the power of each turn arrives (a few, at one heading): 0.01 uT. Within 0.1 uT, a
# tenth of the field (0.4 deg of bearing), with room for a loaded machine, and a fit that
# cancelled less than nine tenths of the field fails. The motors' field measured (half the
# centres' difference) holds only the two turns' own noise: within 0.05 uT.
read -r field_x field_y < <(motor_field sim.log 30)
python3 - calibrate.json "$field_x" "$field_y" <<'PY' || fail "the fit is not the hard iron without the motors' field ($field_x, $field_y): $(cat calibrate.json)"
import json, math, sys
fit = json.load(open(sys.argv[1]))
field = (float(sys.argv[2]), float(sys.argv[3]))
hard_iron = (12.0, -7.0)
assert math.hypot(*field) > 0.5, f"the motors' field {field} is too weak for the test to show anything"
x, y, z = fit["offset_ut"]
error = math.hypot(x - hard_iron[0], y - hard_iron[1])
assert error <= 0.1 and z == 0.0, (fit["offset_ut"], error)
assert fit["verdict"] == "good" and fit["written"] and fit["reloaded"] == "magnetometer", fit
assert fit["swept_deg"] >= 360 and fit["samples"] > 200 and not fit["one_way"], fit
assert abs(fit["radius_ut"] - 13.5) <= 0.3, fit["radius_ut"]  # the simulator's horizontal field
assert fit["check"]["applies_new_calibration"], fit["check"]
turns = fit["turns"]
assert [t["direction"] for t in turns] == ["counter-clockwise", "clockwise"], turns
assert [(t["left_percent"], t["right_percent"]) for t in turns] == [(-30, 30), (30, -30)], turns
assert all(t["samples"] > 100 and t["swept_deg"] >= 360 for t in turns), turns
assert fit["power_percent"] == 30 and len(fit["motor_field_ut"]) == 2, fit
assert math.dist(fit["motor_field_ut"], field) <= 0.05, (fit["motor_field_ut"], field)
# What --one-way would have written: the counter-clockwise turn's own centre, off by its field.
for turn, sign in zip(turns, (1.0, -1.0)):
    expected = (hard_iron[0] + sign * field[0], hard_iron[1] + sign * field[1])
    assert math.dist(turn["offset_ut"], expected) <= 0.1, (turn, expected)
one_way = math.dist(turns[0]["offset_ut"], hard_iron)
print(f"ok - fitted offset ({x:.3f}, {y:.3f}) uT, {error:.3f} uT from the hard iron (12, -7); the motors' field at 30 % "
      f"({fit['motor_field_ut'][0]:.3f}, {fit['motor_field_ut'][1]:.3f}) uT against the simulator's "
      f"({field[0]:.3f}, {field[1]:.3f}); one way the offset would be {one_way:.3f} uT off; "
      f"radius {fit['radius_ut']:.2f} uT, rms {fit['rms_ut']:.3f} uT, {fit['turns_rms_ut']:.3f} about each turn's own centre")
PY
python3 - calibration.toml "$field_x" "$field_y" <<'PY' || fail "the calibration file is not as expected: $(cat calibration.toml)"
import math, sys, tomllib
text = open(sys.argv[1]).read()
assert text.startswith("# The robot's calibration, written by `diddy-ctl calibrate`"), text[:100]
cal = tomllib.loads(text)
assert cal["estimator"] == {"turn_dps_per_percent": 0.46}, cal  # another calibration's table, kept
mag = cal["magnetometer"]
assert math.dist(mag["offset_ut"][:2], (12.0, -7.0)) <= 0.1, mag
assert len(mag["scale"]) == 3 and all(abs(s - 1.0) < 0.02 for s in mag["scale"]), mag
fit = mag["fit"]
assert fit["sensor"] == "sim_mag" and fit["verdict"] == "good" and fit["by"].startswith("diddy-ctl"), fit
assert "made" in fit and fit["samples"] > 200 and fit["swept_deg"] >= 360, fit
assert fit["turns"] == ["counter-clockwise", "clockwise"] and fit["power_percent"] == 30, fit
assert math.dist(fit["motor_field_ut"], (float(sys.argv[2]), float(sys.argv[3]))) <= 0.05, fit
PY
echo "ok - calibration.toml holds the offsets, the scale, how they were made and the motors' field, and the other table"

for component in robot magnetometer simulator pathfinder; do expect_state sim $component ACTIVE; done
if listed "uncalibrated"; then fail "the reloaded magnetometer still says it is uncalibrated: $(ctl list)"; fi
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

# --one-way, as calibrate did before it turned both ways: one turn, and its offset holds the
# motors' field of that turn, about 0.9 uT off the hard iron. A dry run: the file stays.
cp calibration.toml calibration-before.toml
ctl --json calibrate magnetometer --one-way --dry-run >one-way.json 2>one-way.txt ||
  fail "calibrate --one-way failed: $(cat one-way.txt one-way.json)"
grep -q "turning in place counter-clockwise" one-way.txt && ! grep -q "turning in place clockwise" one-way.txt &&
  grep -q "counter-clockwise only (--one-way), swept" one-way.txt &&
  grep -q "motors' field     not measured (--one-way): the offset holds the field the motors make turning counter-clockwise at 30 %" one-way.txt &&
  grep -q "dry run: nothing written, nothing reloaded" one-way.txt || fail "calibrate --one-way: $(cat one-way.txt)"
cmp -s calibration.toml calibration-before.toml || fail "a dry run changed calibration.toml"
python3 - one-way.json "$field_x" "$field_y" <<'PY' || fail "the one-way fit is not off by the motors' field ($field_x, $field_y): $(cat one-way.json)"
import json, math, sys
fit = json.load(open(sys.argv[1]))
field = (float(sys.argv[2]), float(sys.argv[3]))
expected = (12.0 + field[0], -7.0 + field[1])
assert fit["one_way"] and len(fit["turns"]) == 1 and fit["motor_field_ut"] is None and not fit["written"], fit
assert fit["turns"][0]["direction"] == "counter-clockwise" and fit["verdict"] == "good", fit
assert math.dist(fit["offset_ut"][:2], expected) <= 0.1, (fit["offset_ut"], expected)
error = math.dist(fit["offset_ut"][:2], (12.0, -7.0))
assert abs(error - math.hypot(*field)) <= 0.1, (error, field)
print(f"ok - one way the offset is ({fit['offset_ut'][0]:.3f}, {fit['offset_ut'][1]:.3f}) uT, {error:.3f} uT off the "
      f"hard iron: the motors' field ({field[0]:.3f}, {field[1]:.3f}) uT; a dry run writes nothing")
PY

# Again: the table is rewritten (z kept from the file), the magnetometer follows; at 40 % the
# motors' field is 4/3 of that at 30 %.
python3 - calibration.toml <<'PY'
import re, sys
text = open(sys.argv[1]).read()
open(sys.argv[1], "w").write(re.sub(r"offset_ut = \[ ([^,]+), ([^,]+), [^\]]+\]", r"offset_ut = [ \1, \2, 0.25 ]", text))
PY
ctl reload magnetometer >/dev/null
ctl calibrate magnetometer --hard-iron-only --power 40 >again.txt 2>&1 || fail "the second calibration failed: $(cat again.txt)"
grep -q "z stays +0.250 uT" again.txt && grep -q "not fitted (--hard-iron-only)" again.txt &&
  grep -q "the magnetometer applies the new calibration" again.txt || fail "the second calibration: $(cat again.txt)"
grep -q "the motors' field at 40 %" again.txt || fail "the second calibration: $(cat again.txt)"
read -r field_x field_y < <(motor_field sim.log 40)
python3 - calibration.toml "$field_x" "$field_y" <<'PY' || fail "the second calibration's file: $(cat calibration.toml)"
import math, sys, tomllib
cal = tomllib.loads(open(sys.argv[1]).read())
assert cal["magnetometer"]["offset_ut"][2] == 0.25 and cal["magnetometer"]["scale"] == [1.0, 1.0, 1.0], cal
assert math.dist(cal["magnetometer"]["offset_ut"][:2], (12.0, -7.0)) <= 0.1, cal
fit = cal["magnetometer"]["fit"]
assert "--power 40" in fit["by"] and fit["power_percent"] == 40 and "estimator" in cal, cal
assert math.dist(fit["motor_field_ut"], (float(sys.argv[2]), float(sys.argv[3]))) <= 0.05, fit
PY
echo "ok - calibrating again rewrites the table, keeps z and the other table, and the magnetometer follows"
expect_state sim robot ACTIVE
