#!/usr/bin/env bash
# The navigation benchmark's two ways of running a seeded trial agree: in-process (its logic
# called in one thread, no host: navigation_trial) and as a batch run of the real components
# in a diddy-host (--batch: batch_trial). With the fused estimator every trial arrives, and
# the true final errors are the same to the bit; the arrival times to the step (the host's
# report counts from its first state, the trial from its first step).
source "$(dirname "$0")/lib.sh"
bench() { "$DIDDY_BIN/diddy-nav-bench" --runs 3 --estimators fused "$@"; }
bench --output "$WORK/in-process" >"$WORK/in-process.txt" 2>&1 || fail "in-process: $(cat "$WORK/in-process.txt")"
bench --batch --output "$WORK/batch" >"$WORK/batch.txt" 2>&1 || fail "--batch: $(cat "$WORK/batch.txt")"
grep -q "as batch runs" "$WORK/batch.txt" || fail "--batch did not say it ran batch runs: $(cat "$WORK/batch.txt")"
python3 - "$WORK/in-process/navigation.json" "$WORK/batch/navigation.json" <<'PY' || fail "the two modes disagree"
import json, sys
in_process, batch = (json.load(open(path)) for path in sys.argv[1:])
assert (in_process["mode"], batch["mode"]) == ("in-process", "batch"), (in_process["mode"], batch["mode"])
assert len(in_process["results"]) == len(batch["results"]) == 2, batch["results"]
for a, b in zip(in_process["results"], batch["results"]):
    what = f'{a["route"]} / {a["estimator"]}'
    assert a["within_margin"] == a["runs"] == 3, f"{what}: {a['within_margin']} of {a['runs']} within the margin in-process"
    for key in ("within_margin", "finished", "never_declared", "worst_seed", "error_median_m", "error_p95_m", "worst_error_m"):
        assert a[key] == b[key], f"{what}: {key} in-process {a[key]}, as batch runs {b[key]}"
    assert abs(a["arrive_median_s"] - b["arrive_median_s"]) <= 0.0101, f"{what}: arrival {a['arrive_median_s']} s against {b['arrive_median_s']} s"
    print(f"ok - {what}: in-process and as batch runs, {b['within_margin']} of 3 within the margin, "
          f"the same errors to the bit (p50 {b['error_median_m']:.4f} m), arrival {b['arrive_median_s']} s")
PY
