#!/usr/bin/env bash
# The README's prototype run prints what the README shows: scripts/run-prototype.sh as written,
# its output line by line against the README's block, but the wall time (this machine's).
# Lockstep makes the run the same every time unless a lockstep timeout fired on a busy
# machine, which the script says; such a run is run again, once.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)

python3 - "$root/README.md" >"$WORK/readme.txt" <<'PY' || fail "no prototype run's output in the README"
import sys
lines = open(sys.argv[1]).read().split("\n")
start = next(i for i, line in enumerate(lines) if line.startswith("scripts/run-prototype.sh "))
# The output block is the code block that follows the command's own.
begin = next(i for i in range(start + 1, len(lines)) if lines[i] == "```" and lines[i - 1] == "```") + 1
end = next(i for i in range(begin, len(lines)) if lines[i] == "```")
print("\n".join(lines[begin:end]))
PY
[ -s "$WORK/readme.txt" ] || fail "the README's prototype output block is empty"

mask_wall() { sed -E 's/\([0-9.]+ s wall\)/(N s wall)/'; }
for attempt in 1 2; do
  status=0
  DIDDY_BUILD_DIR=$(cd "$DIDDY_BIN/.." && pwd) TMPDIR=$WORK "$root/scripts/run-prototype.sh" \
    >"$WORK/run.txt" 2>"$WORK/run.err" || status=$?
  [ "$status" -eq 0 ] || fail "scripts/run-prototype.sh exited $status: $(cat "$WORK/run.err")"
  grep -q "lockstep timeouts" "$WORK/run.err" || break
  echo "# attempt $attempt: $(grep "lockstep timeouts" "$WORK/run.err")"
  [ "$attempt" -eq 2 ] && fail "both runs had lockstep timeouts: the machine is too busy for this comparison"
done
diff <(mask_wall <"$WORK/readme.txt") <(mask_wall <"$WORK/run.txt") >"$WORK/diff.txt" ||
  fail "scripts/run-prototype.sh does not print what the README shows (README <, the run >):
$(cat "$WORK/diff.txt")"
echo "ok - scripts/run-prototype.sh prints the README's output ($(grep -c . "$WORK/run.txt") lines, the wall time aside)"
