#!/usr/bin/env bash
# Two builds of bench/plan_phases on the same problem, run alternately (A, B, A, B, ...: a new
# process each time, 2 s apart) and each run's end-to-end minimum and median printed, so that a
# change of the code can be told from the machine's drifting speed (bench/phases_spread.sh):
# sort each side's runs by their level and compare like with like.
#
#   bench/ab_phases.sh BUILD_A BUILD_B [SCENARIO.yaml|reference] [STEP_DEG] [ROUNDS]
#   (BUILD_*: build trees with the benchmark on, e.g. build-bench and a tree of an older commit
#   made with `git worktree add`; defaults: reference 6 10)
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: bench/ab_phases.sh BUILD_A BUILD_B [problem] [step_deg] [rounds]" >&2; exit 2; }
a="$1/bench/plan_phases" b="$2/bench/plan_phases"
problem="${3:-reference}" step="${4:-6}" rounds="${5:-10}"
for bin in "$a" "$b"; do
  [ -x "$bin" ] || { echo "ab_phases: $bin not built" >&2; exit 2; }
done
for i in $(seq 1 "$rounds"); do
  for side in A B; do
    bin="$a"; [ "$side" = B ] && bin="$b"
    line=$("$bin" "$problem" "$step" 3000 | grep '^end to end')
    read -r _ _ _ min med <<<"$line"
    printf 'round %2d %s: end to end min %s ms, median %s ms\n' "$i" "$side" "$min" "$med"
    sleep 2
  done
done
