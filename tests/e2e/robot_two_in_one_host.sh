#!/usr/bin/env bash
# Two robots in one host, each a stack of the same libraries with `robot = "r1"` or "r2" in its
# instances' tables (wall clock: one simulator each, and a world each, for now): a goto for r1
# moves r1 and leaves r2 where it stands, and diddy-trace --all-robots tells them apart. r1's
# robot component runs isolated: its child host is told whose it is, or r1 would never move.
source "$(dirname "$0")/lib.sh"

stack() {  # stack NAME START_X: the instance tables of one robot's stack
  local robot=$1 x=$2
  printf '[%s-simulator]\nrobot = "%s"\nstart_x = %s\nstart_y = 1.0\nstart_bearing_deg = 90.0\n' "$robot" "$robot" "$x"
  printf '[%s-pathfinder]\nrobot = "%s"\nsource = "direct"\nstart_x = %s\nstart_y = 1.0\n' "$robot" "$robot" "$x"
  for kind in magnetometer accelerometer; do printf '[%s-%s]\nrobot = "%s"\n' "$robot" "$kind" "$robot"; done
  printf '[%s-robot]\nrobot = "%s"\nisolated = %s\n' "$robot" "$robot" "$([ "$robot" = r1 ] && echo true || echo false)"
}
loads=""
for robot in r1 r2; do
  for kind in magnetometer accelerometer pathfinder robot simulator; do loads+="\"$robot-$kind=$DIDDY_COMPONENTS/$kind.so\", "; done
done
{
  printf '[host]\nload = [%s]\n' "${loads%, }"
  stack r1 1.0
  printf '[r1-robot.isolation]\nwatchdog_ms = 1000\n'
  stack r2 3.0
} >"$WORK/two.toml"
start_host pair --config "$WORK/two.toml"
wait_for_list "r2-simulator +r2 +ACTIVE"
[ "$(ctl list | grep -Ec ' (r1|r2) +ACTIVE ')" -eq 10 ] || fail "not every instance serves its robot: $(ctl list)"
echo "ok - one host runs two robots' stacks of the same libraries, each instance on its robot's channels"

trace_start "$WORK/pair.csv" --all-robots
ctl --robot r1 goto 1.35 1.0 --wait --within 120 >"$WORK/r1.txt" || fail "r1 did not arrive: $(cat "$WORK/r1.txt")"
wait_until_read "$TRACE_PID"
trace_stop
python3 - "$WORK/pair.csv" <<'PY' || fail "the goto for r1 did not move r1 alone"
import csv, sys
truth = {}
for row in csv.DictReader(open(sys.argv[1])):
    if row["channel"] == "DIDDY_GROUND_TRUTH":
        truth.setdefault(row["robot"], []).append((float(row["x"]), float(row["y"])))
assert set(truth) == {"r1", "r2"}, set(truth)
r1, r2 = truth["r1"], truth["r2"]
assert abs(r1[-1][0] - 1.35) < 0.1 and abs(r1[-1][1] - 1.0) < 0.1, r1[-1]
assert all(abs(x - 3.0) < 1e-9 and abs(y - 1.0) < 1e-9 for x, y in r2), max(r2)
print(f"ok - r1 drove to ({r1[-1][0]:.2f}, {r1[-1][1]:.2f}); r2 stood at (3.00, 1.00) in all {len(r2)} of its truths")
PY
