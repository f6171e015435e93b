// The third axis: obstacle heights, the tool and the Z motion.
//
// Model. The links' underside is at ThirdAxis::arm_bottom_z; an obstacle taller than that
// blocks the links (the obstacle map's CSpaceOptions::link_underside_z). The tool is a
// vertical cylinder of radius tool_radius on the tip axis, from its lowest point z (the Z
// joint, within [z_min, z_max]) up to the arm; an obstacle blocks the tool at height z when it
// is taller than z and the tool's disc meets its interior (plus the clearance; touching is
// free).
//
// Planning (planThirdAxis). For each candidate level l (the lower of start_z and goal_z, and
// every obstacle height above it up to z_max) the XY route is planned with the tool kept off
// every obstacle taller than l (a BlockingOverlay on the planner, conservative per cell), then
// shortened and timed jerk-limited (ViaTrajectory). Where the timed route puts the tool over
// lower obstacles (toolIntervals: conservative time intervals, certified along the whole
// motion by a bound on the tip's speed), the Z axis rises, with a jerk-limited S-curve, just
// high enough and just in time, holds, and descends once the last interval is left; XY waits
// at the start only if Z cannot rise in time. The level with the least total time wins.
// No exceptions, no clocks; growable storage.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "scara_planner/clearance.hpp"
#include "scara_planner/jerk.hpp"
#include "scara_planner/planner.hpp"
#include "scara_planner/shape.hpp"
#include "scara_planner/shortcut.hpp"
#include "scara_planner/trajectory.hpp"

