#!/usr/bin/env bash
# SIGKILL at any moment loses nothing that was announced and leaves a whiteboard that
# passes integrity_check and opens again; SIGTERM commits what is queued and exits 0.
source "$(dirname "$0")/dbwriter_lib.sh"

db="$WORK/wb.db"
start_listener

# Three times: a high-rate feed, the writer SIGKILLed in the middle of it, a restart.
announced=0
for round in 1 2 3; do
  start_dbwriter "round$round" --database "$db"
  # The program itself in the background, not the feeder function: killing the function's
  # subshell would leave the feeder running into the next writer.
  "$DIDDY_BIN/measurement-feeder" --sensor "fast$round" --count 200000 --rate 0 >/dev/null &
  feeder_pid=$!
  HOST_PIDS+=($feeder_pid)
  # In the middle of the feed: once this writer has announced a commit, with more coming.
  wait_for_commit $((announced + 1))
  pid=$(eval echo "\$PID_round$round")
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null || true
  kill "$feeder_pid" 2>/dev/null || true
  wait "$feeder_pid" 2>/dev/null || true
  sleep 0.3  # the last announcement has reached the listener
  announced=$(last_commit_field 1)
  [ -n "$announced" ] && [ "$announced" -gt 0 ] || fail "round $round: nothing announced before SIGKILL"
  [ "$(sql "$db" 'PRAGMA integrity_check')" = ok ] || fail "round $round: integrity_check after SIGKILL"
  present=$(sql "$db" "SELECT COUNT(*) FROM measurement WHERE id <= $announced")
  loads=$(sql "$db" "SELECT COUNT(*) FROM dataLoad WHERE measurement_id <= $announced")
  [ "$present" -eq "$announced" ] || fail "round $round: announced up to id $announced, only $present of them there"
  [ "$loads" -eq $((2 * announced)) ] || fail "round $round: $loads loads for $announced measurements"
  echo "ok - round $round: SIGKILL during a high-rate feed: integrity ok, all $announced announced measurements there"
done
start_dbwriter after --database "$db"
stop_dbwriter after
echo "ok - the whiteboard opens again after three SIGKILLs"

# SIGTERM with measurements still queued: with a 10 s pulse nothing is committed before it.
rm -f "$db" "$db"-wal "$db"-shm
: >"$WORK/commits.txt"
start_dbwriter pulsed --database "$db" --pulse-ms 10000
feeder --count 3000 --rate 5000 >/dev/null
wait_until_read "$PID_pulsed"  # every measurement taken off the socket: queued for the commit
[ ! -s "$WORK/commits.txt" ] || fail "committed before the pulse: $(cat "$WORK/commits.txt")"
stop_dbwriter pulsed
wait_for_commit 3000  # its announcement, on its way to the listener
rows=$(sql "$db" 'SELECT COUNT(DISTINCT seq) FROM measurement')
[ "$rows" -eq 3000 ] || fail "after SIGTERM $rows of 3000 measurements are there"
[ "$(wc -l <"$WORK/commits.txt")" -eq 1 ] || fail "expected one db_commit, got: $(cat "$WORK/commits.txt")"
[ "$(last_commit_field 1)" -eq 3000 ] && [ "$(last_commit_field 2)" -eq 3000 ] \
  || fail "the last db_commit is $(tail -n 1 "$WORK/commits.txt"), expected id 3000, n 3000"
echo "ok - SIGTERM commits the 3000 queued measurements, announces them and exits 0"
