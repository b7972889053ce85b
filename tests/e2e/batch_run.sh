#!/usr/bin/env bash
# A batch run (scripts/run-prototype.sh --batch, diddy-host --batch): it arrives and prints
# the prototype run's report (--json: as JSON); it gives the same run as the same config in direct mode on the
# wire with diddy-ctl goto --wait; its event log is LCM's format and holds the run; nothing
# of it reached the bus; [batch] route and within_robot_s; SIGTERM cancels its route; and one
# through the whiteboard is refused with the reason.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
: "${DIDDY_LCMTYPES_PYTHON:?set by CMake}"
mask_wall() { sed -E 's/\([0-9.]+ s wall\)/(N s wall)/'; }

# Anything on the bus is heard from here on.
lcm-logger --quiet "$WORK/bus.lcmlog" >"$WORK/logger.log" 2>&1 &
logger=$!
HOST_PIDS+=($logger)
wait_until_listening "$logger" lcm-logger

status=0
DIDDY_BUILD_DIR=$DIDDY_BUILD_DIR TMPDIR=$WORK "$root/scripts/run-prototype.sh" --batch \
  >"$WORK/batch.txt" 2>"$WORK/batch.err" || status=$?
[ "$status" -eq 0 ] || fail "run-prototype.sh --batch exited $status: $(cat "$WORK/batch.err")"
grep -q "^arrived at destination (2.500000, 3.500000) in " "$WORK/batch.txt" ||
  fail "the batch run did not report its arrival: $(cat "$WORK/batch.txt")"
grep -q "^  (arrived: the pathfinder says so" "$WORK/batch.txt" || fail "no arrival line: $(cat "$WORK/batch.txt")"
echo "ok - run-prototype.sh --batch arrives and prints the report"
log=$(sed -n 's/^run-prototype: the run.s messages, an LCM event log: //p' "$WORK/batch.err")
[ -s "$log" ] || fail "the batch run named no event log: $(cat "$WORK/batch.err")"

# Again: the same run, its report to the digit and its messages to the bit.
DIDDY_BUILD_DIR=$DIDDY_BUILD_DIR TMPDIR=$WORK "$root/scripts/run-prototype.sh" --batch \
  >"$WORK/batch2.txt" 2>"$WORK/batch2.err" || fail "the second batch run failed: $(cat "$WORK/batch2.err")"
[ "$(mask_wall <"$WORK/batch.txt")" = "$(mask_wall <"$WORK/batch2.txt")" ] ||
  fail "two batch runs of one config reported differently: $(diff <(mask_wall <"$WORK/batch.txt") <(mask_wall <"$WORK/batch2.txt"))"
log2=$(sed -n 's/^run-prototype: the run.s messages, an LCM event log: //p' "$WORK/batch2.err")

# With --json, the same report as JSON, as diddy-ctl --json goto --wait prints it.
DIDDY_BUILD_DIR=$DIDDY_BUILD_DIR TMPDIR=$WORK "$root/scripts/run-prototype.sh" --batch --json \
  >"$WORK/batch.json" 2>"$WORK/batch3.err" || fail "the batch run with --json failed: $(cat "$WORK/batch3.err")"
robot_s=$(sed -n 's/^arrived at destination .* in \([0-9.]*\) s of robot time.*/\1/p' "$WORK/batch.txt")
python3 - "$WORK/batch.json" "$robot_s" <<'PY' || fail "the batch run's JSON report is not the text report's: $(cat "$WORK/batch.json")"
import json, sys
report = json.load(open(sys.argv[1]))
assert report["arrived"] is True and report["destination"] == [2.5, 3.5], report
assert f'{report["robot_time_s"]:.2f}' == sys.argv[2], (report["robot_time_s"], sys.argv[2])
assert report["truth_distance_m"] < 0.1 and report["wall_time_s"] > 0, report
PY
echo "ok - run-prototype.sh --batch --json prints the same report as JSON"
expect_refusal "--json without --batch is refused: a host that stays up has no report" 2 \
  "--json prints a batch run's report as JSON: give --batch LOG too" \
  "$DIDDY_BIN/diddy-host" --config "$root/config/prototype-run.toml" --json

