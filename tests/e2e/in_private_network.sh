#!/usr/bin/env bash
# Runs a command in a network namespace of its own, with only a loopback that carries
# multicast: tests that run in parallel never hear each other, and nothing leaves the
# machine. As root this is `unshare -n`; otherwise a user namespace (`unshare -rn`).
#   in_private_network.sh [--no-multicast-route] COMMAND...
set -euo pipefail
route=yes
if [ "${1:-}" = "--no-multicast-route" ]; then
  route=no
  shift
fi
if [ "$(id -u)" -eq 0 ]; then unshare_flags=(-n); else unshare_flags=(-r -n); fi
exec unshare "${unshare_flags[@]}" -- bash -c '
  set -e
  ip link set lo up
  if [ "$0" = yes ]; then
    ip link set lo multicast on
    ip route add 224.0.0.0/4 dev lo
  fi
  exec "$@"' "$route" "$@"
