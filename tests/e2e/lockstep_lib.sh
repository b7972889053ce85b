# Helpers of the tests that compare lockstep runs pose by pose (sourced after lib.sh).

# truth TRACE [absolute]: the true poses a diddy-trace CSV holds, one per utime, as
# "utime,x,y,bearing,velocity"; from the robot's first move on, in time since that move,
# unless `absolute` (then every pose, by its own utime).
truth() {
  grep '^DIDDY_GROUND_TRUTH' "$1" | sort -t, -k2,2n -u |
    awk -F, -v absolute="${2:-}" '
      absolute { print $2 "," $3 "," $4 "," $5 "," $6; next }
      !start && ($5 != 90 || $6 != 0) { start = $2 }
      start { print $2 - start "," $3 "," $4 "," $5 "," $6 }'
}

# same_trajectory A B: the poses both truth files hold up to the robot's stop are equal to
# the last bit, and most (80 %) are in both (diddy-trace hears the bus over UDP like anyone,
# and a busy machine can overflow its socket; the traces go on past the stop). Prints how
# many poses were compared; fails the test otherwise.
same_trajectory() {
  python3 - "$1" "$2" <<'PY' || fail "two lockstep runs gave different trajectories"
import sys
def poses(path):
    return {int(line.split(",", 1)[0]): line.strip() for line in open(path)}
first, second = poses(sys.argv[1]), poses(sys.argv[2])
moving = [t for t, line in first.items() if float(line.split(",")[4]) != 0.0]
assert moving, "the robot never moved"
stopped_at = max(moving) + 10000
run = lambda trace: {t for t in trace if t <= stopped_at}  # up to the stop
assert max(first) > stopped_at and max(second) > stopped_at, "a trace ends before the robot stopped"
both = run(first) & run(second)
different = sorted(t for t in both if first[t] != second[t])
assert not different, f"{len(different)} poses differ, the first at {different[0]} us: {first[different[0]]} vs {second[different[0]]}"
assert len(both) >= 0.8 * max(len(run(first)), len(run(second))), f"only {len(both)} poses in both traces"
print(len(both))
PY
}
