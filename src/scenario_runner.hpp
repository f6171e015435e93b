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

#include "scara_planner/astar.hpp"  // StopPredicate
#include "scara_planner/clearance.hpp"  // MapCollisionChecker
#include "scara_planner/jerk.hpp"
#include "scara_planner/shortcut.hpp"
#include "scara_planner/third_axis.hpp"
#include "scara_planner/trajectory.hpp"
#include "scenario.hpp"

namespace scara_planner {

struct RunOptions {
  CellMode cell_mode = CellMode::kConservative;
  bool corner_cutting = true;
  SearchAlgorithm search = SearchAlgorithm::kAuto;
};

/// Why `algorithm` cannot run with these options, or "" when it can. Jump point search jumps
/// over cells without vetting each move, so it needs conservative cells and corner cutting
/// (both cost models satisfy its move-cost rule). Shared by scara_plan, the runner and the node.
inline std::string searchConflict(SearchAlgorithm algorithm, CellMode mode, bool corner_cutting) {
  if (algorithm != SearchAlgorithm::kJumpPoint || (mode == CellMode::kConservative && corner_cutting)) return "";
  return "jump_point needs conservative cells and corner cutting (it jumps over cells without checking each move)";
}

/// Parses "auto", "astar" or "jump_point"; false for anything else.
inline bool parseSearchAlgorithm(const std::string& s, SearchAlgorithm* out) {
  for (SearchAlgorithm a : {SearchAlgorithm::kAuto, SearchAlgorithm::kAStar, SearchAlgorithm::kJumpPoint}) {
    if (s == toString(a)) {
      *out = a;
      return true;
    }
  }
  return false;
}

struct PhaseTimes {
  double cspace_us = 0.0;  ///< configure + obstacle rasterisation
  double search_us = 0.0;  ///< A* (summed over the elbow solutions tried)
  double path_us = 0.0;    ///< cell sequence -> joint waypoints
  double shorten_us = 0.0;       ///< shortenPath of the chosen path
  double blend_us = 0.0;         ///< blendPath of the chosen path
  double parameterize_us = 0.0;  ///< timeParameterize of the chosen path
  double total_us = 0.0;   ///< everything above, end to end (sampling and reporting excluded)
};

/// One inverse-kinematics solution of a Cartesian goal and what became of it.
struct GoalCandidate {
  Elbow elbow = Elbow::kRight;
  JointVector q{0.0, 0.0};     ///< radians
  Status status = Status::kOk;  ///< kGoalOutOfLimits, kGoalInCollision, planning status, or kOk
  double duration_s = 0.0;     ///< when planned
};

// ---- Shared by scara_plan (runScenario) and the ROS node (src/ros/planner_ros.cpp) ----------

/// The trajectory-layer options scara_plan and the ROS node use (shared with tests and benchmarks).
inline ShortcutOptions defaultShortcutOptions() { return ShortcutOptions{}; }
inline BlendOptions defaultBlendOptions() { return BlendOptions{}; }
inline TimingOptions defaultTimingOptions() { return TimingOptions{}; }

/// A collision checker that answers "not free" to every motion once `stop` fires, and remembers
/// that it did. shortenPath and blendPath only ever drop a shortcut or a blend on a "not free"
/// answer, so after a stop they finish within their remaining (then trivial) checks; the caller
/// discards their result when stopped() is set. The stop is polled before each motion check.
template <typename Checker>
class StoppableChecker {
 public:
  StoppableChecker(const Checker& checker, const StopPredicate& stop) : checker_(&checker), stop_(stop) {}
  const Robot& robot() const { return checker_->robot(); }
  double clearance() const { return checker_->clearance(); }
  bool segmentFree(const JointVector& a, const JointVector& b, double extra = 0.0, double tol = 1e-10) const {
    if (stopped_ || (stop_() && (stopped_ = true))) return false;
    return checker_->segmentFree(a, b, extra, tol);
  }
  double clearanceAt(const ArmPose& pose, ObstacleId* id, int* link) const { return checker_->clearanceAt(pose, id, link); }
  bool stopped() const { return stopped_; }

