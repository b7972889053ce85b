#!/usr/bin/env bash
# The safety layer backs off: the range-sensor example (config/adaptation/range-sensors.toml)
# live at twice real time, its box taken out of the config; while the robot drives east a box
# is dropped (diddy-ctl obstacle add) a little more than its braking distance ahead. The robot
# stops short, reverses (REVERSE on DIDDY_PHYSICAL_STATE, the rear sensor's component started
# by the example's rule while it does and stopped after), plans again from where it stands, and
# arrives round the box without a contact.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/adaptation_lib.sh"
cd "$DIDDY_SOURCE_DIR"  # the example names its map relative to the repository's top

adaptation_example range-sensors "$WORK/example.toml"
sed -e 's/^rate = 0.0 .*/rate = 2.0/' -e '/^obstacles = /d' "$WORK/example.toml" >"$WORK/back_off.toml"
grep -q '^rate = 2.0' "$WORK/back_off.toml" || fail "the example's [simulator] rate line changed: $(grep '^rate' "$WORK/example.toml")"
start_host back_off --config "$WORK/back_off.toml"
wait_for_state back_off simulator ACTIVE 30

venv=${DIDDY_BROWSER_VENV:-$DIDDY_BUILD_DIR/browser-venv}
"$venv/bin/python" -c 'import lcm' 2>/dev/null ||
  fail "no Python venv with LCM's lcm module at $venv: run scripts/run-tests.sh (or scripts/browser-test-env.sh)"
PYTHONPATH=$DIDDY_LCMTYPES_PYTHON "$venv/bin/python" - "$DIDDY_BIN/diddy-ctl" "$WORK" <<'PY' || fail "$(cat "$WORK/drive.txt" 2>/dev/null)"
import select, subprocess, sys, time
import lcm
from diddy.ground_truth_t import ground_truth_t
from diddy.physical_state_t import physical_state_t
ctl, work = sys.argv[1], sys.argv[2]
bus = lcm.LCM()
truth, states = [], []
bus.subscribe("DIDDY_GROUND_TRUTH", lambda channel, data: truth.append(ground_truth_t.decode(data)))
bus.subscribe("DIDDY_PHYSICAL_STATE", lambda channel, data: states.append(physical_state_t.decode(data)))
drive = subprocess.Popen([ctl, "goto", "3.0", "1.0", "--wait", "--within", "240"],
                         stdout=open(work + "/drive.txt", "w"), stderr=subprocess.STDOUT)
dropped = None
deadline = time.monotonic() + 240
while drive.poll() is None and time.monotonic() < deadline:
    if select.select([bus.fileno()], [], [], 0.1)[0]:
        bus.handle()
    if dropped is None and truth and truth[-1].x >= 1.4 and truth[-1].velocity > 0.06:
        # The front face is 0.12 m ahead of the centre; braking from 0.08 m/s takes 0.08 m.
        x = truth[-1].x + 0.12 + 0.13
        placed = subprocess.run([ctl, "obstacle", "add", f"{x:.3f}", "0.7", f"{x + 0.2:.3f}", "1.3", "--name", "dropped"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        # A busy machine may let the robot reach the place first: the simulator refuses a box
        # on the robot, and the next ground truth gives another place.
        if placed.returncode == 0:
            dropped = x
        elif "would cover the robot" not in placed.stderr:
            sys.exit("obstacle add: " + placed.stderr)
if drive.poll() is None:
    drive.kill()
    sys.exit("the robot did not arrive within 240 s")
assert dropped is not None, "the robot never drove east at speed: no box dropped"
assert drive.returncode == 0, f"goto --wait exited {drive.returncode}"
movements = [s.movement_state for s in states]
assert physical_state_t.REVERSE in movements, sorted(set(movements))
first = movements.index(physical_state_t.REVERSE)
# It stopped (BREAKING, then STOPPED) before it reversed, and reversed straight back.
assert physical_state_t.BREAKING in movements[:first], movements[first - 20:first]
reversing = [t for t in truth if t.utime >= states[first].utime][:50]
assert all(abs(t.y - 1.0) < 0.05 for t in reversing), [round(t.y, 3) for t in reversing]
assert truth[-1].contacts == 0, truth[-1].contacts
print(f"box dropped at x {dropped:.3f}; reversed from utime {states[first].utime}; arrived at "
      f"({truth[-1].x:.2f}, {truth[-1].y:.2f})")
PY
echo "ok - a box dropped ahead: the robot stops short, reverses, plans again and arrives without a contact"
wait_for_decision "reversing: stop range_rear@back_off ok"
actual=$(grep -E "^[0-9]+ reversing:" "$WORK/decisions" | cut -d' ' -f2-5)
expected="reversing: start range_rear@back_off ok
reversing: stop range_rear@back_off ok"
[ "$actual" = "$expected" ] || fail "the rear sensor's decisions were
$(cat "$WORK/decisions")
expected
$expected"
echo "ok - the rear sensor's component runs only while the robot reverses (the example's rule)"
kill -TERM "$PID_back_off"; wait "$PID_back_off" || true
grep -q "backing off: range_front reads" "$WORK/back_off.log" || fail "no back-off logged: $(grep -E 'pathfinder' "$WORK/back_off.log" | tail -20)"
grep -Eq "backed off [0-9.]+ m" "$WORK/back_off.log" || fail "the back-off's end was not logged"
grep -Eq "backed off to \\([0-9.]+, [0-9.]+\\): planned again" "$WORK/back_off.log" ||
  fail "no plan from where it backed off to: $(grep -E 'pathfinder' "$WORK/back_off.log" | tail -20)"
grep -q "contacts with walls and obstacles 0$" "$WORK/back_off.log" || fail "the robot touched something: $(grep -E 'ran into|contacts' "$WORK/back_off.log")"
echo "ok - the pathfinder says why it backs off, how far it went, and plans again from there"
