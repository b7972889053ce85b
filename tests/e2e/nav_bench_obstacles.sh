#!/usr/bin/env bash
# The obstacle benchmark (diddy-nav-bench --obstacles) in its smallest form: one run on the
# arena from a random start to a random goal, one with an unknown box across the route. Both
# batch runs give a report, the true route is read from their event logs, and the JSON, the
# table and the map's picture are written. What the robot achieved is the benchmark's figure,
# not this test's.
source "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
"$DIDDY_BIN/diddy-nav-bench" --obstacles --runs 1 --maps "$root/maps/arena.yaml" --output "$WORK/out" \
  >"$WORK/out.txt" 2>"$WORK/out.err" || fail "the benchmark failed: $(cat "$WORK/out.txt" "$WORK/out.err")"
grep -q '^\[2/2\] arena + box seed 2: ' "$WORK/out.err" || fail "no progress line for the run with a box: $(cat "$WORK/out.err")"
grep -q '^| arena | one | 1 | ' "$WORK/out/obstacles.md" || fail "no table row for the box run: $(cat "$WORK/out/obstacles.md")"
python3 - "$WORK/out/obstacles.json" "$WORK/out/arena.png" <<'PY' || fail "the report is not what the runs did: $(cat "$WORK/out.txt")"
import json, sys
report = json.load(open(sys.argv[1]))
runs = report["runs"]
assert [r["unknown_box"] for r in runs] == [False, True], runs
for r in runs:
    assert "error" not in r, r["error"]
    assert r["taken_m"] > 0 and r["shortest_grid_m"] >= 1.0, r
    assert r["finished"] or r.get("reason"), r  # a run that did not arrive says why
# The back-offs (from each run's log) add up in the table's last row.
assert all(isinstance(r["back_offs"], int) and r["back_offs"] >= 0 for r in runs), runs
total = next(g for g in report["groups"] if g["map"] == "all")
assert total["back_offs"] == sum(r["back_offs"] for r in runs), (total, runs)
assert total["backed_off"] == sum(1 for r in runs if r["back_offs"] > 0), total
box = runs[1]["box"]
assert abs((box[2] - box[0]) - 0.3) < 1e-9 and abs((box[3] - box[1]) - 0.3) < 1e-9, box
assert open(sys.argv[2], "rb").read(8) == b"\x89PNG\r\n\x1a\n", "arena.png is not a PNG"
print("ok - two runs on the arena, one with an unknown box, reported, tabled and drawn")
PY
