#!/usr/bin/env bash
# What a fleet puts on one LAN, and what that costs a machine that only listens: N robots in one
# simulator in real time (rate 1), each with its magnetometer, accelerometer, pathfinder and
# robot component, standing on the empty arena (a robot's messages per second do not depend on
# whether it drives), and beside them a diddy-host with no component, as a robot's machine is
# for every other robot's traffic: LCM's multicast brings every datagram of the group to every
# socket that joined it, and the host's receive thread reads each one before it can tell the
# channel is not its own. For each N, over --seconds: the datagrams per second and their bytes
# on the wire, each channel's share, and the listening host's CPU per datagram.
#
#   bench/fleet/lan-load.sh [--robots "1 3 10"] [--seconds 20]
# Runs in a private network namespace (only lo), under the build lock unless
# DIDDY_BENCH_SHARE_CPU=1, from the build in $DIDDY_BUILD (default build/).
set -euo pipefail
source "$(dirname "$0")/fleet_bench_lib.sh" lan-load "1 3 10" 20 "$@"
pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true; rm -rf "$work"' EXIT
ticks_per_s=$(getconf CLK_TCK)

# listen SECONDS FILE: every datagram on the bus's group and port for SECONDS, counted as it
# comes off the socket (not lcm-logger's capture: LCM keeps at most 30 messages of a subscription
# waiting, and a step's burst of a whole fleet is longer, so it loses the end of every burst).
# Prints datagrams per second and kB per second on the wire (UDP's and IP's 28 bytes added); each
# channel's datagrams per second (a robot's channels together, as BASE/*) go into FILE.
listen() {
  python3 - "$1" "$2" "$LCM_DEFAULT_URL" <<'PY'
import collections, re, socket, struct, sys, time
seconds, out_path, url = float(sys.argv[1]), sys.argv[2], sys.argv[3]
group, port = re.match(r"udpm://([\d.]+):(\d+)", url).groups()
sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
sock.bind(("", int(port)))
sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, socket.inet_aton(group) + socket.inet_aton("0.0.0.0"))
sock.settimeout(0.2)
events, wire = 0, 0
by_channel = collections.Counter()
end = time.monotonic() + seconds
while time.monotonic() < end:
    try:
        data = sock.recv(70000)
    except socket.timeout:
        continue
    events += 1
    wire += len(data) + 28
    magic = struct.unpack(">I", data[:4])[0]
    if magic == 0x4C433032:  # a whole message: header, channel, 0, payload
        channel = data[8:data.index(b"\0", 8)].decode()
    elif magic == 0x4C433033:  # a fragment of a large one: the first names the channel
        channel = data[20:data.index(b"\0", 20)].decode() if struct.unpack(">H", data[16:18])[0] == 0 else None
    else:
        channel = "(not LCM)"
    if channel is not None:
        by_channel[re.sub(r"/r\d+$", "/*", channel)] += 1
print(f"{events / seconds:.0f} {wire / seconds / 1000:.1f}")
with open(out_path, "w") as out:
    for channel, n in by_channel.most_common():
        out.write(f"{channel} {n / seconds:.1f}\n")
PY
}

printf '| robots | datagrams/s | per robot | wire kB/s | kB/s per robot | a listening host, CPU µs per datagram | its CPU, %% of a core |\n'
printf '|---|---|---|---|---|---|---|\n'
for n in $robots; do
  standing_fleet_config "$n" "rate = 1.0" >"$work/fleet.toml"
  "$build/bin/diddy-host" --name fleet --config "$work/fleet.toml" >"$work/fleet.log" 2>&1 &
  fleet=$!
  pids+=("$fleet")
  "$build/bin/diddy-host" --name listener >"$work/listener.log" 2>&1 &
  listener=$!
  pids+=("$listener")
  sleep 5  # started, and the robots' sensors running
  before=$(cpu_ticks "$listener")
  read -r rate kbps <<<"$(listen "$seconds" "$work/channels-$n.txt")"
  after=$(cpu_ticks "$listener")
  awk -v n="$n" -v rate="$rate" -v kbps="$kbps" -v ticks=$((after - before)) -v hz="$ticks_per_s" -v s="$seconds" 'BEGIN {
    cpu_s = ticks / hz
    printf "| %d | %d | %.0f | %.1f | %.1f | %.1f | %.1f |\n", n, rate, rate / n, kbps, kbps / n,
      cpu_s / (rate * s) * 1e6, cpu_s / s * 100 }'
  kill -TERM "$fleet" "$listener"; wait "$fleet" "$listener" 2>/dev/null || true
done
# Which channels carry it, per second, for each N (a robot's own channels summed over the robots).
printf '\n| channel | %s |\n|---|%s\n' "$(sed 's/ / robots | /g' <<<"$robots") robots" "$(for _ in $robots; do printf -- '---|'; done)"
python3 - "$work" $robots <<'PY'
import sys
work, counts = sys.argv[1], sys.argv[2:]
tables = []
for n in counts:
    tables.append(dict(line.split() for line in open(f"{work}/channels-{n}.txt")))
for channel in sorted(tables[-1], key=lambda c: -float(tables[-1][c])):
    print(f"| {channel} | " + " | ".join(t.get(channel, "0") for t in tables) + " |")
PY
