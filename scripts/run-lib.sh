# What the run scripts share (sourced by run-simulation.sh, run-robot.sh and run-prototype.sh):
# SIGINT that reaches them however they were started, the multicast route LCM needs, and
# running one host beside diddy-dbwriter until Ctrl-C, or until one of the two ends.
#
#   with_default_signals "$@"          first thing in a script: restarts it with SIGINT and
#                                      SIGTERM at their defaults (once)
#   ensure_multicast_route SCRIPT      adds a route on lo when there is none (as root), or
#                                      says the command and exits
#   run_host_with_dbwriter SCRIPT CONFIG WHITEBOARD KEEP_SECONDS HOST_ARGS...
#                                      starts diddy-dbwriter on WHITEBOARD, then diddy-host with
#                                      CONFIG; stops both cleanly on Ctrl-C, SIGINT or SIGTERM,
#                                      and the host when diddy-dbwriter dies (exit 1, saying so)
#   exit_text STATUS                   "status 1", or "status 137 (killed by SIGKILL)"

with_default_signals() {
  # A script started in the background (`... &`) inherits SIGINT ignored, and bash cannot trap
  # a signal that was ignored when it started: start again with SIGINT and SIGTERM at their
  # defaults, so that `kill -INT` reaches the script's trap however it was started.
  if [ -z "${DIDDY_SIGNALS_RESET:-}" ]; then
    export DIDDY_SIGNALS_RESET=1
    exec env --default-signal=INT,TERM "$0" "$@"
  fi
}

ensure_multicast_route() {
  local script=$1
  # LCM needs a multicast route, even on one machine. A machine with no network has none:
  # then route multicast over loopback (nothing leaves the machine; ttl=0 keeps it so anyway).
  if ! ip route get 239.255.76.67 >/dev/null 2>&1; then
    if [ "$(id -u)" -eq 0 ]; then
      echo "$script: no multicast route; adding one on lo (ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo)"
      ip link set lo multicast on
      ip route add 224.0.0.0/4 dev lo
    else
      echo "$script: no multicast route; as root run: ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo" >&2
      exit 1
    fi
  fi
}

exit_text() {
  local status=$1
  if [ "$status" -gt 128 ] && [ "$status" -lt 160 ]; then
    echo "status $status (killed by SIG$(kill -l "$((status - 128))"))"
  else
    echo "status $status"
  fi
}

run_host_with_dbwriter() {
  local script=$1 config=$2 whiteboard=$3 keep_seconds=$4
  shift 4
  if [ "$keep_seconds" -gt 0 ]; then
    echo "$script: the whiteboard $whiteboard keeps the last $keep_seconds s of measurements" \
         "(DIDDY_KEEP_SECONDS=0 keeps them all)"
  fi
  "$build/bin/diddy-dbwriter" --database "$whiteboard" --keep-seconds "$keep_seconds" &
  dbwriter=$!
  host=""
  trap stop_all EXIT
  sleep 0.5
  kill -0 "$dbwriter" 2>/dev/null || { echo "$script: diddy-dbwriter did not start (its message is above)" >&2; exit 1; }
  "$build/bin/diddy-host" --config "$config" "$@" &
  host=$!
  # Ctrl-C reaches the whole process group; a SIGINT or SIGTERM to the script alone is passed on.
  stopping=""
  trap 'stopping=1; kill -TERM $host 2>/dev/null' INT TERM
  # Until the host ends, or diddy-dbwriter does: without it the whiteboard stands still and the
  # pathfinder has nothing to read, so the run stops. A signal to the script cuts a wait short.
  local ended="" status=0
  while [ -z "${ended:-}" ]; do
    status=0
    wait -n -p ended "$host" "$dbwriter" || status=$?
    kill -0 "$host" 2>/dev/null || kill -0 "$dbwriter" 2>/dev/null || [ -n "${ended:-}" ] || ended=$host
  done
  if [ "$ended" = "$dbwriter" ]; then
    dbwriter=""
    if [ -z "$stopping" ]; then
      echo "$script: diddy-dbwriter exited with $(exit_text "$status") while the host ran (its messages are" \
           "above): no more measurements reach the whiteboard $whiteboard; stopping the host" >&2
      kill -TERM "$host" 2>/dev/null || true
      wait "$host" 2>/dev/null || true
      host=""
      exit 1
    fi
    status=0
    wait "$host" || status=$?
  fi
  host=""
  exit "$status"
}

# On exit, whatever has ended already: stops what still runs and removes the script's $work.
stop_all() {
  if [ -n "${host:-}" ]; then
    kill -TERM "$host" 2>/dev/null || true
    wait "$host" 2>/dev/null || true
  fi
  if [ -n "${dbwriter:-}" ]; then
    kill -TERM "$dbwriter" 2>/dev/null || true
    wait "$dbwriter" 2>/dev/null || true
  fi
  if [ -n "${work:-}" ]; then rm -rf "$work"; fi
}
