#!/usr/bin/env bash
# The build moves: `cmake --install` puts tabletop, plot.py, the configs and the docs into a
# prefix, and the installed binary runs a config from an unrelated folder, drawing its figures
# with the installed plot.py; a binary in a copied checkout uses the copy's plot.py. In both, the
# manifest's git state is the one recorded when the binary was built.
#   tests/install/run.sh BUILD_DIR
set -euo pipefail
build="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
unset TABLETOP_PLOT_SCRIPT TABLETOP_EXPERIMENTS TABLETOP_DATA
fail() { echo "install test: $*" >&2; exit 1; }
field() {  # field MANIFEST EXPR: a value of manifest.json
  /usr/bin/python3 -c "import json,sys; m=json.load(open(sys.argv[1])); print($2)" "$1"
}
commit="$(sed -n 's/#define TABLETOP_GIT_COMMIT "\(.*\)"/\1/p' "$build/generated/git_state.h")"

cmake --install "$build" --prefix "$work/prefix" >/dev/null
for f in bin/tabletop share/tabletop/plot.py share/tabletop/experiments/example/ci.yaml \
         share/tabletop/docs/config/example.md share/tabletop/README.md; do
  [ -e "$work/prefix/$f" ] || fail "cmake --install did not install $f"
done
mkdir "$work/elsewhere"
(cd "$work/elsewhere" && "$work/prefix/bin/tabletop" run \
  "$work/prefix/share/tabletop/experiments/example/ci.yaml" -q >/dev/null)
run="$work/elsewhere/results/example/ci"
[ -f "$run/figures/rmse_hidden.png" ] || fail "the installed binary drew no figure"
manifest="$run/manifest.json"
[ "$(field "$manifest" "m['program']['layout']")" = installed ] || fail "layout is not installed"
[ "$(field "$manifest" "m['program']['plot_script']")" = "$work/prefix/share/tabletop/plot.py" ] ||
  fail "the figures were not drawn by the installed plot.py"
[ "$(field "$manifest" "m['git']['commit']")" = "$commit" ] || fail "git commit is not the build's"
# `list` finds the installed configs from any folder.
(cd "$work/elsewhere" && "$work/prefix/bin/tabletop" list) |
  grep -q "$work/prefix/share/tabletop/experiments/example/ci.yaml" || fail "list misses configs"

# A copied checkout: its own plot.py, not the original's.
copy="$work/copy"
mkdir -p "$copy/scripts" "$copy/build" "$copy/experiments"
cp "$build/../CMakeLists.txt" "$copy/" 2>/dev/null || touch "$copy/CMakeLists.txt"
cp "$work/prefix/share/tabletop/plot.py" "$copy/scripts/plot.py"
cp -r "$work/prefix/share/tabletop/experiments/example" "$copy/experiments/"
cp "$work/prefix/bin/tabletop" "$copy/build/tabletop"
(cd "$work/elsewhere" && "$copy/build/tabletop" run "$copy/experiments/example/ci.yaml" \
  --out "$work/copy_results" -q >/dev/null)
manifest="$work/copy_results/example/ci/manifest.json"
[ "$(field "$manifest" "m['program']['plot_script']")" = "$copy/scripts/plot.py" ] ||
  fail "the copied checkout's binary used another plot.py"
[ "$(field "$manifest" "m['program']['layout']")" = checkout ] || fail "copy layout not checkout"
echo "install test: installed and copied binaries ran and drew with their own plot.py"
