#!/usr/bin/env bash
# A pathfinder reloaded in whiteboard mode hands its whiteboard cursor to its new code:
# across three reloads mid-run every committed measurement is read once (none skipped,
# none twice, no "already processed" rejection) and the robot still arrives.
source "$(dirname "$0")/lib.sh"

database="$WORK/whiteboard.db"
start_whiteboard_writer "$database"
# The simulator's own lockstep timeout, not sim_config's long one: the commit that comes while
# the pathfinder is swapped goes unread until the next, and in lockstep no next comes before the
# step that waits for an answer to it times out.
sim_config "$WORK/reload.toml" 0.0 "lockstep_timeout_ms = 100" "source = \"whiteboard\"
database = \"$database\""
start_host reload --config "$WORK/reload.toml"

ctl --json goto 2.5 3.5 --wait --within 90 >"$WORK/run.json" &
run=$!
for round in 1 2 3; do
  sleep 0.4
  expect_output "reload $round of the pathfinder mid-run hands its state over" \
    "reloaded pathfinder .* \(state handed over, [0-9]+ bytes\); old library unmapped" ctl reload pathfinder
done
wait "$run" || fail "the robot did not arrive across the reloads: $(cat "$WORK/run.json")"
echo "ok - the robot arrives across three reloads"
kill -TERM "$PID_reload"; wait "$PID_reload" || fail "the host did not exit 0"

python3 - "$WORK/reload.log" "$database" <<'PY' || fail "a reload skipped or repeated whiteboard rows"
import re, sqlite3, sys
log = open(sys.argv[1]).read()
reads = [(int(n), int(last)) for n, last in re.findall(r"read (\d+) measurements of the whiteboard \S+, up to id (\d+)", log)]
assert len(reads) == 4, f"{len(reads)} pathfinder instances reported what they read (expected 4): {reads}"
assert "rejected measurement" not in log, "a measurement was rejected (read twice?)"
db = sqlite3.connect(f"file:{sys.argv[2]}?mode=ro", uri=True)
last_id = reads[-1][1]
committed = db.execute("SELECT count(*) FROM measurement WHERE id <= ?", (last_id,)).fetchone()[0]
total = sum(n for n, _ in reads)
assert total == committed, f"the pathfinders read {total} measurements, {committed} were committed up to id {last_id}"
print(f"ok - 4 pathfinder instances read {total} measurements, every one committed up to id {last_id}, once")
PY
