#!/usr/bin/env bash
# The robot profile on the fakes, for both boards: the XLoBorg's driver and the board's driver
# in place of the simulator, the fake world turning the board's outputs into motion and the
# motion into the chips' registers; the robot reaches its destination. Then the drivers show
# their bus, address and board ID in diddy-ctl list and status.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/robot_lib.sh"

for board in thunderborg picoborg; do
  driver=$([ "$board" = picoborg ] && echo picoborg_rev || echo thunderborg)
  robot_profile "$board" "$WORK/$board.toml"
  start_plain_host "$board" --config "$WORK/$board.toml"
  ctl --host "$board" list >"$WORK/$board-list.txt"
  for instance in fake_world xloborg "$driver" magnetometer accelerometer pathfinder robot; do
    grep -q "$instance .*ACTIVE" "$WORK/$board-list.txt" || fail "$instance is not ACTIVE on the $board profile: $(cat "$WORK/$board-list.txt")"
  done
  ctl goto 1.0 1.6 --wait --within 60 >"$WORK/$board-route.txt" || fail "$board: the route was not completed: $(cat "$WORK/$board-route.txt")"
  python3 - "$WORK/$board-route.txt" <<'PY' || fail "$board: the robot did not end at (1.0, 1.6): $(cat "$WORK/$board-route.txt")"
import re, sys
text = open(sys.argv[1]).read()
x, y = map(float, re.search(r"true:\s+\(([-0-9.]+), ([-0-9.]+)\)", text).groups())
assert abs(x - 1.0) <= 0.15 and abs(y - 1.6) <= 0.15, (x, y)
PY
  echo "ok - $board: the robot profile on the fakes reaches (1.0, 1.6)"

  ctl --host "$board" status "$driver" >"$WORK/$board-status.txt"
  for field in "bus: fake:robot" "address: 0x" "board ID: 0x15" "failsafe: on" "deadman trips:"; do
    grep -q "$field" "$WORK/$board-status.txt" || fail "$board: diddy-ctl status $driver does not show '$field': $(cat "$WORK/$board-status.txt")"
  done
  [ "$board" = thunderborg ] && { grep -q "battery: 12.0" "$WORK/$board-status.txt" || fail "no battery voltage: $(cat "$WORK/$board-status.txt")"; }
  ctl --host "$board" list >"$WORK/$board-list.txt"
  grep -q "$driver: .* on fake:robot, board ID 0x15, failsafe on" "$WORK/$board-list.txt" || fail "diddy-ctl list does not show the driver's bus: $(cat "$WORK/$board-list.txt")"
  echo "ok - $board: diddy-ctl list and status show the driver's bus, address, board ID, failsafe and deadman"
  kill -TERM "$(eval echo "\$PID_$board")"; wait "$(eval echo "\$PID_$board")" || true
done
