#!/usr/bin/env bash
# Replay: a run recorded with Debian's lcm-logger, played back with lcm-logplayer into
# diddy-dbwriter and a pathfinder in whiteboard mode, with no simulator, reproduces the
# recorded estimates. (The recording is made in direct mode: the two modes give the same
# estimates from the same measurements.) As docs/whiteboard.md's recipe runs it: on an LCM URL of
# its own, beside a live robot that never hears it.
source "$(dirname "$0")/lib.sh"

# 1. Record a run at 2x real time, some 1,300 messages a second (lockstep would be some 26,000).
# LCM drops what a subscriber has not taken yet beyond its queue (30 messages unless the
# program sets more, and lcm-logger does not), in user space, where no kernel counter sees it:
# at 10x, on a machine busy with a build, a quarter of the runs lost 1-1.7 % of the
# measurements (the recorded pathfinder, in the sensors' host, had them; the replay did not),
# and 5x still left too little room on a contended 2-core machine. At 2x a logger or writer
# that the machine keeps off its core for a while still catches up. A larger socket buffer
# than LCM's default too, for the bursts.
sim_config "$WORK/record.toml" 2.0
lcm-logger --lcm-url="${LCM_DEFAULT_URL}&recv_buf_size=4194304" -f "$WORK/run.lcmlog" >"$WORK/logger.log" 2>&1 &
logger=$!
HOST_PIDS+=($logger)
wait_until_listening "$logger" lcm-logger
start_host recorded --config "$WORK/record.toml"
trace_start "$WORK/recorded.csv"
ctl goto 2.5 3.5 --wait --within 60 >/dev/null || fail "the recorded run did not arrive"
sleep 0.3
trace_stop
kill -TERM "$PID_recorded"; wait "$PID_recorded" || true
kill -INT "$logger"; wait "$logger" || true
[ -s "$WORK/run.lcmlog" ] || fail "lcm-logger recorded nothing"

# 2. A live robot on the bus meanwhile, with its own whiteboard: the replay must not touch it.
live_url=$LCM_DEFAULT_URL
start_whiteboard_writer "$WORK/live.db"
sim_config "$WORK/live.toml" 1.0 "" "source = \"whiteboard\"
database = \"$WORK/live.db\""
start_host live --config "$WORK/live.toml"
"$DIDDY_BIN/diddy-trace" --output "$WORK/live.csv" &
live_trace=$!
HOST_PIDS+=($live_trace)

