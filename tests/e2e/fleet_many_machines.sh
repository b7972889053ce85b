#!/usr/bin/env bash
# The fleet on three machines, with nothing changed: one config file, the one a single host runs
# (traffic_world's), and on each machine a host that loads its part of it with --only. The world
# (the simulator, traffic, the dispatcher, and diddy-dbwriter) runs on one, and each robot's stack
# (its magnetometer, accelerometer, pathfinder and robot) on a machine of its own. The machines
# are network namespaces, each with one veth into a bridge in this test's own namespace: a LAN
# switch with nothing else on it. LCM's multicast needs ttl=1 to leave a machine's own stack; the
# bridge is all it reaches, and nothing leaves this machine. In lockstep, two tasks are
# delivered; diddy-ctl works from any machine; a robot's machine that goes off the LAN fails its
# robot, and the next task goes to the other.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/traffic_lib.sh"
cd "$DIDDY_SOURCE_DIR"
LAN_URL=${LCM_DEFAULT_URL/ttl=0/ttl=1}

ip link add lan0 type bridge
ip link set lan0 type bridge mcast_snooping 0  # no IGMP querier on this LAN: flood multicast
ip link set lan0 up

# machine NAME ADDRESS: a network namespace held by a sleeping process, with lo and eth0
# (10.77.0.ADDRESS on the bridge) up and the multicast route on eth0.
machine() {
  unshare -n sleep 100000 &
  local pid=$! ours
  HOST_PIDS+=("$pid")
  ours=$(readlink /proc/self/ns/net)
  for _ in $(seq 100); do  # until unshare has made the namespace (it then execs sleep in it)
    [ "$(readlink "/proc/$pid/ns/net" 2>/dev/null)" != "$ours" ] && break
    sleep 0.01
  done
  eval "MACHINE_$1=$pid"
  ip link add "v-$1" type veth peer name eth0 netns "$pid"
  ip link set "v-$1" master lan0 up
  on "$1" ip link set lo up
  on "$1" ip addr add "10.77.0.$2/24" dev eth0
  on "$1" ip link set eth0 up
  on "$1" ip route add 224.0.0.0/4 dev eth0
}
# on MACHINE COMMAND...: runs COMMAND there, on the LAN's bus. on_exec: the same in place of
# the shell; `(on_exec MACHINE COMMAND...) &` leaves COMMAND's pid in $!.
on() {
  local pid_of="MACHINE_$1"
  shift
  nsenter -t "${!pid_of}" -n env LCM_DEFAULT_URL="$LAN_URL" "$@"
}
on_exec() {
  local pid_of="MACHINE_$1"
  shift
  exec nsenter -t "${!pid_of}" -n env LCM_DEFAULT_URL="$LAN_URL" "$@"
}
# start_host_on MACHINE NAME ARGS...: start_host, there.
start_host_on() {
  local machine=$1 name=$2
  shift 2
  (on_exec "$machine" "$DIDDY_BIN/diddy-host" --name "$name" --component-dir "$DIDDY_COMPONENTS" "$@") \
    >"$WORK/$name.log" 2>&1 &
  HOST_PIDS+=($!)
  for _ in $(seq 50); do
    if on "$machine" "$DIDDY_BIN/diddy-ctl" --host "$name" --timeout 0.2 list >/dev/null 2>&1; then return 0; fi
  done
  fail "host $name on machine $machine did not answer within 10 s"
}

machine world 1
machine one 2
machine two 3
# The helpers' diddy-ctl, and the sockets they look at, are the world machine's.
ctl() { on world "$DIDDY_BIN/diddy-ctl" "$@"; }
bus_sockets() {
  local port=${LCM_DEFAULT_URL##*:}
  port=${port%%\?*}
  on world ss -Hunap "sport = :$port" | awk -v pid="pid=$1," 'index($0, pid) { print $2 }'
}

# One config for the whole fleet, as one host would run it (traffic_world's); each machine's host
# loads its part with --only.
TRAFFIC_LOADS='"dispatcher.so", ' world_config "r1 4.25 0.35 270.0" "r2 7.00 0.35 270.0" >"$WORK/fleet.toml"

expect_refusal "--only with a pattern that matches no instance is refused, with the names there are" 2 \
  "--only 'r9-\*' matches none of the loads \(traffic, dispatcher, r1-magnetometer, .*\): give an instance's name" \
  "$DIDDY_BIN/diddy-host" --config "$WORK/fleet.toml" --only 'r9-*'

(on_exec world "$DIDDY_BIN/diddy-dbwriter" --database "$WORK/whiteboard.db") >>"$WORK/dbwriter.log" 2>&1 &
WRITER_PID=$!
HOST_PIDS+=($WRITER_PID)
wait_for_output "measurements from" cat "$WORK/dbwriter.log"
start_host_on one r1 --config "$WORK/fleet.toml" --only 'r1-*'
start_host_on two r2 --config "$WORK/fleet.toml" --only 'r2-*'
# The simulator last: the robots listen.
start_host_on world world --config "$WORK/fleet.toml" --only traffic dispatcher simulator
(on_exec world "$DIDDY_BIN/diddy-trace" --output "$WORK/world.csv" --all-robots) &
TRACE_PID=$!
HOST_PIDS+=($TRACE_PID)
wait_until_listening "$TRACE_PID" diddy-trace

wait_for_output '"ready": true' ctl task list --json
wait_for_output "^r1 +idle" ctl traffic
wait_for_output "^r2 +idle" ctl traffic
out=$(on two "$DIDDY_BIN/diddy-ctl" list 2>&1) || fail "diddy-ctl list on machine two: $out"
for row in "world +traffic" "world +dispatcher" "r1 +r1-pathfinder +r1" "r2 +r2-pathfinder +r2"; do
  grep -Eq "$row" <<<"$out" || fail "diddy-ctl list on machine two shows no /$row/: $out"
done
echo "ok - diddy-ctl on a robot's machine lists all three hosts"

expect_output "a task from a robot's machine" "^task 1 added: dock-1 to shelf-1-low" \
  on one "$DIDDY_BIN/diddy-ctl" task add dock-1 shelf-1-low
expect_output "a task from the world's machine" "^task 2 added: dock-2 to dock-1" ctl task add dock-2 dock-1
wait_for_task 1 delivered 300
wait_for_task 2 delivered 300
[ "$(task_field 1 robot)" = r1 ] && [ "$(task_field 2 robot)" = r2 ] ||
  fail "each task should have gone to the robot at its pickup: $(ctl task list)"
echo "ok - r1 on machine one and r2 on machine two delivered their tasks"

# Machine two leaves the LAN: its robot stops answering, traffic fails it, and its next task
# goes to r1.
ip link set v-two down
wait_for_output "^r2 +failed" ctl traffic
expect_output "a task while r2's machine is off the LAN" "^task 3 added" ctl task add shelf-1-high shelf-3-high
wait_for_task 3 to_pickup 60
[ "$(task_field 3 robot)" = r1 ] || fail "task 3 went to $(task_field 3 robot), not to r1: $(ctl task list)"
echo "ok - a machine off the LAN: its robot failed, the next task went to r1"
no_contacts "three machines"
trace_stop
