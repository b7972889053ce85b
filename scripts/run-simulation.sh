#!/usr/bin/env bash
# The README's run command: installs what is missing, builds, and starts the simulated robot:
# diddy-dbwriter on the whiteboard and a host with every component in build/components/,
# configured by config/simulation.toml. Ctrl-C (or SIGINT or SIGTERM to this script) stops
# both cleanly; so does the host's end, and diddy-dbwriter's (exit 1, saying so). Other
# arguments go to diddy-host (e.g. --log-level debug).
#
#   scripts/run-simulation.sh [--name NAME] [--bus PORT|URL] [--panel-port PORT] [diddy-host options]
#
#   --name NAME                 the host's name (default "sim", [host] name) and the whiteboard
#                               ./diddy-whiteboard-NAME.db
#   --bus PORT|URL              the LCM bus of this run: udpm://239.255.76.67:PORT?ttl=0, or the
#                               URL; diddy-dbwriter and the host join it (default: $LCM_DEFAULT_URL,
#                               else LCM's default, port 7667). A second simulation needs a bus of
#                               its own: on one bus the two mix their robots, whiteboards and gotos
#   --panel-port PORT           the control panel's port (default 8080, [control_panel] port)
#
#   DIDDY_WHITEBOARD=FILE       the whiteboard (default ./diddy-whiteboard.db in the repository)
#   DIDDY_KEEP_SECONDS=S        keep the last S seconds of measurements (default 600; 0 keeps all)
#   DIDDY_BUILD_DIR=DIR         the build (default build/)
#
# A second run on a bus where a simulation runs already is refused, with the options to give it.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/run-lib.sh"
with_default_signals "$@"  # SIGINT reaches the trap below also when started with `&`
build=${DIDDY_BUILD_DIR:-$root/build}
keep_seconds=${DIDDY_KEEP_SECONDS:-600}
lcm_default_url="udpm://239.255.76.67:7667?ttl=0"  # core/runtime/lcm_url.hpp

usage() { echo "run-simulation: $1; usage: scripts/run-simulation.sh [--name NAME] [--bus PORT|URL] [--panel-port PORT] [diddy-host options]" >&2; exit 2; }
name="" bus="" panel_port=""
host_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --name|--bus|--panel-port)
      [ $# -ge 2 ] || usage "$1 needs a value"
      case "$1" in --name) name=$2 ;; --bus) bus=$2 ;; --panel-port) panel_port=$2 ;; esac
      shift 2 ;;
    --name=*) name=${1#*=}; shift ;;
    --bus=*) bus=${1#*=}; shift ;;
    --panel-port=*) panel_port=${1#*=}; shift ;;
    *) host_args+=("$1"); shift ;;
  esac
done
is_port() { [[ "$1" =~ ^[0-9]{1,5}$ ]] && [ "$1" -ge 1 ] && [ "$1" -le 65535 ]; }
if [ -n "$name" ] && ! [[ "$name" =~ ^[A-Za-z0-9_.-]{1,64}$ ]]; then
  usage "--name '$name' is not a name: 1 to 64 letters, digits, _, - and ."
fi
if [ -n "$bus" ]; then
  if is_port "$bus"; then
    export LCM_DEFAULT_URL="udpm://239.255.76.67:$bus?ttl=0"
  elif [[ "$bus" == *://* ]]; then
    export LCM_DEFAULT_URL=$bus
  else
    usage "--bus '$bus' is neither a port (1 to 65535) nor an LCM URL (udpm://239.255.76.67:7668?ttl=0)"
  fi
  host_args=(--lcm-url "$LCM_DEFAULT_URL" "${host_args[@]}")
fi
if [ -n "$panel_port" ] && ! is_port "$panel_port"; then usage "--panel-port '$panel_port' is not a port (1 to 65535)"; fi
url=${LCM_DEFAULT_URL:-$lcm_default_url}
host_name=${name:-sim}
whiteboard=${DIDDY_WHITEBOARD:-$root/diddy-whiteboard${name:+-$name}.db}

"$root/scripts/build.sh"

ensure_multicast_route run-simulation

# One simulation a bus: a second would pull sim time back and forth, and every writer, panel
# and goto would serve both robots. What to run instead, on the next port.
running=$("$build/bin/diddy-ctl" --timeout 0.5 list 2>/dev/null | awk '/^$/ { exit } NR > 1 && ($1 == name || $2 == "simulator") { print $1; exit }' name="$host_name") || true
if [ -n "$running" ]; then
  port=${url##*:}
  port=${port%%\?*}
  is_port "$port" && [ "$port" -lt 65535 ] || port=7667
  next_url="udpm://239.255.76.67:$((port + 1))?ttl=0"
  next_name=$([ "$host_name" = two ] && echo three || echo two)
  echo "run-simulation: a simulation (host $running) is already running on this bus, $url; for a second" \
       "simulation: scripts/run-simulation.sh --name $next_name --bus $((port + 1)) --panel-port $(( ${panel_port:-8080} + 1 ))," \
       "and use LCM_DEFAULT_URL='$next_url' build/bin/diddy-ctl ..." >&2
  exit 1
fi

cd "$root"
work=$(mktemp -d "${TMPDIR:-/tmp}/diddy-simulation.XXXXXX")
trap 'rm -rf "$work"' EXIT  # run_host_with_dbwriter's stop_all from when it runs
# The config of this run: the pathfinder reads the whiteboard the writer writes, and the panel
# listens on its port.
sed -e "s|^database = .*|database = \"$whiteboard\"|" \
    -e "/^\[control_panel\]/,/^\[/ s|^port = .*|port = ${panel_port:-8080}|" \
    "$root/config/simulation.toml" >"$work/simulation.toml"
[ -z "$name" ] || host_args=(--name "$name" "${host_args[@]}")
if [ "$url" != "$lcm_default_url" ]; then
  echo "run-simulation: on the bus $url (not LCM's default): talk to this run with" \
       "LCM_DEFAULT_URL='$url' build/bin/diddy-ctl list"
fi
shopt -s nullglob
load=()
for component in "$build"/components/*.so; do load+=(--load "$component"); done
# The whiteboard: diddy-dbwriter is its one writer; the pathfinder reads it (config/simulation.toml).
run_host_with_dbwriter run-simulation "$work/simulation.toml" "$whiteboard" "$keep_seconds" \
  --component-dir "$build/components" "${load[@]}" "${host_args[@]}"
