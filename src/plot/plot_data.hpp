// What the figures draw, as plain data: filled from a RunReport by plotDataFrom() (the one
// adapter that knows the report's layout) so the figure code never reads the report itself.
// Angles in radians, lengths in metres, like the core; the figures print degrees and mm.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "scara_planner/scara_planner.hpp"

namespace scara_planner {

struct RunReport;

namespace plot {

/// Blocked rows [row, row + rows - 1] of the columns [col, col + cols - 1] of the joint grid.
struct CellRun {
  int col = 0;
  int row = 0;
  int rows = 1;
  int cols = 1;
  std::size_t cells() const { return static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols); }
};

/// The cells one obstacle (or the fence) blocks, split by the link that hits it (a cell can be
/// in both).
struct ObstacleCells {
  std::vector<CellRun> upper_arm;  ///< merged across equal neighbouring columns
  std::vector<CellRun> forearm;
  std::size_t upper_arm_cells = 0;
  std::size_t forearm_cells = 0;
};

/// One point of the motion the animation follows: time (s) and joints (rad).
struct TimedPose {
  double t = 0.0;
  JointVector q{0.0, 0.0};
};

/// Closest approach of the arm to one obstacle along the motion (surface to surface, metres;
/// negative = penetration). `link` is kUpperArm or kForearm.
struct Approach {
  bool valid = false;
  int obstacle = -1;
  unsigned link = kForearm;
  double distance = 0.0;
  double t = 0.0;            ///< time on the motion timeline (s)
  JointVector q{0.0, 0.0};
  Point2 on_link{0.0, 0.0};  ///< closest point of the link's centre segment
  Point2 on_obstacle{0.0, 0.0};  ///< closest point of the obstacle's boundary
};

/// An obstacle the tool passes over: while the motion time is in [t_begin, t_end] the tool may
/// be over obstacle `obstacle`, whose top is at `height` (metres).
struct HeightBand {
  double t_begin = 0.0;
  double t_end = 0.0;
  double height = 0.0;
  std::size_t obstacle = 0;
};


/// What the side view draws (present for a run with a Z axis): the tool's lowest point over
/// time, the obstacles under the route, the stroke and the links' underside (metres, seconds).
struct SideView {
  bool present = false;
  double arm_bottom_z = 0.0;
  double z_min = 0.0, z_max = 0.0;
  double tool_radius = 0.0;
  double peak = 0.0;
  double xy_start = 0.0, xy_end = 0.0;  ///< when the XY motion starts and ends
  double duration = 0.0;
  std::vector<std::pair<double, double>> z;  ///< (t, z) of the trajectory samples
  /// Parallel to z: the tip's path length in the plane from the start to each sample (m).
  std::vector<double> path_m;
  std::vector<HeightBand> bands;             ///< in motion time
  /// The tip's path length at time t (m), interpolated between the samples.
  double pathAt(double t) const;
};

struct PlotData {
  std::string name;
  Status status = Status::kNotConfigured;
  std::string status_key;
  std::string message;
  bool path_found = false;

  Robot robot;
  double clearance = 0.0;  ///< scenario clearance (metres)
  CellMode mode = CellMode::kConservative;
  bool has_grid = false;   ///< false when the run failed before the grid existed
  GridGeometry grid;
  /// What the planner was given (plannerShapes of the scenario): the obstacles in file order
  /// (K1, K2, ...), then the keep-in fence when there is one (labelled "fence").
  std::vector<Shape> obstacles;
  /// Obstacles no taller than this pass under the links (the third axis's arm_bottom_z; -inf
  /// for a planar run): they block no cells and have no closest approach to the links.
  double link_underside_z = -std::numeric_limits<double>::infinity();
  /// Parallel to obstacles: "circle", "polygon", "box" or "keep_in" (how the file wrote it).
  std::vector<std::string> obstacle_kinds;

  /// The planner's C-space (from the report): per-column runs of blocked cells, ascending
  /// column then row; the sum of their cells is blocked_cells.
  std::size_t blocked_cells = 0;
  std::vector<CellRun> blocked_runs;
  /// Which obstacle and link blocks what (recomputed with ObstacleMap::columnRuns). Empty and
  /// attribution_complete == false when skipped for size (see kMaxAttributionWork).
  std::vector<ObstacleCells> attribution;
  bool attribution_complete = false;

  JointVector start{0.0, 0.0};
  JointVector goal{0.0, 0.0};
  bool has_goal = false;
  CellId start_cell = 0;
  CellId goal_cell = 0;

  std::vector<JointVector> path;  ///< grid path waypoints: start, cell centres, goal
  std::vector<CellId> path_cells;
  double path_cost = 0.0;
  double path_length = 0.0;       ///< rad
  std::size_t expanded = 0;
  std::size_t reachable_cells = 0;
  std::vector<JointVector> smoothed;  ///< the report's shortened polyline (empty without a path)

  /// The motion the figures follow: the timed trajectory when the report has one, otherwise
  /// the smoothed (or grid) path at uniform time per waypoint.
  std::vector<TimedPose> timeline;
  bool timeline_is_trajectory = false;
  double duration = 0.0;  ///< s

  /// Closest approach to each obstacle along the timeline (sampled every <= 0.25 deg of joint
  /// motion), and the overall minimum. When the report states a minimum clearance it is kept in
  /// report_min_clearance for the numbers table.
  std::vector<Approach> approaches;
  Approach tightest;
  bool has_report_clearance = false;
  double report_min_clearance = 0.0;  ///< metres, the runner's exact minimum along the trajectory
  int report_clearance_obstacle = -1;
  unsigned report_clearance_link = kForearm;
  double report_clearance_t = 0.0;
  JointVector report_clearance_q{0.0, 0.0};

  /// Configurations where the elbow changes hand (q2 crosses 0): the report's when it has a
  /// trajectory, otherwise found on the timeline.
  std::vector<TimedPose> elbow_flips;

  SideView side;  ///< the third axis (side.present false for a planar run)

  /// Rows of the numbers table in index.html (label, value), in order.
  std::vector<std::pair<std::string, std::string>> numbers;
};

/// Upper bound on obstacles x columns for the link attribution (about 0.1 s of work per
/// million); above it the C-space figure shows the planner's blocked cells in one colour.
constexpr std::size_t kMaxAttributionWork = 20000000;

/// "K1", "K2", ... for the obstacles, "fence" for the keep-in fence.
std::string obstacleLabel(const PlotData& d, std::size_t k);

/// One line on obstacle k: "circle (0.35, 0.4) r 0.08", "polygon, 5 vertices",
/// "box 0.12 x 0.6 at (0.47, -0.05), yaw 0 deg" (metres), "keep-in fence, 4 vertices"; an
/// obstacle with a height adds ", height 30 mm".
std::string obstacleDescription(const PlotData& d, std::size_t k);

/// Is obstacle k the keep-in fence?
inline bool isFence(const PlotData& d, std::size_t k) { return k < d.obstacles.size() && d.obstacles[k].keepIn(); }

/// Fills PlotData from a run. Never fails: missing parts are left empty.
PlotData plotDataFrom(const RunReport& report);

/// Joints at time t on the timeline (linear in joint space between its points).
JointVector poseAt(const PlotData& d, double t);

/// Samples of the timeline with at most max_step_rad of joint motion between neighbours
/// (joint-linear interpolation, the motion the planner certified), capped at max_points.
std::vector<TimedPose> denseTimeline(const PlotData& d, double max_step_rad, std::size_t max_points);

}  // namespace plot
}  // namespace scara_planner
