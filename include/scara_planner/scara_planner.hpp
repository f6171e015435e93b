// Umbrella header: the whole core (C++17 + Eigen, no ROS, no exceptions, no clocks).
#pragma once

#include "scara_planner/status.hpp"
#include "scara_planner/types.hpp"
#include "scara_planner/storage.hpp"
#include "scara_planner/kinematics.hpp"
#include "scara_planner/collision.hpp"
#include "scara_planner/polygon.hpp"
#include "scara_planner/shape.hpp"
#include "scara_planner/grid.hpp"
#include "scara_planner/cell_mode.hpp"
#include "scara_planner/obstacle_map.hpp"
#include "scara_planner/astar.hpp"
#include "scara_planner/jump_point.hpp"
#include "scara_planner/path.hpp"
#include "scara_planner/planner.hpp"
#include "scara_planner/names.hpp"
#include "scara_planner/clearance.hpp"
#include "scara_planner/shortcut.hpp"
#include "scara_planner/trajectory.hpp"
#include "scara_planner/stopping.hpp"

/// \mainpage scara_planner API reference
///
/// Collision-free joint-space planning for two-link SCARA arms among circles, polygons and a
/// keep-in fence: a
/// header-only C++17 core (Eigen only; no ROS, no exceptions, no clocks, fixed-size storage for
/// firmware). Include `scara_planner/scara_planner.hpp` for all of it. The data flow, one header
/// per layer: `types.hpp` and `kinematics.hpp` (the arm) -> `shape.hpp`, `polygon.hpp` and
/// `collision.hpp` (obstacles and exact checks) ->
/// `grid.hpp` and `obstacle_map.hpp` (the C-space) -> `astar.hpp` and `jump_point.hpp` (search)
/// -> `path.hpp` and `planner.hpp` (the facade) -> `shortcut.hpp` and `trajectory.hpp` (a short,
/// smooth, timed trajectory). Expected failures are a `scara_planner::Status`; the README and
/// doc/design.md of the repository describe the layers, doc/conventions.md the units and cell
/// numbering.

/// The core: everything a user calls. `scara_planner::detail` holds implementation only.
namespace scara_planner {}
