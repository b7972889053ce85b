#!/usr/bin/env bash
# A run with sensor noise, bias and dropout: the robot still arrives (less precisely), and
# every component is still ACTIVE afterwards.
source "$(dirname "$0")/lib.sh"

sim_config "$WORK/noisy.toml" 0.0 "mag_noise_ut = 0.3
accel_noise_mps2 = 0.0005
mag_dropout = 0.02
accel_dropout = 0.02
mag_bias_ut = [0.5, -0.5, 0.0]
seed = 7" "moving_threshold_mps = 0.005  # the noisy accelerometer leaves ~1 mm/s in the estimate at rest
# Less precisely: the pathfinder claims an arrival only when 2 sd of its position fit in the
# margin, and with this noise the sd at the stop reached 0.083 m in one CI run (it depends on
# the sim time the GOTO arrives at, which the wall clock decides); with 0.10 m the pathfinder
# then says, rightly, that it cannot know it arrived (the true robot was 0.16 m off).
destination_margin_m = 0.25"
start_host noisy --config "$WORK/noisy.toml"
ctl --json goto 2.5 3.5 --wait --within 60 >"$WORK/noisy.json" || fail "the noisy run did not arrive: $(cat "$WORK/noisy.json")"
distance=$(json_field "$(cat "$WORK/noisy.json")" truth_distance_m)
python3 -c "import sys; sys.exit(0 if $distance < 1.0 else 1)" || fail "the noisy run stopped $distance m away"
echo "ok - the noisy run arrived; the true robot is $distance m from the destination"
for component in simulator magnetometer accelerometer pathfinder robot; do expect_state noisy $component ACTIVE; done