# [batch] route: waypoints in order, each reached, the report of the last; within_robot_s
# ends a run that has not arrived by then, at that robot time, with the reason (here as JSON).
sed 's|^source = "whiteboard".*$|source = "direct"|' "$root/config/prototype-run.toml" >"$WORK/route.toml"
printf '\n[batch]\nroute = [[1.0, 2.0], [2.5, 2.0], [2.5, 3.5]]\n' >>"$WORK/route.toml"
"$DIDDY_BIN/diddy-host" --config "$WORK/route.toml" --batch "$WORK/route.lcmlog" >"$WORK/route.txt" 2>"$WORK/route.err" ||
  fail "the batch run of a route failed: $(cat "$WORK/route.txt" "$WORK/route.err")"
grep -q "^arrived at waypoint (2.500000, 3.500000) in " "$WORK/route.txt" || fail "no arrival at the route's end: $(cat "$WORK/route.txt")"
[ "$(grep -o 'reached waypoint ([0-9., ]*)' "$WORK/route.err" | tr '\n' ';')" = \
  "reached waypoint (1, 2);reached waypoint (2.5, 2);reached waypoint (2.5, 3.5);" ] ||
  fail "the route's waypoints were not reached in order: $(grep 'reached waypoint' "$WORK/route.err")"
# The simulator stops at the route's end, not at the host's shut-down after it.
[ "$(grep -n 'simulator is STOPPING' "$WORK/route.err" | cut -d: -f1)" -lt "$(grep -n 'batch run over' "$WORK/route.err" | cut -d: -f1)" ] ||
  fail "the simulator ran on after the route was over: $(grep -E 'simulator is|batch run over' "$WORK/route.err")"
echo "ok - a batch run of [batch] route reaches its waypoints in order, and its simulator stops at the end"
printf 'within_robot_s = 20\n' >>"$WORK/route.toml"
status=0
"$DIDDY_BIN/diddy-host" --config "$WORK/route.toml" --batch "$WORK/short.lcmlog" --json >"$WORK/short.json" 2>"$WORK/short.err" ||
  status=$?
[ "$status" -eq 3 ] || fail "a batch run past its within_robot_s exited $status, expected 3: $(cat "$WORK/short.json")"
python3 - "$WORK/short.json" <<'PY' || fail "the report of a run past within_robot_s: $(cat "$WORK/short.json")"
import json, sys
report = json.load(open(sys.argv[1]))
assert report["arrived"] is False and report["exit_code"] == 3, report
assert report["reason"] == "the robot did not arrive at waypoint (2.500000, 3.500000) within 20 s of robot time", report
# The report is of the state at the limit: where the robot and its estimate were then.
assert abs(report["robot_time_s"] - 20) < 0.05 and "truth" in report and "estimate" in report, report
PY
echo "ok - within_robot_s ends a batch run that has not arrived, with the reason as JSON"

