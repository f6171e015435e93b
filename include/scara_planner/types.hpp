// Plain value types shared by the whole core: the robot model, obstacle circles and the
// constants that bound what the planner accepts. Units: metres and radians (REP 103).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "scara_planner/status.hpp"

namespace scara_planner {

using JointVector = Eigen::Vector2d;  ///< (q1, q2) in radians
using Point2 = Eigen::Vector2d;       ///< (x, y) in metres, robot base frame

/// pi, to double precision.
constexpr double kPi = 3.14159265358979323846;
/// 2 pi, one full turn.
constexpr double kTwoPi = 2.0 * kPi;

/// Degrees to radians.
constexpr double degToRad(double deg) { return deg * (kPi / 180.0); }
/// Radians to degrees.
constexpr double radToDeg(double rad) { return rad * (180.0 / kPi); }

/// Documented input limits (checked, never an allocation failure).
constexpr std::size_t kMaxGridCells = 36000000;   ///< e.g. 6000 x 6000; 0.1 deg over 240 deg is 5.76 M
constexpr std::size_t kMaxObstacles = 10000;      ///< obstacles held by one map
constexpr double kMaxCoordinate = 1.0e6;          ///< |x|, |y|, r, link lengths, metres
/// Widest joint range: one full turn (a wider one would show a pose twice on the grid), with a
/// relative allowance for the rounding of degree-to-radian conversions.
constexpr double kMaxJointRange = kTwoPi * (1.0 + 1e-12);

/// Closed interval of one joint, radians; lower < upper, width at most 2*pi.
struct JointRange {
  double lower = 0.0;  ///< radians
  double upper = 0.0;  ///< radians, > lower
  /// upper - lower, radians.
  double width() const { return upper - lower; }
  /// True when lower <= q <= upper (closed interval).
  bool contains(double q) const { return q >= lower && q <= upper; }
};

/// A two-link horizontal SCARA arm. Link k is a capsule: the segment of length link_length[k]
/// inflated by link_radius[k]. q1 is the upper arm's angle from +X, q2 the forearm's angle
/// relative to the upper arm; both are limited to `limits`.
struct Robot {
  /// Segment lengths of the upper arm [0] and the forearm [1], metres; each in (0, kMaxCoordinate].
  std::array<double, 2> link_length{0.35, 0.25};
  /// Capsule radius of each link, metres; each in [0, kMaxCoordinate].
  std::array<double, 2> link_radius{0.0, 0.0};
  /// Limits of q1 [0] and q2 [1], radians; each range at most kMaxJointRange wide.
  std::array<JointRange, 2> limits{JointRange{degToRad(-120.0), degToRad(120.0)},
                                   JointRange{degToRad(-120.0), degToRad(120.0)}};

  /// True when both joints of q lie within `limits`.
  bool withinLimits(const JointVector& q) const {
    return limits[0].contains(q.x()) && limits[1].contains(q.y());
  }
  /// Largest distance of the tool tip from the base (link lengths summed), metres.
  double reach() const { return link_length[0] + link_length[1]; }
};

/// Circular obstacle in the XY plane of the robot base (a vertical cylinder seen from above).
struct CircleObstacle {
  double x = 0.0;  ///< metres, centre
  double y = 0.0;  ///< metres, centre
  double radius = 0.0;  ///< metres, >= 0
};

/// std::isfinite, one spelling for the whole core.
inline bool isFinite(double v) { return std::isfinite(v); }

/// kOk, or kInvalidRobot naming nothing (callers name the field from their own input).
[[nodiscard]] inline Status validate(const Robot& robot) {
  for (int k = 0; k < 2; ++k) {
    const double len = robot.link_length[k];
    const double rad = robot.link_radius[k];
    if (!isFinite(len) || !(len > 0.0) || len > kMaxCoordinate) return Status::kInvalidRobot;
    if (!isFinite(rad) || rad < 0.0 || rad > kMaxCoordinate) return Status::kInvalidRobot;
    const JointRange& r = robot.limits[k];
    if (!isFinite(r.lower) || !isFinite(r.upper) || !(r.upper > r.lower)) return Status::kInvalidRobot;
    if (r.width() > kMaxJointRange) return Status::kInvalidRobot;
  }
  return Status::kOk;
}

/// kOk, or kInvalidObstacle for a non-finite centre or radius, a negative radius, or a
/// coordinate or radius beyond kMaxCoordinate.
[[nodiscard]] inline Status validate(const CircleObstacle& c) {
  if (!isFinite(c.x) || !isFinite(c.y) || !isFinite(c.radius)) return Status::kInvalidObstacle;
  if (c.radius < 0.0) return Status::kInvalidObstacle;
  if (std::fabs(c.x) > kMaxCoordinate || std::fabs(c.y) > kMaxCoordinate ||
      c.radius > kMaxCoordinate)
    return Status::kInvalidObstacle;
  return Status::kOk;
}

/// Wraps an angle into [0, 2*pi).
inline double wrapTwoPi(double a) {
  // fmod returns a itself when |a| < 2 pi: skip the call there (the common case).
  double w = (a > -kTwoPi && a < kTwoPi) ? a : std::fmod(a, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  if (w >= kTwoPi) w -= kTwoPi;
  return w;
}

/// Wraps an angle into (-pi, pi].
inline double wrapPi(double a) {
  double w = wrapTwoPi(a);
  return w > kPi ? w - kTwoPi : w;
}

/// A caller's predicate polled during planning (the search, and the rasterisation a plan
/// needs); returning true ends the work with kStopped. The core has no clocks: wall-clock
/// timeouts are the caller's predicate.
struct StopPredicate {
  bool (*fn)(void* ctx) = nullptr;  ///< called with ctx; nullptr: never stop
  void* ctx = nullptr;  ///< the caller's state, passed to fn
  /// True when the work should end now.
  bool operator()() const { return fn != nullptr && fn(ctx); }
};

}  // namespace scara_planner
