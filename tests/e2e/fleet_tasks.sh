#!/usr/bin/env bash
# Transport tasks in the warehouse, in lockstep, through the real dispatcher, traffic, simulator and
# diddy-dbwriter: two tasks delivered by two robots, the dispatcher killed and then reloaded
# while they are under way, a third cancelled on its way, and the whiteboard holding every step of
# each task once and in order. The SQL of docs/tasks.md runs on that whiteboard as written. The
# robots have their four range sensors, and their pathfinders hold their estimates to the map.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
start_whiteboard_writer "$WORK/whiteboard.db"
TRAFFIC_RANGES=1 traffic_world "r1 4.25 0.35 270.0" "r2 7.00 0.35 270.0"  # at dock-1 and dock-2
dispatcher_host  # of its own, so that it can be killed as a crash would end it
expect_output "the dispatcher read its (no) tasks back from the whiteboard" "ready" ctl task list
expect_refusal "a task from no station is refused with the stations" 1 \
  'the pickup "nowhere" is no place of the lane graph .*stations are .*dock-1' ctl task add nowhere dock-1
expect_output "a task is added once it is stored" "^task 1 added: dock-1 to shelf-1-low" ctl task add dock-1 shelf-1-low
expect_output "a second one" "^task 2 added: dock-2 to shelf-2-low" ctl task add dock-2 shelf-2-low
wait_for_task 1 to_dropoff 300
[ -n "$(task_field 2 robot)" ] && [ "$(task_field 2 robot)" != "$(task_field 1 robot)" ] ||
  fail "the two tasks are not on two robots: $(ctl task list)"
kill -KILL "$PID_dispatch"  # in the middle of task 1
wait "$PID_dispatch" 2>/dev/null || true
dispatcher_host
expect_output "the dispatcher killed in the middle of task 1 reads its tasks back" "2 submitted" ctl task list
expect_output "and reloads" "reloaded dispatcher" ctl --host dispatch reload dispatcher
wait_for_output '"ready": true' ctl task list --json
wait_for_task 1 delivered 600
wait_for_task 2 delivered 600
no_contacts "two tasks delivered"
# Without the map, the estimates drift by up to 0.12 m over these tasks (they did in the run
# before the range sensors came); with it, within 1 to 2 cm.
estimate_within 0.05

# A task cancelled on its way stops its robot short of the dropoff, and says where the load is.
expect_output "a third task" "^task 3 added" ctl task add shelf-1-low dock-1
wait_for_task 3 to_dropoff 300
robot=$(task_field 3 robot)
expect_output "cancelled on its way" "task 3 cancelled with its load on $robot" ctl task cancel 3
expect_refusal "cancelled once" 1 "task 3 is cancelled already" ctl task cancel 3
deadline=$((SECONDS + 60))
until [ "$(robot_field "$robot" state)" = idle ]; do
  [ $SECONDS -lt $deadline ] || fail "$robot still drives after its task was cancelled: $(ctl traffic)"
  sleep 0.5
done
[ "$(robot_field "$robot" node)" != dock-1 ] || fail "$robot drove on to the cancelled task's dropoff"
echo "ok - $robot stands at $(robot_field "$robot" node), short of dock-1"

wait_until_read "$WRITER_PID"
python3 - "$WORK/whiteboard.db" <<'PY' || fail "the whiteboard's task tables are not as they should be"
import sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
steps = ["submitted", "assigned", "to_pickup", "loading", "to_dropoff", "unloading", "delivered"]
for task, expected in ((1, steps), (2, steps), (3, steps[:5] + ["cancelled"])):
    events = [row[0] for row in db.execute("SELECT event FROM task_event WHERE task_id = ? ORDER BY id", (task,))]
    assert events == expected, (task, events)
    state, robot = db.execute("SELECT state, robot FROM task WHERE id = ?", (task,)).fetchone()
    assert state == expected[-1] and robot in ("r1", "r2"), (task, state, robot)
print("ok - every step of each task is stored once, in order, across the dispatcher's crash and reload")
PY
# The queries of docs/tasks.md, as written there.
python3 - "$WORK/whiteboard.db" "$DIDDY_SOURCE_DIR/docs/tasks.md" <<'PY' || fail "a query of docs/tasks.md does not run"
import re, sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
queries = re.findall(r"```sql\n(.*?)```", open(sys.argv[2]).read(), re.S)
assert len(queries) >= 2, "docs/tasks.md has no sql blocks"
for query in queries:
    rows = db.execute(query).fetchall()
    assert rows, ("no rows", query)
    print(f"ok - {len(rows)} rows from: {query.splitlines()[0]}")
PY
trace_stop
