// How a C-space cell is judged blocked, and which link blocks it: the public vocabulary of
// the obstacle map (obstacle_map.hpp), the planner's configuration and the pictures.
#pragma once

#include <cstdint>

namespace scara_planner {

/// How a cell is judged: kConservative blocks a cell when any configuration in the closed cell
/// collides (every straight move between adjacent free centres is then collision-free);
/// kCenter blocks it when its centre collides (moves are then checked one by one).
enum class CellMode : std::uint8_t {
  kConservative,  ///< blocked when any configuration of the closed cell collides (certified)
  kCenter         ///< blocked when the cell centre collides; moves are checked one by one
};

/// "conservative" or "center", as the CLI, the scenario files and the ROS parameter spell it.
constexpr const char* toString(CellMode m) { return m == CellMode::kConservative ? "conservative" : "center"; }

/// Which link blocks a cell; used to attribute cells (pictures, diagnostics).
enum LinkMask : std::uint8_t {
  kUpperArm = 1,  ///< the upper arm (link 1) collides
  kForearm = 2,   ///< the forearm (link 2) collides
  kBothLinks = 3  ///< both links collide
};

}  // namespace scara_planner
