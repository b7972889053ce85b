#!/usr/bin/env bash
# Makes docs/images/panel.png, the README's picture of the control panel while the robot
# drives to (2.5, 3.5), from the simulation as scripts/run-simulation.sh runs it. Run it again
# when the page changes, and commit the picture.
#
#   scripts/refresh-panel-picture.sh [OUTPUT]     default: docs/images/panel.png
#
# It builds (scripts/build.sh), makes the browser test's venv (scripts/browser-test-env.sh),
# then, in a network namespace of its own (tests/e2e/in_private_network.sh: only lo, so
# nothing leaves the machine and no other run on this machine hears it), starts the
# simulation with its whiteboard in a temporary folder, and has scripts/panel-picture.py take
# the picture with the browser test's chromium and window (tests/e2e/panel/panel_browser.py).
# The robot drives in real time, so it takes about half a minute.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}
venv=${DIDDY_BROWSER_VENV:-$build/browser-venv}
output=$(realpath -m "${1:-$root/docs/images/panel.png}")

say() { echo "refresh-panel-picture: $*"; }
die() { echo "refresh-panel-picture: $*" >&2; exit 1; }

if [ -z "${DIDDY_PANEL_PICTURE_NETWORK:-}" ]; then
  "$root/scripts/build.sh"
  "$root/scripts/browser-test-env.sh" "$venv"
  export DIDDY_PANEL_PICTURE_NETWORK=private
  exec "$root/tests/e2e/in_private_network.sh" "$0" "$output"
fi

# In the private network from here on.
work=$(mktemp -d "${TMPDIR:-/tmp}/diddy-panel-picture.XXXXXX")
simulation=""
stop() {
  if [ -n "$simulation" ]; then
    kill -TERM "$simulation" 2>/dev/null || true
    wait "$simulation" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap stop EXIT

DIDDY_BUILD_DIR=$build DIDDY_WHITEBOARD=$work/diddy-whiteboard.db TMPDIR=$work \
  "$root/scripts/run-simulation.sh" >"$work/simulation.log" 2>&1 &
simulation=$!
url=""
for _ in $(seq 300); do
  url=$(grep -o 'control panel on http://[^ ]*' "$work/simulation.log" | head -n 1 || true)
  [ -n "$url" ] && break
  kill -0 "$simulation" 2>/dev/null || die "the simulation ended before its panel started: $(cat "$work/simulation.log")"
  sleep 0.1
done
[ -n "$url" ] || die "the panel logged no address within 30 s: $(cat "$work/simulation.log")"
url=${url#control panel on }
say "the simulation's panel is on $url"

mkdir -p "$(dirname "$output")"
"$venv/bin/python" "$root/scripts/panel-picture.py" --url "$url" --output "$output" ||
  die "no picture (above); the simulation's log: $(cat "$work/simulation.log")"
say "wrote $output ($(stat -c %s "$output") bytes)"
