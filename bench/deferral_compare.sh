#!/usr/bin/env bash
# Deferred against eager C-space, end to end (configure + setObstacles + plan, bench/plan_phases):
# for each problem, three rounds alternating the default (deferred) and --eager builds of the
# same binary, the least of the rounds' minimum end-to-end times in ms, and how many column x
# circle rasterisations the deferred planner did and left pending.
#
# Usage: bench/deferral_compare.sh [BUILD_DIR (default build-bench)]
# Needs: plan_phases built (cmake -DSCARA_PLANNER_BUILD_BENCH=ON, target plan_phases).
set -euo pipefail
export PATH=/usr/bin:$PATH
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$repo/build-bench}"
pp="$build/bench/plan_phases"
[ -x "$pp" ] || { echo "deferral_compare: $pp not built" >&2; exit 2; }
scen="$repo/test/scenarios"  # the public scenarios, as the benchmark reads them
least() { python3 -c "import sys; print(min(float(x) for x in sys.argv[1:]))" "$@"; }
echo "| problem @ step | deferred (default) ms | deferral off ms | deferred: column x circle rasterisations (columns left pending) | searches |"
echo "|---|---:|---:|---|---:|"
for spec in "reference 0.1" "reference 0.25" "$scen/002_link_radii.yaml 1" "$scen/002_link_radii.yaml 0.25" \
            "$scen/014_big_grid.yaml 1" "$scen/014_big_grid.yaml 0.25" \
            "$repo/bench/scenarios/clutter_capsule.yaml 1" "$repo/bench/scenarios/clutter_capsule.yaml 0.25"; do
  read -r what step <<<"$spec"
  d=(); e=()
  for _ in 1 2 3; do
    out=$("$pp" "$what" "$step")
    d+=("$(tail -1 <<<"$out" | awk '{print $4}')")
    e+=("$("$pp" --eager "$what" "$step" | tail -1 | awk '{print $4}')")
  done
  work=$(sed -n 2p <<<"$out" | sed 's/^columns rasterised //; s/, row-major.*//; s/ left pending//')
  searches=$(sed -n 1p <<<"$out" | grep -o '[0-9]* searches' | awk '{print $1}')
  echo "| $(basename "$what" .yaml) @ $step | $(least "${d[@]}") | $(least "${e[@]}") | $work | $searches |"
done
