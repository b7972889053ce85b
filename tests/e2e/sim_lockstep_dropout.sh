#!/usr/bin/env bash
# Lockstep is deterministic also with sensor noise and dropout: each step waits until the
# host's components have handled all it set off (in-host delivery), so a step whose sample
# was dropped no longer races the next. Two runs of the same seeded config, each sent to
# (2.5, 3.5) before its first step, give the same true trajectory to the last bit, with no
# lockstep timeout.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/lockstep_lib.sh"

sim_config "$WORK/dropout.toml" 0.0 "mag_noise_ut = 0.3
accel_noise_mps2 = 0.0005
mag_dropout = 0.1
accel_dropout = 0.1
seed = 11" "moving_threshold_mps = 0.005  # the noisy accelerometer leaves ~1 mm/s in the estimate at rest"
# The route is set before the simulator's first step, so both runs begin at the same sim time.
sed -i 's/^sim_time = true$/sim_time = true\nnot_started = ["simulator"]/' "$WORK/dropout.toml"

run_once() {  # run_once NAME: one whole run, traced into $WORK/NAME.csv
  start_host "$1" --config "$WORK/dropout.toml"
  wait_for_state "$1" simulator RESOLVED 5
  trace_start "$WORK/$1.csv"
  ctl --json goto 2.5 3.5 --wait --within 90 >"$WORK/$1.json" &
  local goto=$!
  local deadline=$((SECONDS + 10))
  until grep -q "GOTO (2.5, 3.5) accepted" "$WORK/$1.log"; do
    [ $SECONDS -lt $deadline ] || fail "$1: the pathfinder did not accept the GOTO: $(tail -5 "$WORK/$1.log")"
    sleep 0.1
  done
  ctl start simulator >/dev/null || fail "$1: the simulator did not start"
  wait "$goto" || fail "$1: the robot did not arrive: $(cat "$WORK/$1.json")"
  sleep 0.5  # the trace goes on past the stop
  trace_stop
  kill -TERM "$(eval echo "\$PID_$1")"
  wait "$(eval echo "\$PID_$1")" || fail "$1: the host did not exit 0"
  grep -q "lockstep timeouts 0," "$WORK/$1.log" || fail "$1: lockstep waits timed out: $(grep 'lockstep timeouts' "$WORK/$1.log")"
}

run_once first
echo "ok - the first noisy run with 10 % dropout arrived, no lockstep timeout"
run_once second
truth "$WORK/first.csv" absolute >"$WORK/first.truth"
truth "$WORK/second.csv" absolute >"$WORK/second.truth"
common=$(same_trajectory "$WORK/first.truth" "$WORK/second.truth") || exit 1
echo "ok - two lockstep runs with noise and dropout give the same true trajectory, bit for bit ($common poses)"
