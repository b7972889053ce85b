# Helpers for the dbwriter's end-to-end tests (dbwriter_*.sh), on top of lib.sh.
source "$(dirname "$0")/lib.sh"

feeder() { "$DIDDY_BIN/measurement-feeder" "$@"; }
sql() { sqlite3 -batch -noheader "$1" "$2"; }

# start_dbwriter NAME ARGS...: diddy-dbwriter in the background, logging to $WORK/NAME.log;
# waits until it listens. Its pid is in PID_NAME.
start_dbwriter() {
  local name=$1
  shift
  "$DIDDY_BIN/diddy-dbwriter" "$@" >"$WORK/$name.log" 2>&1 &
  HOST_PIDS+=($!)
  eval "PID_$name=$!"
  for _ in $(seq 100); do
    grep -q "measurements from DIDDY_MEASUREMENT" "$WORK/$name.log" && return 0
    kill -0 "$(eval echo "\$PID_$name")" 2>/dev/null || fail "dbwriter $name exited at start"
    sleep 0.05
  done
  fail "dbwriter $name did not start within 5 s"
}

# stop_dbwriter NAME: SIGTERM, which must end it with exit 0.
stop_dbwriter() {
  local pid status=0
  pid=$(eval echo "\$PID_$1")
  kill -TERM "$pid"
  wait "$pid" || status=$?
  [ "$status" -eq 0 ] || fail "dbwriter $1 exited $status after SIGTERM"
}

# start_listener: records every DIDDY_DB_COMMIT in $WORK/commits.txt ("last_id n lost utime").
start_listener() {
  : >"$WORK/commits.txt"
  "$DIDDY_BIN/db-commit-listener" --output "$WORK/commits.txt" &
  HOST_PIDS+=($!)
  wait_until_listening $! db-commit-listener
}
last_commit_field() {  # FIELD (1 = last_measurement_id, 2 = n, 3 = lost_total)
  tail -n 1 "$WORK/commits.txt" | cut -d' ' -f"$1"
}

# wait_for_commit ID: until a db_commit announces last_measurement_id >= ID (10 s).
wait_for_commit() {
  for _ in $(seq 200); do
    [ -s "$WORK/commits.txt" ] && [ "$(last_commit_field 1)" -ge "$1" ] && return 0
    sleep 0.05
  done
  fail "no db_commit announced last_measurement_id >= $1 (last: $(tail -n 1 "$WORK/commits.txt"))"
}
