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
  std::size_t max_obstacle_markers = 2000;  ///< obstacles beyond this are not drawn
  CSpaceLayout cspace;
};

/// Everything the markers show. `trajectory` may be empty (no plan yet).
struct SceneView {
  const sp::Robot* robot = nullptr;
  const std::vector<sp::Shape>* obstacles = nullptr;  ///< circles, polygons, the fence
  const sp::Trajectory<>* trajectory = nullptr;  ///< the core trajectory (blended path + time law)
  const std::vector<std::uint32_t>* cell_ids = nullptr;
  const sp::GridGeometry* grid = nullptr;
};

/// A DELETEALL followed by the namespaces "obstacles" (circles as cylinders, polygons as
/// prisms), "keep_in" (the fence as a closed line strip), "arm_poses", "tool_trace",
/// "cspace_path".
visualization_msgs::MarkerArray makeMarkers(const SceneView& scene, const MarkerStyle& style,
                                            const std::string& frame_id, const ros::Time& stamp);

}  // namespace scara_planner_ros
