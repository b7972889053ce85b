#!/usr/bin/env bash
# The mistakes around diddy-ctl calibrate magnetometer (and one of diddy-calibrate's, which
# runs the same procedures), each with a message that names the value and the fix: no host, no
# robot component, a sensor that is not there, a file that cannot be written or read, a
# magnetometer config with both offset_ut and calibration_file, a turn cut short by the time
# limit or a signal (in the first turn or the second). Whatever happens, the robot component
# runs again afterwards, and nothing is written.
source "$(dirname "$0")/calibrate_lib.sh"
cd "$WORK"

expect_refusal "no host" 3 "^diddy-ctl: no diddy host answered on .* within 0.5 s; is diddy-host running" \
  ctl --timeout 0.5 calibrate magnetometer
expect_refusal "diddy-calibrate with no host says so in its own name" 3 \
  "^diddy-calibrate: no diddy host answered on .* within 0.5 s; is diddy-host running" \
  "$DIDDY_BIN/diddy-calibrate" --timeout 0.5 speed

# A robot without the robot component: calibrate does not know what it would fight with.
calibrate_config "$WORK/no-robot.toml"
sed -i 's|"[^"]*/robot.so",||' "$WORK/no-robot.toml"
grep -q robot.so "$WORK/no-robot.toml" && fail "the config still loads robot.so"
start_host norobot --config "$WORK/no-robot.toml"
expect_refusal "no robot component" 1 \
  "no robot component \(robot.so\) runs on any host \(hosts: norobot\); calibrate stops the robot component .* --robot NAME" \
  ctl calibrate magnetometer
expect_refusal "a --robot that is not there" 1 "no component named 'drive' on any host \(hosts: norobot\)" \
  ctl calibrate magnetometer --robot drive
# diddy-calibrate is the same command under a name of its own: the same arguments, the same
# refusal and exit code, in its own name; its --help lists the three calibrations.
expect_refusal "diddy-calibrate refuses the same mistake in its own name" 1 \
  "^diddy-calibrate: no component named 'drive' on any host \(hosts: norobot\)" \
  "$DIDDY_BIN/diddy-calibrate" magnetometer --robot drive
expect_output "diddy-calibrate --help lists the calibrations and their exit codes" \
  "magnetometer .*rotation .*speed .*Exit codes: 0 done" \
  bash -c '"$0" --help | tr "\n" " "' "$DIDDY_BIN/diddy-calibrate"
kill -TERM "$PID_norobot"; wait "$PID_norobot" || true

calibrate_config "$WORK/sim.toml"
start_host sim --config "$WORK/sim.toml"
expect_refusal "a sensor that is not there" 1 \
  "no samples from sensor 'xloborg_mag3110' on DIDDY_RAW_MAG within 3 s; heard: sim_mag \([0-9]+ samples\); give --sensor one of them" \
  ctl calibrate magnetometer --sensor xloborg_mag3110
expect_refusal "a file in a directory that does not exist" 1 \
  "cannot write the calibration to $WORK/nowhere/calibration.toml: its directory $WORK/nowhere does not exist; give --file a path in a writable directory \(nothing was moved\)" \
  ctl calibrate magnetometer --file nowhere/calibration.toml
expect_refusal "a file that is a directory" 1 "cannot write the calibration to $WORK: $WORK is a directory" \
  ctl calibrate magnetometer --file "$WORK"
expect_state sim robot ACTIVE
[ -e calibration.toml ] && fail "a refused calibration wrote calibration.toml"

# The turn cut short: by the time limit, by SIGINT, by SIGTERM, by SIGINT in the second
# (clockwise) turn. The robot runs again each time.
expect_refusal "no full turn in time" 3 \
  "no full counter-clockwise turn within 0.5 s: the samples swept [0-9]+ deg around the field's centre \([0-9]+ samples, scattering [0-9]+ % of the radius about it\)\. If the robot turned slowly or not at all, raise --power \(now 30 %\); if it was turning, raise --seconds \(the limit of each turn\)" \
  ctl calibrate magnetometer --seconds 0.5
