#!/usr/bin/env bash
# The thesis's prototype run in lockstep on the realistic sensors ([simulator] sensors =
# "xloborg": the XLoBorg's chips from their datasheets, a tilted chassis, the motors' field,
# motors that differ per side), through real hosts and the fused estimator: one seeded run
# arrives within the 0.10 m margin (true position), and a second run of the same config ends
# at the same place, to the last bit. The hard iron is given rather than drawn, and the
# magnetometer is told the same offset: the calibration a user makes first
# (diddy-ctl calibrate magnetometer). The seed is one whose run arrives; across seeds the
# success rate is what diddy-nav-bench measures (bench/README.md).
#
# The route is given before the simulator's first step (the host leaves it RESOLVED,
# `not_started`, and it is started after the goto): in lockstep sim time runs as fast as the
# loop goes, so a goto sent to a running simulator lands at whatever step it has reached, and
# on noisy sensors a different step is a different run.
source "$(dirname "$0")/lib.sh"

sim_config "$WORK/realistic.toml" 0.0 'sensors = "xloborg"
seed = 7
mag_hard_iron_ut = [31.5, -12.25, 8.0]' 'estimator = "fused"'
cat >>"$WORK/realistic.toml" <<'TOML'
[magnetometer]
offset_ut = [31.5, -12.25, 8.0]
TOML
sed -i 's|^sim_time = true$|&\nnot_started = ["simulator"]|' "$WORK/realistic.toml"
grep -q '^not_started = \["simulator"\]' "$WORK/realistic.toml" || fail "the config does not hold the simulator back"

run_once() {  # run_once NAME: one whole run, the result of goto --wait in $WORK/NAME.json
  start_host "$1" --config "$WORK/realistic.toml"
  ctl goto 2.5 3.5 >/dev/null || fail "$1: the pathfinder did not take the route"
  ctl --host "$1" start simulator >/dev/null || fail "$1: the simulator did not start"
  # The same destination again, now with --wait: it changes nothing, and waits for the arrival.
  ctl --json goto 2.5 3.5 --wait --within 120 >"$WORK/$1.json" || fail "$1: the robot did not arrive: $(cat "$WORK/$1.json")"
  kill -TERM "$(eval echo "\$PID_$1")"
  wait "$(eval echo "\$PID_$1")" || fail "$1: the host did not exit 0"
}

run_once first
result=$(cat "$WORK/first.json")
for axis in x y; do
  true_value=$(json_field "$result" truth $axis)
  target=$([ $axis = x ] && echo 2.5 || echo 3.5)
  python3 -c "import sys; sys.exit(0 if abs($true_value - $target) <= 0.10 else 1)" ||
    fail "the true robot stopped at $axis = $true_value, more than 0.10 m from $target"
done
echo "ok - on the realistic sensors the true robot stopped within 0.10 m of (2.5, 3.5): $(json_field "$result" truth_distance_m) m away"

run_once second
for axis in x y; do
  a=$(json_field "$result" truth $axis)
  b=$(json_field "$(cat "$WORK/second.json")" truth $axis)
  [ "$a" = "$b" ] || fail "two lockstep runs of the same seed ended at different $axis: $a and $b"
done
echo "ok - a second run of the same seed ends at the same true position, to the last digit"
