#!/usr/bin/env bash
# Self-adaptation, docs/adaptation.md's third example (config/adaptation/restart-failed.toml): any
# FAILED instance is started again, at most 3 times a minute each, a second apart; then the
# rule says the limit is reached and leaves it FAILED with its reason. The others are untouched.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/adaptation_lib.sh"

adaptation_example restart-failed "$WORK/restart.toml"
start_host restart --config "$WORK/restart.toml" --load "$DIDDY_TEST_COMPONENTS/throws_in_start.so"
wait_for_decision "limit reached"
python3 - "$WORK/decisions" <<'PY' || fail "the restarts were not as the rule says: $(cat "$WORK/decisions")"
import re, sys
lines = open(sys.argv[1]).read().splitlines()
decision = re.compile(r"(\d+) restart-failed \{throws_in_start@restart\}: (\S+) ?(\S*) (ok|FAILED) (.*)")
parsed = [decision.fullmatch(line) for line in lines]
assert all(parsed), f"a decision of another rule or instance: {[l for l, p in zip(lines, parsed) if not p]}"
starts = [p for p in parsed if p[2] == "start"]
assert len(starts) == 3, f"{len(starts)} restarts, expected 3"
assert all(p[3] == "throws_in_start@restart" and p[4] == "FAILED" for p in starts), "a restart that did not fail"
assert "the motors are on fire" in starts[0][5], "the host's reason is not in the decision"
times = [int(p[1]) for p in starts]
assert all(b - a >= 1_000_000 for a, b in zip(times, times[1:])), f"restarts less than cooldown_ms apart: {times}"
limit = [p for p in parsed if p[5].startswith("limit reached")]
assert len(limit) == 1 and int(limit[0][1]) > times[-1], "the limit is not said once, after the third restart"
print(f"ok - 3 restarts {[(b - a) // 1000 for a, b in zip(times, times[1:])]} ms apart, then the limit, said once")
PY
expect_state restart throws_in_start FAILED
expect_output "the reason stays in the status" "on_start threw: the motors are on fire" ctl list
sleep 2
decisions >"$WORK/later"
[ "$(grep -c ": start " "$WORK/later")" -eq 3 ] || fail "it went on restarting after the limit: $(cat "$WORK/later")"
echo "ok - left FAILED after the limit"
