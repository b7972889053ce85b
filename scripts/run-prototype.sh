#!/usr/bin/env bash
# The thesis's prototype run, headless: builds, starts diddy-dbwriter on a fresh whiteboard
# and a lockstep host with the simulation loop, sends the robot from (1.0, 1.0) facing east
# to (2.5, 3.5), waits for it to arrive, and prints how far the true robot stopped from the
# destination. Exit 0 when it arrived; when it did not, or diddy-dbwriter or the host ended
# before, it says so and keeps the logs. Without a multicast route it adds one as root, or
# says the command (as scripts/run-simulation.sh does).
# --batch: the same run in direct mode as a batch run (diddy-host --batch, docs/simulation.md):
# one host, no diddy-dbwriter, nothing on LCM; its messages in an LCM event log, kept with the
# host's log (both named on stderr). The same report (--json: as JSON, in either mode).
#   scripts/run-prototype.sh [--json] [--batch] [DEST_X DEST_Y]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/run-lib.sh"
build=${DIDDY_BUILD_DIR:-$root/build}
json=()
batch=""
while [ $# -gt 0 ]; do
  case $1 in
    --json) json=(--json); shift ;;
    --batch) batch=1; shift ;;
    *) break ;;
  esac
done
dest_x=${1:-2.5}
dest_y=${2:-3.5}

# Lockstep gives the same run every time, unless a step's answer came after the simulator's
# lockstep_timeout_ms (a busy machine): then the figures above are not the usual ones.
say_lockstep_timeouts() {
  local timeouts
  timeouts=$(sed -n 's/.*lockstep timeouts \([0-9]*\),.*/\1/p' "$1" | tail -n 1)
  if [ "${timeouts:-0}" != 0 ]; then
    echo "run-prototype: $timeouts lockstep timeouts (a step's answer came after [simulator] lockstep_timeout_ms," \
         "on a busy machine): this run is not the one the same config gives on a quiet machine" >&2
  fi
}

"$root/scripts/build.sh" >/dev/null
if [ -n "$batch" ]; then
  work=$(mktemp -d "${TMPDIR:-/tmp}/diddy-prototype.XXXXXX")
  # Direct mode (the whiteboard needs diddy-dbwriter on the wire), and the destination in [batch].
  sed 's|^source = "whiteboard".*$|source = "direct"|' "$root/config/prototype-run.toml" >"$work/prototype-run.toml"
  printf '\n[batch]\ngoto = [%s, %s]\nwithin_s = 120\n' "$dest_x" "$dest_y" >>"$work/prototype-run.toml"
  cd "$root"
  status=0
  "$build/bin/diddy-host" --config "$work/prototype-run.toml" --batch "$work/prototype.lcmlog" "${json[@]}" \
    2>"$work/host.log" || status=$?
  if [ "$status" -ne 0 ]; then
    echo "run-prototype: the batch run failed ($(exit_text "$status")); its log: $work/host.log" >&2
    exit "$status"
  fi
  say_lockstep_timeouts "$work/host.log"
  echo "run-prototype: the run's messages, an LCM event log: $work/prototype.lcmlog" >&2
  echo "run-prototype: the host's log: $work/host.log" >&2
  exit 0
fi
# A port of its own, ttl=0: nothing leaves the machine and a running robot is not disturbed.
export LCM_DEFAULT_URL="udpm://239.255.76.67:7671?ttl=0"
ensure_multicast_route run-prototype

work=$(mktemp -d "${TMPDIR:-/tmp}/diddy-prototype.XXXXXX")
# A fresh whiteboard per run, and the config pointing the pathfinder at it.
sed "s|^\[pathfinder\]$|[pathfinder]\ndatabase = \"$work/whiteboard.db\"|" "$root/config/prototype-run.toml" >"$work/prototype-run.toml"
cd "$root"
"$build/bin/diddy-dbwriter" --database "$work/whiteboard.db" >"$work/dbwriter.log" 2>&1 &
dbwriter=$!
"$build/bin/diddy-host" --config "$work/prototype-run.toml" --name "prototype-$$" >"$work/host.log" 2>&1 &
host=$!
stop() { kill -TERM "$@" 2>/dev/null || true; wait "$@" 2>/dev/null || true; }  # whichever still run
trap 'stop $host $dbwriter' EXIT
for _ in $(seq 50); do
  "$build/bin/diddy-ctl" --host "prototype-$$" --timeout 0.2 list >/dev/null 2>&1 && break
done
"$build/bin/diddy-ctl" "${json[@]}" goto "$dest_x" "$dest_y" --wait --within 120 &
goto=$!
# Until the goto has its answer, or diddy-dbwriter or the host ends before it (then it never will).
status=0
ended=""
wait -n -p ended "$goto" "$dbwriter" "$host" || status=$?
if [ "${ended:-}" != "$goto" ]; then
  what=$([ "$ended" = "$dbwriter" ] && echo diddy-dbwriter || echo diddy-host)
  log=$([ "$ended" = "$dbwriter" ] && echo dbwriter.log || echo host.log)
  kill -TERM "$goto" 2>/dev/null || true
  echo "run-prototype: $what exited with $(exit_text "$status") before the robot arrived; its log:" \
       "$work/$log (the others are beside it)" >&2
  exit 1
fi
if [ "$status" -ne 0 ]; then
  echo "run-prototype: the run failed; the logs are in $work" >&2
  exit "$status"
fi
stop $host $dbwriter
say_lockstep_timeouts "$work/host.log"
trap - EXIT
rm -rf "$work"