namespace scara_planner {

/// The Z axis and the tool (metres).
struct ThirdAxis {
  double arm_bottom_z = 0.25;  ///< underside of both links above the base plane
  double z_min = 0.0;          ///< lowest position of the tool's lowest point
  double z_max = 0.2;          ///< highest position of the tool's lowest point (<= arm_bottom_z)
  double tool_radius = 0.0;    ///< radius of the tool cylinder on the tip axis (>= 0)
};

/// Z-axis limits of the reference arm class: 1 m/s, 10 m/s^2, 200 m/s^3.
inline AxisLimits defaultZLimits() { return AxisLimits{1.0, 10.0, 200.0}; }

/// What is wrong with a third-axis set-up (ThirdAxisError::kNone when nothing).
enum class ThirdAxisError : std::uint8_t {
  kNone,
  kArmBottom,    ///< arm_bottom_z not finite or negative
  kStroke,       ///< z_min / z_max not finite, z_min > z_max or z_min < 0
  kStrokeAboveArm,  ///< z_max above arm_bottom_z (the tool would lift into the links)
  kToolRadius,   ///< tool_radius not finite or negative
  kStartZ,       ///< start_z not finite or outside [z_min, z_max]
  kGoalZ,        ///< goal_z not finite or outside [z_min, z_max]
  kZLimits,      ///< a Z limit not finite or not positive
};

/// The scenario key an error concerns ("robot.z_stroke", "start_z", ...).
constexpr const char* keyOf(ThirdAxisError e) {
  switch (e) {
    case ThirdAxisError::kNone: return "";
    case ThirdAxisError::kArmBottom: return "robot.arm_bottom_z";
    case ThirdAxisError::kStroke: return "robot.z_stroke";
    case ThirdAxisError::kStrokeAboveArm: return "robot.z_stroke";
    case ThirdAxisError::kToolRadius: return "robot.tool_radius";
    case ThirdAxisError::kStartZ: return "start_z";
    case ThirdAxisError::kGoalZ: return "goal_z";
    case ThirdAxisError::kZLimits: return "limits.z_max_*";
  }
  return "";
}

/// One sentence on the error.
constexpr const char* toString(ThirdAxisError e) {
  switch (e) {
    case ThirdAxisError::kNone: return "ok";
    case ThirdAxisError::kArmBottom: return "must be a finite height >= 0";
    case ThirdAxisError::kStroke: return "must be [z_min, z_max] with 0 <= z_min <= z_max, finite";
    case ThirdAxisError::kStrokeAboveArm: return "z_max must not exceed robot.arm_bottom_z (the tool stays below the links)";
    case ThirdAxisError::kToolRadius: return "must be a finite radius >= 0";
    case ThirdAxisError::kStartZ: return "must lie within robot.z_stroke";
    case ThirdAxisError::kGoalZ: return "must lie within robot.z_stroke";
    case ThirdAxisError::kZLimits: return "Z velocity, acceleration and jerk must be finite and > 0";
  }
  return "";
}

/// Checks the axis, the end heights and the Z limits, in the order of the enum.
inline ThirdAxisError validate(const ThirdAxis& a, double start_z, double goal_z, const AxisLimits& z_limits) {
  if (!isFinite(a.arm_bottom_z) || a.arm_bottom_z < 0.0) return ThirdAxisError::kArmBottom;
  if (!isFinite(a.z_min) || !isFinite(a.z_max) || a.z_min < 0.0 || a.z_min > a.z_max) return ThirdAxisError::kStroke;
  if (a.z_max > a.arm_bottom_z) return ThirdAxisError::kStrokeAboveArm;
  if (!isFinite(a.tool_radius) || a.tool_radius < 0.0) return ThirdAxisError::kToolRadius;
  if (!isFinite(start_z) || start_z < a.z_min || start_z > a.z_max) return ThirdAxisError::kStartZ;
  if (!isFinite(goal_z) || goal_z < a.z_min || goal_z > a.z_max) return ThirdAxisError::kGoalZ;
  if (validate(z_limits) != Status::kOk) return ThirdAxisError::kZLimits;
  return ThirdAxisError::kNone;
}

/// Signed distance (metres) from the tool's disc (radius r around `tip`) to the shape's
/// forbidden region, less `clearance`: negative when the disc meets the region's interior.
template <std::size_t V>
double toolMargin(const BasicShape<V>& s, const Point2& tip, double r, double clearance) {
  if (V == 0 || s.kind == ShapeKind::kCircle) {
    return (tip - Point2(s.circle.x, s.circle.y)).norm() - s.circle.radius - r - clearance;
  }
  if constexpr (V > 0) {
    return polygon::segmentSignedDistance(s.vertices.data(), s.vertex_count, s.keepIn(), tip, tip) - r - clearance;
  } else {
    return 0.0;
  }
}

/// Bound on the tip's displacement per radian of joint motion: |d tip / d q1| <= L1 + L2,
/// |d tip / d q2| = L2, so a motion dq moves the tip at most (L1 + L2) |dq1| + L2 |dq2|.
inline double tipDisplacementBound(const Robot& robot, const JointVector& dq) {
  return robot.reach() * std::fabs(dq.x()) + robot.link_length[1] * std::fabs(dq.y());
}

/// The tool against the shapes taller than a level: configuration, cell and motion tests, all
/// conservative, and the BlockingOverlay that hands them to Planner::plan. Holds pointers to
/// the robot, the grid and the shapes, which must outlive it.
template <std::size_t V = kMaxPolygonVertices>
class ToolModel {
 public:
  /// The tool of radius `tool_radius` (plus `clearance`) against those of `shapes` [0, n)
  /// whose height exceeds `level`.
  ToolModel(const Robot& robot, const GridGeometry* grid, const BasicShape<V>* shapes, std::size_t n,
            double tool_radius, double clearance, double level)
      : robot_(&robot), grid_(grid), shapes_(shapes), n_(n), r_(tool_radius), clearance_(clearance), level_(level) {}

  double level() const { return level_; }  ///< obstacles taller than this block the tool

  /// Least toolMargin over the blocking shapes at q (+inf without any); *id: the shape.
  double margin(const JointVector& q, std::size_t* id = nullptr) const {
    const Point2 tip = forwardKinematics(*robot_, q).tip;
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n_; ++i) {
      if (!(shapes_[i].height > level_)) continue;
      const double d = toolMargin(shapes_[i], tip, r_, clearance_);
      if (d < m) {
        m = d;
        if (id) *id = i;
      }
    }
    return m;
  }
  /// Does the tool collide at q?
  bool configurationBlocked(const JointVector& q) const { return margin(q) < 0.0; }

