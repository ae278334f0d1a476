#!/usr/bin/env bash
# The scripts' command lines, without setting up, building or running anything. scripts/run
# through --dry-run: options that take a value keep it (it is never read as a study), -j/--jobs
# replaces the default of every core, --name refuses several configs. Bad arguments to
# scripts/run and scripts/fuzz stop with status 2 and one line naming the script.
#   tests/scripts/args.sh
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

refuses() {  # refuses WHAT PREFIX COMMAND ARGS...: status 2, one line on stderr starting PREFIX
  local what="$1" prefix="$2"; shift 2
  local err status=0
  err="$("$@" 2>&1 >/dev/null)" || status=$?
  [ "$status" = 2 ] || fail "$what: status $status, expected 2 ($*)"
  [ "$(echo "$err" | wc -l)" = 1 ] || fail "$what: more than one line: $err"
  [[ "$err" == "$prefix"* ]] || fail "$what: message does not start with '$prefix': $err"
}
refuses "missing value" "scripts/run: " "$run" --dry-run --data-root
refuses "jobs 0" "scripts/run: " "$run" --dry-run -j0
refuses "jobs not a number" "scripts/run: " "$run" --dry-run --jobs many
refuses "unknown study" "scripts/run: " "$run" --dry-run no-such-study
refuses "--name with two configs" "scripts/run: " "$run" --dry-run height-maps --name mine
refuses "fuzz seconds not a number" "fuzz: " "$root/scripts/fuzz" ten
refuses "fuzz two arguments" "fuzz: " "$root/scripts/fuzz" 10 20
"$root/scripts/fuzz" --help | grep -q "SECONDS per target" || fail "scripts/fuzz --help"
"$run" --help | grep -q -- "--dry-run" || fail "scripts/run --help"
echo "scripts: arguments ok"
