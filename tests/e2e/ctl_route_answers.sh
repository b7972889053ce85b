#!/usr/bin/env bash
# Every route command gets the pathfinder's answer: diddy-ctl prints it and exits 1 on a
# refusal, 3 when nobody answers. (That 5,000 refusals do not flood the log is fuzz_bus.sh's.)
source "$(dirname "$0")/lib.sh"

sim_config "$WORK/loop.toml" 10.0
# The simulator held back until the route's answers are checked: a robot standing at (1, 1)
# cannot reach (2, 2) before the waypoint is queued and the route cancelled, however slow the
# commands come.
sed -i 's/^sim_time = true$/&\nnot_started = ["simulator"]/' "$WORK/loop.toml"
grep -q '^not_started = \["simulator"\]' "$WORK/loop.toml" || fail "the config does not hold the simulator back"
start_host answers --config "$WORK/loop.toml"

expect_refusal "a destination outside the arena is refused, with the reason" 1 \
  "refused: pathfinder: refused GOTO \(12, 3\): outside the arena x \[0, 10\] y \[0, 10\]; route kept" ctl goto 12 3
expect_refusal "a waypoint outside the arena is refused too" 1 "refused: pathfinder: refused APPEND \(3, 30\)" \
  ctl goto --append 3 30
expect_output "a destination inside is accepted" "^pathfinder: GOTO \(2, 2\) accepted" ctl goto 2 2
expect_output "a waypoint is queued" "APPEND \(3, 3\) accepted: route has 2 waypoints" ctl goto --append 3 3
expect_output "cancel says what it dropped" "CANCEL accepted: dropped the route \(2 waypoints\)" ctl cancel
json=$(ctl --json goto 12 3 || true)
[ "$(json_field "$json" answers 0 accepted)" = False ] || fail "--json does not say the goto was refused: $json"
echo "ok - --json gives the answers"
ctl start simulator >/dev/null || fail "the simulator did not start"

ctl stop pathfinder >/dev/null
expect_refusal "with no pathfinder running, nobody answers" 3 "no pathfinder answered destination" \
  ctl --timeout 1 goto 2 2
ctl start pathfinder >/dev/null

expect_state answers pathfinder ACTIVE

# --json labels its times: a component's since is the wall clock, the host's utime its own clock.
json=$(ctl --json status pathfinder)
python3 - "$json" <<'PY' || fail "--json status does not say which clock its times are: $json"
import json, sys, time
host = json.loads(sys.argv[1])[0]
assert host["clock"] == "sim" and host["utime"] < 1e12, host  # simulated: seconds since the run began
component = host["components"][0]
assert "since_utime" not in component and abs(component["since_wall_utime"] / 1e6 - time.time()) < 3600, component
PY
echo "ok - --json names its clocks: the host's utime is simulated, a component's since_wall_utime the wall clock"
