// fromMessage/toMessage converters between the ROS interface and the core (grid_map style):
// validation of incoming data with a precise error, and building of outgoing messages.
// No node state here, so every function is tested by plain gtest (test/ros/conversions_test).
#pragma once

#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "messages.hpp"
#include "scara_planner/scara_planner.hpp"
#include "scara_planner/third_axis.hpp"

namespace scara_planner_ros {

namespace sp = scara_planner;

using JointNames = std::array<std::string, 2>;

/// A rigid transform of the plane: p' = R(yaw) p + (x, y).
struct PlanarTransform {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  sp::Point2 apply(const sp::Point2& p) const;
};

/// Accepts a 3-D transform whose rotation keeps Z vertical (tilt <= tilt_tolerance rad); the
/// translation along Z is dropped (obstacles are vertical cylinders). False, with a reason,
/// for a tilted or non-finite transform.
bool planarTransformFromMessage(const geometry_msgs::Transform& msg, PlanarTransform* out, std::string* error,
                                double tilt_tolerance = 1e-6);

/// Validates and transforms the circles of a message into the base frame (heights are checked,
/// not returned: see shapesFromMessage). kInvalidObstacle (naming the index and the value), or kCapacityExceeded when there are more than
/// max_count circles. *out is changed only on success.
sp::Status circlesFromMessage(const scara_planner::CircleObstacles& msg, const PlanarTransform& to_base,
                              std::size_t max_count, std::vector<sp::CircleObstacle>* out, std::string* error);

/// The circles as core shapes, in the same order.
std::vector<sp::Shape> shapesFromCircles(const std::vector<sp::CircleObstacle>& circles);

/// An obstacle's `height` field as the core's Shape::height: 0 (the message default) and +inf
/// mean full height (+inf), a finite value > 0 is the top (m). False, with a reason naming
/// `what`, for a negative or NaN height.
bool heightFromMessage(double height, const std::string& what, double* out, std::string* error);

/// circlesFromMessage, as core shapes with their heights (heightFromMessage). *out is changed
/// only on success.
sp::Status shapesFromMessage(const scara_planner::CircleObstacles& msg, const PlanarTransform& to_base,
                             std::size_t max_count, std::vector<sp::Shape>* out, std::string* error);

/// Validates and transforms a Workcell message into the base frame: its circles, then its
/// polygons, then the fence (when keep_in is not empty), in that order. kInvalidObstacle
/// naming the shape and vertex ("polygons[2] vertex 3: two edges of the polygon cross"),
/// kCapacityExceeded for more than max_count obstacles in all. Heights as heightFromMessage.
/// *out is changed only on success.
sp::Status workcellFromMessage(const scara_planner::Workcell& msg, const PlanarTransform& to_base,
                               std::size_t max_count, std::vector<sp::Shape>* out, std::string* error);

/// [q1, q2] from a service array. kInvalidArgument for a wrong count or a non-finite value.
sp::Status jointVectorFromArray(const std::vector<double>& values, const std::string& what, sp::JointVector* out,
                                std::string* error);

/// The configuration of the named joints; false when a name is missing or a value is not finite.
bool configurationFromJointState(const sensor_msgs::JointState& msg, const JointNames& names, sp::JointVector* out,
                                 std::string* error);

/// Position and velocity of one trajectory state (the core's sp::TrajectoryState: t, q, qd, qdd).
sensor_msgs::JointState toJointStateMessage(const JointNames& names, const sp::TrajectoryState& state,
                                            const ros::Time& stamp);

/// The wanted elbow of a Cartesian goal: "left", "right", "auto" (sp::parseName) or "" (auto);
/// false otherwise.
bool parseElbow(const std::string& text, sp::Elbow* out);

/// The service error code of a core status (the .srv constants equal the enum values).
std::uint8_t errorCodeOf(sp::Status status);
/// "<key>: <sentence>" and "; <detail>" when a detail is given.
std::string errorMessage(sp::Status status, const std::string& detail = std::string());

/// States (e.g. the samples of sp::sampleTrajectory) -> JointTrajectory with positions,
/// velocities, accelerations and time_from_start. header.stamp is left 0 ("start now" for a
/// joint_trajectory_controller). This is the only trajectory code of the ROS layer: the time
/// law is the core's (trajectory.hpp).
trajectory_msgs::JointTrajectory toMessage(const sp::TrajectoryState* states, std::size_t count,
                                           const JointNames& names, const std::string& frame_id);

/// A three-axis motion (sp::planThirdAxis) sampled with sp::evaluate every `period` s from 0,
/// plus one point exactly at its end: joint_names = names + z_name; positions, velocities and
/// accelerations of q1, q2 (rad) and z (m). header.stamp 0, as toMessage. `period` > 0.
trajectory_msgs::JointTrajectory toMessage(const sp::AxisMotion<>& motion, double period, const JointNames& names,
                                           const std::string& z_name, const std::string& frame_id);

/// Where the joint-space grid is drawn in the base frame: a square `size` metres wide along q1,
/// its lower-left corner (q1 = lower, q2 = lower) at `origin`.
struct CSpaceLayout {
  std::array<double, 2> origin{0.8, -0.5};  ///< m
  double size = 1.0;                        ///< m
  double cellSize(const sp::GridGeometry& g) const { return size / g.cols(); }
  /// Position of a joint configuration in the drawing (m, base frame).
  sp::Point2 toDisplay(const sp::GridGeometry& g, const sp::JointVector& q) const;
};

/// Occupancy value of a cell on the path (free cells are 0, blocked cells 100).
constexpr std::int8_t kPathCellValue = 50;

/// An empty OccupancyGrid (every cell 0) laid out as the C-space grid g.
nav_msgs::OccupancyGrid cspaceGridFrame(const sp::GridGeometry& g, const CSpaceLayout& layout,
                                        const std::string& frame_id, const ros::Time& stamp);

/// Sets every blocked cell of the map to 100 in a grid laid out by cspaceGridFrame().
template <typename Map>
void markBlocked(const Map& map, nav_msgs::OccupancyGrid* msg) {
  const sp::GridGeometry& g = map.grid();
  for (int col = 0; col < g.cols(); ++col)
    for (int row = 0; row < g.rows(); ++row)
      if (map.blocked(sp::Cell{col, row})) msg->data[static_cast<std::size_t>(row) * g.cols() + col] = 100;
}

/// The C-space as an OccupancyGrid: cell (col, row) of the grid is map cell x = col, y = row,
/// 100 where blocked, kPathCellValue on the given path, 0 elsewhere.
template <typename Map>
nav_msgs::OccupancyGrid cspaceToOccupancyGrid(const Map& map, const std::vector<std::uint32_t>& path,
                                              const CSpaceLayout& layout, const std::string& frame_id,
                                              const ros::Time& stamp) {
  const sp::GridGeometry& g = map.grid();
  nav_msgs::OccupancyGrid msg = cspaceGridFrame(g, layout, frame_id, stamp);
  markBlocked(map, &msg);
  for (std::uint32_t id : path) {
    sp::Cell c;
    if (g.cellOfId(id, &c)) msg.data[static_cast<std::size_t>(c.row) * g.cols() + c.col] = kPathCellValue;
  }
  return msg;
}

/// Obstacle sets up to this size are coloured one obstacle at a time in cspaceByObstacle().
constexpr std::size_t kMaxColouredObstacles = 256;

/// The occupancy value of the cells of obstacle k (0-based, in the set's order) in
/// cspaceByObstacle(): 1..98, neighbours far apart on RViz's costmap palette.
inline std::int8_t obstacleCellValue(std::size_t k) { return static_cast<std::int8_t>(1 + (k * 37) % 98); }

/// The C-space coloured by obstacle (topic cspace_obstacles): as cspaceToOccupancyGrid without
/// the path, each blocked cell obstacleCellValue(k) of the first obstacle k that blocks it;
/// 100 for a blocked cell of a set larger than kMaxColouredObstacles (not attributed).
template <typename Map>
nav_msgs::OccupancyGrid cspaceByObstacle(const Map& map, const CSpaceLayout& layout, const std::string& frame_id,
                                         const ros::Time& stamp) {
  const sp::GridGeometry& g = map.grid();
  nav_msgs::OccupancyGrid msg = cspaceGridFrame(g, layout, frame_id, stamp);
  markBlocked(map, &msg);
  if (map.obstacleCount() > kMaxColouredObstacles) return msg;
  std::size_t k = 0;
  map.forEachObstacle([&](sp::ObstacleId, const typename Map::ShapeType& shape) {
    const std::int8_t value = obstacleCellValue(k++);
    map.obstacleRuns(shape, 0, g.cols() - 1, sp::kBothLinks, [&](int col, int first, int last) {
      for (int row = first; row <= last; ++row) {
        std::int8_t& v = msg.data[static_cast<std::size_t>(row) * g.cols() + col];
        if (v == 100) v = value;  // blocked and not yet attributed
      }
    });
  });
  return msg;
}

}  // namespace scara_planner_ros