  /// Is any configuration of the closed cell possibly blocked? Subdivides the cell (up to 6
  /// levels) until each part is proven free by the tip-displacement bound, or holds a colliding
  /// centre, or is at the finest level (then blocked).
  bool cellBlocked(const Cell& c) const {
    const JointVector lo(grid_->edge(0, c.col), grid_->edge(1, c.row));
    return boxBlocked(lo, JointVector(grid_->step(0), grid_->step(1)), 0);
  }

  /// Certified: is the straight motion a -> b free for the tool with `extra` metres more
  /// clearance? Bisection with the tip-displacement bound; within `tol` of contact is not free.
  bool motionFree(const JointVector& a, const JointVector& b, double extra = 0.0, double tol = 1e-10) const {
    const double k = tipDisplacementBound(*robot_, b - a);  // tip metres per unit of lambda
    return spanFree(a, b, 0.0, 1.0, k, extra, tol, 0);
  }

  /// The overlay for PlanHooks::overlay (valid while this model lives).
  BlockingOverlay overlay() const {
    BlockingOverlay o;
    o.ctx = const_cast<ToolModel*>(this);
    o.cell_blocked = [](void* ctx, const Cell& c) { return static_cast<const ToolModel*>(ctx)->cellBlocked(c); };
    o.configuration_blocked = [](void* ctx, const JointVector& q) {
      return static_cast<const ToolModel*>(ctx)->configurationBlocked(q);
    };
    o.motion_blocked = [](void* ctx, const JointVector& a, const JointVector& b) {
      return !static_cast<const ToolModel*>(ctx)->motionFree(a, b);
    };
    return o;
  }

 private:
  bool boxBlocked(const JointVector& lo, const JointVector& size, int depth) const {
    const JointVector mid = lo + 0.5 * size;
    const double m = margin(mid);
    if (m < 0.0) return true;
    if (m > tipDisplacementBound(*robot_, 0.5 * size)) return false;
    if (depth >= 6) return true;
    const JointVector half = 0.5 * size;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        if (boxBlocked(lo + JointVector(i * half.x(), j * half.y()), half, depth + 1)) return true;
    return false;
  }
  bool spanFree(const JointVector& a, const JointVector& b, double l0, double l1, double k, double extra, double tol,
                int depth) const {
    const double lm = 0.5 * (l0 + l1);
    const double m = margin((1.0 - lm) * a + lm * b) - extra;
    if (!(m > tol)) return false;
    if (m - tol > k * 0.5 * (l1 - l0)) return true;
    if (depth >= 48) return false;
    return spanFree(a, b, l0, lm, k, extra, tol, depth + 1) && spanFree(a, b, lm, l1, k, extra, tol, depth + 1);
  }

  const Robot* robot_;
  const GridGeometry* grid_;
  const BasicShape<V>* shapes_;
  std::size_t n_;
  double r_, clearance_, level_;
};

/// A collision checker for the links (the map) and the tool (a ToolModel): what shortenPath and
/// timeViaPath check motions against when the tool counts.
template <typename Map, std::size_t V = kMaxPolygonVertices>
class ToolChecker {
 public:
  /// Views of `map` and `tool`, which must outlive the checker.
  ToolChecker(const Map& map, const ToolModel<V>& tool) : links_(map), tool_(&tool) {}
  const Robot& robot() const { return links_.robot(); }    ///< the map's robot
  double clearance() const { return links_.clearance(); }  ///< the map's clearance, metres
  /// Certified for the links and the tool (see MapCollisionChecker::segmentFree).
  bool segmentFree(const JointVector& a, const JointVector& b, double extra = 0.0, double tol = 1e-10) const {
    return links_.segmentFree(a, b, extra, tol) && tool_->motionFree(a, b, extra > 0.0 ? extra : 0.0, tol);
  }
  /// The links' actual clearance at a pose (MapCollisionChecker::clearanceAt).
  double clearanceAt(const ArmPose& pose, ObstacleId* id, int* link) const { return links_.clearanceAt(pose, id, link); }

 private:
  MapCollisionChecker<Map> links_;
  const ToolModel<V>* tool_;
};

