#!/usr/bin/env bash
# The outside methods of examples/external/, end to end at ci.yaml scale, as the README and
# docs/external-methods.md show them: export a study's inputs, predict with the Python method,
# score the predictions beside the built-in methods. Checks that the method is in the trial
# table with every trial ok, in the headline comparison, and in the report.
#   examples/external/run.sh TABLETOP_BINARY [SCRATCH]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
tabletop="$(realpath "$1")"
scratch="${2:-$(mktemp -d /tmp/tabletop-external.XXXXXX)}"
rm -rf "$scratch"
mkdir -p "$scratch"
export TABLETOP_PLOT_SCRIPT="$scratch/no-plot.py"  # the figures are not what is checked here
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$root"

# study  method-name  script
while read -r study method script; do
  config="experiments/$study/ci.yaml"
  "$tabletop" export "$config" --out "$scratch/$study/bundle" -q
  /usr/bin/python3 "$here/$script" "$scratch/$study/bundle" "$scratch/$study/$method"
  "$tabletop" score "$config" --bundle "$scratch/$study/bundle" \
    --predictions "$scratch/$study/$method" --method "$method" --out "$scratch/results" -q --jobs 2
  run="$scratch/results/$study/ci-$method"
  trials="$run/trials.csv"
  rows="$(grep -c ",$method," "$trials" || true)"
  [ "$rows" -gt 0 ] || fail "$study: no row of $method in $trials"
  bad="$(grep ",$method," "$trials" | grep -vc ",ok," || true)"
  [ "$bad" -eq 0 ] || fail "$study: $bad row(s) of $method are not ok in $trials"
  summary="$("$tabletop" compare "$run" "$run" --summary)"  # whole: grep -q would cut the pipe
  grep -qE "[| ]$method[ |]" <<<"$summary" || fail "$study: $method is not in the headline comparison"
  grep -q "$method" "$run/report.md" || fail "$study: $method is not in the report"
  echo "$study: $method scored on $rows rows; $(grep -c '' "$trials") rows in all"
done <<'METHODS'
example pchip example.py
occupancy-kernels knn occupancy-kernels.py
height-maps griddata height-maps.py
shape-completion hull shape-completion.py
icp-recognition numpy_icp icp-recognition.py
shape-context mask_logistic shape-context.py
segment-entropy colour_dbscan segment-entropy.py
METHODS
echo "PASS: every outside method exported, predicted and scored"
