#!/usr/bin/env bash
# Writes the robot profile IN as a profile for the fakes to OUT: every driver's bus becomes the
# fake world's "fake:robot", and the fake world (fakes/fake_world.so of the build's component
# directory, build/components/; an installed prefix has none) is loaded first, with the board
# the profile drives, so that its bus is there when the drivers start.
# scripts/run-robot.sh uses it for DIDDY_FAKE_HARDWARE=1; the end-to-end tests too.
# The drivers run in-process there (isolated = false): they reach the fake world's bus only
# inside the process that loaded it.
#
#   scripts/fake-hardware-config.sh config/robot-thunderborg.toml thunderborg OUT
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: $0 PROFILE thunderborg|picoborg_rev OUT" >&2; exit 2; }
in=$1 board=$2 out=$3
case "$board" in thunderborg|picoborg_rev) ;; *) echo "$0: board '$board': expected thunderborg or picoborg_rev" >&2; exit 2 ;; esac
sed -e 's|^bus = "/dev/i2c-1"|bus = "fake:robot"|' \
    -e 's|^isolated = true.*|isolated = false                 # the fakes: the drivers meet the fake world in this process|' \
    -e 's|^load = \[|load = ["fakes/fake_world.so", |' "$in" >"$out"
printf '\n[fake_world]\nbus = "fake:robot"\nboard = "%s"\n' "$board" >>"$out"
