#!/usr/bin/env bash
# The deadman end to end: the drivers and the fake world run in one host, the robot component
# (with the pathfinder and the sensors) in another. kill -9 of the robot's host while the robot
# drives: the fake board's motors go off, the driver counts the deadman's trip, and the
# driver's host keeps running. (How soon is no wall-clock figure here: the exact 250 ms is
# proven on a fake clock in tests/unit/hardware/test_motor_safety.cpp, and bench/ measures the
# deadman scenario's latency.)
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/robot_lib.sh"

robot_profile thunderborg "$WORK/robot.toml"
# One profile, two hosts: the drivers' host loads the fake world and the drivers, the brain's
# host the rest, each from the same file.
python3 - "$WORK/robot.toml" "$WORK/drivers.toml" "$WORK/brain.toml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
load = re.search(r"^load = \[(.*?)\]", text, re.S | re.M)
paths = [p.strip().strip('"') for p in load.group(1).replace("\n", " ").split(",") if p.strip()]
drivers = [p for p in paths if re.search(r"(^|/)(fakes|hw)/", p)]
brain = [p for p in paths if p not in drivers and "adaptation" not in p and "command_log" not in p]
for out, name, chosen in ((sys.argv[2], "drivers", drivers), (sys.argv[3], "brain", brain)):
    body = text[:load.start()] + "load = [" + ", ".join(f'"{p}"' for p in chosen) + "]" + text[load.end():]
    body = re.sub(r'^name = "robot"', f'name = "{name}"', body, flags=re.M)
    open(out, "w").write(body)
PY
start_plain_host drivers --config "$WORK/drivers.toml"
start_plain_host brain --config "$WORK/brain.toml"
ctl goto 1.0 5.0 >/dev/null
# The tool's default bound (2 s) only catches motors that never stop.
"$DIDDY_BIN/fake-motors-watch" --kill "$PID_brain" >"$WORK/watch.txt" 2>&1 ||
  fail "the motors did not stop after kill -9 of the robot's host: $(cat "$WORK/watch.txt")"
echo "ok - $(cat "$WORK/watch.txt")"
kill -0 "$PID_drivers" || fail "the drivers' host died with the robot's"
wait_for_output "deadman trips: 1" ctl --host drivers status thunderborg
ctl --host drivers status thunderborg >"$WORK/status.txt"
grep -q "deadman trips: 1" "$WORK/status.txt" || fail "the driver did not count one deadman trip: $(cat "$WORK/status.txt")"
grep -q "deadman: tripped" "$WORK/status.txt" || fail "the driver does not show the deadman tripped: $(cat "$WORK/status.txt")"
echo "ok - the drivers' host keeps running and its status counts the deadman's trip"
