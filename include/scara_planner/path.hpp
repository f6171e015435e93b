// The planned path: joint waypoints from the exact start through the chosen cell centres to the
// exact goal, with the cell ids and the numbers a caller reports. Fixed-size when MaxCells > 0.
#pragma once

#include <cmath>
#include <limits>

#include "scara_planner/astar.hpp"
#include "scara_planner/grid.hpp"
#include "scara_planner/storage.hpp"

namespace scara_planner {

/// Capacity helper: a path over at most MaxCells cells has at most MaxCells + 2 waypoints.
constexpr std::size_t waypointCapacity(std::size_t max_cells) { return max_cells == 0 ? 0 : max_cells + 2; }

/// The result of Planner::plan: the joint waypoints from the exact start through the chosen
/// cell centres to the exact goal, the cell ids, the costs and the search's counts. Fixed-size
/// (no heap) when MaxCells > 0.
template <std::size_t MaxCells = 0>
struct PathResult {
  Status status = Status::kNotConfigured;  ///< kOk or the reason there is no path
  Buffer<JointVector, waypointCapacity(MaxCells)> waypoints;  ///< radians, start ... goal
  Buffer<CellId, MaxCells> cell_ids;                          ///< start cell ... goal cell
  double cost = std::numeric_limits<double>::infinity();     ///< grid cost, centre to centre
  double length = std::numeric_limits<double>::infinity();   ///< joint-space length of waypoints, rad
  std::size_t expanded = 0;         ///< cells (A*) or jump points taken from the open list
  std::size_t scanned = 0;          ///< jump point search: cells jumped over (A*: 0)
  std::size_t searches = 0;         ///< searches run: more than 1 when a deferred C-space grew
  SearchAlgorithm algorithm = SearchAlgorithm::kAStar;  ///< the search that ran
  std::size_t reachable_cells = 0;  ///< on kNoPath: cells reachable from the start cell
  CellId start_cell = 0;            ///< 0 when not determined
  CellId goal_cell = 0;  ///< 0 when not determined

  /// True when a path was found.
  bool ok() const { return status == Status::kOk; }
  /// ok(): `if (path)` reads as "a path was found".
  explicit operator bool() const { return ok(); }
};

/// Joint-space length of a polyline (radians).
template <typename Points>
double polylineLength(const Points& pts) {
  double len = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) len += (pts[i] - pts[i - 1]).norm();
  return len;
}

}  // namespace scara_planner
