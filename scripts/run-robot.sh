#!/usr/bin/env bash
# Starts the robot profile: installs what is missing, builds, and runs diddy-dbwriter and a host
# with the XLoBorg's and the motor board's drivers in place of the simulator
# (config/robot-thunderborg.toml or config/robot-picoborg.toml). Ctrl-C stops both, and the
# drivers turn the motors off.
#
#   scripts/run-robot.sh [thunderborg|picoborg] [diddy-host options]
#
#   DIDDY_FAKE_HARDWARE=1      drive the fakes instead (hardware/fakes/): the fake world on the
#                              bus "fake:robot" in the same host, for trying it on a PC
#   DIDDY_WHITEBOARD=FILE      the whiteboard (default ./diddy-whiteboard.db in the repository)
#   DIDDY_KEEP_SECONDS=S       keep the last S seconds of measurements (default 600; 0 keeps all)
#   DIDDY_BUILD_DIR=DIR        the build (default build/)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/run-lib.sh"
with_default_signals "$@"  # SIGINT reaches the trap below also when started with `&`
build=${DIDDY_BUILD_DIR:-$root/build}
whiteboard=${DIDDY_WHITEBOARD:-$root/diddy-whiteboard.db}
keep_seconds=${DIDDY_KEEP_SECONDS:-600}
board=thunderborg
case "${1:-}" in
  thunderborg|picoborg) board=$1; shift ;;
  picoborg_rev|picoborg-rev) board=picoborg; shift ;;
  -*|"") ;;
  *) echo "run-robot: unknown board '$1': expected thunderborg (DiddyBorg v2) or picoborg (PicoBorg Reverse)" >&2
     exit 2 ;;
esac
config="$root/config/robot-$board.toml"

"$root/scripts/build.sh"
ensure_multicast_route run-robot

cd "$root"
work=$(mktemp -d "${TMPDIR:-/tmp}/diddy-robot.XXXXXX")
sed "s|^database = .*|database = \"$whiteboard\"|" "$config" >"$work/robot.toml"
if [ -n "${DIDDY_FAKE_HARDWARE:-}" ]; then
  world_board=$([ "$board" = picoborg ] && echo picoborg_rev || echo thunderborg)
  "$root/scripts/fake-hardware-config.sh" "$work/robot.toml" "$world_board" "$work/fake-robot.toml"
  mv "$work/fake-robot.toml" "$work/robot.toml"
  echo "run-robot: on the fakes (DIDDY_FAKE_HARDWARE): a fake $world_board and XLoBorg on fake:robot"
elif [ ! -e /dev/i2c-1 ]; then
  echo "run-robot: /dev/i2c-1 is missing: enable I2C (sudo raspi-config nonint do_i2c 0, then reboot)," \
       "or try it on the fakes: DIDDY_FAKE_HARDWARE=1 $0 $board" >&2
  exit 1
fi
run_host_with_dbwriter run-robot "$work/robot.toml" "$whiteboard" "$keep_seconds" "$@"
