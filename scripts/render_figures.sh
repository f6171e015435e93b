#!/usr/bin/env bash
# Regenerates the README figures of the reference case (MR-401-600, paper example) into
# doc/images/: reference_{cspace,workspace,motion}.svg, their PNGs (rsvg-convert; motion.png is
# the start pose, the SVG is the animation) and reference_index.png (headless Chromium
# screenshot of index.html); and those of the pick-and-place workcell
# (test/scenarios/workcell/pick_place_cell.yaml): workcell_{cspace,workspace}.svg / .png and
# workcell_index.png; and the side view of the standard SCARA cycle
# (test/scenarios/third_axis/standard_cycle.yaml): third_axis_side.svg / .png.
# Usage: scripts/render_figures.sh [BUILD_DIR]   (default build/figures; configured and built
#        here with the tools only, -j2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/figures}
# shellcheck source=lib/build_dir.sh
source "$root/scripts/lib/build_dir.sh"
prepare_build_dir "$build" "$root"
cmake -S "$root" -B "$build" -DSCARA_PLANNER_BUILD_ROS=OFF -DSCARA_PLANNER_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --target scara_plan -j2 >/dev/null

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# The documented command: plan the reference scenario and write the figures.
"$build/scara_plan" --plot "$out/reference" >/dev/null   # built-in reference = test/scenarios/reference_mr401.yaml

images=$root/doc/images
mkdir -p "$images"
for f in cspace workspace motion; do
  cp "$out/reference/$f.svg" "$images/reference_$f.svg"
  if command -v rsvg-convert >/dev/null; then
    rsvg-convert "$out/reference/$f.svg" -o "$images/reference_$f.png"
  else
    echo "render_figures.sh: rsvg-convert missing (librsvg2-bin, scripts/install_deps.sh): no PNGs" >&2
  fi
done
"$root/scripts/screenshot_index.sh" "$out/reference" "$images/reference_index.png" 1700,1150 >/dev/null

# The pick-and-place cell: boxes, polygons, a circle and a keep-in fence.
"$build/scara_plan" "$root/test/scenarios/workcell/pick_place_cell.yaml" --plot "$out/workcell" >/dev/null
for f in cspace workspace; do
  cp "$out/workcell/$f.svg" "$images/workcell_$f.svg"
  if command -v rsvg-convert >/dev/null; then rsvg-convert "$out/workcell/$f.svg" -o "$images/workcell_$f.png"; fi
done
"$root/scripts/screenshot_index.sh" "$out/workcell" "$images/workcell_index.png" 1900,1250 >/dev/null
# The third axis: the side view of the standard cycle (25 mm up, 305 mm across, 25 mm down).
"$build/scara_plan" "$root/test/scenarios/third_axis/standard_cycle.yaml" --plot "$out/cycle" >/dev/null
cp "$out/cycle/side.svg" "$images/third_axis_side.svg"
if command -v rsvg-convert >/dev/null; then rsvg-convert "$out/cycle/side.svg" -o "$images/third_axis_side.png"; fi
ls -1 "$images"/reference_* "$images"/workcell_* "$images"/third_axis_*
