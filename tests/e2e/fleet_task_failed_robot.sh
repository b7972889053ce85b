#!/usr/bin/env bash
# A task whose robot fails before loading goes to another robot, in lockstep through the real
# dispatcher, traffic and simulator: r2, the nearer, takes the task at shelf-3-low, and its
# pathfinder is stopped as it sets off down aisle 2; traffic calls r2 failed, the dispatcher gives
# the task back, and r1 delivers it by a route that keeps clear of r2. The whiteboard has the
# task's whole story.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
start_whiteboard_writer "$WORK/whiteboard.db"
traffic_world "r1 4.25 0.35 270.0" "r2 4.25 7.75 180.0"  # dock-1 facing west; shelf-2-high facing south
dispatcher_host
wait_for_output "^r2 +idle" ctl traffic  # both have reported where they stand
wait_for_output "^r1 +idle" ctl traffic
expect_output "a task" "^task 1 added: shelf-3-low to shelf-3-high" ctl task add shelf-3-low shelf-3-high
wait_for_task 1 to_pickup 60
[ "$(task_field 1 robot)" = r2 ] || fail "the task went to $(task_field 1 robot), not to r2, 9.0 m from it (r1: 12.4 m): $(ctl task list)"
out=$(ctl --host world stop r2-pathfinder 2>&1) || fail "r2-pathfinder did not stop: $out"
wait_for_output "^r2 +failed" ctl traffic
deadline=$((SECONDS + 30))
until [ "$(task_field 1 robot)" = r1 ]; do
  [ $SECONDS -lt $deadline ] || fail "the failed robot's task did not go to r1: $(ctl task list)"
  sleep 0.5
done
echo "ok - r2 failed before loading; its task went to r1"
wait_for_task 1 delivered 200
no_contacts "a task given to another robot"

wait_until_read "$WRITER_PID"
python3 - "$WORK/whiteboard.db" <<'PY' || fail "the whiteboard does not tell the task's story"
import sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
story = [tuple(row) for row in db.execute("SELECT event, robot FROM task_event WHERE task_id = 1 ORDER BY id")]
expected = [("submitted", ""), ("assigned", "r2"), ("to_pickup", "r2"), ("unassigned", ""), ("assigned", "r1"),
            ("to_pickup", "r1"), ("loading", "r1"), ("to_dropoff", "r1"), ("unloading", "r1"), ("delivered", "r1")]
assert story == expected, story
print("ok - the whiteboard has it: given to r2, given back when r2 failed, delivered by r1")
PY
trace_stop
