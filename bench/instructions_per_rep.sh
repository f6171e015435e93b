#!/usr/bin/env bash
# Instructions per repetition of bench/plan_phases' end-to-end loop (configure + setObstacles +
# plan), counted by callgrind: two runs of N = 200 and 400 repetitions, the difference of their
# totals over 200 (start-up and the warm-up cancel). What a change of the code moves without
# the machine's drifting speed (bench/phases_spread.sh); needs valgrind.
#
#   bench/instructions_per_rep.sh BUILD [SCENARIO.yaml|reference] [STEP_DEG]
#   (BUILD: a build tree with the benchmark on, e.g. build-bench; defaults: reference 6)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: bench/instructions_per_rep.sh BUILD [problem] [step_deg]" >&2; exit 2; }
bin="$1/bench/plan_phases" problem="${2:-reference}" step="${3:-6}"
[ -x "$bin" ] || { echo "instructions_per_rep: $bin not built" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "instructions_per_rep: needs valgrind" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
count() {
  valgrind --tool=callgrind --callgrind-out-file="$tmp/out.$1" "$bin" "$problem" "$step" "$1" 2>&1 >/dev/null |
    sed -n 's/.*I *refs: *//p' | tr -d ,
}
a=$(count 200)
b=$(count 400)
echo "$problem @ $step deg: $(( (b - a) / 200 )) instructions per repetition (callgrind: $a at 200, $b at 400)"
