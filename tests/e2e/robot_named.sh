#!/usr/bin/env bash
# One robot with a name, end to end: [host] robot = "r1" puts every component on r1's channels
# (DIDDY_ENGINE_POWER/r1, ...), the writer stores its sensors as r1/SENSOR and its pathfinder
# reads them from the whiteboard, diddy-ctl --robot r1 drives it, and a command for the robot
# with no name reaches nothing and says which robots there are.
source "$(dirname "$0")/lib.sh"

database="$WORK/whiteboard.db"
start_whiteboard_writer "$database"
writer=$WRITER_PID
sim_config "$WORK/r1.toml" 0.0 "" "source = \"whiteboard\"
database = \"$database\""
sed -i 's/^\[host\]$/[host]\nrobot = "r1"/' "$WORK/r1.toml"
start_host fleet --config "$WORK/r1.toml"

wait_for_list "fleet +pathfinder +r1 +ACTIVE"
ctl list >"$WORK/list.txt"
grep -Eq "^HOST +COMPONENT +ROBOT +STATE" "$WORK/list.txt" && grep -Eq "^fleet +simulator +r1 +ACTIVE" "$WORK/list.txt" ||
  fail "diddy-ctl list shows no ROBOT column with r1: $(cat "$WORK/list.txt")"
echo "ok - diddy-ctl list shows whose each component is"

"$DIDDY_BIN/diddy-trace" --all-robots --output "$WORK/all.csv" &
ALL_PID=$!
HOST_PIDS+=($ALL_PID)
"$DIDDY_BIN/diddy-trace" --output "$WORK/unnamed.csv" &
UNNAMED_PID=$!
HOST_PIDS+=($UNNAMED_PID)
wait_until_listening "$ALL_PID" diddy-trace
wait_until_listening "$UNNAMED_PID" diddy-trace

status=0
ctl --timeout 1 goto 2.0 2.0 >"$WORK/unnamed.txt" 2>&1 || status=$?
[ "$status" -eq 3 ] && grep -q "the robots on the bus are r1: say which with --robot NAME" "$WORK/unnamed.txt" ||
  fail "a goto for the robot with no name did not say which robots there are (exit $status): $(cat "$WORK/unnamed.txt")"
echo "ok - a goto without --robot reaches no pathfinder and names the robots on the bus"

DIDDY_ROBOT=r1 ctl --json goto 2.0 2.5 --wait --within 90 >"$WORK/run.json" ||
  fail "robot r1 did not arrive: $(cat "$WORK/run.json")"
distance=$(json_field "$(cat "$WORK/run.json")" truth_distance_m)
python3 -c "import sys; sys.exit(0 if $distance <= 0.10 * 2 ** 0.5 else 1)" || fail "r1 stopped $distance m from the goal"
echo "ok - DIDDY_ROBOT=r1 diddy-ctl goto --wait drives r1 there ($distance m from the goal)"

status=0
ctl --robot r2 --timeout 1 goto 2.0 2.0 >"$WORK/r2.txt" 2>&1 || status=$?
[ "$status" -eq 3 ] && grep -q "no component serves robot r2; the robots on the bus are r1" "$WORK/r2.txt" ||
  fail "a goto for r2 did not say that none serves it (exit $status): $(cat "$WORK/r2.txt")"
status=0
ctl --robot r.2 list >"$WORK/bad.txt" 2>&1 || status=$?
[ "$status" -eq 2 ] && grep -q "robot name 'r.2' has a character other than" "$WORK/bad.txt" ||
  fail "a bad --robot was not refused with the fix (exit $status): $(cat "$WORK/bad.txt")"
echo "ok - a robot no component serves, and a name that cannot be one, are refused with the reason"

kill -TERM "$ALL_PID" "$UNNAMED_PID"
wait "$ALL_PID" "$UNNAMED_PID" || true
kill -TERM "$PID_fleet"; wait "$PID_fleet" || fail "the host did not exit 0"
wait_until_read "$writer"
kill -TERM "$writer"; wait "$writer" || fail "diddy-dbwriter did not exit 0 after SIGTERM"

python3 - "$WORK/all.csv" "$WORK/unnamed.csv" <<'PY' || fail "the traces do not show r1's channels alone"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows and {r["robot"] for r in rows} == {"r1"}, {r["robot"] for r in rows}
assert {r["channel"] for r in rows} == {"DIDDY_PHYSICAL_STATE", "DIDDY_GROUND_TRUTH", "DIDDY_ENGINE_POWER"}, {r["channel"] for r in rows}
unnamed = list(csv.DictReader(open(sys.argv[2])))
assert unnamed == [] and "robot" not in open(sys.argv[2]).readline(), unnamed[:3]
print(f"ok - every one of {len(rows)} traced messages is r1's; the robot with no name sent none")
PY
python3 - "$database" <<'PY' || fail "the whiteboard does not hold r1's sensors by name"
import sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
names = {row[0] for row in db.execute("SELECT name FROM sensor")}
assert names == {"r1/magnetometer", "r1/accelerometer"}, names
print("ok - the whiteboard stores r1's sensors as r1/magnetometer and r1/accelerometer")
PY
grep -q "reading the whiteboard $database" "$WORK/fleet.log" || fail "the pathfinder did not read the whiteboard"
