# Shared by the control panel's browser tests (control_panel.sh, control_panel_world.sh,
# control_panel_fleet.sh, ...); sourced after lib.sh.

# wait_for_panel LOG: the address the panel logged at start ("control panel on http://...").
wait_for_panel() {
  for _ in $(seq 100); do
    line=$(grep -o 'control panel on http://[^ ]*' "$1" | head -n 1 || true)
    [ -n "$line" ] && { echo "${line#control panel on }"; return 0; }
    sleep 0.1
  done
  return 1
}

# require_browser_venv: fails unless Debian's chromium and the venv with Playwright and lcm are
# there; sets venv to the venv's directory.
require_browser_venv() {
  venv=${DIDDY_BROWSER_VENV:-$DIDDY_BUILD_DIR/browser-venv}
  [ -x /usr/bin/chromium ] ||
    fail "no /usr/bin/chromium: run scripts/bootstrap.sh (it installs Debian's chromium), or scripts/run-tests.sh"
  [ -x "$venv/bin/python" ] && "$venv/bin/python" -c 'import playwright.sync_api, lcm' 2>/dev/null ||
    fail "no Python venv with Playwright and lcm at $venv: run scripts/run-tests.sh (or scripts/browser-test-env.sh)"
}
