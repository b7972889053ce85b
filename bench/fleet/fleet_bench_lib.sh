# What bench/fleet's benchmarks share; sourced after `set -euo pipefail`, with the script's name,
# default robots and default seconds:
#   source "$(dirname "$0")/fleet_bench_lib.sh" NAME "1 5 10" 15 "$@"
# It reads --robots "1 5 10" and --seconds S into $robots and $seconds (and --tasks N into $tasks
# for a script that sets bench_tasks, its default, before), checks the build (in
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
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --tasks) [ -n "${bench_tasks:-}" ] || { echo "$bench_name: no --tasks here; use --robots or --seconds" >&2; exit 2; }
      tasks=$2; shift 2 ;;
    *) echo "$bench_name: unknown option $1; use --robots \"1 5 10\"${bench_tasks:+, --tasks N} or --seconds S" >&2; exit 2 ;;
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
  exec "${lock[@]}" unshare -rn env DIDDY_IN_NAMESPACE=1 "$0" --robots "$robots" --seconds "$seconds" ${tasks:+--tasks "$tasks"}
fi
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
work=$(mktemp -d)

# standing_fleet_config N SIMULATOR_KEYS: a host's config for N robots standing 0.5 m apart on
# the empty arena, each with its magnetometer, accelerometer, pathfinder and robot component,
# and one simulator for all with SIMULATOR_KEYS (e.g. "rate = 0.0").
standing_fleet_config() {
  local n=$1 keys=$2 loads="" i x y kind
  for i in $(seq "$n"); do
    for kind in magnetometer accelerometer pathfinder robot; do loads+="\"r$i-$kind=$build/components/$kind.so\", "; done
  done
  printf '[host]\nsim_time = true\nload = [%s"%s"]\n[simulator]\n%s\n' "$loads" "$build/components/simulator.so" "$keys"
  for i in $(seq "$n"); do
    x=$(awk -v i="$i" 'BEGIN { printf "%.2f", 0.5 + ((i - 1) % 18) * 0.5 }')
    y=$(awk -v i="$i" 'BEGIN { printf "%.2f", 0.5 + int((i - 1) / 18) * 0.5 }')
    printf '[[simulator.robots]]\nname = "r%s"\nstart_x = %s\nstart_y = %s\nstart_bearing_deg = 0.0\n' "$i" "$x" "$y"
    printf '[r%s-pathfinder]\nrobot = "r%s"\nsource = "direct"\nstart_x = %s\nstart_y = %s\nstart_bearing_deg = 0.0\n' \
      "$i" "$i" "$x" "$y"
    for kind in magnetometer accelerometer robot; do printf '[r%s-%s]\nrobot = "r%s"\n' "$i" "$kind" "$i"; done
  done
}

cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }  # PID's CPU, user and system, in clock ticks
