#!/usr/bin/env bash
# diddy-dbwriter takes every measurement on the bus into the whiteboard, announces each
# commit on DIDDY_DB_COMMIT, counts seq gaps as loss and malformed packets as such.
source "$(dirname "$0")/dbwriter_lib.sh"

cd "$WORK"
start_listener
start_dbwriter writer  # the default database, in the working directory
db="$WORK/diddy-whiteboard.db"
grep -q "whiteboard $db\$" "$WORK/writer.log" || fail "the absolute path $db is not printed"
echo "ok - the default database is ./diddy-whiteboard.db and its absolute path is printed"
[ "$(sql "$db" 'PRAGMA journal_mode')" = wal ] || fail "not in WAL mode"
echo "ok - the whiteboard is in WAL mode"

feeder --count 3000 --rate 5000 >/dev/null
wait_for_commit 3000
[ "$(sql "$db" "SELECT COUNT(DISTINCT m.seq) FROM measurement m JOIN sensor s ON s.id = m.sensor_id WHERE s.name = 'feeder'")" -eq 3000 ] \
  || fail "expected 3000 seqs, found $(sql "$db" 'SELECT COUNT(*) FROM measurement')"
[ "$(sql "$db" 'SELECT COUNT(*) FROM dataLoad')" -eq 6000 ] || fail "expected 6000 loads"
[ "$(last_commit_field 1)" -eq "$(sql "$db" 'SELECT MAX(id) FROM measurement')" ] || fail "the last db_commit is not the last id"
[ "$(last_commit_field 3)" -eq 0 ] || fail "lost_total is $(last_commit_field 3) without gaps"
commits=$(wc -l <"$WORK/commits.txt")
echo "ok - 3000 measurements published, 3000 rows, the last db_commit names the last id ($commits commits)"
[ "$(sql "$db" "SELECT COUNT(*) FROM sensor WHERE name = 'feeder'")" -eq 1 ] || fail "the sensor is registered more than once"
[ "$(sql "$db" "SELECT timestamp FROM measurement LIMIT 1")" \< "9" ] && \
  sql "$db" "SELECT timestamp FROM measurement LIMIT 1" | grep -Eq '^[0-9]{4}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2}:[0-9]{2}$' \
  || fail "timestamp is not 'YYYY-MM-DD HH:MM:SS'"
echo "ok - one sensor row, timestamps as the thesis wrote them"

# Seqs 10, 11, 12 and 50 never sent: 4 lost.
feeder --sensor gappy --count 100 --rate 2000 --skip 10 11 12 50 >/dev/null
wait_for_commit 3096
[ "$(sql "$db" "SELECT COUNT(*) FROM measurement m JOIN sensor s ON s.id = m.sensor_id WHERE s.name = 'gappy'")" -eq 96 ] \
  || fail "expected 96 rows of gappy"
loss=$(sql "$db" "SELECT last_seq || ' ' || received || ' ' || lost FROM sensor_loss l JOIN sensor s ON s.id = l.sensor_id WHERE s.name = 'gappy'")
[ "$loss" = "100 96 4" ] || fail "sensor_loss of gappy is '$loss', expected '100 96 4'"
[ "$(last_commit_field 3)" -eq 4 ] || fail "db_commit lost_total is $(last_commit_field 3), expected 4"
echo "ok - a gap of 4 is in sensor_loss (last_seq received lost = $loss) and in db_commit's lost_total"

# The sensor restarts: seq goes back to 1. Not loss.
feeder --sensor gappy --count 10 --rate 2000 >/dev/null
wait_for_commit 3106
[ "$(last_commit_field 3)" -eq 4 ] || fail "a restart counted as loss: lost_total $(last_commit_field 3)"
grep -q "sensor gappy started again: seq went from 100 back to 1" "$WORK/writer.log" || fail "the restart is not logged"
echo "ok - a sensor whose seq goes back is logged as a restart, not counted as loss"

malformed_lines() { grep -c "malformed message on DIDDY_MEASUREMENT" "$WORK/writer.log" || true; }
feeder --malformed 2500 --count 0 --rate 0 >/dev/null
# Until the writer has got through them (the third line comes at the 2000th), then a moment
# for any line too many.
for _ in $(seq 100); do [ "$(malformed_lines)" -ge 3 ] && break; sleep 0.1; done
sleep 0.5
warnings=$(malformed_lines)
[ "$warnings" -eq 3 ] || fail "$warnings log lines for 2500 malformed packets"
echo "ok - 2500 malformed packets: $warnings log lines (the first, then every thousandth)"

stop_dbwriter writer
grep -q "committed 3106 measurements" "$WORK/writer.log" || fail "the summary does not say 3106 measurements"
echo "ok - SIGTERM: exit 0 and a summary"
