# Helpers for the tests of diddy-ctl calibrate rotation and speed: a simulated robot whose
# motor model differs from the thesis's, so that a calibration that finds it has measured it.
source "$(dirname "${BASH_SOURCE[0]}")/calibrate_lib.sh"

# motion_config FILE [SIMULATOR_KEYS]: the simulation loop at 5x real time (diddy-ctl
# publishes the engine power on the wall clock, and lockstep would wait for the robot's answer
# to every step), a little noise on the compass, and the pathfinder's motor model read from
# calibration.toml. SIMULATOR_KEYS: more lines for [simulator].
motion_config() {
  local file=$1 simulator_keys=${2:-}
  local pathfinder_keys='calibration_file = "calibration.toml"'
  sim_config "$file" 5.0 "mag_noise_ut = 0.1
seed = 3
$CALIBRATE_DEADMAN
$simulator_keys" "$pathfinder_keys"
}

# since_of HOST COMPONENT: when the component became ACTIVE (wall clock): a reload changes it.
since_of() {
  ctl --host "$1" --json list | python3 -c '
import json, sys
hosts = json.load(sys.stdin)
print(next((c["since_wall_utime"] for h in hosts for c in h["components"] if c["name"] == sys.argv[1]), 0))' "$2"
}

# start_motion_host: the host sim with $WORK/sim.toml (motion_config); once its pathfinder is
# ACTIVE, when it became so goes into PATHFINDER_SINCE for expect_pathfinder_reloaded.
start_motion_host() {
  start_host sim --config "$WORK/sim.toml"
  expect_state sim pathfinder ACTIVE
  PATHFINDER_SINCE=$(since_of sim pathfinder)
  sleep 1.1  # since is in whole seconds' worth of wall clock: a reload must show
}

# expect_pathfinder_reloaded: the pathfinder of sim became ACTIVE again after start_motion_host.
expect_pathfinder_reloaded() {
  local after
  after=$(since_of sim pathfinder)
  [ "$after" -gt "$PATHFINDER_SINCE" ] ||
    fail "the pathfinder was not reloaded: ACTIVE since $PATHFINDER_SINCE, still since $after"
}

# calibrate_speed_answering OUTPUT ARGS...: diddy-ctl calibrate speed ARGS, answering its
# question on standard input with what the simulator says the robot drove; everything it
# prints goes to OUTPUT. Exits as diddy-ctl does.
calibrate_speed_answering() {
  local output=$1
  shift
  python3 - "$output" "$DIDDY_BIN/diddy-ctl" calibrate speed "$@" <<'PY'
import re, subprocess, sys
output, command = sys.argv[1], sys.argv[2:]
with open(output, "w") as log:
    ctl = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    for line in ctl.stdout:
        log.write(line)
        log.flush()
        said = re.search(r"the simulator says: ([0-9.]+) m", line)
        if said:
            ctl.stdin.write(said.group(1) + "\n")  # read when it asks, after this line
            ctl.stdin.flush()
    ctl.stdin.close()
    sys.exit(ctl.wait())
PY
}