 private:
  const Checker* checker_;
  StopPredicate stop_;
  mutable bool stopped_ = false;
};

/// The trajectory layer on one grid path: shortenPath -> blendPath -> timeParameterize.
struct SmoothedPath {
  Status status = Status::kNotConfigured;
  std::string failed_stage;  ///< "", "shortening", "blending" or "time parameterisation"; the
                             ///< stage a stop ended (status kStopped)
  Buffer<JointVector, 0> smoothed;
  ShortcutStats shortcut_stats;
  BlendStats blend_stats;
  Trajectory<> trajectory;
  double shorten_us = 0.0, blend_us = 0.0, parameterize_us = 0.0;  ///< wall-clock time of each step
};

/// Runs the trajectory layer on `waypoints` (a collision-free grid path) against `map`, with the
/// options above. On success out->trajectory starts and ends at rest on the exact first and
/// last waypoint. `stop` (polled before every motion check of shortening and blending, and
/// before each stage) ends the run with kStopped and the stage it stopped in.
template <typename Map, typename Waypoints>
void smoothPath(const Map& map, const Waypoints& waypoints, const JointLimits& limits, SmoothedPath* out,
                const StopPredicate& stop = StopPredicate{}) {
  using Clock = std::chrono::steady_clock;
  auto us = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::micro>(b - a).count();
  };
  const MapCollisionChecker<Map> map_checker(map);
  const StoppableChecker<MapCollisionChecker<Map>> checker(map_checker, stop);
  auto stopped = [&](const char* stage) {
    if (!checker.stopped() && !stop()) return false;
    out->status = Status::kStopped;
    out->failed_stage = stage;
    return true;
  };
  const auto t0 = Clock::now();
  if (stopped("shortening")) return;
  Status s = shortenPath(checker, waypoints, defaultShortcutOptions(), &out->smoothed, &out->shortcut_stats);
  const auto t1 = Clock::now();
  out->shorten_us = us(t0, t1);
  if (checker.stopped()) {
    stopped("shortening");
    return;
  }
  if (s != Status::kOk) {
    out->status = s;
    out->failed_stage = "shortening";
    return;
  }
  BlendedPath<> blended;
  if (stopped("blending")) return;
  s = blendPath(checker, out->smoothed, defaultBlendOptions(), &blended, &out->blend_stats);
  const auto t2 = Clock::now();
  out->blend_us = us(t1, t2);
  if (checker.stopped()) {
    stopped("blending");
    return;
  }
  if (s != Status::kOk) {
    out->status = s;
    out->failed_stage = "blending";
    return;
  }
  if (stopped("time parameterisation")) return;
  s = timeParameterize(blended, limits, defaultTimingOptions(), &out->trajectory);
  out->parameterize_us = us(t2, Clock::now());
  if (s != Status::kOk) {
    out->status = s;
    out->failed_stage = "time parameterisation";
    return;
  }
  out->failed_stage.clear();
  out->status = Status::kOk;
}

/// The joint goals of a Cartesian goal: every IK solution with its status, and the ones to plan
/// (within limits, collision-free, of the wanted elbow; with elbow auto, or when the goal has a
/// single solution, every valid one). The caller plans each of `to_plan` and keeps the fastest
/// trajectory (strictly faster replaces, so ties keep the first).
struct CartesianGoalChoice {
  Status status = Status::kOk;  ///< kOk, kInvalidArgument, kGoalUnreachable or kGoalNoValidSolution
  std::string qualifier;        ///< " with elbow left|right" when a failure concerns one elbow only
  std::string detail;           ///< why, for failures (message = toString(status) + qualifier + ": " + detail)
  std::vector<GoalCandidate> candidates;
  std::vector<std::size_t> to_plan;  ///< indices into candidates
};

/// `goal_name` names the goal in the detail text ("goal_xy" in scenarios, "goal_position" in ROS).
template <typename Map>
CartesianGoalChoice chooseCartesianGoals(const Robot& robot, const Map& map, const Point2& xy, ElbowPreference elbow,
                                         const std::string& goal_name) {
  auto degPair = [](const JointVector& q) {
    std::ostringstream s;
    s.precision(6);
    s << "(" << radToDeg(q.x()) << ", " << radToDeg(q.y()) << ") deg";
    return s.str();
  };
  auto metres = [](double v) {
    std::ostringstream s;
    s.precision(6);
    s << v << " m";
    return s.str();
  };
  CartesianGoalChoice out;
  const IkResult ik = inverseKinematics(robot, xy);
  if (ik.status != Status::kOk || ik.count == 0) {
    const double l1 = robot.link_length[0], l2 = robot.link_length[1];
    out.status = ik.status == Status::kInvalidArgument ? Status::kInvalidArgument : Status::kGoalUnreachable;
    std::ostringstream m;
    m << goal_name << " (" << xy.x() << ", " << xy.y() << ") is " << metres(xy.norm())
      << " from the base, outside the reach annulus [" << metres(std::fabs(l1 - l2)) << ", " << metres(l1 + l2)
      << "]";
    out.detail = m.str();
    return out;
  }
  const bool any_elbow = elbow == ElbowPreference::kAuto || ik.count == 1;
  const Elbow wanted = elbow == ElbowPreference::kLeft ? Elbow::kLeft : Elbow::kRight;
  std::ostringstream why;
  bool other_valid = false;
  for (int i = 0; i < ik.count; ++i) {
    GoalCandidate c;
    c.elbow = ik.solutions[i].elbow;
    c.q = ik.solutions[i].q;
    if (!ik.solutions[i].within_limits) c.status = Status::kGoalOutOfLimits;
    else if (!map.configurationFree(c.q)) c.status = Status::kGoalInCollision;
    const bool wanted_elbow = any_elbow || c.elbow == wanted;
    if (c.status == Status::kOk && wanted_elbow) out.to_plan.push_back(out.candidates.size());
    else if (c.status == Status::kOk) other_valid = true;
    why << (i == 0 ? "" : "; ") << toString(c.elbow) << " solution " << degPair(c.q)
        << (c.status == Status::kGoalOutOfLimits ? " is outside the joint limits"
            : c.status == Status::kGoalInCollision ? " collides"
            : wanted_elbow ? " is valid" : " is valid but not the requested elbow");
    out.candidates.push_back(c);
  }
  if (out.to_plan.empty()) {
    out.status = Status::kGoalNoValidSolution;
    if (!any_elbow) out.qualifier = std::string(" with elbow ") + toString(wanted);
    out.detail = why.str() + (other_valid ? " (use elbow: auto)" : "");
  }
  return out;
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