# A SIGTERM during a batch run cancels its route: the robot stops, the run says it did not
# arrive and the host exits. Real time ([simulator] rate = 1), so the route is still running.
sed 's|^rate = 0.0 .*$|rate = 1.0|' "$WORK/route.toml" | grep -v '^within_robot_s' >"$WORK/slow.toml"
grep -q '^rate = 1.0' "$WORK/slow.toml" || fail "no [simulator] rate line to change in $root/config/prototype-run.toml"
"$DIDDY_BIN/diddy-host" --config "$WORK/slow.toml" --batch "$WORK/slow.lcmlog" >"$WORK/slow.txt" 2>"$WORK/slow.err" &
slow=$!
HOST_PIDS+=($slow)
for _ in $(seq 100); do grep -q 'simulator is ACTIVE' "$WORK/slow.err" && break; sleep 0.1; done
grep -q 'simulator is ACTIVE' "$WORK/slow.err" || fail "the real-time batch run's simulator did not start: $(cat "$WORK/slow.err")"
kill -TERM "$slow"
wait_for_exit "$slow" "the batch run given SIGTERM"
[ "$EXIT_STATUS" -eq 1 ] || fail "the batch run given SIGTERM exited $EXIT_STATUS, expected 1 (did not arrive): $(cat "$WORK/slow.err")"
grep -q "Terminated: cancelling the batch run's route" "$WORK/slow.err" || fail "no cancel on SIGTERM: $(cat "$WORK/slow.err")"
grep -q "without the pathfinder reaching waypoint (2.500000, 3.500000)" "$WORK/slow.err" ||
  fail "the cancelled run did not say it did not arrive: $(cat "$WORK/slow.err")"
echo "ok - SIGTERM cancels a batch run's route, and the run reports that it did not arrive"

# The same config in direct mode on the wire, the destination from diddy-ctl: the same report.
sed 's|^source = "whiteboard".*$|source = "direct"|' "$root/config/prototype-run.toml" >"$WORK/direct.toml"
"$DIDDY_BIN/diddy-host" --config "$WORK/direct.toml" --name wire-run >"$WORK/wire-host.log" 2>&1 &
HOST_PIDS+=($!)
wait_for_output wire-run ctl --host wire-run --timeout 0.2 list
ctl goto 2.5 3.5 --wait --within 120 >"$WORK/wire.txt" 2>"$WORK/wire.err" || fail "the run on the wire failed: $(cat "$WORK/wire.err")"
# The trajectory is the same: where the pathfinder reached the waypoint, to the printed digit.
# (The reports are not compared: on the wire the goto reaches a simulator already stepping, at a
# step that varies, and the report counts the robot time from the first state after it.)
[ -n "$(sed -n 's/.*route finished//p' "$WORK/wire-host.log")" ] || fail "the run on the wire did not finish its route"
reached() { grep -o 'reached waypoint .*' "$1"; }
if grep -q "lockstep timeouts [1-9]" "$WORK/wire-host.log"; then
  echo "# the run on the wire had lockstep timeouts (a busy machine): not compared"
else
  batch_log=$(sed -n "s/^run-prototype: the host's log: //p" "$WORK/batch.err")
  [ -n "$(reached "$batch_log")" ] || fail "the batch run's host log has no reached waypoint: $(cat "$batch_log")"
  [ "$(reached "$WORK/wire-host.log")" = "$(reached "$batch_log")" ] ||
    fail "the batch run reached the waypoint elsewhere than the same run on the wire: wire $(reached "$WORK/wire-host.log"), batch $(reached "$batch_log")"
  echo "ok - the batch run takes the same trajectory as the same run on the wire ($(reached "$WORK/wire-host.log"))"
fi

# Nothing the batch run did was on the bus (the wire run came after it, and was heard).
kill -TERM "$logger"; wait "$logger" || true

# LCM's own Python reader, lcm.EventLog, from the tests' venv (scripts/browser-test-env.sh
# installs LCM's PyPI module there; scripts/run-tests.sh runs it before ctest).
venv=${DIDDY_BROWSER_VENV:-$DIDDY_BUILD_DIR/browser-venv}
"$venv/bin/python" -c 'import lcm' 2>/dev/null ||
  fail "no Python venv with LCM's lcm module at $venv: run scripts/run-tests.sh (or scripts/browser-test-env.sh)"
PYTHONPATH=$DIDDY_LCMTYPES_PYTHON "$venv/bin/python" - "$log" "$log2" <<'PY' ||
import sys
import lcm

