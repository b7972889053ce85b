#!/usr/bin/env bash
# Two simulations on one machine with the run command: a second run on the bus of the first is
# refused with the options it needs; given them (--name, --bus, --panel-port) the two runs do
# not hear each other. And a run whose diddy-dbwriter dies says so and stops, leaving nothing.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
export DIDDY_BUILD_DIR=$(cd "$DIDDY_BIN/.." && pwd)
port=${LCM_DEFAULT_URL##*:}
port=${port%%\?*}
bus_one=$LCM_DEFAULT_URL
bus_two="udpm://239.255.76.67:$((port + 1))?ttl=0"
ctl_on() { local url=$1; shift; LCM_DEFAULT_URL=$url ctl "$@"; }
# until_listed URL PATTERN SCRIPT_PID: until diddy-ctl on URL lists PATTERN (15 s), while the script runs.
until_listed() {
  for _ in $(seq 75); do
    grep -Eq "$2" <<<"$(ctl_on "$1" --timeout 0.2 list 2>/dev/null)" && return 0
    kill -0 "$3" 2>/dev/null || fail "scripts/run-simulation.sh exited at start"
  done
  fail "no /$2/ on $1 within 15 s"
}

mkdir "$WORK/tmp_one" "$WORK/tmp_two"
TMPDIR=$WORK/tmp_one DIDDY_WHITEBOARD="$WORK/one.db" "$root/scripts/run-simulation.sh" >"$WORK/one.log" 2>&1 &
one=$!
HOST_PIDS+=($one)
until_listed "$bus_one" "sim +pathfinder +ACTIVE" "$one"

expect_refusal "a second run on the same bus is refused, with the options it needs" 1 \
  "a simulation \(host sim\) is already running on this bus, udpm://239.255.76.67:$port\?ttl=0; for a second simulation: scripts/run-simulation.sh --name two --bus $((port + 1)) --panel-port 8081, and use LCM_DEFAULT_URL='udpm://239.255.76.67:$((port + 1))\?ttl=0' build/bin/diddy-ctl" \
  env DIDDY_WHITEBOARD="$WORK/refused.db" "$root/scripts/run-simulation.sh"
[ ! -e "$WORK/refused.db" ] || fail "the refused run started a writer on its whiteboard"

TMPDIR=$WORK/tmp_two DIDDY_WHITEBOARD="$WORK/two.db" \
  "$root/scripts/run-simulation.sh" --name two --bus "$((port + 1))" --panel-port 8081 >"$WORK/two.log" 2>&1 &
two=$!
HOST_PIDS+=($two)
until_listed "$bus_two" "two +pathfinder +ACTIVE" "$two"
expect_output "the second run says how to talk to it" \
  "talk to this run with LCM_DEFAULT_URL='udpm://239.255.76.67:$((port + 1))\?ttl=0' build/bin/diddy-ctl list" cat "$WORK/two.log"
for run in one two; do
  url=$([ $run = one ] && echo "$bus_one" || echo "$bus_two")
  host=$([ $run = one ] && echo sim || echo two)
  other_host=$([ $run = one ] && echo two || echo sim)
  other=$([ $run = one ] && echo two || echo one)
  until_listed "$url" "$WORK/$run.db" "$(eval echo "\$$run")"
  listed=$(ctl_on "$url" list)
  grep -Eq "^$host +pathfinder +ACTIVE" <<<"$listed" || fail "run $run: no pathfinder of its own in: $listed"
  grep -Eq "^$other_host |$WORK/$other.db|two simulators" <<<"$listed" && fail "run $run hears the other run: $listed"
  [ "$(grep -c "$WORK/.*\.db" <<<"$listed")" -eq 1 ] || fail "run $run lists other writers than its own: $listed"
  echo "ok - run $run lists only its own host, pathfinder and writer"
done
grep -q "control panel on http://127.0.0.1:8080/" "$WORK/one.log" || fail "the first run's panel is not on 8080"
grep -q "control panel on http://127.0.0.1:8081/" "$WORK/two.log" || fail "the second run's panel is not on 8081"
echo "ok - each run's control panel is on its own port"

# The first run's writer dies: the run says so, with its exit status, and stops; nothing is left.
writer=$(pgrep -P "$one" -x diddy-dbwriter) || fail "no diddy-dbwriter under the first run"
kill -KILL "$writer"
wait_for_exit "$one" "the first run, whose diddy-dbwriter died (it did not notice),"
[ "$EXIT_STATUS" -eq 1 ] || fail "the run whose writer died exited $EXIT_STATUS, expected 1"
expect_output "the run says its writer died, how, and stops the host" \
  "diddy-dbwriter exited with status 137 \(killed by SIGKILL\) while the host ran .*stopping the host" cat "$WORK/one.log"
[ -z "$(ls -A "$WORK/tmp_one")" ] || fail "the run left its temporary folder: $(ls "$WORK/tmp_one")"
expect_refusal "no host of the first run is left" 3 "no diddy host answered" ctl_on "$bus_one" --timeout 0.5 list
echo "ok - and it left no temporary folder behind"

kill -INT "$two"
wait_for_exit "$two" "the second run, sent SIGINT,"
[ "$EXIT_STATUS" -eq 0 ] || fail "the second run exited $EXIT_STATUS after SIGINT"
[ -z "$(ls -A "$WORK/tmp_two")" ] || fail "the second run left its temporary folder: $(ls "$WORK/tmp_two")"
echo "ok - the second run stops cleanly on SIGINT and leaves nothing"
