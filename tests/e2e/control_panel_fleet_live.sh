#!/usr/bin/env bash
# The control panel's fleet view against a real fleet, in lockstep: two robots in the warehouse
# under traffic, the dispatcher, diddy-dbwriter (tests/e2e/traffic_lib.sh), and a panel in a host
# of its own, started from the repository's top so that it reads the lanes file traffic names.
# Debian's chromium headless (tests/e2e/panel/panel_fleet_live_e2e.py) sees both robots drawn
# where the simulator starts them, adds a task with the form and sees the dispatcher's reply,
# sees the task given to a robot, filters the list to that robot with a click on its marker,
# and watches the task delivered.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
source "$(dirname "$0")/panel_lib.sh"

require_browser_venv

start_whiteboard_writer "$WORK/whiteboard.db"
traffic_world "r1 4.25 0.35 270.0" "r2 7.00 0.35 270.0"  # dock-1 and dock-2, facing west
dispatcher_host
wait_for_output "^r1 +idle" ctl traffic
wait_for_output "^r2 +idle" ctl traffic
printf '[host]\nname = "panel"\nload = ["control_panel.so"]\n[control_panel]\nport = 8093\n' >"$WORK/panel.toml"
start_host panel --config "$WORK/panel.toml"  # from the repository's top, as traffic_world's host
url=$(wait_for_panel "$WORK/panel.log") || fail "the panel on host panel logged no 'control panel on http://...' line"

status=0
PYTHONPATH=$DIDDY_LCMTYPES_PYTHON "$venv/bin/python" "$DIDDY_SOURCE_DIR/tests/e2e/panel/panel_fleet_live_e2e.py" \
  --url "$url" --work "$WORK" || status=$?
for png in "$WORK"/control-panel-fleet-live*.png; do
  [ -e "$png" ] && cp "$png" "$DIDDY_BUILD_DIR/" && echo "# screenshot: $DIDDY_BUILD_DIR/$(basename "$png")"
done
[ "$status" -eq 0 ] || fail "the browser test failed (above)"
expect_output "the task delivered, as diddy-ctl sees it" "^1 +delivered" ctl task list
no_contacts "a task added from the panel"
trace_stop
