// cspace.svg: the joint-space grid (q1 across, q2 up, cell 1 bottom-left) with the blocked
// cells coloured by obstacle (hue; the keep-in fence teal) and by the link that hits them
// (dark = upper arm, light = forearm; found per obstacle with ObstacleMap::columnRuns), the
// legend naming each obstacle (circle, polygon, box, fence), the grid path (green, one dot per waypoint), the smoothed path (dashed), start
// (green star) and goal (red star). The q2 = 0 line splits the left-handed (q2 < 0) from the
// right-handed (q2 > 0) arm.
//
// Size: blocked cells are drawn as per-column runs, never one element per cell. Up to
// kMaxRunRects runs are <rect class="blocked-run" data-col data-row data-rows> (hover shows the
// run); beyond that one <path class="blocked-runs"> of about 20 bytes per run. Per-cell hover
// ids (<title>) only for grids of at most kMaxHoverCells cells. Machine-checkable data: the root
// carries data-blocked-cells, data-blocked-runs, data-path-points, data-path-cells.
#pragma once

#include <string>
#include <utility>

#include "plot/plot_data.hpp"

namespace scara_planner {
namespace plot {

constexpr std::size_t kMaxRunRects = 20000;
constexpr std::size_t kMaxHoverCells = 10000;   ///< 100 x 100
constexpr int kMaxLabelledAxisCells = 24;       ///< cell ids printed in every cell up to 24 x 24

/// Pixel size (width, height) of cspaceSvg(d).
std::pair<double, double> cspaceSize(const PlotData& d);

std::string cspaceSvg(const PlotData& d);

}  // namespace plot
}  // namespace scara_planner
