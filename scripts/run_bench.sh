#!/usr/bin/env bash
# The benchmark in one command (see bench/README.md): checks the Debian packages it needs
# (installs nothing: scripts/install_deps.sh does), configures and builds a Release tree with
# the benchmark on, measures the ROS plan service when ROS is available, runs every peer on
# every problem, writes bench/results.json and bench/results.md and prints the table.
#
# Usage: scripts/run_bench.sh [scara_bench options, e.g. --quick or --only reference_mr401]
# Env:   SCARA_BENCH_BUILD_DIR  build tree (default build-bench in the source tree; reused: incremental)
#        SCARA_BENCH_JOBS       parallel compile jobs (default 2)
#        SCARA_BENCH_ROS=0      skip the ROS plan-service entry
#        SCARA_BENCH_ROS_WS     colcon workspace of that entry (default /tmp/scara_bench_ros_ws)
# Exit status: 0; 1 when the grid searches disagree on an optimal cost (or a peer fails);
# 2 when a dependency is missing.
set -euo pipefail
export PATH=/usr/bin:$PATH  # Debian's python3 and cmake, not a shim
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SCARA_BENCH_BUILD_DIR:-$repo/build-bench}"
jobs="${SCARA_BENCH_JOBS:-2}"
# shellcheck source=lib/build_dir.sh
source "$repo/scripts/lib/build_dir.sh"
prepare_build_dir "$build" "$repo"
t_start=$(date +%s)

need=(cmake g++ libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libboost-graph-dev libompl-dev)
missing=()
for p in "${need[@]}"; do
  if [ "$p" = cmake ] || [ "$p" = g++ ]; then
    command -v "$p" >/dev/null || missing+=("$p")
  else
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "run_bench: missing: ${missing[*]} (scripts/install_deps.sh installs them)" >&2
  exit 2
fi

echo "== build ($build, Release, -j$jobs)"
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSCARA_PLANNER_BUILD_BENCH=ON \
  -DSCARA_PLANNER_BUILD_TESTS=OFF -DSCARA_PLANNER_BUILD_ROS=OFF >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 2; }
cmake --build "$build" -j "$jobs" --target scara_bench search_steps plan_phases

# The ROS plan service, reference case, from the C++ client src/ros/plan_service_bench.cpp
# (rostest: a real master, the real node). Its printed figures become rows of the table.
ros_rows="$build/ros_rows.json"
echo '[]' >"$ros_rows"
ros_skip=""
if [ "${SCARA_BENCH_ROS:-1}" = 0 ]; then
  ros_skip="SCARA_BENCH_ROS=0"
elif ! command -v colcon >/dev/null || ! command -v rostest >/dev/null; then
  ros_skip="ROS (colcon, rostest) not installed"
elif [ ! -f "$repo/src/ros/plan_service_bench.cpp" ] || [ ! -f "$repo/cmake/ros.cmake" ] ||
     [ ! -f "$repo/test/ros/plan_service_bench.test" ]; then
  ros_skip="the ROS layer or its service client (src/ros/plan_service_bench.cpp) is not in this tree"
fi
if [ -z "$ros_skip" ]; then
  # The workspace lives outside the source tree: inside it, its src/ symlink back to the tree
  # would make the package contain itself.
  ws="${SCARA_BENCH_ROS_WS:-/tmp/scara_bench_ros_ws}"
  echo "== ROS plan service (colcon workspace $ws)"
  mkdir -p "$ws/src" "$ws/log/ros" "$ws/ros_home"
  ln -sfn "$repo" "$ws/src/scara_planner"
  export ROS_LOG_DIR="$ws/log/ros" ROS_HOME="$ws/ros_home"
  ros_log="$build/ros_bench.log"
  ros_args=(--cmake-args -DCMAKE_BUILD_TYPE=Release -DSCARA_PLANNER_BUILD_TESTS=OFF)
  # The node first, then the client (a rostest target, outside `all`); rostest runs from the
  # devel space, where it finds the test file in the source tree and both executables.
  if (cd "$ws" && export MAKEFLAGS="-j$jobs" &&
      colcon build "${ros_args[@]}" >"$ros_log" 2>&1 &&
      colcon build --cmake-target scara_planner_plan_service_bench "${ros_args[@]}" >>"$ros_log" 2>&1 &&
      set +u && source build/scara_planner/devel/setup.bash && set -u &&
      timeout 300 rostest --text scara_planner plan_service_bench.test >>"$ros_log" 2>&1); then
    /usr/bin/python3 - "$ros_log" "$ros_rows" <<'PY'
import json, re, sys
rows = []
pat = re.compile(r"plan_service_bench: (.+?): (\d+) calls, median ([\d.]+) ms, min ([\d.]+) ms, max ([\d.]+) ms")
phases = {"round trip (persistent connection)": "plan_service",
          "round trip (new connection per call)": "plan_service_new_connection",
          "core planning time inside the node": "plan_in_node"}
for line in open(sys.argv[1], errors="replace"):
    m = pat.search(line)
    if not m or m.group(1) not in phases:
        continue
    rows.append({"problem": "reference_mr401", "step_deg": 6.0, "peer": "ros", "phase": phases[m.group(1)],
                 "median_ms": float(m.group(3)), "min_ms": float(m.group(4)), "max_ms": float(m.group(5)),
                 "reps": int(m.group(2)), "expanded": None, "ns_per_expansion": None, "cost_deg": None,
                 "length_deg": None, "peak_rss_kb": None, "cells": 1600, "status": "ok",
                 "note": "plan service, C++ client (src/ros/plan_service_bench.cpp): " + m.group(1)})
json.dump(rows, open(sys.argv[2], "w"), indent=1)
print("run_bench: %d ROS rows" % len(rows))
PY
  else
    echo "run_bench: ROS plan service: FAILED (log: $ros_log); the table marks it not measured" >&2
  fi
else
  echo "== ROS plan service: skipped ($ros_skip); the table marks it not measured"
fi

echo "== scara_bench"
rc=0
"$build/bench/scara_bench" --out "$repo/bench/results.json" --md "$repo/bench/results.md" \
  --extra-rows "$ros_rows" "$@" || rc=$?
echo "run_bench: $(( $(date +%s) - t_start )) s in all (build included)"
exit "$rc"
