#!/usr/bin/env bash
# A robot's range sensors see the other robots of its world: r1, with three front HC-SR04s and
# its map, is sent east straight through where r2 stands. Its sensors see r2, it plans again
# around it and arrives, and neither robot has a contact.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"  # the maps are relative to the working directory: the shipped maps/

sensors="1 range_front 0.12 0.0 0.0
2 range_left 0.11 0.06 30.0
3 range_right 0.11 -0.06 -30.0"
loads="\"r1-range_front=range.so\", \"r1-range_left=range.so\", \"r1-range_right=range.so\", "
for robot in r1 r2; do
  for kind in magnetometer accelerometer pathfinder robot; do loads+="\"$robot-$kind=$kind.so\", "; done
done
{
  printf '[host]\nsim_time = true\nload = [%s"simulator.so"]\n' "$loads"
  printf '[simulator]\nrate = 0.0\nlockstep_timeout_ms = 10000\nmap = "maps/arena.yaml"\n'
  while read -r socket name x y yaw; do
    printf '[[simulator.ultrasonic]]\nsocket = %s\nx_m = %s\ny_m = %s\nyaw_deg = %s\n' "$socket" "$x" "$y" "$yaw"
  done <<<"$sensors"
  for robot in "r1 1.0 90.0" "r2 2.6 0.0"; do
    read -r name x bearing <<<"$robot"
    printf '[[simulator.robots]]\nname = "%s"\nstart_x = %s\nstart_y = 1.0\nstart_bearing_deg = %s\n' "$name" "$x" "$bearing"
    printf '[%s-pathfinder]\nrobot = "%s"\nsource = "direct"\nmap = "maps/arena.yaml"\nstart_x = %s\nstart_y = 1.0\n' \
      "$name" "$name" "$x"
    printf 'start_bearing_deg = %s\n' "$bearing"
    for kind in magnetometer accelerometer robot; do printf '[%s-%s]\nrobot = "%s"\n' "$name" "$kind" "$name"; done
  done
  while read -r socket name x y yaw; do
    printf '[r1-%s]\nrobot = "r1"\nmodule = %s\nx_m = %s\ny_m = %s\nyaw_deg = %s\n' "$name" "$socket" "$x" "$y" "$yaw"
  done <<<"$sensors"
} >"$WORK/sensing.toml"
start_host sensing --config "$WORK/sensing.toml"
wait_for_list "r2-robot +r2 +ACTIVE"

ctl --robot r1 goto 4.0 1.0 --wait --within 180 >"$WORK/r1.txt" 2>&1 ||
  fail "r1 did not arrive around r2: $(cat "$WORK/r1.txt"; grep -E 'r1-pathfinder|ran into' "$WORK/sensing.log" | tail -5)"
grep -Eq "r1-pathfinder\] .*the route was blocked at \\([0-9.]+, [0-9.]+\\): planned again" "$WORK/sensing.log" ||
  fail "r1 did not plan again around what its sensors saw: $(grep -E 'r1-pathfinder' "$WORK/sensing.log" | tail -5)"
grep -q "ran into" "$WORK/sensing.log" && fail "a robot ran into something: $(grep 'ran into' "$WORK/sensing.log")"
kill -TERM "$PID_sensing"; wait "$PID_sensing" || fail "the host did not exit 0"
grep -q "contacts with walls, obstacles and robots 0$" "$WORK/sensing.log" ||
  fail "the contacts were not 0: $(grep 'lockstep timeouts' "$WORK/sensing.log")"
echo "ok - r1's sensors saw r2 standing in its way: it planned around it and arrived, and no robot touched another"
