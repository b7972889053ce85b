#!/usr/bin/env bash
# In-host delivery loses nothing: a burst of 10,000 messages at full speed from one component
# to another in the same host arrives complete and in order. The same burst still reaches a
# second host over LCM, each message at most once (UDP may drop some of a burst that fast:
# that is LCM's, as before; the counts are printed). With [host] in_host_delivery = false the host's own counter
# hears the burst over LCM again, also at most once each.
source "$(dirname "$0")/lib.sh"

burst=10000
counted() {  # counted CHANNEL: "HEARD MISSED" from the counter reporting there, once the count settles
  local report previous="" deadline=$((SECONDS + 20))
  while [ $SECONDS -lt $deadline ]; do
    report=$(probe --timeout 2 counted --channel "$1") || fail "no counter reports on $1"
    [ "$report" = "$previous" ] && [ "$(awk '{print $2}' <<<"$report")" -gt 0 ] && break
    previous=$report
    sleep 0.3
  done
  awk '{print $2, $4}' <<<"$report"
}

cat >"$WORK/on.toml" <<TOML
[burst_sender]
count = $burst
[sequence_counter]
report_channel = "COUNTED_IN_HOST"
TOML
cat >"$WORK/witness.toml" <<TOML
[host]
in_host_delivery = false
[sequence_counter]
report_channel = "COUNTED_ELSEWHERE"
TOML
# The witness first: a second host that hears the burst over LCM, as any other process does.
start_host witness --config "$WORK/witness.toml" --load "$DIDDY_TEST_COMPONENTS/sequence_counter.so"
wait_for_state witness sequence_counter ACTIVE 5
start_host bars --config "$WORK/on.toml" --load "$DIDDY_TEST_COMPONENTS/sequence_counter.so" \
  "$DIDDY_TEST_COMPONENTS/burst_sender.so"
grep -q "in-host delivery on" "$WORK/bars.log" || fail "the host does not say in-host delivery is on: $(head -3 "$WORK/bars.log")"
grep -q "in-host delivery off" "$WORK/witness.log" || fail "in_host_delivery = false did not turn it off"

read -r heard missed < <(counted COUNTED_IN_HOST)
[ "$heard" = $burst ] && [ "$missed" = 0 ] ||
  fail "the counter in the burst's host heard $heard and missed $missed of $burst (expected all, in order)"
echo "ok - in-host delivery: all $burst messages of the burst arrived, in order"

read -r heard missed < <(counted COUNTED_ELSEWHERE)
# A message heard twice would count as 65,535 missed (the count goes back by one).
[ "$heard" -gt 0 ] && [ $((heard + missed)) -le $burst ] ||
  fail "the second host heard $heard and missed $missed: more than the $burst sent (a message twice)"
echo "ok - the second host heard $heard of $burst over LCM, none twice (LCM lost $missed of the burst)"
expect_output "the sender says it sent the burst" "sent a burst of $burst ticks" cat "$WORK/bars.log"

kill -TERM "$PID_bars"; wait "$PID_bars" || fail "the host did not exit 0"
# The same host with in-host delivery off: over LCM, each tick at most once.
sed -i '1i [host]\nin_host_delivery = false' "$WORK/on.toml"
start_host off --config "$WORK/on.toml" --load "$DIDDY_TEST_COMPONENTS/sequence_counter.so" \
  "$DIDDY_TEST_COMPONENTS/burst_sender.so"
read -r heard missed < <(counted COUNTED_IN_HOST)
[ "$heard" -gt 0 ] && [ $((heard + missed)) -le $burst ] ||
  fail "with in-host delivery off the counter heard $heard and missed $missed: more than the $burst sent"
echo "ok - in_host_delivery = false: the counter heard $heard of $burst over LCM (lost $missed), none twice"
