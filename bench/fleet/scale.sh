#!/usr/bin/env bash
# A first look at how a world of N robots scales in one host, in lockstep, every message also on
# the wire (in-host delivery sends each one to LCM for other processes): N robots standing in a
# grid on the empty arena, each with its magnetometer, accelerometer, pathfinder and robot
# component, one simulator for all. For each N it runs the host for --seconds of wall time and
# reports simulated seconds per wall second (the real-time factor), the host's CPU per
# robot-step, and its memory. No traffic, no map, no range sensors yet: the floor of the cost.
#
#   bench/fleet/scale-probe.sh [--robots "1 5 10 25"] [--seconds 15]
# Runs in a private network namespace (only lo), under the build lock unless
# DIDDY_BENCH_SHARE_CPU=1, from the build in $DIDDY_BUILD (default build/).
set -euo pipefail
source "$(dirname "$0")/fleet_bench_lib.sh" scale-probe "1 5 10 25" 15 "$@"
trap 'rm -rf "$work"' EXIT

sim_utime() { "$build/bin/diddy-ctl" --json --timeout 2 list | python3 -c '
import json, sys
print(next(e["utime"] for e in json.load(sys.stdin) if e["kind"] == "host"))'; }

printf '| robots | instances | real-time factor | host CPU, cores | CPU per robot-step, us | host RSS, MiB |\n|---|---|---|---|---|---|\n'
for n in $robots; do
  standing_fleet_config "$n" "rate = 0.0
lockstep_timeout_ms = 10000" >"$work/fleet.toml"
  "$build/bin/diddy-host" --name fleet --config "$work/fleet.toml" >"$work/host.log" 2>&1 &
  host=$!
  for _ in $(seq 300); do
    grep -q "started simulator" "$work/host.log" && break
    kill -0 "$host" 2>/dev/null || { cat "$work/host.log" >&2; exit 1; }
    sleep 0.1
  done
  sleep 2  # past the start-up
  start_sim=$(sim_utime); start_cpu=$(cpu_ticks "$host"); start_wall=$(date +%s.%N)
  sleep "$seconds"
  end_sim=$(sim_utime); end_cpu=$(cpu_ticks "$host"); end_wall=$(date +%s.%N)
  rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$host/status")
  kill -TERM "$host"; wait "$host" || true
  python3 - "$n" "$start_sim" "$end_sim" "$start_cpu" "$end_cpu" "$start_wall" "$end_wall" "$rss" "$(getconf CLK_TCK)" <<'PY'
import sys
n, s0, s1, c0, c1, w0, w1, rss, tck = sys.argv[1:]
n = int(n); sim = (int(s1) - int(s0)) / 1e6; wall = float(w1) - float(w0); cpu = (int(c1) - int(c0)) / int(tck)
steps = sim / 0.01
print(f"| {n} | {4 * n + 1} | {sim / wall:.1f} | {cpu / wall:.2f} | {cpu / (steps * n) * 1e6 if steps else float('nan'):.0f} | {int(rss) / 1024:.0f} |")
PY
done
