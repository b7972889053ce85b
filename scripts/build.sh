#!/usr/bin/env bash
# Installs what is missing, then configures and builds diddy into build/ (or $DIDDY_BUILD_DIR).
# Each stage prints how long it took (scripts/stage-lib.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}
source "$root/scripts/stage-lib.sh"

stage "native: bootstrap" "$root/scripts/bootstrap.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  stage "native: configure" cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
stage "native: build" cmake --build "$build" -j "$(nproc)"
