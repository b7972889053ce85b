#!/usr/bin/env bash
# goto --wait believes an arrival only from the pathfinder's claim for this goal, and says at
# once why a robot will not get there: each case with its own exit code (diddy-ctl --help).
source "$(dirname "$0")/lib.sh"

# At 4x real time, not in lockstep: a lockstep loop's traffic overflows UDP sockets now and
# then (thousands of RcvbufErrors a run), and a host's reply to stop or install is not resent.
sim_config "$WORK/loop.toml" 4.0
# A second pathfinder that knows its start only to 0.5 m: it cannot know any arrival.
cat >>"$WORK/loop.toml" <<TOML
[unsure]
source = "direct"
start_x = 1.0
start_y = 1.0
start_position_sd_m = 0.5
TOML
start_host goals --config "$WORK/loop.toml"

# until_accepted "GOTO (X, Y)" N: until the host log holds N lines saying the pathfinder accepted it (10 s).
until_accepted() {
  local deadline=$((SECONDS + 10))
  until [ "$(grep -c "$1 accepted" "$WORK/goals.log")" -ge "$2" ]; do
    [ $SECONDS -lt $deadline ] || fail "the pathfinder did not accept $1: $(tail -5 "$WORK/goals.log")"
    sleep 0.05
  done
}

# A reload under the wait is no stop: the route, its request_id and the claim are handed over.
ctl goto 1.5 1 --wait --within 60 >"$WORK/reloaded.txt" 2>&1 &
goto=$!
until_accepted "GOTO (1.5, 1)" 1
ctl reload pathfinder >/dev/null
wait "$goto" || fail "goto --wait across a reload exited $?: $(cat "$WORK/reloaded.txt")"
grep -Eq "^arrived at destination \(1\.50*, 1\.0+\)" "$WORK/reloaded.txt" ||
  fail "the pathfinder's claim across a reload is no arrival: $(cat "$WORK/reloaded.txt")"
echo "ok - the pathfinder's claim for this goal is an arrival, across a reload of the pathfinder"

# An uninstalled pathfinder's estimate is gone: installed anew it believes the robot at its
# start, (1, 1), and claims that goal at once; the simulator's true robot is 0.5 m away.
ctl uninstall pathfinder >/dev/null
ctl install "$DIDDY_COMPONENTS/pathfinder.so" >/dev/null
expect_refusal "the true robot contradicts the claim of a pathfinder installed anew" 7 \
  "says it arrived at destination \(1\.0+, 1\.0+\), but the true robot .* is [0-9.]+ m away, [0-9.]+ m from the estimate: its estimate is wrong" \
  ctl goto 1 1 --wait --within 60

ctl stop robot >/dev/null
expect_output "goto warns that nothing drives the motors" \
  "warning: the robot component 'robot' is RESOLVED \(stopped\) in host goals: nothing drives the motors; start it: diddy-ctl start robot" \
  ctl goto 2 2
expect_refusal "goto --wait says it at once" 6 "the robot component 'robot' is RESOLVED \(stopped\) in host goals" \
  ctl goto 2 2 --wait --within 60
ctl start robot >/dev/null

ctl stop pathfinder >/dev/null
ctl install "$DIDDY_COMPONENTS/pathfinder.so" --name unsure >/dev/null
expect_refusal "goto --wait says the pathfinder cannot know it arrived, and why" 4 \
  "the pathfinder stopped where it believes destination \(1\.0+, 1\.0+\) is, but cannot know it arrived: .*standard deviation" \
  ctl goto 1 1 --wait --within 60
ctl uninstall unsure >/dev/null
ctl start pathfinder >/dev/null

# interrupted_goto "DESCRIPTION" PATTERN ACTION...: goto 9 9 --wait (--timeout 1) in the
# background; once the pathfinder has accepted it, ACTION; the wait must then end with
# exit 5 and print PATTERN (grep -E).
accepted=0
interrupted_goto() {
  local what=$1 pattern=$2 goto status=0
  shift 2
  ctl --timeout 1 goto 9 9 --wait --within 60 >"$WORK/interrupted.txt" 2>&1 &
  goto=$!
  accepted=$((accepted + 1))
  until_accepted "GOTO (9, 9)" $accepted
  "$@" >/dev/null
  wait "$goto" || status=$?
  [ "$status" -eq 5 ] || fail "$what: goto --wait exited $status, expected 5, with: $(cat "$WORK/interrupted.txt")"
  grep -Eq -- "$pattern" "$WORK/interrupted.txt" || fail "$what: expected /$pattern/ in: $(cat "$WORK/interrupted.txt")"
  echo "ok - $what"
}

# The robot held where it is (no simulator: no step) while the wait is interrupted.
ctl stop simulator >/dev/null
interrupted_goto "goto --wait says at once that the pathfinder stopped" \
  "the pathfinder 'pathfinder' stopped \(RESOLVED \(stopped\) in host goals\) while the robot drove to destination \(9\.0*, 9\.0*\)" \
  ctl stop pathfinder
ctl start pathfinder >/dev/null
# Its host killed: no status for 3 s, no answer to a list within --timeout.
interrupted_goto "goto --wait says when the pathfinder's host went away" \
  "the host goals of the pathfinder 'pathfinder' went away \(no status for 3 s, and no answer to a list\) while the robot drove to destination \(9\.0*, 9\.0*\)" \
  kill -KILL "$PID_goals"
