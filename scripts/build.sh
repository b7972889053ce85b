#!/usr/bin/env bash
# Installs what is missing, then configures and builds diddy into build/ (or $DIDDY_BUILD_DIR).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}

"$root/scripts/bootstrap.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build "$build" -j "$(nproc)"
