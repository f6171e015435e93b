// Umbrella header: the whole core (C++17 + Eigen, no ROS, no exceptions, no clocks).
#pragma once

#include "scara_planner/status.hpp"
#include "scara_planner/types.hpp"
#include "scara_planner/storage.hpp"
#include "scara_planner/kinematics.hpp"
#include "scara_planner/collision.hpp"
#include "scara_planner/grid.hpp"
#include "scara_planner/obstacle_map.hpp"
#include "scara_planner/astar.hpp"
#include "scara_planner/jump_point.hpp"
#include "scara_planner/path.hpp"
#include "scara_planner/planner.hpp"
#include "scara_planner/clearance.hpp"
#include "scara_planner/shortcut.hpp"
#include "scara_planner/trajectory.hpp"
#include "scara_planner/stopping.hpp"
