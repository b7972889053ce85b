# Helpers for the calibration tests: a simulated robot whose magnetometer has a hard-iron
# offset, and the check of its bearing against the simulator's truth.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# calibrate_config FILE [MAGNETOMETER_KEYS] [ROBOT_LOADED]: the simulation loop at 5x real time
# (diddy-ctl publishes the engine power on the wall clock, and lockstep would wait for the
# robot's answer to every step), the magnetometer offset by [12, -7, 0] uT in the body frame.
calibrate_config() {
  local file=$1 magnetometer_keys=${2:-calibration_file = \"calibration.toml\"}
  sim_config "$file" 5.0 "mag_bias_ut = [12.0, -7.0, 0.0]
mag_noise_ut = 0.1
seed = 3"
  printf '[magnetometer]\n%s\n' "$magnetometer_keys" >>"$file"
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