/// A time interval during which the tool's disc may meet an obstacle: the tool must be at
/// least `height` high throughout.
struct HeightInterval {
  double t_begin = 0.0;  ///< seconds (of the XY trajectory)
  double t_end = 0.0;    ///< seconds
  double height = 0.0;   ///< metres: the obstacle's top
  std::size_t obstacle = 0;  ///< index of the shape
};

/// The intervals of the XY trajectory during which the tool's disc may meet each shape whose
/// height lies in (min_height, max_height]: a superset of the true set, certified along the
/// whole motion (the tip moves at most (L1 + L2) v1 + L2 v2 metres per second). Intervals are
/// refined to `resolution` seconds. Appends to *out, per shape in order of time.
template <std::size_t P, std::size_t V>
void toolIntervals(const ViaTrajectory<P>& xy, const Robot& robot, const BasicShape<V>* shapes, std::size_t n,
                   double tool_radius, double clearance, double min_height, double max_height,
                   std::vector<HeightInterval>* out, double resolution = 1e-5) {
  const JerkLimits& l = xy.limits();
  const double speed = robot.reach() * l.max_velocity[0] + robot.link_length[1] * l.max_velocity[1];
  const double T = xy.duration();
  for (std::size_t i = 0; i < n; ++i) {
    const BasicShape<V>& s = shapes[i];
    if (!(s.height > min_height) || s.height > max_height) continue;
    auto margin = [&](double t) { return toolMargin(s, forwardKinematics(robot, xy.evaluate(t).q).tip, tool_radius, clearance); };
    const std::size_t first = out->size();
    auto mark = [&](double a, double b) {
      if (out->size() > first && out->back().t_end >= a) {
        out->back().t_end = std::max(out->back().t_end, b);
        return;
      }
      out->push_back(HeightInterval{a, b, s.height, i});
    };
    // Depth-first in order of time, so marks arrive sorted.
    struct Span {
      double a, b;
    };
    std::vector<Span> stack;
    stack.push_back(Span{0.0, T});
    while (!stack.empty()) {
      const Span sp = stack.back();
      stack.pop_back();
      const double mid = 0.5 * (sp.a + sp.b), half = speed * 0.5 * (sp.b - sp.a);
      const double m = margin(mid);
      if (m > half) continue;
      if (m + half < 0.0 || sp.b - sp.a <= resolution) {
        mark(sp.a, sp.b);
        continue;
      }
      stack.push_back(Span{mid, sp.b});
      stack.push_back(Span{sp.a, mid});
    }
  }
}

/// The Z motion: from start_z up to `peak` (a rest-to-rest S-curve starting at rise_start),
/// held, and down to goal_z (starting at descend_start); peak equal to an end height means no
/// rise (or no descent).
struct ZMotion {
  double start_z = 0.0;        ///< metres, the tool's lowest point at the start
  double goal_z = 0.0;         ///< metres, at the goal
  double peak = 0.0;           ///< metres, the highest point (the hold)
  double rise_start = 0.0;     ///< seconds, when the rise starts
  double descend_start = 0.0;  ///< seconds, when the descent starts
  SCurve rise;                 ///< start_z -> peak, rest to rest
  SCurve descend;              ///< peak -> goal_z, rest to rest
  /// Seconds until Z is at rest at goal_z.
  double end() const { return std::max(rise_start + rise.duration(), descend_start + descend.duration()); }
  /// z and its derivatives at t (seconds).
  Derivatives evaluate(double t) const {
    const Derivatives r = rise.evaluate(t - rise_start), d = descend.evaluate(t - descend_start);
    Derivatives z;
    if (t >= end()) {  // at rest at the goal, exactly
      z.x = goal_z;
      return z;
    }
    z.x = start_z + r.x - d.x;
    z.v = r.v - d.v;
    z.a = r.a - d.a;
    z.j = r.j - d.j;
    return z;
  }
};

/// The timed motion of all three axes: XY starts at xy_start, Z per ZMotion.
template <std::size_t P = 0>
struct AxisMotion {
  ViaTrajectory<P> xy;    ///< q1, q2 (its own time starts at xy_start)
  double xy_start = 0.0;  ///< seconds XY waits at the start for Z
  ZMotion z;              ///< the Z axis (motion time)
  /// Seconds until every axis is at rest at the goal.
  double duration() const { return std::max(xy_start + xy.duration(), z.end()); }
};

