#!/usr/bin/env bash
# scripts/bench.py as scripts/bench runs it, on its cheapest comparisons (the height map's
# nearest neighbour against scipy's griddata, ICP against Open3D, which is skipped with its reason
# where Open3D is not installed, and the GP classifier at fixed hyperparameters where
# scikit-learn is), and its refusals of bad arguments.
#   tests/bench/run.sh BUILD_DIR
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

/usr/bin/python3 "$root/scripts/bench.py" --build "$build" --out "$work/out" --repeat 1 \
  --only heightmap-nearest,icp > "$work/log" 2>&1 || { cat "$work/log"; fail "bench.py failed"; }
md="$work/out/bench.md"
[ -f "$md" ] && [ -f "$work/out/bench.json" ] || fail "no bench.md / bench.json"
# The machine as the timings depend on it: processor, vector extensions, OpenBLAS's kernels,
# and where OPENBLAS_CORETYPE chose them, that and OpenBLAS's own choice.
grep -q "^Machine: .*(family [0-9]*, model [0-9]*), .* CPUs, vector extensions .*; OpenBLAS .*, kernels '[A-Za-z0-9]*'\( (set by OPENBLAS_CORETYPE=[^ ]* in the environment, for both sides; OpenBLAS's own choice here: '[A-Za-z0-9]*')\)\?\.$" "$md" ||
  { cat "$md"; fail "bench.md does not describe the machine"; }
if [ -n "${OPENBLAS_CORETYPE+set}" ]; then
  grep -q "^Machine: .* (set by OPENBLAS_CORETYPE=$OPENBLAS_CORETYPE in the environment" "$md" ||
    { cat "$md"; fail "bench.md does not say OPENBLAS_CORETYPE chose the kernels"; }
fi
grep -q "^Built from: commit [0-9a-f]\{12\}\( with uncommitted changes\)\?\.$" "$md" ||
  { cat "$md"; fail "bench.md does not name the commit it measured"; }
grep -q "^BLAS and LAPACK (\(the same\|NOT the same: .*\)): tabletop /.*; NumPy and SciPy /.*\.$" "$md" ||
  { cat "$md"; fail "bench.md does not name both sides' BLAS libraries"; }
# Both sides ran and gave the same map (under tabletop's tie rule).
grep -q "^| heightmap-nearest | scipy .* | yes: coverage 1.0000 / 1.0000" "$md" ||
  { cat "$md"; fail "heightmap-nearest row missing or the results disagree"; }
if /usr/bin/python3 -c "import open3d" 2>/dev/null; then
  grep -q "^| icp | Open3D .* | yes: RMSE" "$md" || { cat "$md"; fail "icp row"; }
else
  grep -q "^| icp | .*skipped: Python module open3d is not installed" "$md" ||
    { cat "$md"; fail "icp not reported as skipped"; }
fi
# Where scikit-learn is installed: the classifier at fixed hyperparameters, and the work table
# counting both sides' factorisations (the peer's counted inside scikit-learn's own module).
if /usr/bin/python3 -c "import sklearn" 2>/dev/null; then
  /usr/bin/python3 "$root/scripts/bench.py" --build "$build" --out "$work/gpc" --repeat 1 \
    --only gpc-fixed > "$work/gpc.log" 2>&1 || { cat "$work/gpc.log"; fail "bench.py gpc-fixed"; }
  grep -q "^| gpc-fixed | scikit-learn .* | yes: AUC" "$work/gpc/bench.md" ||
    { cat "$work/gpc/bench.md"; fail "gpc-fixed row missing or the results disagree"; }
  grep -q "^| Cholesky factorisations of B = I + W^1/2 K W^1/2 (n x n) | [1-9][0-9]* | [1-9][0-9]* |$" \
    "$work/gpc/bench.md" || { cat "$work/gpc/bench.md"; fail "no factorisation counts"; }
fi
/usr/bin/python3 -c "
import json, sys
j = json.load(open('$work/out/bench.json'))
s = {r['name']: r for r in j['summary']}
r = s['heightmap-nearest']
assert r['ours_cpu_s'] > 0 and r['theirs_cpu_s'] > 0, r
assert abs(r['ratio'] - r['theirs_cpu_s'] / r['ours_cpu_s']) < 1e-12, r
assert len(j['runs']['heightmap-nearest']['ours']) == 1, j['runs']
assert j['meta']['openblas']['core'], j['meta']
assert j['meta']['blas_libraries']['tabletop'], j['meta']
assert len(j['meta']['build']['commit']) == 40, j['meta']
assert j['meta']['blas_libraries']['peers'], j['meta']
assert j['meta']['cpu']['family'] and j['meta']['cpu']['model'], j['meta']
" || fail "bench.json"

# Bad arguments: an error naming the argument and its value, exit status 2, nothing written.
check_refusal() {  # ARGS EXPECTED_MESSAGE
  set +e
  /usr/bin/python3 "$root/scripts/bench.py" --build "$build" --out "$work/bad" $1 \
    > "$work/bad.log" 2>&1
  local status=$?
  set -e
  [ "$status" = 2 ] || fail "'$1' exited $status, not 2"
  [ ! -e "$work/bad" ] || fail "'$1' wrote $work/bad"
  grep -q "$2" "$work/bad.log" || { cat "$work/bad.log"; fail "'$1': no '$2'"; }
}
check_refusal "--only bogus" "unknown comparison 'bogus'"
check_refusal "--repeat 0" "repeat must be at least 1, got 0"
echo "bench: ok"
