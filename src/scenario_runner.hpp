// Runs one scenario through the core (C-space, search, path, shortening, blending, timing)
// and keeps everything a report, a picture or a benchmark needs, with the wall-clock time of
// each phase. A scenario with a third axis (robot.z_stroke) or jerk limits runs through
// planThirdAxis instead (jerk-limited timing, Z schedule). The clocks live here, outside the core.
#pragma once

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "scara_planner/jerk.hpp"
#include "scara_planner/pipeline.hpp"  // smoothPath, chooseCartesianGoals, searchConflict: shared with the node
#include "scara_planner/third_axis.hpp"
#include "scenario.hpp"

namespace scara_planner {

struct RunOptions {
  CellMode cell_mode = CellMode::kConservative;
  bool corner_cutting = true;
  SearchAlgorithm search = SearchAlgorithm::kAuto;
};

struct PhaseTimes {
  double cspace_us = 0.0;  ///< configure + obstacle rasterisation
  double search_us = 0.0;  ///< A* (summed over the elbow solutions tried)
  double path_us = 0.0;    ///< cell sequence -> joint waypoints
  double shorten_us = 0.0;       ///< shortenPath of the chosen path
  double blend_us = 0.0;         ///< blendPath of the chosen path
  double parameterize_us = 0.0;  ///< timeParameterize of the chosen path
  double total_us = 0.0;   ///< everything above, end to end (sampling and reporting excluded)
};

/// The steady clock in microseconds, as a StepClock for smoothPath (the clocks live out here,
/// not in the core).
inline StepClock steadyClock() {
  StepClock c;
  c.now_us = [](void*) {
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
  return c;
}

/// A run through planThirdAxis: a scenario with robot.z_stroke, or jerk limits without one (then
/// a planar axis: no stroke, every obstacle full height, links only; `has_z` false).
struct ThirdAxisRun {
  bool has_z = false;           ///< the scenario has a Z axis (z fields in the output)
  ThirdAxis axis;               ///< the planar run's: arm_bottom_z 0, stroke [0, 0], no tool
  double start_z = 0.0, goal_z = 0.0;  ///< metres
  JerkLimits jerk_limits;       ///< radians based
  bool default_jerk = true;     ///< no limits.max_jerk_deg_s3: JerkLimits{} (velocity and
                                ///< acceleration still from the scenario's limits when given)
  AxisLimits z_limits = defaultZLimits();  ///< m/s, m/s^2, m/s^3
  bool default_z_limits = true;  ///< no limits.z_max_* key
  ThirdAxisResult result;       ///< the chosen goal's (levels, path, intervals, motion)
  std::vector<AxisState> samples;  ///< every sample_period_s of result.motion, the last at its end
  // The lower bounds are the core's: result.bounds (timeBounds on the chosen shortened route).
};

struct RunReport {
  Scenario scenario;
  RunOptions options;
  Status status = Status::kNotConfigured;
  std::string message;          ///< one sentence, with the details the status alone lacks
  GridGeometry grid;
  JointVector goal{0.0, 0.0};   ///< the joint goal planned to (radians)
  PathResult<> path;            ///< the grid path
  std::size_t blocked_cells = 0;
  std::vector<CellId> blocked_cell_ids;  ///< ascending
  PhaseTimes times;

  // Cartesian goal (goal_xy): every IK solution considered, the one taken, and the tip error.
  std::vector<GoalCandidate> goal_candidates;
  std::optional<Elbow> goal_elbow;  ///< the elbow of the goal planned to
  double tip_error_m = 0.0;         ///< |FK(goal) - goal_xy|

  // Trajectory layer (present when status is kOk).
  JointLimits limits;               ///< the limits used (radians based)
  bool default_limits = true;       ///< no `limits` key: the documented defaults
  Buffer<JointVector, 0> smoothed_path;  ///< shortened polyline, radians
  ShortcutStats shortcut_stats;
  BlendStats blend_stats;
  Trajectory<> trajectory;
  Buffer<TrajectoryState, 0> samples;    ///< every sample_period_s, last one at the goal
  ClearanceResult clearance;        ///< actual minimum clearance along trajectory.path()
  double clearance_time_s = 0.0;    ///< when it occurs
  std::vector<ElbowFlip> elbow_flips;

  /// Present for a run through planThirdAxis; then `trajectory` is empty, `samples` are the
  /// joints of third_axis->samples, `smoothed_path` is the shortened route and the clearance
  /// and elbow flips are those of the jerk-limited motion.
  std::optional<ThirdAxisRun> third_axis;
};

/// Seconds of the run's motion: the trajectory's, or the third-axis motion's.
inline double motionDuration(const RunReport& r) {
  return r.third_axis ? r.third_axis->result.motion.duration() : r.trajectory.duration();
}

/// Plans the scenario: grid path, shortened path, blended path, timed trajectory and samples.
/// Never throws on bad scenario values: they come back as statuses. With robot.z_stroke or
/// limits.max_jerk_deg_s3 the run goes through planThirdAxis (see ThirdAxisRun).
RunReport runScenario(const Scenario& scenario, const RunOptions& options);

/// Most trajectory samples a run produces; more is kCapacityExceeded (raise sample_period_s).
constexpr std::size_t kMaxSamples = 2000000;

/// 0 when a path was found, 2 for invalid input (parameters, limits), 1 otherwise.
int exitCodeOf(Status status);

}  // namespace scara_planner
