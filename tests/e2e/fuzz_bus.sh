#!/usr/bin/env bash
# No packet of any content, size or timing from the bus kills, wedges or bloats a diddy
# process or component: a seeded campaign of hostile packets of every kind on every channel
# of the contract (bus-fuzzer) against a live host with the whole loop and its diddy-dbwriter.
# Afterwards every component is ACTIVE, the refusals are counted in the statuses, the logs
# hold a handful of lines per flood, memory grew by little, and the robot still arrives.
source "$(dirname "$0")/lib.sh"

rss_kib() { awk '/^VmRSS:/ { print $2 }' "/proc/$1/status"; }
# refusals_counted JSON: every process's status counts the refusals of its channels.
refusals_counted() {
  python3 - "$1" <<'PY'
import json, sys
entries = json.loads(sys.argv[1])
host = next(e for e in entries if e["kind"] == "host")
writer = next(e for e in entries if e["kind"] == "dbwriter")
def malformed(refused): return {r["channel"]: r["malformed"] for r in refused}
host_channels = malformed(host["refused"])
assert host_channels.get("DIDDY_HOST_REQUEST", 0) > 0 and host_channels.get("DIDDY_CLOCK", 0) > 0, host["refused"]
assert any(r["channel"] == "DIDDY_CLOCK" and r["implausible"] > 0 for r in host["refused"]), "no forged tick refused"
components = {c["name"]: c for c in host["components"]}
for name, channel in (("magnetometer", "DIDDY_RAW_MAG"), ("accelerometer", "DIDDY_RAW_ACCEL"),
                      ("pathfinder", "DIDDY_COMMAND"), ("robot", "DIDDY_PHYSICAL_STATE"), ("simulator", "DIDDY_ENGINE_POWER")):
    assert malformed(components[name]["refused"]).get(channel, 0) > 0, (name, components[name]["refused"])
assert any(r["implausible"] > 0 for r in components["magnetometer"]["refused"]), "no future-stamped sample refused"
assert malformed(writer["refused"]).get("DIDDY_MEASUREMENT", 0) > 0, writer["refused"]
print("ok - the statuses count what was refused, per channel:",
      sum(r["malformed"] + r["implausible"] for e in [host, writer] + list(components.values()) for r in e["refused"]))
PY
}
refused_gotos() { grep -cE "refused (GOTO|APPEND)" "$WORK/fuzzed.log" || true; }

start_whiteboard_writer "$WORK/wb.db"
writer=$WRITER_PID
sim_config "$WORK/loop.toml" 10.0 "" "source = \"whiteboard\"
database = \"$WORK/wb.db\""
start_host fuzzed --config "$WORK/loop.toml"
# The baseline once the loop runs and both processes have warmed up: the pathfinder reads the
# whiteboard, and neither grows by 1 MiB in a second any more (at most 10 s of that).
for _ in $(seq 100); do grep -q "reading the whiteboard" "$WORK/fuzzed.log" && break; sleep 0.1; done
grep -q "reading the whiteboard" "$WORK/fuzzed.log" || fail "the pathfinder did not begin reading the whiteboard"
host_before=$(rss_kib "$PID_fuzzed")
writer_before=$(rss_kib "$writer")
for _ in $(seq 10); do
  sleep 1
  host_now=$(rss_kib "$PID_fuzzed")
  writer_now=$(rss_kib "$writer")
  growth=$(( host_now - host_before > writer_now - writer_before ? host_now - host_before : writer_now - writer_before ))
  host_before=$host_now
  writer_before=$writer_now
  [ "$growth" -lt 1024 ] && break
done

mkfifo "$WORK/fifo"
"$DIDDY_BIN/bus-fuzzer" --seed 20261215 --per-kind 250 --rate-hz 4000 --fifo "$WORK/fifo" >"$WORK/fuzzer.log" 2>&1 ||
  fail "bus-fuzzer failed: $(cat "$WORK/fuzzer.log")"
sent=$(awk '{ for (i = 1; i <= NF; ++i) if ($i == "packets") sum += $(i - 1) } END { print sum + 0 }' "$WORK/fuzzer.log")
# 5,000 impossible gotos on their own: each is answered, the log must not grow by a line each.
"$DIDDY_BIN/bus-fuzzer" --seed 7 --per-kind 5000 --kinds impossible-gotos --channels DIDDY_COMMAND --rate-hz 4000 \
  >>"$WORK/fuzzer.log" 2>&1 || fail "bus-fuzzer (gotos) failed"
# Until the processes have worked through what was sent: the statuses count it and the host has
# logged a refused goto (at most 10 s). The checks below then judge.
deadline=$((SECONDS + 10))
while [ $SECONDS -lt $deadline ]; do
  json=$(ctl --json list 2>/dev/null) && refusals_counted "$json" >/dev/null 2>&1 && [ "$(refused_gotos)" -ge 1 ] && break
  sleep 0.2
done

kill -0 "$PID_fuzzed" 2>/dev/null || fail "diddy-host died under the campaign"
kill -0 "$writer" 2>/dev/null || fail "diddy-dbwriter died under the campaign"
echo "ok - diddy-host and diddy-dbwriter live through $sent hostile packets and 5,000 impossible gotos"
for component in magnetometer accelerometer pathfinder robot simulator; do expect_state fuzzed "$component" ACTIVE; done
host_after=$(rss_kib "$PID_fuzzed")
writer_after=$(rss_kib "$writer")
[ $((host_after - host_before)) -lt 20480 ] || fail "diddy-host grew from $host_before to $host_after KiB"
[ $((writer_after - writer_before)) -lt 40960 ] || fail "diddy-dbwriter grew from $writer_before to $writer_after KiB"
echo "ok - memory: diddy-host $host_before -> $host_after KiB, diddy-dbwriter $writer_before -> $writer_after KiB"

json=$(ctl --json list)
refusals_counted "$json" || fail "the refusals are not in the statuses: $json"
lines=$(wc -l <"$WORK/fuzzed.log")
[ "$lines" -lt 2000 ] || fail "the host wrote $lines log lines under the campaign"
gotos=$(refused_gotos)
[ "$gotos" -ge 1 ] && [ "$gotos" -le 12 ] || fail "$gotos log lines for the refused gotos"
echo "ok - the logs stay short: $lines host lines in all, $gotos for the refused gotos"
[ "$(sqlite3 "$WORK/wb.db" 'PRAGMA integrity_check')" = ok ] || fail "the whiteboard fails integrity_check"
echo "ok - the whiteboard passes integrity_check"

expect_output "and the robot still arrives" "^arrived at destination \(2.500000, 3.500000\)" \
  ctl goto 2.5 3.5 --wait --within 60
