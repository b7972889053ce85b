# The warehouse under the traffic component, in lockstep, for one scenario of
# docs/traffic.md: robots placed where the scenario needs them, and the checks every scenario
# makes. Sourced after lib.sh.

# traffic_world "NAME X Y BEARING [VOLTS]"...: writes the world (one host: traffic, a stack per
# robot, the simulator) and starts it, from the repository's top (the maps are relative to it). A
# robot that misses one step's wait is then not waited for (lockstep_timeout_ms 1000). VOLTS is
# its battery at the start. TRAFFIC_LOADS adds components to the host's (e.g. '"dispatcher.so", '),
# TRAFFIC_SIMULATOR lines to [simulator], TRAFFIC_KEYS lines to [traffic]. TRAFFIC_RANGES=1 gives
# every robot the DiddyBorg's four HC-SR04s (RANGE_MODULES) and a range component for each: its
# pathfinder localises against the map.
traffic_world() {
  cd "$DIDDY_SOURCE_DIR"
  world_config "$@" >"$WORK/world.toml"
  start_host world --config "$WORK/world.toml"
  wait_for_list "traffic +- +ACTIVE"
  listed "traffic .*ACTIVE" || fail "traffic is not ACTIVE: $(ctl list)"
  trace_start "$WORK/world.csv" --all-robots
}

# world_config "NAME X Y BEARING [VOLTS]"...: traffic_world's config, on stdout.
world_config() {
  local loads="\"traffic.so\", ${TRAFFIC_LOADS:-}" robot name x y bearing
  for robot in "$@"; do
    read -r name x y bearing _ <<<"$robot"
    loads+=$(robot_stack_loads "$name")
  done
  printf '[host]\nname = "world"\nsim_time = true\nload = [%s"simulator.so"]\n' "$loads"
  world_tables "$@"
  for robot in "$@"; do
    read -r name x y bearing _ <<<"$robot"
    robot_stack_tables "$name" "$x" "$y" "$bearing"
  done
}

# world_tables "NAME X Y BEARING [VOLTS]"...: [traffic] and [simulator], with a
# [[simulator.robots]] table per robot.
world_tables() {
  local robot name x y bearing volts socket yaw names=""
  for robot in "$@"; do
    read -r name _ <<<"$robot"
    names+="${names:+, }\"$name\""
  done
  printf '[traffic]\nlanes = "maps/warehouse.lanes.toml"\nrobots = [%s]\n%s\n' "$names" "${TRAFFIC_KEYS:-}"
  printf '[simulator]\nrate = 0.0\nlockstep_timeout_ms = 1000\nmap = "maps/warehouse.yaml"\n%s\n' "${TRAFFIC_SIMULATOR:-}"
  if [ "${TRAFFIC_RANGES:-}" = 1 ]; then
    while read -r socket _ x y yaw; do
      printf '[[simulator.ultrasonic]]\nsocket = %s\nx_m = %s\ny_m = %s\nyaw_deg = %s\n' "$socket" "$x" "$y" "$yaw"
    done <<<"$RANGE_MODULES"
  fi
  for robot in "$@"; do
    read -r name x y bearing volts <<<"$robot"
    printf '[[simulator.robots]]\nname = "%s"\nstart_x = %s\nstart_y = %s\nstart_bearing_deg = %s\n' "$name" "$x" "$y" "$bearing"
    [ -z "$volts" ] || printf 'battery_volts = %s\n' "$volts"
  done
}

# robot_stack_loads NAME / robot_stack_tables NAME X Y BEARING: one robot's components (its
# magnetometer, accelerometer, pathfinder on traffic's grants, and robot) as a host's load entries,
# and their config tables: the same whichever host loads them.
# With TRAFFIC_RANGES=1, a range component per module of RANGE_MODULES too.
robot_stack_loads() {
  local kind socket name
  for kind in magnetometer accelerometer pathfinder robot; do printf '"%s-%s=%s.so", ' "$1" "$kind" "$kind"; done
  [ "${TRAFFIC_RANGES:-}" = 1 ] || return 0
  while read -r socket name _; do printf '"%s-%s=range.so", ' "$1" "$name"; done <<<"$RANGE_MODULES"
}
robot_stack_tables() {
  local kind socket name x y yaw
  printf '[%s-pathfinder]\nrobot = "%s"\ntraffic = true\nsource = "direct"\nmap = "maps/warehouse.yaml"\n' "$1" "$1"
  printf 'start_x = %s\nstart_y = %s\nstart_bearing_deg = %s\n' "$2" "$3" "$4"
  for kind in magnetometer accelerometer robot; do printf '[%s-%s]\nrobot = "%s"\n' "$1" "$kind" "$1"; done
  [ "${TRAFFIC_RANGES:-}" = 1 ] || return 0
  while read -r socket name x y yaw; do
    printf '[%s-%s]\nrobot = "%s"\nmodule = %s\nx_m = %s\ny_m = %s\nyaw_deg = %s\n' "$1" "$name" "$1" "$socket" "$x" "$y" "$yaw"
  done <<<"$RANGE_MODULES"
}

# The DiddyBorg's four HC-SR04s (docs/simulator-sensors.md): socket, name, x, y, yaw.
RANGE_MODULES="1 range_front 0.12 0.0 0.0
2 range_left 0.11 0.06 30.0
3 range_right 0.11 -0.06 -30.0
4 range_rear -0.12 0.0 180.0"

