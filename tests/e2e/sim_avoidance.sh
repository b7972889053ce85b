#!/usr/bin/env bash
# The robot meets what its map does not have, in batch runs of the real components: three
# simulated HC-SR04s on the front bumper, a range component for each, the pathfinder planning
# on its map. A box across the planned route is seen, the route planned again around it, and
# the robot arrives without a contact; a robot whose way out the sensors find closed stops,
# says it is boxed in, and touches nothing.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"  # the maps are relative to the working directory: the shipped maps/
sensing_config() {  # sensing_config FILE OBSTACLES GOAL_X GOAL_Y
  cat >"$1" <<TOML
[host]
sim_time = true
load = ["magnetometer.so", "accelerometer.so", "range_front=range.so", "range_left=range.so",
        "range_right=range.so", "pathfinder.so", "robot.so", "simulator.so"]
[simulator]
rate = 0.0
lockstep_timeout_ms = 10000
start_x = 1.0
start_y = 1.0
start_bearing_deg = 90.0
map = "maps/arena.yaml"
obstacles = $2
$(front_range_sensors)
[pathfinder]
start_x = 1.0
start_y = 1.0
source = "direct"
map = "maps/arena.yaml"
[batch]
goto = [$3, $4]
within_robot_s = 600
TOML
}

# A box across the straight line east, which the robot's map does not have.
sensing_config "$WORK/around.toml" '[[2.4, 0.6, 2.8, 1.5]]' 4.0 1.0
"$DIDDY_BIN/diddy-host" --config "$WORK/around.toml" --batch "$WORK/around.lcmlog" >"$WORK/around.txt" 2>"$WORK/around.err" ||
  fail "the robot did not arrive around the obstacle: $(cat "$WORK/around.txt"; grep -E 'warn|error|route' "$WORK/around.err")"
grep -Eq "the route was blocked at \\([0-9.]+, [0-9.]+\\): planned again" "$WORK/around.err" ||
  fail "no replan around what the sensors saw: $(grep -E 'pathfinder' "$WORK/around.err")"
grep -q "contacts with walls and obstacles 0$" "$WORK/around.err" ||
  fail "the robot touched the obstacle: $(grep -E 'ran into|contacts' "$WORK/around.err")"
venv=${DIDDY_BROWSER_VENV:-$DIDDY_BUILD_DIR/browser-venv}
"$venv/bin/python" -c 'import lcm' 2>/dev/null ||
  fail "no Python venv with LCM's lcm module at $venv: run scripts/run-tests.sh (or scripts/browser-test-env.sh)"
PYTHONPATH=$DIDDY_LCMTYPES_PYTHON "$venv/bin/python" - "$WORK/around.lcmlog" <<'PY' ||
import sys
import lcm
from diddy.ground_truth_t import ground_truth_t
from diddy.measurement_t import measurement_t
from diddy.route_t import route_t
events = list(lcm.EventLog(sys.argv[1], "r"))
truth = [ground_truth_t.decode(e.data) for e in events if e.channel == "DIDDY_GROUND_TRUTH"]
# It went round the box: north of it (the box spans y 0.6 to 1.5) while passing x 2.4 to 2.8.
beside = [t for t in truth if 2.3 < t.x < 2.9]
assert beside and all(t.y > 1.5 for t in beside), min(t.y for t in beside)
assert truth[-1].contacts == 0, truth[-1].contacts
ranges = [measurement_t.decode(e.data) for e in events if e.channel == "DIDDY_MEASUREMENT"]
ranges = [m for m in ranges if m.sensor.startswith("range_")]
assert {m.sensor for m in ranges} == {"range_front", "range_left", "range_right"}, {m.sensor for m in ranges}
echoes = [m for m in ranges if dict((l.description, l.value) for l in m.loads)["echo"] == 1.0]
assert echoes, "no range measurement heard an echo"
routes = [route_t.decode(e.data) for e in events if e.channel == "DIDDY_ROUTE"]
assert any(r.state == route_t.REPLANNED for r in routes), sorted({r.state for r in routes})
PY
  fail "the run's messages do not show the way round the obstacle"
echo "ok - a box the map does not have is seen, planned around, and the robot arrives without a contact"

# Boxes close the robot in: its map says the way is open, its sensors find it shut.
sensing_config "$WORK/boxed.toml" '[[1.3, 0.2, 1.6, 1.8], [0.2, 1.3, 1.6, 1.6], [0.2, 0.2, 1.6, 0.55]]' 4.0 1.0
status=0
"$DIDDY_BIN/diddy-host" --config "$WORK/boxed.toml" --batch /dev/null >"$WORK/boxed.txt" 2>"$WORK/boxed.err" || status=$?
[ "$status" -ne 0 ] || fail "a robot boxed in reported an arrival: $(cat "$WORK/boxed.txt")"
grep -Eq "boxed in: the route was blocked at .* and no other route reaches \\(4, 1\\): .*stopped and dropped the route" "$WORK/boxed.err" ||
  fail "the pathfinder did not say it is boxed in: $(grep -E 'pathfinder' "$WORK/boxed.err")"
grep -q "contacts with walls and obstacles 0$" "$WORK/boxed.err" ||
  fail "the boxed-in robot touched something: $(grep -E 'ran into|contacts' "$WORK/boxed.err")"
echo "ok - a robot its sensors find boxed in stops, says so, and touches nothing"
