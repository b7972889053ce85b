#!/usr/bin/env bash
# The mistakes around diddy-ctl calibrate rotation and speed, each with a message that names
# the value and the fix: no host, a distance that is not a positive number (given, or typed),
# a distance no speed explains, a file that cannot be written or read, a magnetometer that
# publishes no bearings, an uncalibrated one (a warning), a turn cut short by a signal.
# Whatever happens, the robot component runs again afterwards, and nothing is written.
source "$(dirname "$0")/calibrate_motion_lib.sh"
cd "$WORK"

expect_refusal "no host (rotation)" 3 "no diddy host answered on .* within 0.5 s; is diddy-host running" \
  ctl --timeout 0.5 calibrate rotation
expect_refusal "no host (speed)" 3 "no diddy host answered on .* within 0.5 s; is diddy-host running" \
  ctl --timeout 0.5 calibrate speed --distance 1.0
expect_refusal "a --distance that is not a number is bad usage, before anything moves" 2 \
  "'one metre' is not a distance: give the metres the robot drove as a positive number, e.g. 1.25; nothing was moved" \
  ctl --timeout 0.5 calibrate speed --distance "one metre"
expect_refusal "a --distance of 0 too" 2 "'0' is not a distance" ctl calibrate speed --distance 0

# A magnetometer whose calibration file has no table for it: uncalibrated, which calibrate
# rotation warns of.
motion_config "$WORK/sim.toml"
printf '[magnetometer]\ncalibration_file = "calibration.toml"\n' >>"$WORK/sim.toml"
start_host sim --config "$WORK/sim.toml"
wait_for_list "uncalibrated"

expect_refusal "a file in a directory that does not exist" 1 \
  "cannot write the calibration to $WORK/nowhere/calibration.toml: its directory $WORK/nowhere does not exist; give --file a path in a writable directory \(nothing was moved\)" \
  ctl calibrate rotation --file nowhere/calibration.toml
printf '[pathfinder.speed]\npower_percent = [100.0, 50.0]\nmps = [0.08, 0.04]\n' >bad.toml
expect_refusal "a malformed motion table is not overwritten" 1 \
  "calibration file $WORK/bad.toml line 2: \[pathfinder.speed\] power_percent: not ascending \(50 after 100\).*fix that line, or run diddy-ctl calibrate speed again \(calibrate keeps the file's other tables" \
  ctl calibrate speed --file bad.toml --distance 1.0
expect_refusal "a --magnetometer that is not there" 1 \
  "no component named 'compass' on any host \(hosts: sim\); calibrate rotation measures the turn from its bearings" \
  ctl calibrate rotation --magnetometer compass
expect_state sim robot ACTIVE
[ -e calibration.toml ] && fail "a refused calibration wrote calibration.toml"

expect_output "an uncalibrated magnetometer is warned of, with the fix" \
  "warning: magnetometer says: uncalibrated: .*warning: the rotation rate comes from its bearings, which an uncalibrated compass bends: run \`diddy-ctl calibrate magnetometer\` first.*dry run: nothing written" \
  bash -c 'set -o pipefail; "$DIDDY_BIN/diddy-ctl" calibrate rotation --powers 100 --seconds-per-power 1 --dry-run 2>&1 | tr "\n" " "'

# A distance typed that is not a number: refused after the drive, the robot runs again.
expect_refusal "a typed distance that is not a number" 1 \
  "How far did it drive, in metres\? diddy-ctl: 'about 2' is not a distance: give the metres the robot drove as a positive number, e.g. 1.25 \(or give it with --distance M\); nothing written" \
  bash -c 'echo "about 2" | "$DIDDY_BIN/diddy-ctl" calibrate speed --seconds 1 2>&1'
expect_refusal "standard input that ends before a distance" 1 "no distance: standard input ended before a line; give it with --distance M" \
  bash -c '"$DIDDY_BIN/diddy-ctl" calibrate speed --seconds 1 </dev/null 2>&1'
# 5 s of the robot's clock at 0.01 m/s^2 reach 0.05 m/s: 0.156 m at most.
expect_refusal "a distance no speed explains" 1 \
  "no speed explains 3 m in [0-9.]+ s: if it accelerates at 0.01 m/s\^2 .*, it drives at most 0\.[0-9]+ m in that time .* give its acceleration with --acceleration-mps2" \
  ctl calibrate speed --seconds 1 --distance 3
expect_state sim robot ACTIVE
[ -e calibration.toml ] && fail "a refused calibration wrote calibration.toml"

# The turn cut short by SIGINT and SIGTERM: the robot runs again each time, nothing written.
for signal in INT TERM; do
  "$DIDDY_BIN/diddy-ctl" calibrate rotation >"signal-$signal.txt" 2>&1 &  # not ctl: the signal must reach diddy-ctl itself
  calibrating=$!
  for _ in $(seq 300); do grep -q "turning left" "signal-$signal.txt" && break; sleep 0.1; done
  grep -q "turning left" "signal-$signal.txt" || fail "SIG$signal: no turn began: $(cat "signal-$signal.txt")"
  sleep 0.5
  kill -"$signal" "$calibrating"
  status=0
  wait "$calibrating" || status=$?
  [ "$status" -eq 1 ] || fail "SIG$signal: calibrate rotation exited $status: $(cat "signal-$signal.txt")"
  grep -q "interrupted by SIG$signal: stopped turning, the robot component runs again; nothing written" "signal-$signal.txt" &&
    grep -q "started robot on host sim again" "signal-$signal.txt" || fail "SIG$signal: $(cat "signal-$signal.txt")"
  expect_state sim robot ACTIVE
  [ -e calibration.toml ] && fail "an interrupted calibration wrote calibration.toml"
  echo "ok - SIG$signal stops the turn, starts the robot component again and writes nothing"
done
kill -TERM "$PID_sim"; wait "$PID_sim" || true

# A magnetometer with no sensor to read: no bearings within --timeout.
motion_config "$WORK/deaf.toml" 'magnetometers = []'
start_host deaf --config "$WORK/deaf.toml"
expect_refusal "no bearings within --timeout" 3 \
  "no bearings from magnetometer on DIDDY_MEASUREMENT within 0.5 s \(it is ACTIVE\): does its sensor publish \(the simulator, or the XLoBorg driver: \`diddy-ctl list\`\)\? --timeout waits longer" \
  ctl --timeout 0.5 calibrate rotation
expect_state deaf robot ACTIVE
