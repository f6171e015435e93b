#!/usr/bin/env bash
# Remakes doc/images/rviz_demo.png headlessly: Xvfb, the reference demo (demo.launch with RViz),
# then a screenshot of the X screen while the arm is moving along the plan.
# Needs the package built in a workspace: scripts/ros_screenshot.sh <workspace> [output.png]
# (e.g. the one scripts/run_ros_tests.sh made). Packages: rviz xvfb imagemagick libgl1-mesa-dri.
# Env: SCARA_SCREENSHOT_LAUNCH  a launch file in launch/ (default demo.launch; the output then
#                               defaults to doc/images/rviz_<name without _demo>.png), e.g.
#                               workcell_demo.launch -> doc/images/rviz_workcell.png
#      SCARA_SCREENSHOT_DELAY   s after launch before the shot (default 9)
set -eo pipefail
export PATH=/usr/bin:$PATH
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="${1:?usage: ros_screenshot.sh <colcon workspace with scara_planner built> [output.png]}"
launch_file="${SCARA_SCREENSHOT_LAUNCH:-demo.launch}"
[ -f "$repo/launch/$launch_file" ] || { echo "error: no launch file $repo/launch/$launch_file" >&2; exit 2; }
case "$launch_file" in
  demo.launch) default_out="$repo/doc/images/rviz_demo.png" ;;
  *) name="${launch_file%.launch}"; default_out="$repo/doc/images/rviz_${name%_demo}.png" ;;
esac
out="${2:-$default_out}"
delay="${SCARA_SCREENSHOT_DELAY:-9}"   # s after launch: RViz up (~3 s) and the arm mid-way

display_num=":${SCARA_SCREENSHOT_DISPLAY:-97}"
export DISPLAY="$display_num" LIBGL_ALWAYS_SOFTWARE=1 XDG_RUNTIME_DIR="$(mktemp -d /tmp/xdg.XXXXXX)"
chmod 700 "$XDG_RUNTIME_DIR"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ws/log/ros}" ROS_HOME="${ROS_HOME:-$ws/ros_home}"
mkdir -p "$ROS_LOG_DIR" "$ROS_HOME"
export ROS_MASTER_URI="http://localhost:${SCARA_SCREENSHOT_PORT:-11399}"

xvfb_pid="" launch_pid=""
cleanup() {
  # roslaunch first (it stops RViz and the nodes), then the X server.
  if [ -n "$launch_pid" ]; then
    kill -INT "$launch_pid" 2>/dev/null || true
    for _ in $(seq 1 30); do kill -0 "$launch_pid" 2>/dev/null || break; sleep 0.5; done
    kill -KILL "$launch_pid" 2>/dev/null || true
  fi
  if [ -n "$xvfb_pid" ]; then kill -TERM "$xvfb_pid" 2>/dev/null || true; fi
  rm -rf "$XDG_RUNTIME_DIR"
}
trap cleanup EXIT

Xvfb "$display_num" -screen 0 1280x1024x24 -nolisten tcp > /dev/null 2>&1 &
xvfb_pid=$!
sleep 1

set +u
# shellcheck disable=SC1091
source "$ws/install/setup.bash"
roslaunch -p "${ROS_MASTER_URI##*:}" "$repo/launch/$launch_file" rviz:=true rviz_config:="$repo/rviz/scara_planner.rviz" > "$ROS_LOG_DIR/screenshot_launch.log" 2>&1 &
launch_pid=$!
sleep "$delay"
mkdir -p "$(dirname "$out")"
/usr/bin/import -display "$display_num" -window root "$out"
echo "wrote $out"
