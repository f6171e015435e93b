// The package's generated message and service types, included in one place. The message
// scara_planner/Circle is scara_planner::Circle; the core's obstacle type is
// scara_planner::CircleObstacle, so both can be used in one translation unit.
#pragma once

#include <scara_planner/Circle.h>
#include <scara_planner/CircleObstacles.h>
#include <scara_planner/Plan.h>
#include <scara_planner/PolygonObstacle.h>
#include <scara_planner/Workcell.h>
