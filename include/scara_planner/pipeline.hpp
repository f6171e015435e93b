// The planning pipeline every front end runs (scara_plan, the ROS node, the benchmarks): the
// trajectory layer on a grid path (shortenPath -> blendPath -> timeParameterize) with a stop
// predicate polled before every motion check, the choice of joint goals for a Cartesian goal,
// and the search/cell-mode rule. No clocks: a caller that times the steps passes a StepClock.
// Host code (std::string, std::vector); not part of the umbrella header.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "scara_planner/clearance.hpp"
#include "scara_planner/kinematics.hpp"
#include "scara_planner/shortcut.hpp"
#include "scara_planner/trajectory.hpp"

namespace scara_planner {

/// Why `algorithm` cannot run with these options, or "" when it can. Jump point search jumps
/// over cells without vetting each move, so it needs conservative cells and corner cutting
/// (both cost models satisfy its move-cost rule).
inline const char* searchConflict(SearchAlgorithm algorithm, CellMode mode, bool corner_cutting) {
  if (algorithm != SearchAlgorithm::kJumpPoint || (mode == CellMode::kConservative && corner_cutting)) return "";
  return "jump_point needs conservative cells and corner cutting (it jumps over cells without checking each move)";
}

/// The trajectory-layer options the front ends use (shared with tests and benchmarks).
inline ShortcutOptions defaultShortcutOptions() { return ShortcutOptions{}; }
/// As defaultShortcutOptions().
inline BlendOptions defaultBlendOptions() { return BlendOptions{}; }
/// As defaultShortcutOptions().
inline TimingOptions defaultTimingOptions() { return TimingOptions{}; }

/// A caller's clock for timing the steps: microseconds from any origin (nullptr: no timing).
struct StepClock {
  double (*now_us)(void* ctx) = nullptr;  ///< called with ctx
  void* ctx = nullptr;                    ///< the caller's state
  /// Microseconds now, or 0 without a clock.
  double operator()() const { return now_us ? now_us(ctx) : 0.0; }
};

/// A collision checker that answers "not free" to every motion once `stop` fires, and remembers
/// that it did. shortenPath and blendPath only ever drop a shortcut or a blend on a "not free"
/// answer, so after a stop they finish within their remaining (then trivial) checks; the caller
/// discards their result when stopped() is set. The stop is polled before each motion check.
template <typename Checker>
class StoppableChecker {
 public:
  /// A view of `checker` (which must outlive it) that stops when `stop` fires.
  StoppableChecker(const Checker& checker, const StopPredicate& stop) : checker_(&checker), stop_(stop) {}
  const Robot& robot() const { return checker_->robot(); }        ///< the checker's robot
  double clearance() const { return checker_->clearance(); }      ///< the checker's clearance, metres
  /// The checker's answer, or false once the stop has fired (polled first).
  bool segmentFree(const JointVector& a, const JointVector& b, double extra = 0.0, double tol = 1e-10) const {
    if (stopped_ || (stop_() && (stopped_ = true))) return false;
    return checker_->segmentFree(a, b, extra, tol);
  }
  /// The checker's clearance at a pose (never stopped).
  double clearanceAt(const ArmPose& pose, ObstacleId* id, int* link) const { return checker_->clearanceAt(pose, id, link); }
  bool stopped() const { return stopped_; }  ///< has a motion check been refused by the stop?

