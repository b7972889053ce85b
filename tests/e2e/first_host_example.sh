#!/usr/bin/env bash
# docs/running-a-host.md's first host example, as a new user runs it from the repository: every
# component, no config, no diddy-dbwriter yet. The pathfinder says from the start that no
# writer announced a commit and what to do; once diddy-dbwriter runs the robot drives.
source "$(dirname "$0")/lib.sh"

cd "$WORK"  # the pathfinder's default whiteboard is ./diddy-whiteboard.db, as diddy-dbwriter's
start_host example --load "$DIDDY_COMPONENTS"/*.so
for component in accelerometer command_log magnetometer pathfinder robot simulator; do
  expect_state example "$component" ACTIVE
done
# Said once a running writer would have been heard (its status comes every second), not at once.
wait_for_list "pathfinder: no diddy-dbwriter announced"
expect_output "without diddy-dbwriter the pathfinder says so, and what to do" \
  "pathfinder: no diddy-dbwriter announced DIDDY_DB_COMMIT on this bus yet: start it \(diddy-dbwriter --database $WORK/diddy-whiteboard.db\), or set source = \"direct\"" \
  ctl list
expect_output "a destination is still accepted (the route waits for measurements)" "GOTO \(1.2, 1\) accepted" \
  ctl goto 1.2 1.0

"$DIDDY_BIN/diddy-dbwriter" >"$WORK/dbwriter.log" 2>&1 &  # as docs/running-a-host.md says: no options
HOST_PIDS+=($!)
wait_until_gone "pathfinder: no diddy-dbwriter"
! listed "pathfinder: no diddy-dbwriter" || fail "the pathfinder's problem stayed with diddy-dbwriter running"
echo "ok - with diddy-dbwriter running the problem is gone"
expect_output "and the robot drives there" "^arrived at destination \(1.200000, 1.000000\)" \
  ctl goto 1.2 1.0 --wait --within 40
