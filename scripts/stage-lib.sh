# Stages of a long script, timed (sourced by the build, test and cross-build scripts and by
# .ci/run). Each stage prints its duration as it ends; with DIDDY_STAGE_LOG set (.ci/run sets
# it) it is also recorded there, and stage_table prints every recorded stage at the end.
#
#   stage NAME COMMAND...     runs COMMAND (a program, not a shell function: bash ignores
#                             set -e inside a function whose status is tested) as stage NAME
#   stage_begin NAME ... stage_end
#                             the same around shell code; under set -e, a failure in between
#                             ends the script and is recorded as the stage's failure (EXIT trap)
#   stage_not_run NAME WHY    records that stage NAME did not run, and why
#   stage_table               the table of the stages recorded in DIDDY_STAGE_LOG (and the
#                             whole run's time, from DIDDY_STAGE_STARTED, an $EPOCHREALTIME)
#   ctest_summary LOG         "N passed, N failed" over the ctest runs whose output is in LOG

_stage_name=""

_stage_record() {  # NAME SECONDS HOW
  if [ -n "${DIDDY_STAGE_LOG:-}" ]; then printf '%s\t%s\t%s\n' "$1" "$2" "$3" >>"$DIDDY_STAGE_LOG"; fi
}

stage_begin() {
  _stage_name=$1
  _stage_started=$EPOCHREALTIME
  echo "== stage '$_stage_name': started at $(date +%H:%M:%S)"
  # A script's own EXIT trap (.ci/run's) stays: this one is only for scripts that have none.
  if [ -z "$(trap -p EXIT)" ]; then trap '_stage_exit $?' EXIT; fi
}

stage_end() {  # [EXIT CODE]
  local rc=${1:-0} took
  took=$(awk -v a="$_stage_started" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')
  if [ "$rc" -eq 0 ]; then
    echo "== stage '$_stage_name': done in $took s"
    _stage_record "$_stage_name" "$took" ok
  else
    echo "== stage '$_stage_name': FAILED (exit $rc) after $took s"
    _stage_record "$_stage_name" "$took" "FAILED (exit $rc)"
  fi
  _stage_name=""
}

_stage_exit() {
  if [ -n "$_stage_name" ]; then stage_end "$1"; fi
}

stage() {
  local name=$1 rc=0
  shift
  stage_begin "$name"
  "$@" || rc=$?
  stage_end "$rc"
  return "$rc"
}

stage_not_run() {
  local name=$1 why=$2
  echo "== stage '$name': not run: $why"
  _stage_record "$name" - "not run: $why"
}

stage_table() {
  [ -n "${DIDDY_STAGE_LOG:-}" ] && [ -s "$DIDDY_STAGE_LOG" ] || return 0
  echo
  echo "Stages (wall-clock seconds, $(nproc) cores):"
  awk -F'\t' '
    { names[NR] = $1; took[NR] = $2; how[NR] = $3; if ($2 != "-") total += $2 }
    END {
      for (i = 1; i <= NR; i++) printf "  %-24s %8s s  %5.1f min  %s\n", names[i], took[i], (took[i] == "-" ? 0 : took[i] / 60), how[i]
      printf "  %-24s %8.1f s  %5.1f min\n", "stages in all", total, total / 60
      if (whole != "") printf "  %-24s %8.1f s  %5.1f min  (with what ran between the stages)\n", "the whole run", whole, whole / 60
    }' whole="$(if [ -n "${DIDDY_STAGE_STARTED:-}" ]; then
                 awk -v a="$DIDDY_STAGE_STARTED" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }'; fi)" \
     "$DIDDY_STAGE_LOG"
}

ctest_summary() {
  # ctest closes each run with "NN% tests passed, F tests failed out of T".
  awk '/tests passed, [0-9]+ tests? failed out of [0-9]+/ {
         failed += $4; total += $NF; runs++ }
       END { if (runs) printf "%d passed, %d failed\n", total - failed, failed }' "$1"
}