/// State of the three axes at one instant.
struct AxisState {
  JerkState joints;  ///< q1, q2 (t is the motion's time)
  Derivatives z;     ///< z (m), m/s, m/s^2, m/s^3
};

/// State at t in [0, duration()].
template <std::size_t P>
AxisState evaluate(const AxisMotion<P>& m, double t) {
  AxisState s;
  s.joints = m.xy.evaluate(t - m.xy_start);
  s.joints.t = t;
  s.z = m.z.evaluate(t);
  return s;
}

/// Schedules Z for the XY trajectory and its intervals (heights above min(start_z, goal_z)):
/// peak = the highest of start_z, goal_z and the intervals' heights; the XY start is delayed
/// only as far as the rise needs to clear each interval's height by its begin; the descent
/// starts once every interval is left at its height; the rise starts as late as that allows.
/// By construction z(t) >= height over every interval (the rise and the descent are monotone).
inline Status scheduleZ(double xy_duration, const std::vector<HeightInterval>& iv, double start_z, double goal_z,
                        const AxisLimits& z_limits, double* xy_start, ZMotion* out) {
  ZMotion z;
  z.start_z = start_z;
  z.goal_z = goal_z;
  z.peak = std::max(start_z, goal_z);
  for (const HeightInterval& h : iv) z.peak = std::max(z.peak, h.height);
  Status s = SCurve::make(z.peak - start_z, z_limits, &z.rise);
  if (s == Status::kOk) s = SCurve::make(z.peak - goal_z, z_limits, &z.descend);
  if (s != Status::kOk) return s;
  const double inf = std::numeric_limits<double>::infinity();
  auto rise_time = [&](double h) { return h <= start_z ? 0.0 : z.rise.timeAt(h - start_z); };
  auto fall_time = [&](double h) { return h <= goal_z ? inf : z.descend.timeAt(z.peak - h); };
  double t0 = 0.0;
  for (const HeightInterval& h : iv) t0 = std::max(t0, rise_time(h.height) - h.t_begin);
  double d0 = z.rise.duration();
  for (const HeightInterval& h : iv) {
    const double f = fall_time(h.height);
    if (f < inf) d0 = std::max(d0, t0 + h.t_end - f);
  }
  double r0 = d0 - z.rise.duration();
  for (const HeightInterval& h : iv) r0 = std::min(r0, t0 + h.t_begin - rise_time(h.height));
  if (iv.empty()) r0 = 0.0;
  z.rise_start = std::max(0.0, r0);
  z.descend_start = d0;
  // With no descent d0 only orders the S-curves; with no interval Z may descend at once.
  if (iv.empty()) z.descend_start = z.rise.duration();
  (void)xy_duration;
  *xy_start = t0;
  *out = z;
  return Status::kOk;
}

/// Options of planThirdAxis.
struct ThirdAxisOptions {
  ShortcutOptions shortcut{};  ///< extra_clearance is replaced by each of room_candidates
  ViaOptions via{};            ///< the jerk-limited timing
  /// Metres of room (ShortcutOptions::extra_clearance) the shortened path keeps for the
  /// blends; each value is tried per level and the fastest motion kept. A little room lets
  /// the blends pass corners that wrap around obstacles at speed; none keeps the path taut.
  std::array<double, 2> room_candidates{3e-3, 1e-4};
  double interval_resolution = 1e-5;  ///< seconds, toolIntervals' refinement
};

/// Honest lower bounds to judge a jerk-limited motion by.
struct TimeBounds {
  /// The acceleration-limited layer (blendPath + timeParameterize, velocity and acceleration
  /// limits only) on the same shortened polyline: the time-optimal answer without jerk limits
  /// for that geometry (its corners are circular arcs, the jerk-limited blends differ).
  double accel_limited = 0.0;
  std::array<double, 2> joint_rest_to_rest{0.0, 0.0};  ///< restToRestTime of each joint's |goal - start|
  double z_rest_to_rest = 0.0;  ///< restToRestTime of |goal_z - start_z| (a bound on Z alone)
  /// The largest of the above.
  double largest() const {
    return std::max({accel_limited, joint_rest_to_rest[0], joint_rest_to_rest[1], z_rest_to_rest});
  }
};

