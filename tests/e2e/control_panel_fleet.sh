#!/usr/bin/env bash
# The control panel's fleet view in a real browser (docs/control-panel.md, "The fleet"): a host
# with only the panel, and a fleet the test plays itself with LCM's Python module
# (tests/e2e/panel/panel_fleet_e2e.py): traffic's and the dispatcher's statuses, two robots'
# poses and routes, and a dispatcher that answers task requests (the second copy of each: the
# panel must send again). Debian's chromium headless sees the robots drawn, the task list,
# filters it with a click on a robot, adds a task with the form and sees the reply, cancels
# one, and sees what to start when no dispatcher answers.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/panel_lib.sh"

require_browser_venv

# The lane graph the fake traffic names: two stations and a charger on a loop (docs/traffic.md).
cat >"$WORK/test.lanes.toml" <<'LANES'
spacing_m = 0.45
separation_m = 0.45

[[lanes]]
name = "east"
points = [[1.0, 1.0], [4.0, 1.0]]

[[lanes]]
name = "back"
points = [[4.0, 1.0], [4.0, 3.0], [1.0, 3.0], [1.0, 1.0]]

[[places]]
name = "dock-1"
kind = "station"
at = [1.0, 1.0]

[[places]]
name = "shelf-1"
kind = "station"
at = [4.0, 3.0]

[[places]]
name = "bay-1"
kind = "charger"
at = [1.0, 3.0]
LANES

printf '[host]\nload = ["%s"]\n[control_panel]\nport = 8092\nrequest_timeout_ms = 1000\n' \
  "$DIDDY_COMPONENTS/control_panel.so" >"$WORK/panel.toml"
start_host panel --config "$WORK/panel.toml"
url=$(wait_for_panel "$WORK/panel.log") || fail "the panel on host panel logged no 'control panel on http://...' line"

status=0
PYTHONPATH=$DIDDY_LCMTYPES_PYTHON "$venv/bin/python" "$DIDDY_SOURCE_DIR/tests/e2e/panel/panel_fleet_e2e.py" \
  --url "$url" --lanes "$WORK/test.lanes.toml" --work "$WORK" || status=$?
for png in "$WORK"/control-panel-fleet*.png; do
  [ -e "$png" ] && cp "$png" "$DIDDY_BUILD_DIR/" && echo "# screenshot: $DIDDY_BUILD_DIR/$(basename "$png")"
done
[ "$status" -eq 0 ] || fail "the browser test failed (above)"
kill -0 "$PID_panel" || fail "the panel's host died during the browser test"
echo "ok - the panel's host still runs"
