// Forward and inverse kinematics of the two horizontal SCARA links. Elbow naming: "right" means
// the elbow lies to the right of the line from the base to the tip, seen from above (+Z towards
// the viewer), which is q2 > 0; "left" is q2 < 0. See doc/conventions.md.
#pragma once

#include <cmath>

#include "scara_planner/types.hpp"

namespace scara_planner {

struct ArmPose {
  Point2 elbow;  ///< end of the upper arm, metres
  Point2 tip;    ///< end of the forearm (tool axis), metres
};

/// The elbow of a configuration (kLeft: q2 < 0, kRight: q2 > 0), or, as a preference for a
/// Cartesian goal, kAuto: either, whichever plans faster. Kinematics never returns kAuto.
enum class Elbow : std::uint8_t { kLeft, kRight, kAuto };

constexpr const char* toString(Elbow e) {
  return e == Elbow::kLeft ? "left" : (e == Elbow::kRight ? "right" : "auto");
}

inline Elbow elbowOf(const JointVector& q) { return q.y() < 0.0 ? Elbow::kLeft : Elbow::kRight; }

inline ArmPose forwardKinematics(const Robot& robot, const JointVector& q) {
  const double l1 = robot.link_length[0];
  const double l2 = robot.link_length[1];
  const double a = q.x() + q.y();
  ArmPose pose;
  pose.elbow = Point2(l1 * std::cos(q.x()), l1 * std::sin(q.x()));
  pose.tip = pose.elbow + Point2(l2 * std::cos(a), l2 * std::sin(a));
  return pose;
}

struct IkSolution {
  JointVector q{0.0, 0.0};
  Elbow elbow = Elbow::kRight;
  bool within_limits = false;  ///< q (wrapped into the joint ranges when possible) inside limits
};

/// Up to two solutions; count is 0 when the point is outside the annulus of reach, 1 at the
/// boundary (q2 = 0 or pi) and 2 otherwise (index 0 is left-handed, index 1 right-handed).
struct IkResult {
  Status status = Status::kGoalUnreachable;
  int count = 0;
  IkSolution solutions[2];
};

namespace detail {
/// Shifts q by multiples of 2*pi into range when some shift fits; otherwise returns q.
inline double shiftIntoRange(double q, const JointRange& r) {
  if (r.contains(q)) return q;
  const double k = std::ceil((r.lower - q) / kTwoPi);
  const double shifted = q + k * kTwoPi;
  return r.contains(shifted) ? shifted : q;
}
}  // namespace detail

/// Closed-form inverse kinematics of the tip position, with a tolerance of `tol` metres on the
/// annulus bounds (points within tol outside are snapped onto it).
inline IkResult inverseKinematics(const Robot& robot, const Point2& tip, double tol = 1e-12) {
  IkResult out;
  const double l1 = robot.link_length[0];
  const double l2 = robot.link_length[1];
  if (!isFinite(tip.x()) || !isFinite(tip.y())) {
    out.status = Status::kInvalidArgument;
    return out;
  }
  const double r2 = tip.squaredNorm();
  const double r = std::sqrt(r2);
  const double r_min = std::fabs(l1 - l2);
  const double r_max = l1 + l2;
  if (r > r_max + tol || r < r_min - tol) return out;
  double c2 = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  c2 = c2 > 1.0 ? 1.0 : (c2 < -1.0 ? -1.0 : c2);
  const double q2_abs = std::acos(c2);
  const double phi = std::atan2(tip.y(), tip.x());
  const int n = (q2_abs == 0.0 || q2_abs == kPi) ? 1 : 2;
  const double signs[2] = {-1.0, 1.0};
  out.count = 0;
  for (int i = 0; i < 2; ++i) {
    const double q2 = signs[i] * q2_abs;
    if (n == 1 && i == 0) continue;
    const double q1 = phi - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    IkSolution s;
    s.q = JointVector(detail::shiftIntoRange(wrapPi(q1), robot.limits[0]),
                      detail::shiftIntoRange(q2, robot.limits[1]));
    s.elbow = signs[i] < 0.0 ? Elbow::kLeft : Elbow::kRight;
    s.within_limits = robot.withinLimits(s.q);
    out.solutions[out.count++] = s;
  }
  out.status = Status::kOk;
  return out;
}

}  // namespace scara_planner