/// The bounds for a polyline (collision-free for `checker`) and its end heights.
template <typename Checker, typename Points>
TimeBounds timeBounds(const Checker& checker, const Points& polyline, const JerkLimits& limits, double start_z,
                      double goal_z, const AxisLimits& z_limits) {
  TimeBounds b;
  const std::size_t n = polyline.size();
  if (n == 0) return b;
  for (int i = 0; i < 2; ++i)
    b.joint_rest_to_rest[i] = restToRestTime(polyline[n - 1][i] - polyline[0][i], limits.axis(i));
  b.z_rest_to_rest = restToRestTime(goal_z - start_z, z_limits);
  JointLimits acc;
  acc.max_velocity = limits.max_velocity;
  acc.max_acceleration = limits.max_acceleration;
  BlendedPath<> path;
  Trajectory<> t;
  if (blendPath(checker, polyline, BlendOptions{}, &path) == Status::kOk &&
      timeParameterize(path, acc, TimingOptions{}, &t) == Status::kOk)
    b.accel_limited = t.duration();
  else
    b.accel_limited = std::numeric_limits<double>::quiet_NaN();
  return b;
}

/// One level tried by planThirdAxis.
struct LevelResult {
  double level = 0.0;            ///< obstacles taller than this were kept off the tool in XY
  Status status = Status::kNotConfigured;  ///< kOk, or why this level gave no motion
  double duration = 0.0;         ///< total motion time when planned, seconds
  double xy_duration = 0.0;      ///< the XY trajectory's time, seconds
  double room = 0.0;             ///< the room candidate that gave it, metres
};

/// What planThirdAxis gives: the chosen motion with its route, and every level tried.
struct ThirdAxisResult {
  Status status = Status::kNotConfigured;  ///< kOk, or why no level gave a motion
  std::vector<LevelResult> levels;         ///< every level tried, in increasing height
  std::size_t chosen = 0;          ///< index into levels
  PathResult<> path;               ///< the chosen level's grid path
  Buffer<JointVector, 0> shortened;  ///< its shortened polyline
  ShortcutStats shortcut_stats;    ///< what shortenPath did on the chosen level
  ViaStats via_stats;              ///< what timeViaPath did on the chosen level
  std::vector<HeightInterval> intervals;  ///< the chosen motion's intervals (XY time)
  AxisMotion<> motion;             ///< the chosen motion of the three axes
  TimeBounds bounds;               ///< lower bounds for the chosen motion (timeBounds)
};