expect_state sim robot ACTIVE
for case in "INT counter-clockwise" "TERM counter-clockwise" "INT clockwise"; do
  read -r signal turn <<<"$case"
  output="signal-$signal-$turn.txt"
  "$DIDDY_BIN/diddy-ctl" calibrate magnetometer >"$output" 2>&1 &  # not ctl: the signal must reach diddy-ctl itself
  calibrating=$!
  for _ in $(seq 300); do grep -q "turning in place $turn" "$output" && break; sleep 0.1; done
  grep -q "turning in place $turn" "$output" || fail "no $turn turn began: $(cat "$output")"
  sleep 0.5
  kill -"$signal" "$calibrating"
  status=0
  wait "$calibrating" || status=$?
  [ "$status" -eq 1 ] || fail "SIG$signal: calibrate exited $status: $(cat "$output")"
  grep -q "interrupted by SIG$signal: stopped turning, the robot component runs again; nothing written" "$output" &&
    grep -q "started robot on host sim again" "$output" || fail "SIG$signal: $(cat "$output")"
  if [ "$turn" = counter-clockwise ] && grep -q "turning in place clockwise" "$output"; then
    fail "SIG$signal in the first turn, and the second began: $(cat "$output")"
  fi
  expect_state sim robot ACTIVE
  [ -e calibration.toml ] && fail "an interrupted calibration wrote calibration.toml"
  echo "ok - SIG$signal in the $turn turn stops it, starts the robot component again and writes nothing"
done

# A malformed calibration file: the magnetometer fails with the path and the line, and
# calibrate will not overwrite what it cannot read.
printf '[magnetometer]\noffset_ut = [12.0, -7.0]\n' >calibration.toml
ctl reload magnetometer >/dev/null 2>&1 || true
expect_output "a malformed calibration file fails the magnetometer with the path, the line and the fix" \
  "magnetometer: (the constructor threw: )?calibration file $WORK/calibration.toml line 2: \[magnetometer\] offset_ut: expected a list of 3 finite numbers, e.g. offset_ut = \[12.0, -7.0, 0.0\]; fix that line, or run diddy-ctl calibrate magnetometer again" \
  ctl list
expect_state sim magnetometer FAILED
printf '[magnetometer]\noffset_ut = [12.0, -7.0\n' >calibration.toml
expect_refusal "calibrate will not overwrite a file it cannot read" 1 \
  "calibration file $WORK/calibration.toml \(line 2, column [0-9]+\) is not valid TOML: .*; fix that line, or delete the file" \
  ctl calibrate magnetometer
grep -q "offset_ut = \[12.0, -7.0$" calibration.toml || fail "calibrate changed the file it could not read"
rm calibration.toml

# offset_ut and calibration_file together: which would count? Refused.
printf 'offset_ut = [1.0, 2.0, 0.0]\n' >>"$WORK/sim.toml"
ctl reload magnetometer >/dev/null 2>&1 || true
expect_output "offset_ut with calibration_file is refused" \
  "magnetometer: (the constructor threw: )?config \[magnetometer\]: set offset_ut or calibration_file, not both" ctl list
expect_state sim robot ACTIVE
kill -TERM "$PID_sim"; wait "$PID_sim" || true

# A sensor too noisy for a good fit (1 uT on a 13.5 uT field, 7 %): the verdict says poor and
# why, nothing is written; --force writes it, and the file says so.
calibrate_config "$WORK/noisy.toml"
sed -i 's|^mag_noise_ut = .*|mag_noise_ut = 1.0|' "$WORK/noisy.toml"
start_host noisy --config "$WORK/noisy.toml"
expect_refusal "a poor fit is shown and not written" 1 \
  "verdict           poor:.*the samples scatter [0-9.]+ uT \([0-9.]+ % of the radius, at most 5 %\).*a poor fit: not written \(the file keeps what it had\); .* --force" \
  bash -c 'set -o pipefail; "$DIDDY_BIN/diddy-ctl" calibrate magnetometer 2>&1 | tr "\n" " "'
[ -e calibration.toml ] && fail "a poor fit was written"
expect_output "--force writes a poor fit" "wrote \[magnetometer\]" ctl calibrate magnetometer --force
python3 - calibration.toml <<'PY' || fail "the forced fit's file does not say it is poor: $(cat calibration.toml)"
import sys, tomllib
fit = tomllib.loads(open(sys.argv[1]).read())["magnetometer"]["fit"]
assert fit["verdict"].startswith("poor, written with --force; the samples scatter"), fit["verdict"]
PY
echo "ok - the file of a forced poor fit says it is poor and why"
expect_state noisy robot ACTIVE
