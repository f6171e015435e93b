#!/usr/bin/env bash
# How much bench/plan_phases' end to end moves from one process to the next: runs it N times
# (a new process each time, 2 s apart) and prints each run's end-to-end minimum and median (ms),
# then how many runs had a median above a threshold. For telling a slow stretch of the machine
# from a change of the code: compare two binaries with the same N on the same day.
#
#   bench/phases_spread.sh [SCENARIO.yaml|reference] [STEP_DEG] [RUNS] [THRESHOLD_MS]
#   (defaults: reference 6 20 0.025; the binary is $SCARA_BENCH_BUILD_DIR/bench/plan_phases,
#   build-bench by default, as scripts/run_bench.sh builds it)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${SCARA_BENCH_BUILD_DIR:-$repo/build-bench}/bench/plan_phases"
problem="${1:-reference}" step="${2:-6}" runs="${3:-20}" threshold="${4:-0.025}"
[ -x "$bin" ] || { echo "phases_spread: $bin not built (scripts/run_bench.sh builds it)" >&2; exit 2; }
above=0
for i in $(seq 1 "$runs"); do
  line=$("$bin" "$problem" "$step" 3000 | grep '^end to end')
  read -r _ _ _ min med <<<"$line"
  printf 'run %2d: end to end min %s ms, median %s ms\n' "$i" "$min" "$med"
  if awk -v m="$med" -v t="$threshold" 'BEGIN { exit !(m > t) }'; then above=$((above + 1)); fi
  sleep 2
done
echo "$above of $runs runs had a median above $threshold ms"
