#!/usr/bin/env bash
# The thesis's design end to end: sensors -> diddy-dbwriter -> SQLite whiteboard -> pathfinder
# (after every DIDDY_DB_COMMIT). The prototype run arrives in whiteboard mode, the database
# holds every measurement that was published (by seq), and the thesis's Figure 8.44 query runs.
source "$(dirname "$0")/lib.sh"

database="$WORK/whiteboard.db"
start_whiteboard_writer "$database"
writer=$WRITER_PID

sim_config "$WORK/whiteboard.toml" 0.0 "" "source = \"whiteboard\"
database = \"$database\""
start_host board --config "$WORK/whiteboard.toml"
ctl --json goto 2.5 3.5 --wait --within 90 >"$WORK/run.json" || fail "the robot did not arrive in whiteboard mode: $(cat "$WORK/run.json")"
distance=$(json_field "$(cat "$WORK/run.json")" truth_distance_m)
python3 -c "import sys; sys.exit(0 if $distance <= 0.10 * 2 ** 0.5 else 1)" || fail "stopped $distance m from the destination"
echo "ok - the prototype run arrives in whiteboard mode ($distance m from the destination)"
grep -q "reading the whiteboard $database" "$WORK/board.log" || fail "the pathfinder did not read the whiteboard"

kill -TERM "$PID_board"; wait "$PID_board" || fail "the host did not exit 0"
wait_until_read "$writer"  # the run's last measurements taken off its socket: SIGTERM commits them
kill -TERM "$writer"; wait "$writer" || fail "diddy-dbwriter did not exit 0 after SIGTERM"

python3 - "$database" <<'PY' || fail "the whiteboard does not hold the run"
import re, sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
for name, count, low, high in db.execute(
        "SELECT s.name, count(*), min(m.seq), max(m.seq) FROM measurement m JOIN sensor s ON s.id = m.sensor_id GROUP BY s.name"):
    assert count == high - low + 1, f"{name}: {count} rows for seq {low}..{high}"
    print(f"ok - {name}: {count} measurements, seq {low}..{high}, none missing")
names = {row[0] for row in db.execute("SELECT name FROM sensor")}
assert names == {"magnetometer", "accelerometer"}, names
loads = dict(db.execute("SELECT s.name, group_concat(DISTINCT d.description) FROM dataLoad d JOIN measurement m ON m.id = d.measurement_id JOIN sensor s ON s.id = m.sensor_id GROUP BY s.name"))
assert set(loads["magnetometer"].split(",")) == {"bearing"}, loads
assert set(loads["accelerometer"].split(",")) == {"x", "y", "z", "breaking"}, loads
# The thesis's own query (Figure 8.44), unchanged.
rows = db.execute("""select m.id AS mID, m.sensor_id AS sID, s.name AS sName, m.timestamp AS timestamp, d.id AS dID, d.measurement_id AS dmID, d.value AS value, d.description AS description from measurement m, dataLoad d, sensor s where m.id = d.measurement_id and s.id = m.sensor_id ORDER BY timestamp DESC;""").fetchall()
assert len(rows) == db.execute("SELECT count(*) FROM dataLoad").fetchone()[0] and rows, len(rows)
# Simulated time reads as what it is, not as 1970.
newest = rows[0][3]
# The run is about 50 s of sim time, and the simulator steps on until it is stopped: under an
# hour, whatever the machine's speed.
assert re.match(r"sim 0000:[0-5][0-9]:[0-5][0-9]", newest) and not any(row[3].startswith("1970") for row in rows), newest
print(f"ok - Figure 8.44's query returns {len(rows)} rows, newest first, stamped with sim time ({newest})")
PY
