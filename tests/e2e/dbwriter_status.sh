#!/usr/bin/env bash
# diddy-dbwriter in diddy-ctl list: its file, what it wrote, its rate, its loss and its last
# commit, from the status it publishes; retention against a running writer; and a clean exit
# that leaves no lock file behind.
source "$(dirname "$0")/dbwriter_lib.sh"

db="$WORK/wb.db"
start_dbwriter rows --database "$db" --keep-rows 500
feeder --sensor fed --count 3000 --rate 2000 >/dev/null
wait_for_list "$db +3000 "  # its status comes once a second
expect_output "diddy-ctl list shows the writer with no host on the bus" \
  "WRITER +DATABASE +WRITTEN +RATE +LOST +LAST COMMIT" ctl list
expect_output "with its file and what it wrote" "$db +3000 +[0-9.]+/s +0 +[0-9.]+ s ago" ctl list
json=$(ctl --json list)
python3 - "$json" "$db" <<'PY' || fail "diddy-ctl --json list lacks the writer's status: $json"
import json, sys
writer = next(entry for entry in json.loads(sys.argv[1]) if entry["kind"] == "dbwriter")
assert writer["database"] == sys.argv[2], writer
assert writer["measurements"] == 3000 and writer["lost_total"] == 0 and writer["keep_rows"] == 500, writer
assert len(writer["whiteboard_id"]) == 16 and writer["last_commit_wall_utime"] > 0, writer
PY
echo "ok - --json gives the writer's totals, retention and whiteboard id"
wait_for_output "deleted 2500" ctl status  # retention deletes a few rows at a time, between commits
expect_output "status gives the writer's every field" "retention: +keep the newest 500 rows, deleted 2500" ctl status
[ "$(sql "$db" 'SELECT COUNT(*) FROM measurement')" -eq 500 ] || fail "--keep-rows 500 kept $(sql "$db" 'SELECT COUNT(*) FROM measurement') rows"
[ "$(sql "$db" 'SELECT MIN(seq) FROM measurement')" -eq 2501 ] || fail "retention did not keep the newest rows"
echo "ok - --keep-rows 500 keeps the newest 500 of 3000, while the writer runs"
[ -e "$db.writer-lock" ] || fail "no writer lock while it runs"
stop_dbwriter rows
[ ! -e "$db.writer-lock" ] || fail "the writer lock stayed after a clean exit"
echo "ok - a clean exit removes the writer lock"

# By age: the wall clock goes on while no measurement comes, and old rows go.
db2="$WORK/aged.db"
start_dbwriter aged --database "$db2" --keep-seconds 2
feeder --sensor aged --count 200 --rate 200 >/dev/null   # 1 s of measurements
# All 200 written (the status counts what was written, whatever retention deletes since).
wait_for_list "$db2 +200 "
expect_output "the aged writer wrote every measurement" "$db2 +200 " ctl list
# No measurement comes any more: only the wall clock going on can age the rows out. Until
# they are (they are 2 s old a second after the feed), at most 10 s.
for _ in $(seq 100); do [ "$(sql "$db2" 'SELECT COUNT(*) FROM measurement')" -eq 1 ] && break; sleep 0.1; done
[ "$(sql "$db2" 'SELECT COUNT(*) FROM measurement')" -eq 1 ] ||
  fail "--keep-seconds 2 left $(sql "$db2" 'SELECT COUNT(*) FROM measurement') rows 10 s later (the newest one always stays)"
[ "$(sql "$db2" 'SELECT seq FROM measurement')" -eq 200 ] || fail "the row that stayed is not the newest: seq $(sql "$db2" 'SELECT seq FROM measurement')"
echo "ok - --keep-seconds 2 removes what grew older than 2 s while the writer idles (the newest row stays)"
stop_dbwriter aged
