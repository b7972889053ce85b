#!/usr/bin/env bash
# How a world of N robots scales in one host, in lockstep, every message also on the wire
# (in-host delivery sends each one to LCM for other processes): issue 26's scale benchmark. N
# robots stand on the warehouse's free floor, 0.5 m apart, each with its magnetometer,
# accelerometer, pathfinder (localising against the map), robot component and the DiddyBorg's
# four range sensors, one simulator for all, seeded. For each N it runs the host for --seconds of
# wall time and reports simulated seconds per wall second (the real-time factor), the host's CPU
# per robot-step, the datagrams it sent a second (UDP's count in the benchmark's own network
# namespace), and its memory. With --bare: the empty arena, no map and no range sensors (the
# floor of the cost). Standing, not driving: a robot's planner and traffic are in
# task-throughput.sh's real-time factor.
#
#   bench/fleet/scale.sh [--robots "1 5 10 25 50 100"] [--seconds 15] [--bare]
# Runs in a private network namespace (only lo), under the build lock unless
# DIDDY_BENCH_SHARE_CPU=1, from the build in $DIDDY_BUILD (default build/).
set -euo pipefail
bench_bare=0
source "$(dirname "$0")/fleet_bench_lib.sh" scale "1 5 10 25 50 100" 15 "$@"
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT

sim_utime() { "$build/bin/diddy-ctl" --json --timeout 2 list | python3 -c '
import json, sys
print(next(e["utime"] for e in json.load(sys.stdin) if e["kind"] == "host"))'; }
# Datagrams UDP has sent in this network namespace: the host's, and diddy-ctl's few.
udp_sent() { awk '$1 == "Udp:" && $2 ~ /^[0-9]+$/ { print $5 }' /proc/net/snmp; }

world=warehouse
[ "$bare" != 1 ] || world=""
per_robot=8
[ -n "$world" ] || per_robot=4
printf '| robots | instances | real-time factor | host CPU, cores | CPU per robot-step, µs | datagrams/s | per robot and simulated s | host RSS, MiB |\n'
printf '|---|---|---|---|---|---|---|---|\n'
for n in $robots; do
  standing_fleet_config "$n" "rate = 0.0
lockstep_timeout_ms = 10000" $world >"$work/fleet.toml"
  "$build/bin/diddy-host" --name fleet --config "$work/fleet.toml" >"$work/host.log" 2>&1 &
  host=$!
  for _ in $(seq 1200); do
    grep -q "started simulator" "$work/host.log" && break
    kill -0 "$host" 2>/dev/null || { cat "$work/host.log" >&2; exit 1; }
    sleep 0.1
  done
  grep -q "started simulator" "$work/host.log" || { echo "scale: the host of $n robots did not start in 2 min; its log: $work/host.log" >&2; exit 1; }
  sleep 2  # past the start-up
  start_sim=$(sim_utime); start_cpu=$(cpu_ticks "$host"); start_udp=$(udp_sent); start_wall=$(date +%s.%N)
  sleep "$seconds"
  end_sim=$(sim_utime); end_cpu=$(cpu_ticks "$host"); end_udp=$(udp_sent); end_wall=$(date +%s.%N)
  rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$host/status")
  kill -TERM "$host"; wait "$host" || true
  # A world that is not what it says (a sensor refused, a robot lost) must not pass for a figure.
  if grep -E "\[(warning|error|critical)\]" "$work/host.log" | grep -v "stopping" >"$work/said.txt"; then
    echo "scale: the host of $n robots warned $(wc -l <"$work/said.txt") times; the first:" >&2
    head -3 "$work/said.txt" >&2
  fi
  python3 - "$n" "$((per_robot * n + 1))" "$start_sim" "$end_sim" "$start_cpu" "$end_cpu" "$start_wall" "$end_wall" \
    "$start_udp" "$end_udp" "$rss" "$(getconf CLK_TCK)" <<'PY'
import sys
n, instances = int(sys.argv[1]), sys.argv[2]
s0, s1, c0, c1, w0, w1, u0, u1, rss, tck = sys.argv[3:]
sim = (int(s1) - int(s0)) / 1e6; wall = float(w1) - float(w0); cpu = (int(c1) - int(c0)) / int(tck)
sent = int(u1) - int(u0)
steps = sim / 0.01
per_step = f"{cpu / (steps * n) * 1e6:.0f}" if steps else "-"
per_robot = f"{sent / (sim * n):.0f}" if sim else "-"
print(f"| {n} | {instances} | {sim / wall:.1f} | {cpu / wall:.2f} | {per_step} | {sent / wall:,.0f} | {per_robot} | {int(rss) / 1024:.0f} |")
PY
done
