#!/usr/bin/env bash
# Mistakes in the adaptation's config make it FAILED with the rule's name and the fix, as the
# user sees it in diddy-ctl list: a typo in a condition (when the component is made), and a
# mode naming an instance the host does not have (as soon as the host reports).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/adaptation_lib.sh"

adaptation_example sensor-fallback "$WORK/typo.toml"
sed -i 's/silent 300 ms/silnet 300 ms/' "$WORK/typo.toml"
start_host typo --config "$WORK/typo.toml"
expect_state typo adaptation FAILED
expect_output "a typo in a condition is named, with what is expected" \
  "rule 'compass-fallback' when: 'DIDDY_RAW_MAG\[sim_mag\] silnet 300 ms': expected e.g. .* fix the rule in the host's config file" \
  ctl list
kill -TERM "$PID_typo"; wait "$PID_typo" 2>/dev/null || true

adaptation_example sensor-fallback "$WORK/unknown.toml"
sed -i 's/^degraded = \["mag_b"/degraded = ["mag_c"/' "$WORK/unknown.toml"
grep -q '"mag_c"' "$WORK/unknown.toml" || fail "the test's edit of the example did not apply"
start_host unknown --config "$WORK/unknown.toml"
wait_for_list "adaptation: .*mag_c"
expect_state unknown adaptation FAILED
expect_output "an instance no host has is named, with the instances there and the fix" \
  "mode 'degraded' names 'mag_c', which host 'unknown' does not have \(it has: .*mag_b.*\); fix the name in the config" \
  ctl list
