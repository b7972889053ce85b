#!/usr/bin/env bash
# Self-adaptation, docs/adaptation.md's first example (config/adaptation/sensor-fallback.toml), in
# lockstep: compass A falls silent at 20 s; 300 ms later the rule switches to the degraded
# mode (A's instance stopped, B's started) and the robot still arrives. Two runs make the same
# decisions at the same simulated steps. A dry run decides the same and sends no host request.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/adaptation_lib.sh"

stop_host() {  # stop_host PID
  kill -TERM "$1"; wait "$1" 2>/dev/null || true
}

run_once() {  # run_once N: the example, a goto, its decisions in $WORK/decisions.N
  adaptation_example sensor-fallback "$WORK/fallback.$1.toml"
  start_host "fallback$1" --config "$WORK/fallback.$1.toml"
  ctl goto 2.5 3.5 --wait --within 100 >"$WORK/arrival.$1" || fail "run $1: the robot did not arrive: $(cat "$WORK/arrival.$1")"
  decisions >"$WORK/decisions.$1"
  ctl list >"$WORK/list.$1"
  local pid_var="PID_fallback$1"
  stop_host "${!pid_var}"
}

run_once 1
grep -q "^21290000 compass-fallback: mode degraded ok now in mode degraded" "$WORK/decisions.1" ||
  fail "no switch to the degraded mode at 21.29 s (A's last sample at 20.99 s plus 300 ms): $(cat "$WORK/decisions.1")"
grep -q "^21290000 compass-fallback: mode degraded: stop magnetometer@fallback1 ok" "$WORK/decisions.1" ||
  fail "A's instance was not stopped first: $(cat "$WORK/decisions.1")"
grep -Eq "^fallback1 +mag_b +ACTIVE" "$WORK/list.1" && grep -Eq "fallback1 +magnetometer +RESOLVED" "$WORK/list.1" ||
  fail "after the switch mag_b should be ACTIVE and magnetometer RESOLVED: $(cat "$WORK/list.1")"
grep -q "arrived at destination" "$WORK/arrival.1" || fail "no arrival: $(cat "$WORK/arrival.1")"
echo "ok - compass A silent at 20 s: at 21.29 s of sim time the degraded mode, and the robot arrived"

# Without the rule: the robot stops at the silence (a stale compass), and the status says why.
adaptation_example sensor-fallback "$WORK/without.toml"
sed -i -E 's|"([^"]*/)?adaptation\.so",[[:space:]]*||' "$WORK/without.toml"
! grep -q adaptation.so "$WORK/without.toml" || fail "the test's edit of the example did not remove adaptation.so"
start_host without --config "$WORK/without.toml"
ctl goto 2.5 3.5 >/dev/null
wait_for_list "pathfinder: no bearing from 'magnetometer'"
expect_output "without the rule, the robot stops when compass A falls silent" \
  "pathfinder: no bearing from 'magnetometer' for [0-9]+ ms \(stale_after_ms = 500\): robot stopped" ctl list
stop_host "$PID_without"

run_once 2
sed 's/fallback2/fallback1/g' "$WORK/decisions.2" | diff - "$WORK/decisions.1" ||
  fail "two runs of the same config made different decisions"
echo "ok - a second run makes the same decisions at the same simulated steps"

# The dry run: the same decisions, reported, and no host request but list on the bus.
lcm-logger --quiet --channel=DIDDY_HOST_REQUEST "$WORK/requests.lcmlog" &
LISTENER=$!
HOST_PIDS+=($LISTENER)
wait_until_listening "$LISTENER" lcm-logger
adaptation_example sensor-fallback "$WORK/dry.toml" "dry_run = true"
start_host dry --config "$WORK/dry.toml"
wait_for_decision "compass-fallback: mode degraded ok"
cp "$WORK/decisions" "$WORK/decisions.dry"
grep -q "^21290000 compass-fallback: mode degraded: start mag_b@dry ok dry run: not sent" "$WORK/decisions.dry" ||
  fail "the dry run did not decide the switch at 21.29 s: $(cat "$WORK/decisions.dry")"
expect_state dry mag_b RESOLVED
expect_state dry magnetometer ACTIVE
kill -INT $LISTENER; wait $LISTENER 2>/dev/null || true
# The log's events, each: sync word, number, time, channel and data lengths, channel, data.
PYTHONPATH=$DIDDY_LCMTYPES_PYTHON python3 - "$WORK/requests.lcmlog" >"$WORK/requests.txt" <<'PY'
import struct, sys
from diddy.host_request_t import host_request_t
data = open(sys.argv[1], "rb").read()
at = 0
while at + 28 <= len(data):
    sync, number, utime, channel_length, data_length = struct.unpack(">IqqII", data[at:at + 28])
    assert sync == 0xEDA1DA01, f"not an LCM log at byte {at}"
    at += 28 + channel_length
    print(host_request_t.decode(data[at:at + data_length]).verb)
    at += data_length
PY
if grep -v "^list$" "$WORK/requests.txt"; then fail "the dry run sent host requests (above)"; fi
grep -q "^list$" "$WORK/requests.txt" || fail "the logger heard no request at all, so it proves nothing"
echo "ok - a dry run decides the same switch, reports it, and sends no host request but list"
