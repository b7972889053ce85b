# Helpers for the calibration tests: a simulated robot whose magnetometer has a hard-iron
# offset, and the check of its bearing against the simulator's truth.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# diddy-ctl paces its engine powers by the wall clock, 40 ms apart: 200 ms of sim time at 5x,
# too near the simulator's 250 ms deadman for a busy machine, whose late power would stop the
# turn for a moment. The calibrations' simulators give it room.
CALIBRATE_DEADMAN="deadman_ms = 1000"

# calibrate_config FILE [MAGNETOMETER_KEYS] [SIMULATOR_KEYS]: the simulation loop at 5x real
# time (diddy-ctl publishes the engine power on the wall clock, and lockstep would wait for the
# robot's answer to every step), the magnetometer offset by [12, -7, 0] uT in the body frame;
# SIMULATOR_KEYS are more lines for [simulator] (motor_field_ut = 2.0).
calibrate_config() {
  local file=$1 magnetometer_keys=${2:-calibration_file = \"calibration.toml\"} simulator_keys=${3:-}
  sim_config "$file" 5.0 "mag_bias_ut = [12.0, -7.0, 0.0]
mag_noise_ut = 0.1
seed = 3
$CALIBRATE_DEADMAN
$simulator_keys"
  printf '[magnetometer]\n%s\n' "$magnetometer_keys" >>"$file"
}

# motor_field LOG POWER: the simulator's motors' field at the compass while the robot turns
# counter-clockwise at POWER % (left -P, right +P; clockwise the opposite), from the draws it
# logs at the start ("motor field at full power left (x, y, z) right (x, y, z) uT"): "X Y",
# uT in the body frame.
motor_field() {
  python3 - "$1" "$2" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
vector = r"\((-?[0-9.]+), (-?[0-9.]+), (-?[0-9.]+)\)"
match = re.search(f"motor field at full power left {vector} right {vector}", text)
if not match:
    sys.exit(f"no motor field logged in {sys.argv[1]}")
left = [float(v) for v in match.groups()[0:3]]
right = [float(v) for v in match.groups()[3:6]]
power = float(sys.argv[2]) / 100.0
print(f"{(right[0] - left[0]) * power:.4f} {(right[1] - left[1]) * power:.4f}")
PY
}

# bearing_errors TRACE: the magnetometer's bearing (the pathfinder's estimate takes it as it
# is) against the true one, for every utime both have: "MEAN MAX COUNT" in degrees.
bearing_errors() {
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
truth = {r["utime"]: float(r["bearing_deg"]) for r in rows if r["channel"] == "DIDDY_GROUND_TRUTH"}
errors = [abs((float(r["bearing_deg"]) - truth[r["utime"]] + 180.0) % 360.0 - 180.0)
          for r in rows if r["channel"] == "DIDDY_PHYSICAL_STATE" and r["utime"] in truth]
print(f"{sum(errors) / max(len(errors), 1):.3f} {max(errors, default=0.0):.3f} {len(errors)}")
PY
}

# trace_for SECONDS FILE: the run for a while, as CSV.
trace_for() {
  "$DIDDY_BIN/diddy-trace" --duration "$1" --output "$2"
}
