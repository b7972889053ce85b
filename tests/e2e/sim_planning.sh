#!/usr/bin/env bash
# The pathfinder with a map ([pathfinder] map, docs/planning.md): batch runs through the room's
# furniture and down a warehouse aisle arrive without a contact, on a planned route; goals in a
# wall, too near one and enclosed are refused with the reason, and nothing moves.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"  # the maps are relative to the working directory: the shipped maps/
planned_run() {  # planned_run NAME MAP X Y: the prototype run in direct mode, both on MAP, to (X, Y)
  local name=$1 map=$2 x=$3 y=$4
  sed -e 's|^source = "whiteboard".*$|source = "direct"|' -e "s|^\\[simulator\\]\$|[simulator]\\nmap = \"$map\"|" \
    -e "s|^\\[pathfinder\\]\$|[pathfinder]\\nmap = \"$map\"|" "$root/config/prototype-run.toml" >"$WORK/$name.toml"
  printf '\n[batch]\ngoto = [%s, %s]\nwithin_robot_s = 1200\n' "$x" "$y" >>"$WORK/$name.toml"
  [ "$(grep -c "^map = \"$map\"" "$WORK/$name.toml")" -eq 2 ] || fail "no [simulator] and [pathfinder] tables for the map"
  "$DIDDY_BIN/diddy-host" --config "$WORK/$name.toml" --batch /dev/null >"$WORK/$name.txt" 2>"$WORK/$name.err" ||
    fail "the planned run $name did not arrive: $(cat "$WORK/$name.txt"; grep -E 'warn|error' "$WORK/$name.err")"
  grep -Eq "GOTO \\($x, $y\\) accepted: planned [0-9.]+ m, [0-9]+ waypoints, on $map" "$WORK/$name.txt" ||
    fail "$name: no planned route in the answer: $(cat "$WORK/$name.txt")"
  grep -q "contacts with walls and obstacles 0$" "$WORK/$name.err" ||
    fail "$name: the robot touched something: $(grep -E 'ran into|contacts' "$WORK/$name.err")"
}

# The straight line from (1, 1) to (8.5, 8.5) crosses the room's furniture.
planned_run room maps/room.yaml 8.5 8.5
echo "ok - through the room's furniture to (8.5, 8.5) on a planned route, without a contact"
# Through the loading area and the cross aisle, then up an aisle 0.50 m wide.
planned_run warehouse maps/warehouse.yaml 6.1 8.5
echo "ok - down a warehouse aisle to (6.1, 8.5) on a planned route, without a contact"

sim_config "$WORK/live.toml" 20.0 'map = "maps/room.yaml"' 'map = "maps/room.yaml"'
start_host live --config "$WORK/live.toml"
expect_refusal "a goal inside a wall is refused with its pixel" 1 \
  "refused: pathfinder: refused GOTO \\(0.02, 8\\): the goal \\(0.02, 8.00\\) is inside the wall at pixel \\(0, 39\\) of .*room.pgm: choose a goal in free space" \
  ctl goto 0.02 8
expect_refusal "a goal too near a wall for the robot is refused with the clearance it needs" 1 \
  "too close for the robot: the robot.s centre must stay more than 0.18 m from obstacles, to turn in place" \
  ctl goto 0.15 8
ctl --json goto 2.5 3.5 >"$WORK/answer.json" || fail "goto (2.5, 3.5): $(cat "$WORK/answer.json")"
python3 - "$WORK/answer.json" <<'PY' || fail "the answer has no planned route: $(cat "$WORK/answer.json")"
import json, sys
answer = json.load(open(sys.argv[1]))["answers"][0]
assert answer["accepted"], answer
route = answer["route"]
assert len(route) >= 2 and route[-1] == [2.5, 3.5], route
PY
echo "ok - the answer to GOTO carries the planned route, the goal last"
kill -TERM "$PID_live"; wait "$PID_live" || true