# 3. Replay the sensors' measurements, the robot's engine powers, the command and the clock
# into a writer and a pathfinder, on the replay's own bus (docs/whiteboard.md's recipe). The powers
# are the fused estimator's process input: without them the replayed pathfinder predicts with
# the power it decided itself, and it may decide a step earlier than the recorded one did (its
# GOTO comes straight off the bus, its measurements through the whiteboard), which moved every
# estimate after it (CI saw bearings 0.2 degrees apart).
live_port=${live_url##*:}
live_port=${live_port%%\?*}
export LCM_DEFAULT_URL="udpm://239.255.76.67:$((live_port + 1000))?ttl=0"
database="$WORK/replay.db"
start_whiteboard_writer "$database"
cat >"$WORK/replay.toml" <<TOML
[host]
sim_time = true
load = ["$DIDDY_COMPONENTS/pathfinder.so"]
[pathfinder]
start_x = 1.0
start_y = 1.0
source = "whiteboard"
database = "$database"
# The replayed clock runs at the recording's pace, 2x real time: 500 ms of it pass in 250 ms
# of wall time, and on a busy machine the whiteboard falls seconds behind it. Staleness is
# not what this test is about.
stale_after_ms = 60000
max_behind_ms = 60000
TOML
# Its engine powers and clock come over LCM too: a larger buffer here as well (a lost power
# would move the estimates with no gap in any seq to show it).
start_host replay --config "$WORK/replay.toml" --lcm-url "${LCM_DEFAULT_URL}&recv_buf_size=4194304"
trace_start "$WORK/replayed.csv"
# The replayed states logged too (lcm-logger writes them out every 100 ms, diddy-trace only at
# its end), to see when the replay is through.
lcm-logger --lcm-url="${LCM_DEFAULT_URL}&recv_buf_size=4194304" -c '^DIDDY_PHYSICAL_STATE$' -q \
  -f "$WORK/replayed-states.lcmlog" >"$WORK/states-logger.log" 2>&1 &
states_logger=$!
HOST_PIDS+=($states_logger)
wait_until_listening "$states_logger" lcm-logger
lcm-logplayer -e '^(DIDDY_MEASUREMENT|DIDDY_ENGINE_POWER|DIDDY_COMMAND|DIDDY_CLOCK)$' "$WORK/run.lcmlog" >"$WORK/player.log" 2>&1 ||
  fail "lcm-logplayer failed: $(cat "$WORK/player.log")"
# The whiteboard may be seconds behind the player: until the replayed pathfinder has published
# its estimate of the recorded run's last moving step (at most 30 s).
last_moving=$(awk -F, '$1 == "DIDDY_PHYSICAL_STATE" && $7 != "STOPPED" { last = $2 } END { print last + 0 }' "$WORK/recorded.csv")
replayed_up_to() {  # the newest utime of the replayed states logged so far
  PYTHONPATH=$DIDDY_LCMTYPES_PYTHON python3 - "$WORK/replayed-states.lcmlog" <<'PY' || echo 0
import struct, sys
from diddy.physical_state_t import physical_state_t
data, at, newest = open(sys.argv[1], "rb").read(), 0, 0
while at + 28 <= len(data):  # each event: sync word, number, time, channel and data lengths, channel, data
    sync, number, utime, channel_length, data_length = struct.unpack(">IqqII", data[at:at + 28])
    end = at + 28 + channel_length + data_length
    if sync != 0xEDA1DA01 or end > len(data):
        break  # one being written
    newest = max(newest, physical_state_t.decode(data[end - data_length:end]).utime)
    at = end
print(newest)
PY
}
deadline=$((SECONDS + 30))
until [ "$(replayed_up_to)" -ge "$last_moving" ]; do
  [ $SECONDS -lt $deadline ] || fail "the replayed pathfinder got no further than utime $(replayed_up_to) in 30 s, short of $last_moving"
  sleep 0.2
done
wait_until_read "$TRACE_PID"  # diddy-trace has taken them off its socket too
trace_stop
kill -TERM "$live_trace"; wait "$live_trace" || true

python3 - "$WORK/recorded.csv" "$WORK/replayed.csv" "$database" <<'PY' || fail "the replay did not reproduce the recorded estimates"
import csv, sqlite3, sys
def estimates(path):
    return {int(r["utime"]): r for r in csv.DictReader(open(path)) if r["channel"] == "DIDDY_PHYSICAL_STATE"}
recorded, replayed = estimates(sys.argv[1]), estimates(sys.argv[2])
moving = {t for t, e in recorded.items() if e["movement_state"] != "STOPPED"}
both = recorded.keys() & replayed.keys()
assert moving and len(moving & both) >= 0.95 * len(moving), f"{len(moving & both)} of {len(moving)} moving estimates replayed"

# A measurement lost on the way (UDP, in the recording or the replay, on a busy machine) is one
# the replayed pathfinder never had: the fused estimator's estimates move from there on. The
# replay's writer sees the loss as a gap in the sensor's seq: the estimates are compared bit for
# bit up to the last measurement before the first gap, and closely after it.
rows = sqlite3.connect(sys.argv[3]).execute(
    "SELECT sensor_id, session, seq, utime FROM measurement ORDER BY sensor_id, session, seq").fetchall()
gaps = [before[3] for before, after in zip(rows, rows[1:]) if before[:2] == after[:2] and after[2] != before[2] + 1]
lost = sum(after[2] - before[2] - 1 for before, after in zip(rows, rows[1:]) if before[:2] == after[:2])
assert lost <= 0.01 * len(rows), f"{lost} of {len(rows)} measurements lost on the way: too many to compare"
exact_until = min(gaps, default=max(both))
exact = [t for t in both if t <= exact_until]
# Before it: equal decisions, and positions within a micrometre.
far = [t for t in exact if any(abs(float(recorded[t][k]) - float(replayed[t][k])) > 1e-6 for k in ("x", "y", "bearing_deg", "velocity"))]
assert not far, f"{len(far)} estimates differ, the first at {min(far)}: {recorded[min(far)]} vs {replayed[min(far)]}"
after_loss = [t for t in both if t > exact_until]
drifted = [t for t in after_loss if any(abs(float(recorded[t][k]) - float(replayed[t][k])) > 0.01 for k in ("x", "y"))]
assert not drifted, f"after the first lost measurement (utime {exact_until}) {len(drifted)} positions are more than 1 cm apart, the first at {min(drifted)}"
# The replayed GOTO comes straight off the bus while the measurements take the whiteboard's
# way: the replayed pathfinder takes the command while it is still working through the
# measurements of earlier steps, as many as the whiteboard is behind (on a busy machine a dozen
# at 10x: CI saw 6 and 12). So the runs may disagree on whether there is a destination, but only
# in one unbroken run of steps where the recorded route begins (at most a second of sim time);
# elsewhere only after a lost measurement (its arrival a few steps apart). With a destination
# in both, they must decide the same (before a loss; a few steps apart after it).
order = sorted(both)
without_route = {t for t in both if recorded[t]["has_destination"] != replayed[t]["has_destination"]}
route_begins = next((i for i, t in enumerate(order) if recorded[t]["has_destination"] == "1"), None)
assert route_begins is not None, "the recorded run never had a destination"
disagree = {i for i, t in enumerate(order) if t in without_route}
at_command = set()
for step in (-1, 1):  # the run that ends just before the route begins, or that begins with it
    i = route_begins if step == 1 else route_begins - 1
    while i in disagree:
        at_command.add(i)
        i += step
assert len(at_command) <= 100, f"{len(at_command)} estimates disagree on the destination where the route begins (utime {order[route_begins]})"
elsewhere = sorted(order[i] for i in disagree - at_command)
assert not [t for t in elsewhere if t <= exact_until], \
    f"{len(elsewhere)} estimates away from the command disagree on the destination before any loss, the first at {elsewhere[0] if elsewhere else None}"
assert len(elsewhere) <= 5, f"{len(elsewhere)} estimates away from the command disagree on the destination after the first lost measurement"
decided = [t for t in both if t not in without_route and recorded[t]["movement_state"] != replayed[t]["movement_state"]]
assert not [t for t in decided if t <= exact_until], f"{len(decided)} decisions differ, the first at {min(decided)}"
assert len(decided) <= 10, f"{len(decided)} decisions differ after the first lost measurement"
identical = sum(1 for t in exact if recorded[t] == replayed[t])
print(f"ok - the replay reproduces the {len(exact)} recorded estimates before any loss ({identical} bit for bit, "
      f"the rest within 1e-6); {lost} measurements lost on the way, the {len(after_loss)} estimates after the first within 1 cm; "
      f"{len(at_command)} steps took the command at another measurement")
PY

python3 - "$WORK/live.csv" <<'PY' || fail "the live robot heard the replay"
import csv, sys
states = [r for r in csv.DictReader(open(sys.argv[1])) if r["channel"] == "DIDDY_PHYSICAL_STATE"]
assert states, "nothing from the live robot"
assert all(r["has_destination"] == "0" for r in states), "the live robot took the replayed destination"
print(f"ok - the live robot on its own bus never took the replayed destination ({len(states)} of its states)")
PY
export LCM_DEFAULT_URL=$live_url
json=$(ctl --json list)
python3 - "$json" "$WORK/live.db" <<'PY' || fail "the live writer counted the replay's measurements: $json"
import json, sys
writer = next(e for e in json.loads(sys.argv[1]) if e["kind"] == "dbwriter" and e["database"] == sys.argv[2])
assert writer["lost_total"] == 0, writer
print(f"ok - the live writer lost nothing and wrote only its own robot's {writer['measurements']} measurements")
PY
