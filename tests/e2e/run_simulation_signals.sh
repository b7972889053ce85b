#!/usr/bin/env bash
# The README's run command started in the background, as a script starts it (`... &`, which
# makes the shell ignore SIGINT in it): kill -INT still stops the host and diddy-dbwriter
# cleanly, and nothing is left behind.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)

DIDDY_BUILD_DIR=$(cd "$DIDDY_BIN/.." && pwd) DIDDY_WHITEBOARD="$WORK/wb.db" \
  "$root/scripts/run-simulation.sh" >"$WORK/run.log" 2>&1 &
script=$!
HOST_PIDS+=($script)
for _ in $(seq 150); do
  ctl --host sim --timeout 0.2 list 2>/dev/null | grep -q "sim +simulator +ACTIVE" && break
  kill -0 "$script" 2>/dev/null || fail "scripts/run-simulation.sh exited at start"
done
expect_output "the run command's host runs every component" "sim +pathfinder +ACTIVE" ctl --host sim list
expect_output "the run command says how long the whiteboard keeps measurements" \
  "keeps the last 600 s of measurements \(DIDDY_KEEP_SECONDS=0 keeps them all\)" cat "$WORK/run.log"
expect_output "and its diddy-dbwriter writes the whiteboard it was given" "$WORK/wb.db" ctl list

kill -INT "$script"
wait_for_exit "$script" "scripts/run-simulation.sh, sent SIGINT,"
[ "$EXIT_STATUS" -eq 0 ] || fail "scripts/run-simulation.sh exited $EXIT_STATUS after SIGINT"
expect_refusal "no host is left" 3 "no diddy host answered" ctl --timeout 0.5 list
[ ! -e "$WORK/wb.db.writer-lock" ] || fail "diddy-dbwriter left its lock file"
grep -q "committing what is queued" "$WORK/run.log" || fail "diddy-dbwriter was not stopped cleanly"
echo "ok - SIGINT to the backgrounded run command stops the host and diddy-dbwriter cleanly"
