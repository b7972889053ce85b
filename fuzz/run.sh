#!/usr/bin/env bash
# A libFuzzer campaign over every diddy decode path (fuzz/README.md): builds decode_fuzzer with
# clang, ASan and UBSan against a build dir's generated headers, seeds each type with valid
# messages, fuzzes each type for --seconds, and prints what it ran and what it found.
#
#   fuzz/run.sh [--seconds N per type, default 60] [--jobs N types at once, default 1]
#               [--build-dir DIR, default build] [--seed S, default 1]
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
seconds=60
jobs=1
build_dir=$root/build
seed=1
while [ $# -gt 0 ]; do
  case $1 in
    --seconds) seconds=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --build-dir) build_dir=$(realpath -m "$2"); shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done

# clang, and libclang_rt.fuzzer, which Debian 12 ships in libclang-rt-14-dev, not in clang.
"$root/scripts/bootstrap.sh" clang libclang-rt-14-dev

# Compiles share the machine: one at a time through the same lock as the project's builds.
lock=${DIDDY_BUILD_LOCK:-/tmp/diddy-build.lock}
locked() { flock "$lock" "$@"; }

if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  "$root/scripts/bootstrap.sh"
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
locked cmake --build "$build_dir" --target diddy_lcmtypes_generated >/dev/null

out=$build_dir/fuzz
mkdir -p "$out"
includes=(-I "$build_dir/lcmtypes/cpp" -I "$root/tests/support" -I "$root/fuzz")
# -fno-strict-aliasing: LCM's coretypes write doubles through int64_t pointers (lcmtypes/CMakeLists.txt).
flags=(-std=c++20 -g -O1 -fno-strict-aliasing -fno-omit-frame-pointer)
echo "run.sh: building $out/decode_fuzzer"
locked clang++ "${flags[@]}" -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  "${includes[@]}" "$root/fuzz/decode_fuzzer.cpp" -o "$out/decode_fuzzer"
locked clang++ "${flags[@]}" "${includes[@]}" "$root/fuzz/write_seeds.cpp" -o "$out/write_seeds"

rm -rf "$out/seeds"
mapfile -t types < <("$out/write_seeds" "$out/seeds")

# One campaign per type, from that type's seeds. Inputs whose first byte mutates into another
# type's selector are fuzzed as that type: the campaign is per type only in where it starts.
campaign() {
  local type=$1
  mkdir -p "$out/corpus/$type" "$out/crashes/$type"
  # -malloc_limit_mb: a decode that allocates more than this for one input of at most a few kB
  # is a failure, the very bloat the check prevents. -seed: the same run every time.
  # ASan's quarantine of freed memory (256 MB by default) would count against -rss_limit_mb.
  ASAN_OPTIONS=${ASAN_OPTIONS:-quarantine_size_mb=64} \
  "$out/decode_fuzzer" "$out/corpus/$type" "$out/seeds/$type" \
    -max_total_time="$seconds" -seed="$seed" -malloc_limit_mb=64 -rss_limit_mb=512 \
    -artifact_prefix="$out/crashes/$type/" -print_final_stats=1 >"$out/$type.log" 2>&1 || true
}
export -f campaign
export out seconds seed

echo "run.sh: ${#types[@]} types, ${seconds} s each, $jobs at a time, seed $seed"
printf '%s\n' "${types[@]}" | xargs -P "$jobs" -I{} bash -c 'campaign {}'

total_runs=0
total_crashes=0
printf '\n%-22s %12s %8s %8s\n' type executions corpus crashes
for type in "${types[@]}"; do
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$type.log" | tail -1)
  corpus=$(find "$out/corpus/$type" -type f | wc -l)
  crashes=$(find "$out/crashes/$type" -type f | wc -l)
  printf '%-22s %12s %8s %8s\n' "$type" "${runs:-?}" "$corpus" "$crashes"
  total_runs=$((total_runs + ${runs:-0}))
  total_crashes=$((total_crashes + crashes))
done
printf '%-22s %12s %8s %8s\n' total "$total_runs" "" "$total_crashes"
echo
echo "logs: $out/<type>.log   corpus: $out/corpus/<type>/   crash files: $out/crashes/<type>/"
if [ "$total_crashes" -gt 0 ]; then
  echo "replay one: $out/decode_fuzzer $out/crashes/<type>/<file>"
  exit 1
fi
