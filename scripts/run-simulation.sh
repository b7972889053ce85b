#!/usr/bin/env bash
# The README's run command: installs what is missing, builds, and starts a host with every
# component built so far, configured by config/simulation.toml. Ctrl-C stops it cleanly.
# Extra arguments go to diddy-host (e.g. --log-level debug).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}

"$root/scripts/build.sh"

# LCM needs a multicast route, even on one machine. A machine with no network has none:
# then route multicast over loopback (nothing leaves the machine; ttl=0 keeps it so anyway).
if ! ip route get 239.255.76.67 >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "run-simulation: no multicast route; adding one on lo (ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo)"
    ip link set lo multicast on
    ip route add 224.0.0.0/4 dev lo
  else
    echo "run-simulation: no multicast route; as root run: ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo" >&2
    exit 1
  fi
fi

cd "$root"
shopt -s nullglob
load=()
for component in "$build"/components/*.so; do load+=(--load "$component"); done
exec "$build/bin/diddy-host" --config "$root/config/simulation.toml" "${load[@]}" "$@"
