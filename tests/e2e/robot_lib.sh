# The robot profile on the fakes, for the end-to-end tests: robot_profile BOARD OUT writes
# config/robot-BOARD.toml as scripts/run-robot.sh runs it with DIDDY_FAKE_HARDWARE=1 (its loads
# name components in the host's component directories), and `source = "direct"` (no whiteboard
# writer to start; the whiteboard path is the simulation's tests' business).
robot_profile() {
  local board=$1 out=$2 world_board=$1
  [ "$board" = picoborg ] && world_board=picoborg_rev
  "$DIDDY_SOURCE_DIR/scripts/fake-hardware-config.sh" "$DIDDY_SOURCE_DIR/config/robot-$board.toml" "$world_board" "$out.in"
  sed -e 's|^source = "whiteboard"|source = "direct"|' -e '/^database = /d' "$out.in" >"$out"
}
