#!/usr/bin/env bash
# Transport tasks per hour with N robots in the warehouse: the issue's throughput benchmark. For
# each N, one host in lockstep holds traffic, the dispatcher, N robot stacks with their four range
# sensors (tests/e2e/traffic_lib.sh's world, as the fleet tests run it) and the simulator, beside
# diddy-dbwriter. From a seeded stream of tasks between random stations, the dispatcher is kept
# 2 × N tasks ahead, for --seconds of robot time. It reports the tasks delivered per robot hour,
# each N's share of N times the one-robot figure (the goal: at least 70 % at 10 robots), the
# contacts, traffic's deadlocks and its longest hold, and the real-time factor.
# With --tasks T it submits T tasks in all and runs until each is delivered or given up, --seconds
# of robot time at most, then lists every task not delivered with its state and the reason its
# last event gave. The issue's 1,000 tasks with 10 robots take about 62,000 s of robot time:
#   bench/fleet/task-throughput.sh --robots 10 --tasks 1000 --seconds 90000
#
#   bench/fleet/task-throughput.sh [--robots "1 5 10"] [--seconds 3600] [--tasks T]
# The share of N x one robot needs 1 first in --robots. It prints its progress to standard error
# every 10 minutes of wall time. With DIDDY_BENCH_PICTURE=FILE.png it also draws the robots' true
# routes in FILE-N.png (one point a second each, from diddy-trace --all-robots) with
# diddy-fleet-picture.
# Runs in a private network namespace (only lo), under the build lock unless
# DIDDY_BENCH_SHARE_CPU=1, from the build in $DIDDY_BUILD (default build/).
set -euo pipefail
bench_tasks=0  # --tasks: 0, keep 2 x N tasks ahead for --seconds
source "$(dirname "$0")/fleet_bench_lib.sh" task-throughput "1 5 10" 3600 "$@"
source "$root/tests/e2e/traffic_lib.sh"  # world_config: the fleet tests' world
trap 'kill $(jobs -p) 2>/dev/null || true; if [ -n "${DIDDY_BENCH_KEEP:-}" ]; then echo "kept $work" >&2; else rm -rf "$work"; fi' EXIT
cd "$root"  # the world names maps/ from here
export PATH="$build/bin:$PATH"

# Where the robots start: the six bays, the two docks and two nodes of the bottom road
# (docs/traffic.md's warehouse). A robot idle in another's way is sent to park.
starts=("1.35 1.45 0.0" "1.35 2.85 0.0" "1.35 4.25 0.0" "1.35 5.65 0.0" "1.35 7.05 0.0" "1.35 8.45 0.0"
        "4.25 0.35 270.0" "7.00 0.35 270.0" "5.60 0.35 270.0" "8.30 0.35 270.0")

printf '| robots | tasks delivered | per robot hour | share of N x 1 robot | contacts | deadlocks | longest hold, s | holds over 10 s | real-time factor |\n'
printf '|---|---|---|---|---|---|---|---|---|\n'
one_robot=""
[ "$tasks" -eq 0 ] || echo "task-throughput: $tasks tasks for each N, at most $seconds s of robot time" >&2
for n in $robots; do
  [ "$n" -le ${#starts[@]} ] || { echo "task-throughput: at most ${#starts[@]} robots have a start place" >&2; exit 2; }
  run="$work/$n"
  mkdir -p "$run"
  world=()
  for i in $(seq "$n"); do world+=("r$i ${starts[$((i - 1))]}"); done
  TRAFFIC_RANGES=1 TRAFFIC_LOADS='"dispatcher.so", ' world_config "${world[@]}" >"$run/world.toml"
  # The pathfinders read their sensors directly; the tasks' tables are what counts here, so the
  # measurements are kept for 10 minutes of robot time only (a day of ten robots is 30 GB).
  diddy-dbwriter --database "$run/whiteboard.db" --keep-seconds 600 >"$run/dbwriter.log" 2>&1 &
  writer=$!
  diddy-host --config "$run/world.toml" >"$run/world.log" 2>&1 &
  host=$!
  if [ -n "${DIDDY_BENCH_PICTURE:-}" ]; then
    # One true pose a second per robot: a day of ten robots stays a few megabytes.
    diddy-trace --all-robots | awk -F, 'NR == 1 || ($1 == "DIDDY_GROUND_TRUTH" && $2 - last[$NF] >= 1000000) { last[$NF] = $2; print; fflush() }' \
      >"$run/world.csv" &
    tracer=$!
  fi
  ready=""
  for _ in $(seq 600); do
    listed=$(diddy-ctl --timeout 1 task list --json 2>/dev/null || true)
    case "$listed" in *'"ready": true'*) ready=1; break ;; esac
    kill -0 "$host" 2>/dev/null || { tail -n 20 "$run/world.log" >&2; exit 1; }
    sleep 0.2
  done
  [ -n "$ready" ] || { echo "task-throughput: the dispatcher was not ready after 2 minutes: see $run/world.log" >&2; exit 1; }
  # Keep the dispatcher 2 x N tasks ahead, from a seeded stream of station pairs, for --seconds
  # of robot time from the first task; the window's robot and wall times go to window.txt.
  python3 - "$n" "$seconds" "$run/window.txt" "$tasks" <<'PY'
import json, random, subprocess, sys, time, tomllib
n, seconds, window, limit = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3], int(sys.argv[4])
places = tomllib.load(open("maps/warehouse.lanes.toml", "rb"))["places"]
stations = [p["name"] for p in places if p["kind"] == "station"]
stream = random.Random(2026)
def ctl(*args):
    return subprocess.run(["diddy-ctl", "--timeout", "3", *args], capture_output=True, text=True)
