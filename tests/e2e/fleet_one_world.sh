#!/usr/bin/env bash
# Two robots in one simulated world, in lockstep (the shipped config/two-robots.toml: one host,
# a stack per robot): both drive at once and arrive; then r1 is sent through where r2 stands,
# with no sensor to see it and no traffic to stop it, and runs into r2 as into a wall: it
# stops, the contact is counted and logged, and r2 is not pushed.
source "$(dirname "$0")/lib.sh"

# The shipped config/two-robots.toml, in lockstep.
sed 's/^rate = 1.0 .*/rate = 0.0\nlockstep_timeout_ms = 10000/' "$DIDDY_SOURCE_DIR/config/two-robots.toml" >"$WORK/world.toml"
grep -q "^rate = 0.0" "$WORK/world.toml" || fail "config/two-robots.toml has no 'rate = 1.0' line to put in lockstep"
start_host world --config "$WORK/world.toml"
wait_for_list "r2-pathfinder +r2 +ACTIVE"
trace_start "$WORK/world.csv" --all-robots

ctl --robot r1 goto 1.0 1.4 --wait --within 120 >"$WORK/r1.txt" 2>&1 &
first=$!
ctl --robot r2 goto 2.0 1.4 --wait --within 120 >"$WORK/r2.txt" 2>&1 || fail "r2 did not arrive: $(cat "$WORK/r2.txt")"
wait "$first" || fail "r1 did not arrive: $(cat "$WORK/r1.txt")"
echo "ok - two robots in one lockstep world drive at once, and both arrive"

status=0
ctl --robot r1 goto 3.0 1.4 --wait --within 120 >"$WORK/into.txt" 2>&1 || status=$?
[ "$status" -ne 0 ] || fail "r1 arrived through r2: $(cat "$WORK/into.txt")"
grep -q "robot r1 at ([0-9.]*, [0-9.]*) facing [0-9.]* ran into robot r2: it stopped there" "$WORK/world.log" ||
  fail "the simulator did not log r1 running into r2"
wait_until_read "$TRACE_PID"
trace_stop
python3 - "$WORK/world.csv" <<'PY' || fail "the trace does not show r1 stopped at r2"
import csv, sys
truth = {}
for row in csv.DictReader(open(sys.argv[1])):
    if row["channel"] == "DIDDY_GROUND_TRUTH":
        truth.setdefault(row["robot"], []).append(row)
r1, r2 = truth["r1"], truth["r2"]
assert int(r1[-1]["contacts"]) >= 1 and int(r2[-1]["contacts"]) >= 1, (r1[-1], r2[-1])
r2_x = {round(float(r["x"]), 9) for r in r2[len(r2) // 2:]}
assert r2_x == {2.0}, r2_x  # standing, and never pushed
farthest = max(float(r["x"]) for r in r1)
assert farthest <= 2.0 - 0.20 + 1e-6, farthest  # nose to its side: never through it
print(f"ok - r1 stopped at x {farthest:.3f}, at r2's side (x 2.0); both count the contact, and r2 was not pushed")
PY
