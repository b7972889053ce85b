#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test with ctest.
# End-to-end tests make network namespaces of their own (root, or unprivileged user namespaces).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}

"$root/scripts/build.sh"
# The browser test's Python venv (Playwright, driving Debian's chromium): made or updated only
# when it is missing or out of date.
DIDDY_BUILD_DIR=$build "$root/scripts/browser-test-env.sh"
cd "$build"
ctest --output-on-failure -j "$(nproc)"
