#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test with ctest.
# End-to-end tests make network namespaces of their own (root, or unprivileged user namespaces).
# Each stage prints how long it took (scripts/stage-lib.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}
source "$root/scripts/stage-lib.sh"

"$root/scripts/build.sh"
# The browser test's Python venv (Playwright, driving Debian's chromium): made or updated only
# when it is missing or out of date.
stage "native: browser venv" env DIDDY_BUILD_DIR="$build" "$root/scripts/browser-test-env.sh"
cd "$build"
# The longest tests start first: each has a COST (tests/CMakeLists.txt), and ctest keeps the
# times of earlier runs in Testing/Temporary/CTestCostData.txt. Without DIDDY_STAGE_LOG: tests
# that run the scripts (run-simulation.sh builds) must not add their stages to CI's table.
stage "native: tests" env -u DIDDY_STAGE_LOG ctest --output-on-failure -j "$(nproc)"
