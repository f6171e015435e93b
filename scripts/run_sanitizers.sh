#!/usr/bin/env bash
# Builds the tests with AddressSanitizer + UndefinedBehaviorSanitizer (-DSCARA_PLANNER_SANITIZE=ON,
# -O1 -g, asserts on) and runs ctest. Any ASan/UBSan report, leak or test failure fails the run.
#   SAN_BUILD_DIR  build directory (default build-asan in the source tree)
#   SAN_JOBS       build and ctest parallelism (default 2)
#   SAN_CTEST_ARGS extra ctest arguments (e.g. "-L core_test" or "-E property")
# The property test runs 250 cases here unless SCARA_PROPERTY_CASES says otherwise, the polygon
# property test 12 (SCARA_POLYGON_CASES).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SAN_BUILD_DIR:-$here/build-asan}"
jobs="${SAN_JOBS:-2}"
# shellcheck source=lib/build_dir.sh
source "$here/scripts/lib/build_dir.sh"
prepare_build_dir "$build" "$here"

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g -fno-omit-frame-pointer" \
  -DSCARA_PLANNER_SANITIZE=ON -DSCARA_PLANNER_BUILD_TESTS=ON -DSCARA_PLANNER_BUILD_TOOLS=ON \
  -DSCARA_PLANNER_BUILD_ROS=OFF >/dev/null
cmake --build "$build" -j "$jobs"

# halt_on_error + -fno-sanitize-recover=all (set by the CMake option) make every report fatal, so a
# report is a failed test. detect_leaks needs ptrace-free LeakSanitizer; it works in containers.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="report_objects=1"
# The sanitized property test runs ~15x slower than Release: a smaller batch of the same kind.
export SCARA_PROPERTY_CASES="${SCARA_PROPERTY_CASES:-250}"
export SCARA_POLYGON_CASES="${SCARA_POLYGON_CASES:-12}"
# shellcheck disable=SC2086
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 600 ${SAN_CTEST_ARGS:-}
