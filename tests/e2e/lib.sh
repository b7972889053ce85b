# Helpers for the end-to-end tests: start hosts, run diddy-ctl, check what they print.
# The test's CMake entry sets DIDDY_BIN, DIDDY_COMPONENTS, DIDDY_TEST_COMPONENTS,
# DIDDY_BUILD_DIR (the build tree) and LCM_DEFAULT_URL (a port of its own).
set -euo pipefail

WORK=$(mktemp -d "${TMPDIR:-/tmp}/diddy-e2e.XXXXXX")
HOST_PIDS=()

cleanup() {
  # TERM first, so that hosts remove their private copies of libraries; KILL what stays.
  for pid in "${HOST_PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for _ in $(seq 20); do
    local alive=0
    for pid in "${HOST_PIDS[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for pid in "${HOST_PIDS[@]}"; do
    kill -KILL "$pid" 2>/dev/null || true
    rm -rf "${TMPDIR:-/tmp}/diddy-host.$pid".*
  done
  if [ -n "${KEEP_WORK:-}" ]; then echo "kept $WORK" >&2; else rm -rf "$WORK"; fi
}
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  for log in "$WORK"/*.log; do [ -e "$log" ] && { echo "--- $log" >&2; cat "$log" >&2; }; done
  exit 1
}

ctl() { "$DIDDY_BIN/diddy-ctl" "$@"; }

# start_host NAME ARGS...: starts diddy-host in the background, logging to $WORK/NAME.log,
# and waits until diddy-ctl sees it. It may load the build's components and the test
# components (--component-dir).
start_host() {
  local name=$1
  shift
  start_plain_host "$name" --component-dir "$DIDDY_COMPONENTS" --component-dir "$DIDDY_TEST_COMPONENTS" "$@"
}

# start_plain_host NAME ARGS...: the same with no component directories but those in ARGS
# (none: the host's defaults).
start_plain_host() {
  local name=$1
  shift
  "$DIDDY_BIN/diddy-host" --name "$name" "$@" >"$WORK/$name.log" 2>&1 &
  HOST_PIDS+=($!)
  eval "PID_$(echo "$name" | tr -c 'a-zA-Z0-9\n' _)=$!"
  for _ in $(seq 50); do
    if ctl --host "$name" --timeout 0.2 list >/dev/null 2>&1; then return 0; fi
  done
  fail "host $name did not answer within 10 s"
}

# How many writers logged to $WORK/dbwriter.log that they listen for measurements.
writers_listening() {
  [ -e "$WORK/dbwriter.log" ] || { echo 0; return; }
  grep -c "measurements from" "$WORK/dbwriter.log" || true
}

# start_whiteboard_writer FILE [ARGS...]: diddy-dbwriter on FILE in the background, logging to
# $WORK/dbwriter.log; waits until it listens for measurements (its "writing ..." line), so
# nothing published after this returns is missed. Its pid is in WRITER_PID.
start_whiteboard_writer() {
  local file=$1
  shift
  local before
  before=$(writers_listening)
  "$DIDDY_BIN/diddy-dbwriter" --database "$file" "$@" >>"$WORK/dbwriter.log" 2>&1 &
  WRITER_PID=$!
  HOST_PIDS+=($WRITER_PID)
  for _ in $(seq 100); do
    [ "$(writers_listening)" -gt "$before" ] && return 0
    kill -0 "$WRITER_PID" 2>/dev/null || fail "diddy-dbwriter on $file exited: $(tail -n 5 "$WORK/dbwriter.log")"
    sleep 0.1
  done
  fail "diddy-dbwriter on $file did not start listening within 10 s: $(tail -n 5 "$WORK/dbwriter.log")"
}

# wait_for_exit PID WHAT: until PID (a child of the test) has exited, for at most 15 s (then the
# test fails: WHAT still runs); its exit status is in EXIT_STATUS.
wait_for_exit() {
  for _ in $(seq 150); do kill -0 "$1" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$1" 2>/dev/null && fail "$2 still runs after 15 s"
  EXIT_STATUS=0
  wait "$1" || EXIT_STATUS=$?
}

# wait_for_output PATTERN COMMAND...: until COMMAND prints PATTERN (grep -E), for at most 10 s;
# the caller then checks (expect_output says what was printed instead).
wait_for_output() {
  local pattern=$1 deadline=$((SECONDS + 10))
  shift
  until grep -Eq -- "$pattern" <<<"$("$@" 2>/dev/null)"; do
    [ $SECONDS -lt $deadline ] || return 0
    sleep 0.2
  done
}

# wait_for_list PATTERN / wait_until_gone PATTERN: until `diddy-ctl list` shows (no longer
# shows) PATTERN (grep -E), for at most 10 s; the caller then checks.
wait_for_list() { wait_for_output "$1" ctl list; }
# listed PATTERN: `diddy-ctl list` shows PATTERN (grep), in one of three lists: a host busy in
# lockstep can miss one list request (its receive buffer full), and then shows in no row of it.
# Not `ctl list | grep -q`: grep's early exit ends ctl with SIGPIPE when more follows the match,
# and under pipefail a match then reads as none.
listed() {
  local try
  for try in 1 2 3; do
    grep -q -- "$1" <<<"$(ctl list)" && return 0
  done
  return 1
}
wait_until_gone() {
  local deadline=$((SECONDS + 10))
  while grep -Eq -- "$1" <<<"$(ctl list 2>/dev/null)"; do
    [ $SECONDS -lt $deadline ] || return 0
    sleep 0.2
  done
}

# bus_sockets PID: the unread bytes (Recv-Q) of each UDP socket PID has bound on the bus's port
# (LCM_DEFAULT_URL's), one a line; none before it subscribes to anything (LCM binds then).
bus_sockets() {
  local port=${LCM_DEFAULT_URL##*:}
  port=${port%%\?*}
  ss -Hunap "sport = :$port" | awk -v pid="pid=$1," 'index($0, pid) { print $2 }'
}

# wait_until_listening PID WHAT: until PID has a socket on the bus (10 s): from then on the
# kernel keeps for it every message sent, whenever it gets round to reading them.
wait_until_listening() {
  local deadline=$((SECONDS + 10))
  until [ -n "$(bus_sockets "$1")" ]; do
    kill -0 "$1" 2>/dev/null || fail "$2 exited before it listened on the bus"
    [ $SECONDS -lt $deadline ] || fail "$2 did not listen on the bus within 10 s"
    sleep 0.05
  done
}

# wait_until_read PID: until PID has read every datagram waiting on its bus sockets (10 s; the
# caller then checks what it made of them).
wait_until_read() {
  local deadline=$((SECONDS + 10))
  while grep -q '[1-9]' <<<"$(bus_sockets "$1")"; do
    [ $SECONDS -lt $deadline ] || return 0
    sleep 0.05
  done
}

# expect_output "DESCRIPTION" PATTERN COMMAND...: runs COMMAND, which must succeed and print PATTERN (grep -E).
expect_output() {
  local what=$1 pattern=$2
  shift 2
  local output
  output=$("$@" 2>&1) || fail "$what: '$*' exited $? with: $output"
  grep -Eq -- "$pattern" <<<"$output" || fail "$what: expected /$pattern/ in: $output"
  echo "ok - $what"
}

# expect_refusal "DESCRIPTION" EXIT_CODE PATTERN COMMAND...: COMMAND must exit EXIT_CODE and print PATTERN.
expect_refusal() {
  local what=$1 code=$2 pattern=$3
  shift 3
  local output status=0
  output=$("$@" 2>&1) || status=$?
  [ "$status" -eq "$code" ] || fail "$what: '$*' exited $status, expected $code, with: $output"
  grep -Eq -- "$pattern" <<<"$output" || fail "$what: expected /$pattern/ in: $output"
  echo "ok - $what"
}

# state_of HOST COMPONENT: the component's state as diddy-ctl --json reports it (ABSENT: none).
state_of() { component_field "$1" "$2" state; }

expect_state() {
  local actual
  actual=$(state_of "$1" "$2")
  [ "$actual" = "$3" ] || fail "$2 on $1 is $actual, expected $3"
  echo "ok - $2 on $1 is $3"
}

# sim_config FILE RATE [SIMULATOR_KEYS] [PATHFINDER_KEYS] [MORE_LOADS]: a host config with the whole
# simulation loop, sim time on, the simulator at RATE (0 = lockstep), starting at the
# thesis's (1, 1) facing east. The KEYS are more lines for the [simulator] and [pathfinder] tables;
# MORE_LOADS (paths, separated by spaces) are loaded too, before the simulator.
sim_config() {
  local file=$1 rate=$2 simulator_keys=${3:-} pathfinder_keys=${4:-} more_loads=${5:-} extra_loads="" path
  for path in $more_loads; do extra_loads+="\"$path\", "; done
  # In lockstep every step waits for the loop's answer; a wait that times out steps on without
  # it, and the run is another. A busy machine may take far longer than the simulator's 100 ms
  # to answer, so here the timeout only bounds a hang. A test whose run needs it to fire (a
  # component that never answers) gives its own lockstep_timeout_ms.
  if awk -v rate="$rate" 'BEGIN { exit !(rate == 0) }' && ! grep -q '^lockstep_timeout_ms' <<<"$simulator_keys"; then
    simulator_keys="lockstep_timeout_ms = 10000
$simulator_keys"
  fi
  # Direct mode unless the test says otherwise: most tests are about the loop, not the whiteboard.
  grep -q '^source' <<<"$pathfinder_keys" || pathfinder_keys="source = \"direct\"
$pathfinder_keys"
  cat >"$file" <<TOML
[host]
sim_time = true
# The simulator last: its first step goes out when the others already listen.
load = ["$DIDDY_COMPONENTS/magnetometer.so", "$DIDDY_COMPONENTS/accelerometer.so",
        "$DIDDY_COMPONENTS/pathfinder.so", "$DIDDY_COMPONENTS/robot.so",
        $extra_loads"$DIDDY_COMPONENTS/simulator.so"]
[simulator]
rate = $rate
start_x = 1.0
start_y = 1.0
start_bearing_deg = 90.0
$simulator_keys
[pathfinder]
start_x = 1.0
start_y = 1.0
$pathfinder_keys
TOML
}

# trace_start FILE [OPTIONS...] / trace_stop: record the run with diddy-trace (OPTIONS: its
# own, e.g. --all-robots).
trace_start() {
  # diddy-trace asks for a 4 MB socket buffer itself: a lockstep run sends in bursts.
  "$DIDDY_BIN/diddy-trace" --output "$1" "${@:2}" &
  TRACE_PID=$!
  HOST_PIDS+=($TRACE_PID)
  wait_until_listening "$TRACE_PID" diddy-trace  # it hears the run from here on
}
trace_stop() {
  kill -TERM "$TRACE_PID"
  wait "$TRACE_PID" || true
}

# json_field JSON KEY...: a value from diddy-ctl's --json output.
json_field() {
  python3 -c 'import json, sys
value = json.loads(sys.argv[1])
for key in sys.argv[2:]:
    value = value[int(key)] if isinstance(value, list) else value[key]
print(value)' "$@"
}

# component_field HOST COMPONENT FIELD: one field of a component as diddy-ctl --json list
# reports it (ABSENT when there is no such component).
component_field() {
  ctl --host "$1" --json list | python3 -c '
import json, sys
hosts = json.load(sys.stdin)
found = [c for h in hosts for c in h["components"] if c["name"] == sys.argv[1]]
print(found[0][sys.argv[2]] if found else "ABSENT")' "$2" "$3"
}

# host_utime HOST: the host's clock (the simulator's with sim time on) as diddy-ctl --json list reports it.
host_utime() {
  ctl --host "$1" --json list | python3 -c 'import json, sys
print(next(h["utime"] for h in json.load(sys.stdin) if h["kind"] == "host"))'
}

# wait_for_sim_time HOST UTIME: until the host's clock has reached UTIME (30 s at most): a span of
# the robot's time, however slowly a busy machine runs it.
wait_for_sim_time() {
  local deadline=$((SECONDS + 30))
  until [ "$(host_utime "$1")" -ge "$2" ]; do
    [ $SECONDS -lt $deadline ] || fail "the clock of $1 did not reach $2 within 30 s (at $(host_utime "$1"))"
    sleep 0.05
  done
}

# wait_for_state HOST COMPONENT STATE SECONDS: until the component is in STATE; fails after SECONDS.
wait_for_state() {
  local deadline=$((SECONDS + $4))
  while [ "$(state_of "$1" "$2")" != "$3" ]; do
    [ $SECONDS -lt $deadline ] || fail "$2 on $1 is $(state_of "$1" "$2"), not $3, after $4 s"
    sleep 0.05
  done
}

probe() { "$DIDDY_BIN/isolation-probe" "$@"; }

# running PID: the process exists and is no zombie (a killed child that its new parent has
# not reaped yet still answers kill -0).
running() {
  [ -r "/proc/$1/stat" ] || return 1
  local state
  state=$(sed -e 's/^.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f1) || return 1
  [ -n "$state" ] && [ "$state" != Z ] && [ "$state" != X ]
}

# front_range_sensors: the TOML of three HC-SR04s on the front bumper (front, and 30 degrees
# left and right), for the simulator ([[simulator.ultrasonic]]) and for a range component each
# (range_front, range_left, range_right); load those as NAME=range.so.
front_range_sensors() {
  local socket name x y yaw
  for sensor in "1 range_front 0.12 0.0 0.0" "2 range_left 0.11 0.06 30.0" "3 range_right 0.11 -0.06 -30.0"; do
    read -r socket name x y yaw <<<"$sensor"
    printf '[[simulator.ultrasonic]]\nsocket = %s\nx_m = %s\ny_m = %s\nyaw_deg = %s\n' "$socket" "$x" "$y" "$yaw"
    printf '[%s]\nmodule = %s\nx_m = %s\ny_m = %s\nyaw_deg = %s\n' "$name" "$socket" "$x" "$y" "$yaw"
  done
}
