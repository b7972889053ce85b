#!/usr/bin/env bash
# Creates or updates the Python venv the browser tests run in (tests/e2e/control_panel.sh):
# Playwright from PyPI, pinned in tests/e2e/panel/requirements.txt, driving Debian's chromium.
# Does nothing when the venv is there and was made from the same requirements and Python.
#   browser-test-env.sh [VENV]   default: $DIDDY_BROWSER_VENV, else build/browser-venv
#                                (the build directory is $DIDDY_BUILD_DIR, default build/)
# Needs Debian's python3-venv and chromium (scripts/bootstrap.sh installs both). It never runs
# `playwright install`: the tests launch /usr/bin/chromium, no browser is downloaded.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DIDDY_BUILD_DIR:-$root/build}
venv=${1:-${DIDDY_BROWSER_VENV:-$build/browser-venv}}
requirements=$root/tests/e2e/panel/requirements.txt
chromium=/usr/bin/chromium

say() { echo "browser-test-env: $*"; }
die() { echo "browser-test-env: $*" >&2; exit 1; }

# Debian's Python (the one python3-venv is for), unless there is none.
python=/usr/bin/python3
[ -x "$python" ] || python=$(command -v python3) || die "no python3: run scripts/bootstrap.sh"
[ -x "$chromium" ] || die "no $chromium: run scripts/bootstrap.sh (it installs Debian's chromium)"
[ -f "$requirements" ] || die "no $requirements"

# What the venv was made from: the requirements and the Python's version and path.
wanted="$(sha256sum "$requirements" | cut -d' ' -f1) $("$python" -c 'import sys; print(sys.version.split()[0], sys.executable)')"
stamp=$venv/.diddy-browser-env
pinned=$(sed -n 's/^playwright==//p' "$requirements")
installed() { "$venv/bin/python" -c 'import playwright.sync_api, importlib.metadata as m; print(m.version("playwright"))' 2>/dev/null; }
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$wanted" ] && [ -x "$venv/bin/python" ] && [ "$(installed)" = "$pinned" ]; then
  say "up to date: $venv"
  exit 0
fi

if [ -e "$venv" ]; then
  say "updating $venv (made from other requirements or another Python, or not the pinned Playwright)"
  rm -rf "$venv"
else
  say "creating $venv"
fi
"$python" -m venv "$venv" 2>&1 ||
  die "'$python -m venv $venv' failed: install Debian's python3-venv (scripts/bootstrap.sh does)"
say "installing $(grep -Ev '^\s*(#|$)' "$requirements" | tr '\n' ' ')from PyPI"
"$venv/bin/python" -m pip install --quiet --no-input --disable-pip-version-check -r "$requirements" ||
  die "pip could not install $requirements into $venv (is PyPI reachable?)"

# The pinned Playwright must drive this chromium: launch it once, headless, on a blank page.
browser=$("$venv/bin/python" - "$root/tests/e2e/panel" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from panel_browser import launch_chromium  # the browser test's own launch
from playwright.sync_api import sync_playwright
with sync_playwright() as p:
    b = launch_chromium(p)
    page = b.new_page()
    page.set_content("<p id=p>ok</p>")
    assert page.locator("#p").text_content() == "ok"
    print(b.version)
    b.close()
PY
) || die "Playwright from $venv could not drive $chromium (see above); tests/e2e/panel/requirements.txt pins a version that works with Debian's chromium"
echo "$wanted" >"$stamp"
[ "$(installed)" = "$pinned" ] || die "$venv has Playwright $(installed), not the $pinned pinned in $requirements"
say "ready: $venv, Playwright $pinned driving chromium $browser"
