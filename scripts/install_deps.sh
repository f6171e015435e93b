#!/usr/bin/env bash
# Installs every Debian 12 package this project needs to build, test, benchmark and render.
# Usage: scripts/install_deps.sh [--minimal]   (--minimal: core + CLI + unit tests only, no ROS)
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

# python3 and doxygen: the docs checks of ctest (test/docs).
core=(build-essential cmake ninja-build pkg-config libeigen3-dev libgtest-dev libyaml-cpp-dev nlohmann-json3-dev
      python3 python3-venv doxygen)
# The example firmware, cross-built and run under QEMU by the core ctest (doc/firmware.md).
core+=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)
ros=(ros-core-dev colcon python3-colcon-ros python3-colcon-bash python3-colcon-test-result
     python3-colcon-package-selection python3-colcon-parallel-executor python3-rostest rosbash
     python3-trajectory-msgs python3-visualization-msgs python3-sensor-msgs python3-nav-msgs
     python3-geometry-msgs python3-std-msgs libtf2-ros-dev ros-robot-state-publisher
     # what the README's commands decode through Python: `rostopic echo /tf` (tf2_msgs),
     # /rosout (rosgraph_msgs), `rosservice call /plan`
     python3-tf2-msgs python3-rosgraph-msgs python3-rostopic python3-rosservice
     libactionlib-dev libactionlib-msgs-dev python3-actionlib python3-actionlib-msgs
     rviz xvfb imagemagick libgl1-mesa-dri)
extra=(libboost-graph-dev libompl-dev clang libclang-rt-14-dev)
# Figures: scripts/screenshot_index.sh (headless Chromium), scripts/render_figures.sh (SVG -> PNG).
viz=(chromium librsvg2-bin fonts-dejavu-core)

pkgs=("${core[@]}")
if [ "${1:-}" != "--minimal" ]; then pkgs+=("${ros[@]}" "${extra[@]}" "${viz[@]}"); fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# ruckig (PyPI), the independent reference of the jerk-limited timing tests
# (test/reference/ruckig_reference_test.py), in a virtual environment of its own.
venv=/opt/scara_planner/venv
if ! "$venv/bin/python3" -c "import ruckig" 2>/dev/null; then
  $SUDO mkdir -p /opt/scara_planner
  $SUDO /usr/bin/python3 -m venv "$venv"
  $SUDO "$venv/bin/pip" install --quiet "ruckig==0.19.4"
fi
