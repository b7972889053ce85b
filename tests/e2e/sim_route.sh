#!/usr/bin/env bash
# The waypoint queue and cancel, over the bus: goto + goto --append visits both points in
# order; cancel stops the robot and clears its route.
source "$(dirname "$0")/lib.sh"

sim_config "$WORK/lockstep.toml" 0.0
start_host route --config "$WORK/lockstep.toml"
trace_start "$WORK/route.csv"
ctl goto 2.0 1.0 >/dev/null
ctl goto --append 2.0 2.5 --wait --within 60 >"$WORK/route.txt" || fail "the route was not completed: $(cat "$WORK/route.txt")"
trace_stop
grep -q "true: .*(2\.[01][0-9]*, 2\.[45][0-9]*)" "$WORK/route.txt" || fail "did not end at (2.0, 2.5): $(cat "$WORK/route.txt")"
# The margin is per axis: the arrival says so, with each axis's offset.
grep -Eq "estimate: \(2\.[0-9]+, 2\.[0-9]+\) bearing [0-9.]+, off by dx [-+][0-9.]+, dy [-+][0-9.]+ \([0-9.]+ m\)" "$WORK/route.txt" &&
  grep -q "destination_margin_m in x and in y" "$WORK/route.txt" || fail "the arrival gives no offsets per axis: $(cat "$WORK/route.txt")"
echo "ok - the arrival gives the offset in x and in y and says the margin is per axis"
python3 - "$WORK/route.csv" <<'PY' || fail "the robot did not pass the first waypoint before the second"
import csv, sys
truth = [(int(r["utime"]), float(r["x"]), float(r["y"])) for r in csv.DictReader(open(sys.argv[1])) if r["channel"] == "DIDDY_GROUND_TRUTH"]
near = lambda p, x, y: abs(p[1] - x) <= 0.15 and abs(p[2] - y) <= 0.15
first = next(t for t, *_ in [(p[0], p) for p in truth if near(p, 2.0, 1.0)])
second = next(t for t, *_ in [(p[0], p) for p in truth if near(p, 2.0, 2.5)])
assert first < second, (first, second)
PY
echo "ok - goto then goto --append visits (2.0, 1.0) then (2.0, 2.5)"
kill -TERM "$PID_route"; wait "$PID_route" || true

# Cancel at 20x real time: the robot brakes, stops short, and has no destination any more.
sim_config "$WORK/fast.toml" 20.0
start_host cancel --config "$WORK/fast.toml"
trace_start "$WORK/cancel.csv"
ctl goto 8.0 8.0 >/dev/null
# Spans of the robot's time, not of the wall clock: 20 s to turn and drive some 1.4 m of the
# 9.9 m, then 10 s to brake (2 s) and stand.
wait_for_sim_time cancel $(($(host_utime cancel) + 20000000))
expect_output "cancel" "CANCEL accepted" ctl cancel
wait_for_sim_time cancel $(($(host_utime cancel) + 10000000))
wait_until_read "$TRACE_PID"  # the trace has what was sent until now
trace_stop
python3 - "$WORK/cancel.csv" <<'PY' || fail "cancel did not stop the robot"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
states = [r for r in rows if r["channel"] == "DIDDY_PHYSICAL_STATE"]
truth = [r for r in rows if r["channel"] == "DIDDY_GROUND_TRUTH"]
assert any(int(s["has_destination"]) for s in states), "it never took the destination"
last = states[-1]
assert int(last["has_destination"]) == 0 and last["movement_state"] == "STOPPED", last
assert float(truth[-1]["velocity"]) == 0.0, truth[-1]
assert abs(float(truth[-1]["x"]) - 8.0) > 1.0 or abs(float(truth[-1]["y"]) - 8.0) > 1.0, truth[-1]
PY
echo "ok - cancel stops the robot short of its destination and clears the route"