 private:
  const Checker* checker_;
  StopPredicate stop_;
  mutable bool stopped_ = false;
};

/// The trajectory layer on one grid path: shortenPath -> blendPath -> timeParameterize.
struct SmoothedPath {
  Status status = Status::kNotConfigured;  ///< kOk, or the failing stage's status
  std::string failed_stage;  ///< "", "shortening", "blending" or "time parameterisation"; the
                             ///< stage a stop ended (status kStopped)
  Buffer<JointVector, 0> smoothed;  ///< the shortened polyline, radians
  ShortcutStats shortcut_stats;     ///< what shortenPath did
  BlendStats blend_stats;           ///< what blendPath did
  Trajectory<> trajectory;          ///< the timed trajectory (status kOk)
  double shorten_us = 0.0;          ///< microseconds of shortenPath by the caller's StepClock (0 without)
  double blend_us = 0.0;            ///< microseconds of blendPath, likewise
  double parameterize_us = 0.0;     ///< microseconds of timeParameterize, likewise
};

/// Runs the trajectory layer on `waypoints` (a collision-free grid path) against `map`, with the
/// options above. On success out->trajectory starts and ends at rest on the exact first and
/// last waypoint. `stop` (polled before every motion check of shortening and blending, and
/// before each stage) ends the run with kStopped and the stage it stopped in.
template <typename Map, typename Waypoints>
void smoothPath(const Map& map, const Waypoints& waypoints, const JointLimits& limits, SmoothedPath* out,
                const StopPredicate& stop = StopPredicate{}, const StepClock& clock = StepClock{}) {
  const MapCollisionChecker<Map> map_checker(map);
  const StoppableChecker<MapCollisionChecker<Map>> checker(map_checker, stop);
  auto stopped = [&](const char* stage) {
    if (!checker.stopped() && !stop()) return false;
    out->status = Status::kStopped;
    out->failed_stage = stage;
    return true;
  };
  const double t0 = clock();
  if (stopped("shortening")) return;
  Status s = shortenPath(checker, waypoints, defaultShortcutOptions(), &out->smoothed, &out->shortcut_stats);
  const double t1 = clock();
  out->shorten_us = t1 - t0;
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
  const double t2 = clock();
  out->blend_us = t2 - t1;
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
  out->parameterize_us = clock() - t2;
  if (s != Status::kOk) {
    out->status = s;
    out->failed_stage = "time parameterisation";
    return;
  }
  out->failed_stage.clear();
  out->status = Status::kOk;
}

/// One inverse-kinematics solution of a Cartesian goal and what became of it.
struct GoalCandidate {
  Elbow elbow = Elbow::kRight;  ///< which of the two solutions
  JointVector q{0.0, 0.0};     ///< radians
  Status status = Status::kOk;  ///< kGoalOutOfLimits, kGoalInCollision, planning status, or kOk
  double duration_s = 0.0;     ///< when planned
};

/// The joint goals of a Cartesian goal: every IK solution with its status, and the ones to plan
/// (within limits, collision-free, of the wanted elbow; with Elbow::kAuto, or when the goal
/// has a single solution, every valid one). The caller plans each of `to_plan` and keeps the
/// fastest trajectory (strictly faster replaces, so ties keep the first).
struct CartesianGoalChoice {
  Status status = Status::kOk;  ///< kOk, kInvalidArgument, kGoalUnreachable or kGoalNoValidSolution
  std::string qualifier;        ///< " with elbow left|right" when a failure concerns one elbow only
  std::string detail;           ///< why, for failures (message = toString(status) + qualifier + ": " + detail)
  std::vector<GoalCandidate> candidates;  ///< every IK solution, in IK order
  std::vector<std::size_t> to_plan;  ///< indices into candidates
};

/// `goal_name` names the goal in the detail text ("goal_xy" in scenarios, "goal_position" in
/// ROS); `elbow` is the wanted elbow, Elbow::kAuto for either.
template <typename Map>
CartesianGoalChoice chooseCartesianGoals(const Robot& robot, const Map& map, const Point2& xy, Elbow elbow,
                                         const std::string& goal_name) {
  // Numbers as a stream prints them by default (6 significant digits).
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return std::string(b);
  };
  auto degPair = [&](const JointVector& q) { return "(" + num(radToDeg(q.x())) + ", " + num(radToDeg(q.y())) + ") deg"; };
  auto metres = [&](double v) { return num(v) + " m"; };
  CartesianGoalChoice out;
  const IkResult ik = inverseKinematics(robot, xy);
  if (ik.status != Status::kOk || ik.count == 0) {
    const double l1 = robot.link_length[0], l2 = robot.link_length[1];
    out.status = ik.status == Status::kInvalidArgument ? Status::kInvalidArgument : Status::kGoalUnreachable;
    out.detail = goal_name + " (" + num(xy.x()) + ", " + num(xy.y()) + ") is " + metres(xy.norm()) +
                 " from the base, outside the reach annulus [" + metres(std::fabs(l1 - l2)) + ", " +
                 metres(l1 + l2) + "]";
    return out;
  }
  const bool any_elbow = elbow == Elbow::kAuto || ik.count == 1;
  const Elbow wanted = elbow == Elbow::kLeft ? Elbow::kLeft : Elbow::kRight;
  std::string why;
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
    why += std::string(i == 0 ? "" : "; ") + toString(c.elbow) + " solution " + degPair(c.q) +
           (c.status == Status::kGoalOutOfLimits ? " is outside the joint limits"
            : c.status == Status::kGoalInCollision ? " collides"
            : wanted_elbow ? " is valid" : " is valid but not the requested elbow");
    out.candidates.push_back(c);
  }
  if (out.to_plan.empty()) {
    out.status = Status::kGoalNoValidSolution;
    if (!any_elbow) out.qualifier = std::string(" with elbow ") + toString(wanted);
    out.detail = why + (other_valid ? " (use elbow: auto)" : "");
  }
  return out;
}

}  // namespace scara_planner
