# What bench/fleet's benchmarks share; sourced after `set -euo pipefail`, with the script's name,
# default robots and default seconds:
#   source "$(dirname "$0")/fleet_bench_lib.sh" NAME "1 5 10" 15 "$@"
# It reads --robots "1 5 10" and --seconds S into $robots and $seconds (and --tasks N into $tasks
# for a script that sets bench_tasks, its default, before; --bare into $bare=1 for a script that
# sets bench_bare=0 before), checks the build (in
# $DIDDY_BUILD, default build/), and runs the script again in a private network namespace (only
# lo, multicast on it) under the build lock, unless DIDDY_BENCH_SHARE_CPU=1; there it sets
# LCM_DEFAULT_URL and a scratch folder, $work.
bench_name=$1
robots=$2
seconds=$3
shift 3
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${DIDDY_BUILD:-$root/build}
tasks=${bench_tasks:-}
bare=${bench_bare:-}
while [ $# -gt 0 ]; do
  case "$1" in
    --bare) [ -n "${bench_bare:-}" ] || { echo "$bench_name: no --bare here; use --robots or --seconds" >&2; exit 2; }
      bare=1; shift ;;
    --robots) robots=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --tasks) [ -n "${bench_tasks:-}" ] || { echo "$bench_name: no --tasks here; use --robots or --seconds" >&2; exit 2; }
      tasks=$2; shift 2 ;;
    *) echo "$bench_name: unknown option $1; use --robots \"1 5 10\"${bench_tasks:+, --tasks N}${bench_bare:+, --bare} or --seconds S" >&2; exit 2 ;;
  esac
done
for number in $robots $tasks; do
  case "$number" in *[!0-9]*) echo "$bench_name: \"$number\" is not a whole number: --robots \"1 5 10\"${bench_tasks:+, --tasks N}" >&2; exit 2 ;; esac
done
case "$seconds" in '' | *[!0-9.]* | *.*.*) echo "$bench_name: --seconds \"$seconds\" is not a number of seconds" >&2; exit 2 ;; esac
[ -x "$build/bin/diddy-host" ] || { echo "$bench_name: no $build/bin/diddy-host: build first (cmake --build build)" >&2; exit 2; }
if [ -z "${DIDDY_IN_NAMESPACE:-}" ]; then
  lock=()
  [ -n "${DIDDY_BENCH_SHARE_CPU:-}" ] || lock=(flock /tmp/diddy-build.lock)
  exec "${lock[@]}" unshare -rn env DIDDY_IN_NAMESPACE=1 "$0" --robots "$robots" --seconds "$seconds" ${tasks:+--tasks "$tasks"} $([ "$bare" != 1 ] || echo --bare)
fi
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
work=$(mktemp -d)

# standing_fleet_config N SIMULATOR_KEYS [warehouse]: a host's config for N robots standing, each
# with its magnetometer, accelerometer, pathfinder and robot component, and one simulator for all
# with SIMULATOR_KEYS (e.g. "rate = 0.0"). On the empty arena 0.5 m apart; with "warehouse", on
# free floor of maps/warehouse.yaml 0.5 m apart (up to 103 robots), each robot with the
# DiddyBorg's four HC-SR04s (tests/e2e/traffic_lib.sh's RANGE_MODULES) and a range component for
# each, its pathfinder localising against the map.
standing_fleet_config() {
  local n=$1 keys=$2 world=${3:-} loads="" i x y kind socket name yaw places
  local kinds="magnetometer accelerometer pathfinder robot"
  [ -z "$world" ] || source "$root/tests/e2e/traffic_lib.sh"  # RANGE_MODULES
  if [ -n "$world" ]; then
    places=$(warehouse_places "$n")
  else
    places=$(awk -v n="$n" 'BEGIN { for (i = 0; i < n; ++i) printf "%.2f %.2f\n", 0.5 + (i % 18) * 0.5, 0.5 + int(i / 18) * 0.5 }')
  fi
  for i in $(seq "$n"); do
    for kind in $kinds; do loads+="\"r$i-$kind=$build/components/$kind.so\", "; done
    if [ -n "$world" ]; then
      while read -r socket name _; do loads+="\"r$i-$name=$build/components/range.so\", "; done <<<"$RANGE_MODULES"
    fi
  done
  printf '[host]\nsim_time = true\nload = [%s"%s"]\n[simulator]\n%s\n' "$loads" "$build/components/simulator.so" "$keys"
  if [ -n "$world" ]; then
    printf 'map = "%s/maps/warehouse.yaml"\n' "$root"
    while read -r socket _ x y yaw; do
      printf '[[simulator.ultrasonic]]\nsocket = %s\nx_m = %s\ny_m = %s\nyaw_deg = %s\n' "$socket" "$x" "$y" "$yaw"
    done <<<"$RANGE_MODULES"
  fi
  i=0
  while read -r x y; do
    i=$((i + 1))
    printf '[[simulator.robots]]\nname = "r%s"\nstart_x = %s\nstart_y = %s\nstart_bearing_deg = 0.0\n' "$i" "$x" "$y"
    printf '[r%s-pathfinder]\nrobot = "r%s"\nsource = "direct"\nstart_x = %s\nstart_y = %s\nstart_bearing_deg = 0.0\n' \
      "$i" "$i" "$x" "$y"
    [ -z "$world" ] || printf 'map = "%s/maps/warehouse.yaml"\n' "$root"
    for kind in magnetometer accelerometer robot; do printf '[r%s-%s]\nrobot = "r%s"\n' "$i" "$kind" "$i"; done
    if [ -n "$world" ]; then
      while read -r socket name x y yaw; do
        printf '[r%s-%s]\nrobot = "r%s"\nmodule = %s\nx_m = %s\ny_m = %s\nyaw_deg = %s\n' "$i" "$name" "$i" "$socket" "$x" "$y" "$yaw"
      done <<<"$RANGE_MODULES"
    fi
  done <<<"$places"
}

# warehouse_places N: N places on the warehouse's free floor, "X Y" a line, on a 0.5 m grid from
# the bottom left, each with 0.2 m of free floor around it (a robot's footprint is 0.24 x 0.20 m).
warehouse_places() {
  python3 - "$1" "$root/maps/warehouse.pgm" <<'PY'
import sys
n, path = int(sys.argv[1]), sys.argv[2]
magic, size, _, pixels = open(path, "rb").read().split(b"\n", 3)
width, height = map(int, size.split())
resolution = 0.05  # maps/warehouse.yaml's
def free(x, y):
    column, row = int(x / resolution), height - 1 - int(y / resolution)
    return 0 <= column < width and 0 <= row < height and pixels[row * width + column] > 200
places = [(i * 0.5, j * 0.5) for j in range(1, 20) for i in range(1, 20)
          if all(free(i * 0.5 + dx, j * 0.5 + dy) for dx in (-0.2, 0.0, 0.2) for dy in (-0.2, 0.0, 0.2))]
if n > len(places):
    sys.exit(f"the warehouse has free floor for {len(places)} robots 0.5 m apart, not {n}: use --robots with at most {len(places)}")
for x, y in places[:n]:
    print(f"{x:.2f} {y:.2f}")
PY
}

cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }  # PID's CPU, user and system, in clock ticks
