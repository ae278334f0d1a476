#!/usr/bin/env bash
# The outside methods of examples/external/, end to end at ci.yaml scale (and two of them on
# recorded clouds, at a small scale), as the README and docs/external-methods.md show them:
# export a study's inputs, predict with the Python method, score the predictions beside the
# built-in methods (haptic-exploration: score the Python agent, which each trial asks). Checks that the method is in the trial table with every trial ok, in the
# headline comparison, and in the report.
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

data="${TABLETOP_DATA:-../shared/data}"  # tabletop's default data root, from the checkout
# study  config  method-name  script  [--set key=value ...]: ci.yaml (height-maps also in
# exploration mode), and two recorded configs at a small scale (skipped without the recorded
# data)
while read -r study name method script sets; do
  config="experiments/$study/$name.yaml"
  if [ "$name" != ci ] && [ ! -d "$data/mosd" ]; then
    echo "$study $name: skipped, no recorded data under $data (set TABLETOP_DATA)"
    continue
  fi
  read -ra set_args <<<"$sets"
  work="$scratch/$study-$name-$method"
  if [ "$study" = haptic-exploration ]; then  # its methods act: an agent, asked by each trial
    "$tabletop" score "$config" --agent "/usr/bin/python3 $here/$script" --method "$method" \
      --out "$scratch/results" -q --jobs 2 "${set_args[@]}"
  else
    "$tabletop" export "$config" --out "$work/bundle" -q "${set_args[@]}"
    /usr/bin/python3 "$here/$script" "$work/bundle" "$work/$method"
    "$tabletop" score "$config" --bundle "$work/bundle" --predictions "$work/$method" \
      --method "$method" --out "$scratch/results" -q --jobs 2 "${set_args[@]}"
  fi
  run="$scratch/results/$study/$name-$method"
  trials="$run/trials.csv"
  rows="$(grep -c ",$method," "$trials" || true)"
  [ "$rows" -gt 0 ] || fail "$study: no row of $method in $trials"
  bad="$(grep ",$method," "$trials" | grep -vc ",ok," || true)"
  [ "$bad" -eq 0 ] || fail "$study: $bad row(s) of $method are not ok in $trials"
  summary="$("$tabletop" compare "$run" "$run" --summary)"  # whole: grep -q would cut the pipe
  grep -qE "[| ]$method[ |]" <<<"$summary" || fail "$study: $method is not in the headline comparison"
  grep -q "$method" "$run/report.md" || fail "$study: $method is not in the report"
  echo "$study $name: $method scored on $rows rows; $(grep -c '' "$trials") rows in all"
done <<'METHODS'
example ci pchip example.py
occupancy-kernels ci knn occupancy-kernels.py
height-maps ci griddata height-maps.py
height-maps ci griddata_exploration height-maps.py --set mode=exploration --set gp.methods=[sod_confidence,nearest,trivial] --set exploration.budget=40 --set exploration.every=20
shape-completion ci hull shape-completion.py
icp-recognition ci numpy_icp icp-recognition.py
shape-context ci mask_logistic shape-context.py
segment-entropy ci colour_dbscan segment-entropy.py
haptic-exploration ci frontier haptic-exploration.py
occupancy-kernels mosd knn occupancy-kernels.py --set recorded.max_scenes=3 --set gp.kernels=[SE,Mat3] --set gp.free_samples=[200]
height-maps recorded griddata height-maps.py --set recorded.max_scenes=2 --set gp.methods=[sod_confidence,sr,nearest,natural,trivial]
METHODS
echo "PASS: every outside method exported, predicted and scored"
