#!/usr/bin/env bash
# Builds the ROS package in a colcon workspace in a temporary directory (this source tree is
# symlinked into <ws>/src), then runs its tests: the plain gtest of the conversions and the
# rostests (real master, real node). Then the same in a fresh catkin_make workspace
# (<ws>-catkin): `catkin_make`, `catkin_make run_tests`, and its results must count as many
# test cases as colcon's (catkin skips gtests without a word when libgtest-dev is missing).
# Prints the test counts; exits non-zero on any failure or when no test ran.
# Usage: scripts/run_ros_tests.sh [workspace_dir]    (default: a new mktemp -d directory; outside
#        this source tree, as is <workspace_dir>-catkin)
# Env:   SCARA_ROS_CORE_TESTS=ON  also build and run the core's own test suites in the workspaces.
#        SCARA_ROS_CATKIN=OFF     skip the catkin_make workspace (colcon only).
set -eo pipefail
export PATH=/usr/bin:$PATH  # Debian's python3 with catkin_pkg, not a pyenv shim
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="${1:-$(mktemp -d /tmp/scara_ros_ws.XXXXXX)}"
mkdir -p "$ws/src"
ws="$(cd "$ws" && pwd)"
# rostest and roslaunch look for test files and nodes by walking the package's source tree
# following symlinks (roslib.packages), so a workspace inside this tree (its src/ links back
# here) makes that walk loop, and two such workspaces make it run for hours.
case "$ws/" in
  "$repo"/*) echo "error: the workspace $ws is inside the source tree $repo; give one outside it" >&2
             echo "ROS: 0 passed, 1 failed"; exit 2 ;;
esac
ln -sfn "$repo" "$ws/src/scara_planner"
export ROS_LOG_DIR="$ws/log/ros"
export ROS_HOME="$ws/ros_home"
mkdir -p "$ROS_LOG_DIR" "$ROS_HOME"
core_tests="${SCARA_ROS_CORE_TESTS:-OFF}"
cd "$ws"
echo "== workspace $ws"

cmake_args=(-DCMAKE_BUILD_TYPE=Release -DSCARA_PLANNER_BUILD_TESTS="$core_tests" -DSCARA_PLANNER_BUILD_TOOLS="$core_tests")
colcon build --event-handlers console_direct+ --cmake-args "${cmake_args[@]}"
# catkin test executables are outside `all`; build them too.
colcon build --event-handlers console_direct+ --cmake-target tests --cmake-args "${cmake_args[@]}"

set +e
colcon test --event-handlers console_direct+ --return-code-on-test-failure
test_rc=$?
colcon test-result --test-result-base build/scara_planner --verbose | tee "$ws/test-result.txt"
result_rc=${PIPESTATUS[0]}
set -e

# count_cases DIR: "TOTAL FAILED SKIPPED" test cases in the JUnit files under DIR (counted from
# the files themselves: colcon's summary adds up suite totals).
count_cases() {
  /usr/bin/python3 - "$1" <<'PY'
import glob, sys, xml.etree.ElementTree as ET
total = failed = skipped = 0
for f in glob.glob(sys.argv[1] + "/**/*.xml", recursive=True):
    for case in ET.parse(f).getroot().iter("testcase"):
        total += 1
        if case.find("failure") is not None or case.find("error") is not None:
            failed += 1
        elif case.find("skipped") is not None or case.get("status") == "notrun":
            skipped += 1
print(total, failed, skipped)
PY
}
read -r total failed skipped < <(count_cases "$ws/build/scara_planner/test_results")
passed=$((total - failed - skipped))
echo "== colcon: $(grep -E '^Summary: ' "$ws/test-result.txt" | tail -1)"
echo "== colcon test cases: $total run, $passed passed, $failed failed, $skipped skipped (gtest cases plus one launch check per rostest; results in $ws/build/scara_planner/test_results)"
if [ "$total" -eq 0 ]; then
  echo "error: no test ran (is libgtest-dev installed? is catkin testing enabled?)" >&2
  echo "ROS: 0 passed, 1 failed"
  exit 1
fi
status=0
if [ "$test_rc" -ne 0 ] || [ "$result_rc" -ne 0 ] || [ "$failed" -ne 0 ]; then status=1; fi

# ---- catkin_make in a fresh workspace: what the README promises beside colcon.
if [ "${SCARA_ROS_CATKIN:-ON}" != "OFF" ]; then
  cws="${ws%/}-catkin"
  rm -rf "$cws/build" "$cws/devel"
  mkdir -p "$cws/src"
  ln -sfn "$repo" "$cws/src/scara_planner"
  cd "$cws"
  echo "== catkin_make workspace $cws"
  catkin_args=(-DCMAKE_BUILD_TYPE=Release -DSCARA_PLANNER_BUILD_TESTS="$core_tests" -DSCARA_PLANNER_BUILD_TOOLS="$core_tests")
  set +e
  catkin_make "${catkin_args[@]}" -j2
  build_rc=$?
  c_total=0; c_failed=0; c_skipped=0
  if [ "$build_rc" -eq 0 ]; then
    catkin_make "${catkin_args[@]}" run_tests -j2
    catkin_test_results build/test_results | tail -n 3
    read -r c_total c_failed c_skipped < <(count_cases "$cws/build/test_results/scara_planner")
  fi
  set -e
  c_passed=$((c_total - c_failed - c_skipped))
  echo "== catkin_make test cases: $c_total run, $c_passed passed, $c_failed failed, $c_skipped skipped (results in $cws/build/test_results/scara_planner)"
  if [ "$build_rc" -ne 0 ]; then
    echo "error: catkin_make failed" >&2
    status=1; c_failed=$((c_failed + 1))
  elif [ "$c_total" -ne "$total" ]; then
    echo "error: catkin_make run_tests ran $c_total test cases, colcon $total (a missing libgtest-dev drops gtests silently)" >&2
    status=1; c_failed=$((c_failed + 1))
  fi
  [ "$c_failed" -eq 0 ] || status=1
  passed=$((passed + c_passed)); failed=$((failed + c_failed))
fi
echo "ROS: $passed passed, $failed failed"
exit $status