def answer(args, pick):
    # A host busy stepping many robots may miss a request's 3 s: asked again, ten times at most.
    for _ in range(10):
        reply = ctl(*args)
        try:
            picked = pick(json.loads(reply.stdout))
        except (ValueError, KeyError, IndexError, StopIteration):
            continue
        if picked is not None:
            return picked
    sys.exit(f"task-throughput: diddy-ctl {' '.join(args)} got no answer ten times: {reply.stdout}{reply.stderr}")
def sim_now():
    return answer(["--json", "list"], lambda hosts: next(e["utime"] / 1e6 for e in hosts if e["kind"] == "host"))
start, submitted, told = None, 0, time.time()
while True:
    now = sim_now()
    if start is None:
        start, wall_start = now, time.time()
    elif now - start >= seconds:
        break
    tasks = answer(["task", "list", "--json"], lambda listed: listed["tasks"])
    open_tasks = [t for t in tasks if t["state"] not in ("delivered", "cancelled")]
    if limit and submitted >= limit and not open_tasks:
        break
    if time.time() - told >= 600:
        told = time.time()
        # The list has every open task but only the newest finished ones.
        print(f"task-throughput: {n} robots, {submitted - len(open_tasks)} tasks done of {submitted} submitted after "
              f"{(now - start) / 3600:.1f} h of robot time ({(told - wall_start) / 3600:.1f} h here)", file=sys.stderr)
    wanted = 2 * n - len(open_tasks)
    if limit:
        wanted = min(wanted, limit - submitted)
    for _ in range(max(0, wanted)):
        submitted += 1
        pickup, dropoff = stream.sample(stations, 2)
        added = ctl("task", "add", pickup, dropoff)
        if added.returncode != 0:
            sys.exit(f"task-throughput: task add {pickup} {dropoff}: {added.stdout}{added.stderr}")
    time.sleep(0.5)
open(window, "w").write(f"{start} {now} {wall_start} {time.time()}\n")
PY
  read -r start_sim end_sim start_wall end_wall <"$run/window.txt"
  for _ in 1 2 3; do diddy-ctl --json traffic >"$run/traffic.json" 2>/dev/null && break; done
  [ -z "${tracer:-}" ] || { kill -TERM "$tracer" 2>/dev/null; wait "$tracer" 2>/dev/null || true; }
  kill -TERM "$host"; wait "$host" || true
  sleep 1  # the writer's last commit
  kill -TERM "$writer"; wait "$writer" || true
  python3 - "$n" "$run" "$start_sim" "$end_sim" "$start_wall" "$end_wall" "$one_robot" >"$run/row.txt" <<'PY'
import json, re, sqlite3, sys
n, run, s0, s1, w0, w1, one = sys.argv[1:]
n = int(n); s0, s1 = float(s0) * 1e6, float(s1) * 1e6
db = sqlite3.connect(f"file:{run}/whiteboard.db?mode=ro", uri=True)
delivered = db.execute("SELECT COUNT(*) FROM task_event WHERE event = 'delivered' AND utime BETWEEN ? AND ?",
                       (s0, s1)).fetchone()[0]
hours = (s1 - s0) / 3.6e9
per_robot_hour = delivered / hours / n
share = "-" if not one else f"{per_robot_hour / float(one) * 100:.0f} %"
log = open(f"{run}/world.log").read()
# The simulator's last line: "contacts with walls and obstacles N" (", obstacles and robots" with two or more).
contacts = re.findall(r"contacts with walls(?:, obstacles and robots| and obstacles) (\d+)", log)
traffic = json.load(open(f"{run}/traffic.json"))
holds = [r["longest_hold_s"] for r in traffic["robots"]]
over = sum(1 for h in holds if h > 10.0)
rtf = (s1 - s0) / 1e6 / (float(w1) - float(w0))
print(f"| {n} | {delivered} | {per_robot_hour:.2f} | {share} | {contacts[-1] if contacts else '?'} | "
      f"{traffic.get('deadlocks', '?')} | {max(holds):.1f} | {over} of {n} robots | {rtf:.1f} |")
open(f"{run}/per_robot_hour", "w").write(f"{per_robot_hour}\n")
PY
  cat "$run/row.txt"
  if [ "$tasks" -gt 0 ]; then
    python3 - "$run" <<'PY'
import sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}/whiteboard.db?mode=ro", uri=True)
states = db.execute("SELECT state, COUNT(*) FROM task GROUP BY state ORDER BY state").fetchall()
print("\ntasks by state: " + ", ".join(f"{state} {count}" for state, count in states))
for row in db.execute("SELECT id, state, pickup, dropoff, detail FROM task WHERE state != 'delivered' ORDER BY id"):
    print(f"  task {row[0]} {row[1]} ({row[2]} to {row[3]}): {row[4] or 'no detail'}")
PY
  fi
  if [ -n "${DIDDY_BENCH_PICTURE:-}" ]; then
    diddy-fleet-picture --map maps/warehouse.yaml --trace "$run/world.csv" --output "${DIDDY_BENCH_PICTURE%.png}-$n.png"
    echo "the robots' routes with $n robots: ${DIDDY_BENCH_PICTURE%.png}-$n.png" >&2
  fi
  [ "$n" -ne 1 ] || one_robot=$(cat "$run/per_robot_hour")
done
