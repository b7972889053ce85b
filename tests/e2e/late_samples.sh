#!/usr/bin/env bash
# Late samples are used, not dropped: the loop split over three hosts in real time (the
# simulator, the accelerometer and the robot in one; the magnetometer in a second; the
# pathfinder in a third), and the magnetometer's host stalled for 300 ms, three times, while
# the robot drives. Its bearings then reach the pathfinder after newer accelerometer groups
# were processed (the pathfinder waits 80 ms for a group's other input at most), as on a LAN
# after a stall. The pathfinder takes them into their groups and filters again (it logs the
# first late sample it used, and every 1000th), drops none (a dropped one would be logged as
# later than max_lateness_ms), and the robot arrives. max_lateness_ms = 3000 here, so that
# however long a busy machine takes to run the stalled host again its bearings are in time;
# where exactly the bound lies (250 ms kept, 260 ms dropped) is tests/unit/pathfinder/test_late_samples.cpp's.
source "$(dirname "$0")/lib.sh"

write_config() {  # write_config FILE COMPONENT...: a real-time sim-time host with these components
  local file=$1
  shift
  local load=""
  for component in "$@"; do load+="${load:+, }\"$DIDDY_COMPONENTS/$component.so\""; done
  cat >"$file" <<TOML
[host]
sim_time = true
load = [$load]
[simulator]
rate = 1.0
start_x = 1.0
start_y = 1.0
start_bearing_deg = 90.0
[pathfinder]
start_x = 1.0
start_y = 1.0
source = "direct"
estimator = "fused"
max_lateness_ms = 3000
# The stall is about late samples, not silence: the robot is not stopped for a stalled compass.
stale_after_ms = 3000
TOML
}
# A table that names no instance of the host is shown as its problem: each host keeps its own.
write_config "$WORK/compass.toml" magnetometer
write_config "$WORK/planner.toml" pathfinder
write_config "$WORK/body.toml" accelerometer robot simulator
python3 - "$WORK" <<'PY'
import re, sys
work = sys.argv[1]
keep = {"compass": [], "planner": ["pathfinder"], "body": ["simulator"]}
for name, tables in keep.items():
    path = f"{work}/{name}.toml"
    text = open(path).read()
    parts = re.split(r"(?m)^(?=\[)", text)
    kept = [p for p in parts if p.startswith("[host]") or any(p.startswith(f"[{t}]") for t in tables)]
    open(path, "w").write("".join(kept))
PY

start_host compass --config "$WORK/compass.toml"
start_host planner --config "$WORK/planner.toml"
start_host body --config "$WORK/body.toml"

ctl --json goto 2.5 3.5 --wait --within 120 >"$WORK/goto.json" &
goto_pid=$!
sleep 12  # turning done, driving
compass_pid=$PID_compass
for _ in 1 2 3; do
  kill -STOP "$compass_pid"
  sleep 0.3
  kill -CONT "$compass_pid"
  sleep 3
done
wait "$goto_pid" || fail "the robot did not arrive after the stalls: $(cat "$WORK/goto.json")"

used=$(grep -c "used a late measurement" "$WORK/planner.log" || true)
[ "$used" -ge 1 ] || fail "the pathfinder used no late measurement: the stalls made none late?"
grep -q "later than max_lateness_ms" "$WORK/planner.log" && fail "a late sample was dropped: $(grep 'later than max_lateness_ms' "$WORK/planner.log" | head -1)"
echo "ok - the magnetometer's host stalled 3 x 300 ms: the pathfinder used its late bearings ($used log lines), dropped none, and the robot arrived"
