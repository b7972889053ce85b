# Helpers for the self-adaptation end-to-end tests, on top of lib.sh.

# adaptation_example NAME OUT [EXTRA_LINE]: config/adaptation/NAME.toml with EXTRA_LINE added to
# its [adaptation] table (its loads name components in the host's component directories).
adaptation_example() {
  local source="$DIDDY_SOURCE_DIR/config/adaptation/$1.toml"
  [ -e "$source" ] || fail "$source is missing"
  sed -e "s|^\[adaptation\]$|[adaptation]\n${3:-}|" "$source" >"$2"
}

# decisions: every adaptation component's last decisions, "utime rule: action ok|FAILED message", one a line.
decisions() {
  ctl --json --timeout 3 adaptation | python3 -c 'import json, sys
for status in json.load(sys.stdin):
    for e in status["recent"]:
        print(e["utime"], e["rule"] + ":", e["action"], "ok" if e["ok"] else "FAILED", e["message"])'
}

# wait_for_decision PATTERN: until a decision matches (grep -E), at most 30 s; leaves them in $WORK/decisions.
wait_for_decision() {
  for _ in $(seq 150); do
    decisions >"$WORK/decisions" 2>/dev/null || true
    grep -Eq "$1" "$WORK/decisions" && return 0
    sleep 0.2
  done
  fail "no decision matching '$1' within 30 s: $(cat "$WORK/decisions")"
}
