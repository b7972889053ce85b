#!/usr/bin/env bash
# One silent sensor stops the robot: the compass stopped while the robot turns must not leave
# it turning on a bearing estimate that no longer changes. The status names the silent sensor;
# when it comes back the robot carries on and arrives. Through the whiteboard, as the README's
# run command runs it.
source "$(dirname "$0")/lib.sh"

start_whiteboard_writer "$WORK/wb.db"
sim_config "$WORK/loop.toml" 2.0 "" "source = \"whiteboard\"
database = \"$WORK/wb.db\""
start_host silent --config "$WORK/loop.toml"

# (1, 1) facing east to (0.5, 1): a half turn first, about 8 s of robot time (4 s here).
ctl goto 0.5 1.0 >/dev/null
sleep 0.5
ctl --host silent stop magnetometer >/dev/null
wait_for_list "pathfinder: no bearing from 'magnetometer'"
expect_output "the silent compass is named in the pathfinder's status" \
  "pathfinder: no bearing from 'magnetometer' for [0-9]+ ms \(stale_after_ms = 500\): robot stopped; the acceleration still comes" \
  ctl list
trace_start "$WORK/stopped.csv"
sleep 1
trace_stop
python3 - "$WORK/stopped.csv" <<'PY' || fail "the robot went on turning with its compass silent"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
truth = [r for r in rows if r["channel"] == "DIDDY_GROUND_TRUTH"]
power = [r for r in rows if r["channel"] == "DIDDY_ENGINE_POWER"]
assert len(truth) > 50, f"only {len(truth)} true poses in 1 s"
bearings = [float(r["bearing_deg"]) for r in truth]
assert max(bearings) - min(bearings) < 0.01, f"the true bearing moved from {bearings[0]} to {bearings[-1]}"
assert power and all(r["left_power"] == "0" and r["right_power"] == "0" for r in power), "the engines were not off"
assert abs(bearings[-1] - 270.0) > 20.0, f"it stopped only at {bearings[-1]}, its destination's bearing"
print(f"ok - with the compass silent the robot stops mid-turn and stands still (true bearing {bearings[-1]:.1f}, engines off)")
PY

ctl start magnetometer >/dev/null
wait_until_gone "pathfinder: no bearing"
! listed "pathfinder: no bearing" || fail "the problem stayed after the compass came back"
echo "ok - the problem clears when the compass comes back"
expect_output "and the robot carries on to its destination" "^arrived at destination \(0.500000, 1.000000\)" \
  ctl goto 0.5 1.0 --wait --within 60

# All silent: the status says the sensors are missing, and that diddy-dbwriter is running.
ctl stop magnetometer >/dev/null
ctl stop accelerometer >/dev/null
# The writer is running is known once its next status comes (one a second) after its last commit.
wait_for_list "pathfinder: no measurement for.*is running but has committed nothing new"
expect_output "with every sensor silent the status blames them, not the running dbwriter" \
  "pathfinder: no measurement for [0-9]+ ms \(bearing from 'magnetometer', acceleration from 'accelerometer'\).*diddy-dbwriter on $WORK/wb.db is running but has committed nothing new" \
  ctl list