# Every message of the two runs the same to the bit, as far as both ran (the host stops a run
# a little after its arrival, so one may be longer), but for the random ids a run draws: the
# route request's (physical states carry it at the arrival), the sensors' sessions, and the
# simulator's pid in its clock ticks.
def payloads(path, channel):
    return [event.data for event in lcm.EventLog(path, "r") if event.channel == channel]
for channel in ("DIDDY_GROUND_TRUTH", "DIDDY_ENGINE_POWER", "DIDDY_RAW_MAG", "DIDDY_RAW_ACCEL"):
    first, second = payloads(sys.argv[1], channel), payloads(sys.argv[2], channel)
    common = min(len(first), len(second))
    assert common > 4000, f"{channel}: only {common} messages in both runs"
    differ = next((i for i in range(common) if first[i] != second[i]), None)
    assert differ is None, f"{channel}: message {differ} of {common} differs between the two batch runs"
print("ok - two batch runs of one config: the same report, and the same ground truth, engine powers and raw "
      "samples to the bit")
PY
  fail "two batch runs of one config did not give the same run"

PYTHONPATH=$DIDDY_LCMTYPES_PYTHON "$venv/bin/python" - "$log" "$WORK/bus.lcmlog" <<'PY' ||
import sys
import lcm
from diddy.physical_state_t import physical_state_t
from diddy.ground_truth_t import ground_truth_t

def events(path):
    for event in lcm.EventLog(path, "r"):
        yield event.channel, event.timestamp, event.data

batch = list(events(sys.argv[1]))
channels = {channel for channel, _, _ in batch}
for wanted in ("DIDDY_GROUND_TRUTH", "DIDDY_PHYSICAL_STATE", "DIDDY_CLOCK", "DIDDY_COMMAND"):
    assert wanted in channels, f"no {wanted} in the batch run's log: {sorted(channels)}"
states = [physical_state_t.decode(payload) for channel, _, payload in batch if channel == "DIDDY_PHYSICAL_STATE"]
assert states[-1].arrival == physical_state_t.ARRIVED, "the log's last physical state is no arrival"
truth = [ground_truth_t.decode(payload) for channel, _, payload in batch if channel == "DIDDY_GROUND_TRUTH"]
assert abs(truth[-1].x - 2.5) < 0.1 and abs(truth[-1].y - 3.5) < 0.1, (truth[-1].x, truth[-1].y)
utimes = [utime for _, utime, _ in batch]
assert utimes == sorted(utimes), "the events are not in the order they were written"
# The bus's log: only the wire run's messages, all heard after the batch run ended.
batch_end = utimes[-1]
heard = list(events(sys.argv[2]))
early = [channel for channel, utime, _ in heard if utime <= batch_end]
assert not early, f"{len(early)} messages on the bus during the batch run: {sorted(set(early))}"
print(f"ok - the event log holds the run ({len(batch)} events, {len(states)} physical states, "
      f"{len(truth)} ground truths) and nothing of it was on the bus ({len(heard)} heard, all from the wire run)")
PY
  fail "the batch run's event log is not what it should be"

# Through the whiteboard: refused, saying why and the fix.
cp "$root/config/prototype-run.toml" "$WORK/whiteboard.toml"
printf '\n[batch]\ngoto = [2.5, 3.5]\n' >>"$WORK/whiteboard.toml"
expect_refusal "a batch run given a bus is refused: it would join none" 2 \
  "--batch keeps every message in this host and joins no bus, so --lcm-url udpm://239.255.76.67:7699\\?ttl=0 would do nothing" \
  "$DIDDY_BIN/diddy-host" --config "$WORK/whiteboard.toml" --batch "$WORK/refused.lcmlog" --lcm-url "udpm://239.255.76.67:7699?ttl=0"
expect_refusal "a batch run through the whiteboard is refused with the reason" 2 \
  'source = "whiteboard" reads the measurements through diddy-dbwriter.*set source = "direct"' \
  "$DIDDY_BIN/diddy-host" --config "$WORK/whiteboard.toml" --batch "$WORK/refused.lcmlog"
