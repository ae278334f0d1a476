#!/usr/bin/env bash
# Generates the example inputs into OUT_DIR and runs every study that reads user data on them,
# at a tiny scale (about 2-3 minutes in all on 2 cores):
#
#   examples/byod/run.sh OUT_DIR [TABLETOP_BINARY]
#
# Runs go to OUT_DIR/results/<study>/byod*/. Each run must exit 0 and leave report.md and a
# trials.csv with at least one row whose status is ok. One line per run; the exit status is 1
# when any run failed (all are tried).
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 OUT_DIR [TABLETOP_BINARY]" >&2
  exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
mkdir -p "$1"
out="$(cd "$1" && pwd)"  # absolute: every path below is absolute
if [[ "$out" == *[\'\|]* ]]; then
  echo "$0: OUT_DIR must not contain ' or | (it is quoted into YAML values)" >&2
  exit 2
fi
bin="${2:-$repo/build/tabletop}"
if [[ ! -x "$bin" ]]; then
  echo "$0: no tabletop binary at $bin (build it, or pass its path)" >&2
  exit 2
fi
bin="$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")"
py=/usr/bin/python3  # Debian's python: numpy (the python3 on PATH may lack it)
exp="$repo/experiments"
results="$out/results"

"$py" "$here/make_data.py" "$out"

# The runs: name, config, then the --set overrides.
small_svm=(--set 'svm.log2_c=[-1, 3]' --set 'svm.log2_gamma=[-9, -5]' --set svm.folds=3)
meshes="objects=['$out/meshes/mug.off', '$out/meshes/carton.ply']"
clouds="recorded.dir='$out/clouds'"
runs=(
  "occupancy-kernels|$exp/occupancy-kernels/mosd.yaml|--set|$clouds|--set|gp.kernels=[SE, Mat1]|--set|gp.free_samples=[200]"
  "height-maps|$exp/height-maps/recorded.yaml|--set|$clouds|--set|recorded.max_scenes=0|--set|recorded.cell_size_m=0.01"
  "haptic-exploration|$exp/haptic-exploration/recorded.yaml|--set|$clouds|--set|budget=60|--set|eval.report_steps=[30, 60]"
  "segment-entropy|$exp/segment-entropy/ci.yaml|--set|sources=[synthetic, mosd]|--set|$clouds"
  "shape-completion|$exp/shape-completion/ci.yaml|--set|$meshes"
  "icp-recognition|$exp/icp-recognition/ci.yaml|--set|$meshes"
  "shape-context|$exp/shape-context/jacquard.yaml|--set|jacquard.dir='$out/jacquard'|--set|training_sets=[mugs_cups]|--set|images.train_per_class=4|--set|repeat.images_per_class=1|SVM"
  "shape-context|$exp/shape-context/jacquard-loo.yaml|--set|jacquard.dir='$out/jacquard'|SVM"
  "shape-context|$exp/shape-context/cornell.yaml|--set|cornell.dir='$out/cornell'|--set|training_sets=[mugs_cups]|--set|images.train_per_class=4|--set|repeat.images_per_class=1|SVM"
)

# At least one trials.csv row whose status column is ok.
has_ok_trial() {
  "$py" - "$1" <<'EOF'
import csv, sys
with open(sys.argv[1], newline="") as f:
    rows = list(csv.DictReader(f))
sys.exit(0 if any(r.get("status") == "ok" for r in rows) else 1)
EOF
}

failed=0
for spec in "${runs[@]}"; do
  IFS='|' read -r -a parts <<<"$spec"
  study="${parts[0]}"
  config="${parts[1]}"
  args=()
  for a in "${parts[@]:2}"; do
    if [[ "$a" == SVM ]]; then args+=("${small_svm[@]}"); else args+=("$a"); fi
  done
  name="byod-$(basename "$config" .yaml)"
  dir="$results/$study/$name"
  log="$results/$study/$name.log"
  mkdir -p "$results/$study"
  start=$(date +%s%N)
  rc=0
  "$bin" run "$config" "${args[@]}" --out "$results" --name "$name" --force -q >"$log" 2>&1 || rc=$?
  secs=$((($(date +%s%N) - start + 500000000) / 1000000000))
  why=""
  if [[ $rc -ne 0 ]]; then
    why="exit $rc: $(tail -n 1 "$log")"
  elif [[ ! -f "$dir/report.md" ]]; then
    why="no report.md"
  elif [[ ! -f "$dir/trials.csv" ]]; then
    why="no trials.csv"
  elif ! has_ok_trial "$dir/trials.csv"; then
    why="no trial with status ok in trials.csv"
  fi
  if [[ -z "$why" ]]; then
    printf 'ok    %-20s %-18s %4ss  %s\n' "$study" "$name" "$secs" "$dir"
  else
    printf 'FAIL  %-20s %-18s %4ss  %s\n' "$study" "$name" "$secs" "$why"
    failed=1
  fi
done
exit "$failed"