# move_and_wait NAME PLACE...: sends the robot and waits in the background for its arrival; its
# pid is in MOVE_PID, its output in $WORK/move-NAME.txt.
move_and_wait() {
  ctl --robot "$1" move "${@:2}" --wait --within 600 >"$WORK/move-$1.txt" 2>&1 &
  MOVE_PID=$!
}

# arrived PID NAME X Y: the move's diddy-ctl ended with the robot at its goal: its pathfinder
# claimed the arrival (exit 0), or stopped there unsure of its position (exit 4: the estimate has
# no absolute position, and its uncertainty grows with the distance driven); and the true robot
# stands within 0.25 m of the goal (X, Y).
arrived() {
  local status=0
  wait "$1" || status=$?
  [ "$status" -eq 0 ] || [ "$status" -eq 4 ] || fail "$2 did not arrive (exit $status): $(cat "$WORK/move-$2.txt"); $(ctl traffic)"
  wait_until_read "$TRACE_PID"
  python3 - "$WORK/world.csv" "$2" "$3" "$4" <<'PY' || fail "$2 is not at its goal ($3, $4): $(cat "$WORK/move-$2.txt")"
import csv, math, sys
truth = [row for row in csv.DictReader(open(sys.argv[1]))
         if row["channel"] == "DIDDY_GROUND_TRUTH" and row.get("robot") == sys.argv[2]]
x, y = float(truth[-1]["x"]), float(truth[-1]["y"])
off = math.hypot(x - float(sys.argv[3]), y - float(sys.argv[4]))
assert off <= 0.25, (x, y, off)
print(f"ok - {sys.argv[2]} stands {off:.3f} m from its goal")
PY
}

# no_contacts WHAT: no robot touched another or a wall (every robot's last ground truth counts 0).
no_contacts() {
  wait_until_read "$TRACE_PID"
  python3 - "$WORK/world.csv" "$1" <<'PY' || fail "a robot touched something: see $WORK/world.log"
import csv, sys
last = {}
for row in csv.DictReader(open(sys.argv[1])):
    if row["channel"] == "DIDDY_GROUND_TRUTH" and row.get("robot"):  # not a line still being written
        last[row["robot"]] = row
assert last, "no ground truth recorded"
touched = {name: row["contacts"] for name, row in last.items() if int(row["contacts"]) != 0}
assert not touched, touched
print(f"ok - {sys.argv[2]}: no robot touched another or a wall")
PY
}

# estimate_within METRES: every robot's estimate was within METRES of its true position at every
# step both were recorded.
estimate_within() {
  wait_until_read "$TRACE_PID"
  python3 - "$WORK/world.csv" "$1" <<'PY' || fail "an estimate drifted more than $1 m from its robot"
import csv, math, sys
truth, worst = {}, {}
for row in csv.DictReader(open(sys.argv[1])):
    if not row.get("robot") or not row.get("y"):  # a line still being written
        continue
    key = (row["robot"], row["utime"])
    if row["channel"] == "DIDDY_GROUND_TRUTH":
        truth[key] = (float(row["x"]), float(row["y"]))
    elif row["channel"] == "DIDDY_PHYSICAL_STATE" and key in truth:
        error = math.hypot(float(row["x"]) - truth[key][0], float(row["y"]) - truth[key][1])
        worst[key[0]] = max(worst.get(key[0], 0.0), error)
assert worst, "no estimate recorded beside its truth"
assert max(worst.values()) <= float(sys.argv[2]), worst
print("ok - every estimate within " + sys.argv[2] + " m of its robot: " +
      ", ".join(f"{name} {error:.3f} m at worst" for name, error in sorted(worst.items())))
PY
}

# longest_hold: the longest any robot has waited at a stop line, in robot seconds (the scenario's
# figure for bench/README.md; the goal of 10 s is the benchmark's, not the test's).
longest_hold() {
  ctl --json traffic | python3 -c 'import json, sys
robots = json.load(sys.stdin)["robots"]
print(max(r["longest_hold_s"] for r in robots))'
}

# robot_field NAME FIELD: the robot's field as traffic reports it (state, node, goal, ...).
robot_field() {
  ctl --json traffic | python3 -c 'import json, sys
print([r for r in json.load(sys.stdin)["robots"] if r["name"] == sys.argv[1]][0][sys.argv[2]])' "$1" "$2"
}

# dispatcher_host: the dispatcher in a host of its own, "dispatch" (its pid in PID_dispatch), and
# waits until it has read its tasks back from the whiteboard (a writer must run).
dispatcher_host() {
  printf '[host]\nname = "dispatch"\nsim_time = true\nload = ["dispatcher.so"]\n' >"$WORK/dispatch.toml"
  start_host dispatch --config "$WORK/dispatch.toml"
  wait_for_output '"ready": true' ctl task list --json
}

# task_field ID FIELD: the task's field as the dispatcher reports it ("" when it has no such task).
task_field() {
  ctl task list --json 2>/dev/null | python3 -c 'import json, sys
tasks = [t for t in json.load(sys.stdin)["tasks"] if t["id"] == int(sys.argv[1])]
print(tasks[0][sys.argv[2]] if tasks else "")' "$1" "$2"
}
# wait_for_task ID STATE SECONDS: until the task is in STATE, for at most SECONDS of wall time.
wait_for_task() {
  local deadline=$((SECONDS + $3))
  until [ "$(task_field "$1" state)" = "$2" ]; do
    [ $SECONDS -lt $deadline ] || fail "task $1 is not $2 after $3 s: $(ctl task list)"
    sleep 0.5
  done
}