/// Plans start -> goal (radians) with the tool from start_z to goal_z over the levels described
/// in the file comment and keeps the fastest. `planner` must be configured with
/// CSpaceOptions::link_underside_z = axis.arm_bottom_z and hold `shapes` [0, n) as its
/// obstacles (in that order: ids are indices). The start and goal are checked for the tool at
/// their own heights (kStartInCollision / kGoalInCollision). Statuses: kOk, kInvalidArgument,
/// otherwise the status of the highest level tried (the most permissive) when none succeeds.
template <typename PlannerT, std::size_t V>
Status planThirdAxis(PlannerT& planner, const BasicShape<V>* shapes, std::size_t n, const ThirdAxis& axis,
                     const JointVector& start, double start_z, const JointVector& goal, double goal_z,
                     const JerkLimits& limits, const AxisLimits& z_limits, const ThirdAxisOptions& options,
                     ThirdAxisResult* out, const PlanHooks& hooks = PlanHooks{}) {
  *out = ThirdAxisResult{};
  if (validate(axis, start_z, goal_z, z_limits) != ThirdAxisError::kNone || validate(limits) != Status::kOk)
    return out->status = Status::kInvalidArgument;
  const Robot& robot = planner.obstacleMap().robot();
  const double clearance = planner.obstacleMap().options().clearance;
  const GridGeometry& grid = planner.grid();
  // The tool at the end heights.
  if (ToolModel<V>(robot, &grid, shapes, n, axis.tool_radius, clearance, start_z).configurationBlocked(start))
    return out->status = Status::kStartInCollision;
  if (ToolModel<V>(robot, &grid, shapes, n, axis.tool_radius, clearance, goal_z).configurationBlocked(goal))
    return out->status = Status::kGoalInCollision;
  const double floor = std::min(start_z, goal_z);
  std::vector<double> levels{floor};
  for (std::size_t i = 0; i < n; ++i)
    if (shapes[i].height > floor && shapes[i].height <= axis.z_max) levels.push_back(shapes[i].height);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());

  // The tool needs checks of its own only where the links' do not cover it: a tool wider than
  // the forearm, or a shape that blocks the tool but not the links (within the forearm's
  // capsule the links' exact C-space already keeps the tool off the rest).
  auto toolNeeded = [&](double level) {
    bool needed = axis.tool_radius > robot.link_radius[1];
    for (std::size_t i = 0; i < n && !needed; ++i)
      needed = shapes[i].height > level && !(shapes[i].height > axis.arm_bottom_z);
    return needed;
  };
  Status last_failure = Status::kNoPath;
  double best = std::numeric_limits<double>::infinity();
  for (double level : levels) {
    LevelResult lr;
    lr.level = level;
    const bool tool_needed = toolNeeded(level);
    const ToolModel<V> tool(robot, &grid, shapes, tool_needed ? n : 0, axis.tool_radius, clearance, level);
    const BlockingOverlay overlay = tool.overlay();
    PlanHooks h = hooks;
    if (tool_needed) h.overlay = &overlay;
    PathResult<> path;
    lr.status = planner.plan(start, goal, &path, h);
    const ToolChecker<typename PlannerT::Map, V> checker(planner.obstacleMap(), tool);
    bool any = false;
    Status level_status = lr.status;
    for (double room : options.room_candidates) {
      if (lr.status != Status::kOk) break;
      ThirdAxisResult cand;
      ShortcutOptions so = options.shortcut;
      so.extra_clearance = room;
      Status s = shortenPath(checker, path.waypoints, so, &cand.shortened, &cand.shortcut_stats);
      if (s == Status::kOk) s = timeViaPath(checker, cand.shortened, limits, options.via, &cand.motion.xy, &cand.via_stats);
      if (s == Status::kOk) {
        toolIntervals(cand.motion.xy, robot, shapes, n, axis.tool_radius, clearance, floor, level, &cand.intervals,
                      options.interval_resolution);
        std::sort(cand.intervals.begin(), cand.intervals.end(),
                  [](const HeightInterval& a, const HeightInterval& b) { return a.t_begin < b.t_begin; });
        s = scheduleZ(cand.motion.xy.duration(), cand.intervals, start_z, goal_z, z_limits, &cand.motion.xy_start,
                      &cand.motion.z);
      }
      if (s != Status::kOk) {
        if (!any) level_status = s;
        continue;
      }
      const double d = cand.motion.duration();
      if (!any || d < lr.duration) {
        lr.duration = d;
        lr.xy_duration = cand.motion.xy.duration();
        lr.room = room;
      }
      any = true;
      level_status = Status::kOk;
      if (d < best) {
        best = d;
        out->chosen = out->levels.size();
        out->path = path;
        out->shortened = cand.shortened;
        out->shortcut_stats = cand.shortcut_stats;
        out->via_stats = cand.via_stats;
        out->intervals = cand.intervals;
        out->motion = cand.motion;
      }
    }
    lr.status = level_status;
    if (lr.status != Status::kOk) last_failure = lr.status;
    out->levels.push_back(lr);
    if (lr.status == Status::kStopped) break;
  }
  // With no level planned, the most permissive level's failure (the last) says most.
  if (!(best < std::numeric_limits<double>::infinity())) return out->status = last_failure;
  // The bounds of the chosen motion, with the checker its level planned with.
  const double level = out->levels[out->chosen].level;
  const ToolModel<V> tool(robot, &grid, shapes, toolNeeded(level) ? n : 0, axis.tool_radius, clearance, level);
  const ToolChecker<typename PlannerT::Map, V> checker(planner.obstacleMap(), tool);
  out->bounds = timeBounds(checker, out->shortened, limits, start_z, goal_z, z_limits);
  return out->status = Status::kOk;
}

}  // namespace scara_planner
