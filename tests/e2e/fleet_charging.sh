#!/usr/bin/env bash
# A robot low on battery charges before its task, in lockstep through the real dispatcher,
# traffic and simulator: r1 starts at dock-1 with 8.5 V, below low_battery_volts (11.0), and sets
# off for the nearest charger, bay-1. Its task is assigned "after charging at bay-1"; the simulator
# charges it there, and only at charged_volts (11.8) does it set off for the pickup. The battery
# drains with the motors on the way.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
start_whiteboard_writer "$WORK/whiteboard.db"
# It charges at 0.01 V/s: 330 s of robot time from 8.5 V, longer than the task takes to be added.
TRAFFIC_SIMULATOR='lanes = "maps/warehouse.lanes.toml"
charge_v_per_s = 0.01
battery_motor_drain_v_per_s = 0.002' traffic_world "r1 4.25 0.35 270.0 8.5"  # dock-1, facing west
dispatcher_host
wait_for_output "^r1 +idle" ctl traffic
wait_for_output '"volts": 8\.[45]' ctl task list --json  # the dispatcher has heard the battery
expect_output "a task" "^task 1 added: shelf-1-low to dock-2" ctl task add shelf-1-low dock-2
wait_for_task 1 delivered 400
echo "ok - task 1 delivered"
# In lockstep a charge is over in a few seconds of wall time: the dispatcher's log tells the order.
python3 - "$WORK/dispatch.log" <<'PY' || fail "r1 did not charge before its task: $(grep -E 'r1: |task 1' "$WORK/dispatch.log")"
import re, sys
lines = open(sys.argv[1]).read().splitlines()
def first(pattern):
    found = [i for i, line in enumerate(lines) if re.search(pattern, line)]
    assert found, f"no line matches {pattern!r}"
    return found[0]
low = first(r"r1: battery 8\.\d+ V, below low_battery_volts 11\.00")
charging = first(r"r1: charging at bay-1 from")
charged = first(r"r1: charged \((11\.[89]|12\.0)\d* V\) at bay-1")
to_pickup = first(r"task 1: to_pickup \(r1\)")
assert low < charging < charged < to_pickup, (low, charging, charged, to_pickup)
print("ok - r1 went to bay-1, charged to charged_volts, and only then set off for the pickup")
PY
volts=$(ctl task list --json | python3 -c 'import json, sys
print("%.2f" % [r for r in json.load(sys.stdin)["robots"] if r["name"] == "r1"][0]["volts"])')
python3 -c "import sys; assert 11.0 < float(sys.argv[1]) < 11.8, sys.argv[1]" "$volts" ||
  fail "r1's battery after the task is $volts V: it should have drained on the way from the 11.8 V it left the charger with"
echo "ok - r1's battery drained on the task, to $volts V"

wait_until_read "$TRACE_PID"
python3 - "$WORK/world.csv" <<'PY' || fail "r1 was never at the charger"
import csv, math, sys
truth = [row for row in csv.DictReader(open(sys.argv[1])) if row["channel"] == "DIDDY_GROUND_TRUTH" and row.get("robot") == "r1"]
nearest = min(math.hypot(float(r["x"]) - 1.35, float(r["y"]) - 1.45) for r in truth)
assert nearest <= 0.2, nearest
print(f"ok - r1 stood {nearest:.3f} m from bay-1's charger")
PY
no_contacts "a robot charging before its task"

wait_until_read "$WRITER_PID"
python3 - "$WORK/whiteboard.db" <<'PY' || fail "the whiteboard does not tell the task's story"
import sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
story = [tuple(row) for row in db.execute("SELECT event, detail FROM task_event WHERE task_id = 1 ORDER BY id")]
assert [event for event, _ in story] == ["submitted", "assigned", "to_pickup", "loading", "to_dropoff", "unloading",
                                         "delivered"], story
assert "after charging at bay-1 (8." in story[1][1], story[1]
print("ok - the assignment says r1 charges first; charging is no step of the task: the whiteboard has its seven")
PY
trace_stop
