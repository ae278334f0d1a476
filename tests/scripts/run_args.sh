#!/usr/bin/env bash
# scripts/run's command line, through --dry-run (no setup, build or run): options that take a
# value keep it (it is never read as a study), -j/--jobs replaces the default of every core,
# --name refuses several configs, and bad arguments stop with status 2 and one line.
#   tests/scripts/run_args.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
run="$root/scripts/run"
fail() { echo "FAIL: $*" >&2; exit 1; }

out="$("$run" --dry-run --data-root /some/data haptic-exploration -j 3 --set seed=5 \
  --out=/tmp/somewhere --force)"
[ "$(echo "$out" | wc -l)" = 1 ] || fail "one config expected: $out"
[[ "$out" == *"/tabletop run experiments/haptic-exploration/quick.yaml --jobs 3 --data-root /some/data --set seed=5 --out=/tmp/somewhere --force" ]] ||
  fail "options and values not passed as given: $out"

out="$("$run" --dry-run height-maps --trial-timeout 60 --jobs=4)"
[ "$(echo "$out" | grep -c -- '--jobs 4 --trial-timeout 60$')" = 2 ] ||
  fail "height-maps' two quick configs with --jobs 4 --trial-timeout 60 expected: $out"

out="$("$run" --dry-run --paper occupancy-kernels)"
[[ "$out" == *"experiments/occupancy-kernels/paper.yaml --jobs "[1-9]*" --force" ]] ||
  fail "--paper: paper.yaml with --force expected: $out"

refuses() {  # refuses WHAT ARGS...: status 2 and one line on stderr
  local what="$1"; shift
  local err status=0
  err="$("$run" --dry-run "$@" 2>&1 >/dev/null)" || status=$?
  [ "$status" = 2 ] || fail "$what: status $status, expected 2 (scripts/run $*)"
  [ "$(echo "$err" | wc -l)" = 1 ] || fail "$what: more than one line: $err"
  [[ "$err" == "scripts/run: "* ]] || fail "$what: message does not name scripts/run: $err"
}
refuses "missing value" --data-root
refuses "jobs 0" -j0
refuses "jobs not a number" --jobs many
refuses "unknown study" no-such-study
refuses "--name with two configs" height-maps --name mine
echo "scripts/run: arguments ok"
