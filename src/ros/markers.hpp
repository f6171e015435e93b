// RViz markers of the planning scene: obstacle cylinders, the arm at poses along the plan, the
// tool-tip trace, and the path drawn over the C-space grid (see CSpaceLayout). Pure functions
// of core data; the node decides when to publish.
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <string>
#include <vector>

#include "conversions.hpp"

namespace scara_planner_ros {

struct MarkerStyle {
  double obstacle_height = 0.3;        ///< m, cylinder and prism height (when the obstacle has none)
  double arm_z = 0.3;                  ///< m, height of the link plane (as in the URDF)
  double link_width = 0.02;            ///< m, line width of drawn links
  int arm_poses = 8;                   ///< poses drawn along a plan, >= 2
  /// Obstacles drawn, nearest to the base first; the rest are not drawn, and a text marker in
  /// namespace "obstacles_not_drawn" says how many. One CYLINDER marker per drawn circle.
  std::size_t max_obstacle_markers = 2000;
  CSpaceLayout cspace;
};

/// Everything the markers show. `trajectory` may be empty (no plan yet).
struct SceneView {
  const sp::Robot* robot = nullptr;
  const std::vector<sp::Shape>* obstacles = nullptr;  ///< circles, polygons, the fence
  /// When set, used instead of obstacleMarkers(*obstacles, ...) (a copy made when the obstacles
  /// changed, so that a new plan does not rebuild them); their stamps are replaced.
  const std::vector<visualization_msgs::Marker>* obstacle_markers = nullptr;
  const sp::Trajectory<>* trajectory = nullptr;  ///< the core trajectory (blended path + time law)
  /// A three-axis plan (sp::planThirdAxis), drawn instead of `trajectory` when set together
  /// with `axis`: the arm poses, the tool at each pose (namespace "tool": a cylinder of
  /// tool_radius from z up to arm_bottom_z), the trace of the tool's lowest point at its height.
  const sp::AxisMotion<>* motion = nullptr;
  const sp::ThirdAxis* axis = nullptr;
  const std::vector<std::uint32_t>* cell_ids = nullptr;
  const sp::GridGeometry* grid = nullptr;
};

/// The "obstacles" markers (ids = obstacle indices, 0-based as in the message: circles as
/// cylinders, polygons as prisms, from 0 up to the obstacle's height, or obstacle_height for a
/// full-height one), the fence as a closed line strip ("keep_in") and, when some
/// are left out, the "obstacles_not_drawn" text.
std::vector<visualization_msgs::Marker> obstacleMarkers(const std::vector<sp::Shape>& obstacles,
                                                        const MarkerStyle& style, const std::string& frame_id,
                                                        const ros::Time& stamp);

/// A DELETEALL followed by the namespaces "obstacles" (and "keep_in", "obstacles_not_drawn"),
/// "arm_poses", ("tool" for a three-axis plan), "tool_trace", "cspace_path".
visualization_msgs::MarkerArray makeMarkers(const SceneView& scene, const MarkerStyle& style,
                                            const std::string& frame_id, const ros::Time& stamp);

}  // namespace scara_planner_ros
