// Exact collision geometry of the two capsule links against circles: configuration margins,
// the closed-form sets of colliding directions used to build the C-space, and a certified
// continuous check of straight joint-space motions. A configuration collides when a circle's
// centre is closer to a link segment than (circle radius + link radius + clearance); touching
// is not a collision.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "scara_planner/detail/trig.hpp"
#include "scara_planner/kinematics.hpp"
#include "scara_planner/types.hpp"

namespace scara_planner {

/// Distance from p to the segment [a, b].
inline double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (p - (a + t * ab)).norm();
}

/// Signed distance margin of an arm pose to one circle: min over both links of
/// (centre-to-segment distance - circle radius - link radius - clearance). Negative = collision.
inline double configurationMargin(const Robot& robot, const ArmPose& pose, const CircleObstacle& c, double clearance) {
  const Point2 centre(c.x, c.y);
  const double m1 = pointSegmentDistance(centre, Point2::Zero(), pose.elbow) - (c.radius + robot.link_radius[0] + clearance);
  const double m2 = pointSegmentDistance(centre, pose.elbow, pose.tip) - (c.radius + robot.link_radius[1] + clearance);
  return std::min(m1, m2);
}
/// The same for a configuration q (its pose computed here).
inline double configurationMargin(const Robot& robot, const CircleObstacle& c, double clearance, const JointVector& q) {
  return configurationMargin(robot, forwardKinematics(robot, q), c, clearance);
}

namespace detail {

/// An open arc of directions: centre +- half (radians). half >= pi means every direction.
struct Arc {
  double centre = 0.0;
  double half = -1.0;  ///< < 0: empty
  bool empty() const { return half < 0.0; }
  bool full() const { return half >= kPi; }
  static Arc none() { return Arc{}; }
  static Arc all() { return Arc{0.0, kPi}; }
};

/// Directions u in which the segment [0, length * u] from a pivot passes closer than rho to a
/// point at distance d and direction phi from the pivot. The distance from the point to the
/// segment grows monotonically with the angle between u and the point, so the set is one open
/// arc around phi.
inline Arc sweptSegmentArc(double d, double phi, double length, double rho) {
  if (!(rho > 0.0)) return Arc::none();
  if (d < rho) return Arc::all();            // the pivot itself is inside
  if (d - length >= rho) return Arc::none();  // out of reach even when pointing straight at it
  const double foot2 = d * d - rho * rho;     // squared distance to the tangent point
  if (foot2 <= length * length) return Arc{phi, arcTan2(rho, std::sqrt(foot2))};
  // The segment end decides: |p - length*u| = rho, written as a product for accuracy.
  const double s = (rho * rho - (d - length) * (d - length)) * ((d + length) * (d + length) - rho * rho);
  return Arc{phi, arcTan2(std::sqrt(std::max(0.0, s)), d * d + length * length - rho * rho)};
}

/// Directions u in which the point radius * u lies closer than dist_max to a point at distance
/// d and direction phi (law of cosines).
inline Arc pointOnCircleArc(double d, double phi, double radius, double dist_max) {
  if (!(dist_max > 0.0)) return Arc::none();
  if (std::fabs(d - radius) >= dist_max) return Arc::none();
  if (d + radius < dist_max) return Arc::all();
  const double s = (dist_max * dist_max - (d - radius) * (d - radius)) *
                   ((d + radius) * (d + radius) - dist_max * dist_max);
  return Arc{phi, arcTan2(std::sqrt(std::max(0.0, s)), d * d + radius * radius - dist_max * dist_max)};
}

/// The copy of angle `centre` (plus a multiple of 2*pi) nearest to the middle of [a, b].
inline double nearestCopy(double centre, double a, double b) {
  const double mid = 0.5 * (a + b);
  return mid + wrapPi(centre - mid);
}

/// arcMeetsInterval() for an arc whose centre is the one nearestCopy() gave m for: arcs about
/// one centre (a circle's, CircleGeometry) share that copy.
inline bool arcMeetsIntervalAt(const Arc& arc, double m, double a, double b) {
  if (arc.empty()) return false;
  if (arc.full()) return true;
  for (int k = -1; k <= 1; ++k) {
    const double c = m + k * kTwoPi;
    if (c - arc.half < b && c + arc.half > a) return true;
  }
  return false;
}

/// Does the open arc meet the closed interval [a, b] (b - a <= 2*pi), modulo 2*pi?
inline bool arcMeetsInterval(const Arc& arc, double a, double b) {
  if (arc.empty()) return false;
  if (arc.full()) return true;
  return arcMeetsIntervalAt(arc, nearestCopy(arc.centre, a, b), a, b);
}

/// Is angle x inside the open arc?
inline bool arcContains(const Arc& arc, double x) {
  if (arc.empty()) return false;
  if (arc.full()) return true;
  return std::fabs(wrapPi(x - arc.centre)) < arc.half;
}

/// Is angle x (mod 2*pi) within the closed angular interval [lo, lo + width], with slack?
inline bool angleWithin(double x, double lo, double width, double slack) {
  const double w = wrapTwoPi(x - lo + slack);
  return w <= width + 2.0 * slack;
}

/// A closed arc of the circle of radius d about the pivot: directions from u_lo turning
/// counter-clockwise by width (radians, <= 2*pi). Precomputing the end directions lets the
/// membership test use cross products instead of atan2.
struct CircleArc {
  double d = 0.0;
  double width = 0.0;
  double cos_width = 1.0;  ///< cos(width), kept with it
  Point2 u_lo{1.0, 0.0};
  Point2 u_hi{1.0, 0.0};

  static CircleArc make(double d, double psi_lo, double width) {
    CircleArc a;
    a.d = d;
    a.width = width;
    a.cos_width = std::cos(width);
    a.u_lo = Point2(std::cos(psi_lo), std::sin(psi_lo));
    a.u_hi = Point2(std::cos(psi_lo + width), std::sin(psi_lo + width));
    return a;
  }

  /// Is direction v (any length > 0) within the arc, with a small angular slack?
  bool containsDirection(const Point2& v) const {
    constexpr double kSlack = 1e-12;
    const double n = v.norm();
    if (!(n > 0.0)) return false;
    const Point2 w = v / n;
    const double c_lo = u_lo.x() * w.y() - u_lo.y() * w.x();  // sin of the angle from u_lo to w
    const double c_hi = w.x() * u_hi.y() - w.y() * u_hi.x();  // sin of the angle from w to u_hi
    if (width <= kPi) {
      // Both turns are within [0, width] <= pi: both sines are >= 0 and the dot products agree.
      if (c_lo >= -kSlack && c_hi >= -kSlack && u_lo.dot(w) >= cos_width - kSlack) return true;
      return false;
    }
    const double ang = wrapTwoPi(std::atan2(c_lo, u_lo.dot(w)) + kSlack);
    return ang <= width + 2.0 * kSlack;
  }
};

/// Minimum distance between a circular arc and the segment [p, q]. Closed form: the minimum is
/// at an arc end, at a segment end's radial projection, at a crossing, or where a radius is
/// perpendicular to the segment.
inline double arcSegmentDistance(const CircleArc& arc, const Point2& p, const Point2& q) {
  const double d = arc.d;
  double best = std::min(pointSegmentDistance(d * arc.u_lo, p, q), pointSegmentDistance(d * arc.u_hi, p, q));
  if (d <= 0.0) return best;
  auto radial = [&](const Point2& s) {
    if (arc.containsDirection(s)) best = std::min(best, std::fabs(s.norm() - d));
  };
  radial(p);
  radial(q);
  const Point2 v = q - p;
  const double vv = v.squaredNorm();
  if (vv > 0.0) {
    // Crossings |p + t v| = d.
    const double b = p.dot(v);
    const double c = p.squaredNorm() - d * d;
    const double disc = b * b - vv * c;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      const double ts[2] = {(-b - sq) / vv, (-b + sq) / vv};
      for (double t : ts)
        if (t >= 0.0 && t <= 1.0 && arc.containsDirection(p + t * v)) return 0.0;
    }
    // Foot of the perpendicular from the pivot onto the segment's line.
    const double tf = -b / vv;
    if (tf >= 0.0 && tf <= 1.0) {
      const Point2 f = p + tf * v;
      const double h = f.norm();
      const Point2 n = h > 0.0 ? Point2(f / h) : Point2(Point2(-v.y(), v.x()).normalized());
      if (arc.containsDirection(n)) best = std::min(best, std::fabs(d - h));
      if (arc.containsDirection(-n)) best = std::min(best, d + h);
    }
  }
  return best;
}

/// Convenience form: the arc {d * u(psi) : psi in [psi_lo, psi_lo + width]}.
inline double arcSegmentDistance(double d, double psi_lo, double width, const Point2& p, const Point2& q) {
  return arcSegmentDistance(CircleArc::make(d, psi_lo, width), p, q);
}

/// Distance between the segments [p0, p1] and [q0, q1] in the plane (0 when they cross).
inline double segmentSegmentDistance(const Point2& p0, const Point2& p1, const Point2& q0, const Point2& q1) {
  auto cross = [](const Point2& u, const Point2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const Point2 r = p1 - p0, s = q1 - q0, w = q0 - p0;
  const double den = cross(r, s);
  if (den != 0.0) {
    const double t = cross(w, s) / den, u = cross(w, r) / den;
    if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0) return 0.0;
  }
  return std::min(std::min(pointSegmentDistance(p0, q0, q1), pointSegmentDistance(p1, q0, q1)),
                  std::min(pointSegmentDistance(q0, p0, p1), pointSegmentDistance(q1, p0, p1)));
}

}  // namespace detail

/// Certified check of the straight joint motion a -> b against one circle: returns true only
/// when the margin is proven >= 0 along the whole motion. The upper arm is decided in closed
/// form (its colliding q1 set is one arc). The forearm uses interval subdivision with a
/// first-order bound (no forearm point moves faster than |dq1| L1 + |dq1 + dq2| L2) and a
/// second-order bound, which keeps grazing motions cheap. In the forearm's own frame the circle centre moves along a smooth curve p(t) and the forearm is
/// the fixed segment [0, L2] x {0}; over a span |t - tm| <= h, p(t) stays within M h^2 / 2 of
/// the straight sweep p(tm) + (t - tm) p'(tm), where M bounds |p''| over the whole motion:
///   p' = -w J p - R(-phi) E',  |p''| <= w^2 |p| + 2 |w| |E'| + |E''|,  |p| <= |C| + L1,
/// with w = dq1 + dq2, |E'| = L1 |dq1|, |E''| = L1 dq1^2. The distance from the sweep to the
/// segment is exact (segment-segment distance), so a span is proven free when that distance
/// minus M h^2 / 2 (or the first-order bound, whichever is larger) is at least the inflated
/// radius. Returns true only when proven; a motion that comes within `tol` metres of the
/// inflated circle, or that needs more than `max_evaluations`, is not free (conservative).
inline bool motionFree(const Robot& robot, const CircleObstacle& c, double clearance, const JointVector& a,
                       const JointVector& b, double tol = 1e-10, int max_evaluations = 200000) {
  const double l1 = robot.link_length[0];
  const double l2 = robot.link_length[1];
  const double d = std::hypot(c.x, c.y);
  const double phi = std::atan2(c.y, c.x);
  const double rho1 = c.radius + robot.link_radius[0] + clearance;
  const double rho2 = c.radius + robot.link_radius[1] + clearance;
  const double q1_lo = std::min(a.x(), b.x());
  const double q1_hi = std::max(a.x(), b.x());
  // Upper arm, in closed form.
  if (q1_hi - q1_lo >= kTwoPi) {
    if (!detail::sweptSegmentArc(d, phi, l1, rho1).empty()) return false;
  } else if (detail::arcMeetsInterval(detail::sweptSegmentArc(d, phi, l1, rho1), q1_lo, q1_hi)) {
    return false;
  }
  if (!(rho2 > 0.0)) return true;
  if (q1_hi - q1_lo < kTwoPi &&
      !detail::arcMeetsInterval(detail::pointOnCircleArc(d, phi, l1, l2 + rho2), q1_lo, q1_hi))
    return true;
  const Point2 centre(c.x, c.y);
  const JointVector dq = b - a;
  const double w = dq.x() + dq.y();
  const double e1 = l1 * std::fabs(dq.x());
  const double m2 = w * w * (d + l1) + 2.0 * std::fabs(w) * e1 + e1 * std::fabs(dq.x());
  const double speed = e1 + std::fabs(w) * l2;
  const Point2 seg0(0.0, 0.0), seg1(l2, 0.0);
  struct Span { double t0, t1; };
  Span stack[64];
  int top = 0;
  stack[top++] = Span{0.0, 1.0};
  int evaluations = 0;
  while (top > 0) {
    const Span s = stack[--top];
    const double tm = 0.5 * (s.t0 + s.t1);
    const double h = 0.5 * (s.t1 - s.t0);
    if (++evaluations > max_evaluations) return false;
    const double q1 = a.x() + tm * dq.x();
    const double fa = q1 + a.y() + tm * dq.y();
    const double c1 = std::cos(q1), s1 = std::sin(q1), cf = std::cos(fa), sf = std::sin(fa);
    const Point2 rel = centre - l1 * Point2(c1, s1);
    const Point2 p(cf * rel.x() + sf * rel.y(), -sf * rel.x() + cf * rel.y());
    // Distance to the forearm segment [0, L2] x {0}, in its frame.
    const double px = p.x() < 0.0 ? p.x() : (p.x() > l2 ? p.x() - l2 : 0.0);
    const double m = std::hypot(px, p.y()) - rho2;
    if (m < 0.0) return false;  // witness of a collision
    if (m - speed * h >= 0.0) continue;
    const Point2 e_dot = (l1 * dq.x()) * Point2(-s1, c1);
    const Point2 r_e(cf * e_dot.x() + sf * e_dot.y(), -sf * e_dot.x() + cf * e_dot.y());
    const Point2 p_dot = -w * Point2(-p.y(), p.x()) - r_e;
    const double second = detail::segmentSegmentDistance(p - h * p_dot, p + h * p_dot, seg0, seg1) - rho2 -
                          0.5 * m2 * h * h;
    if (second >= 0.0) continue;
    if ((speed * h < tol && 0.5 * m2 * h * h < tol) || m < tol || top + 2 > 64) return false;
    // The half the centre is moving towards the forearm in is searched first: a colliding
    // motion is refuted sooner. The answer does not depend on the order (a span is proven or
    // split on its own values alone, and the stack never holds more than one span per level).
    const bool approaching = px * p_dot.x() + p.y() * p_dot.y() < 0.0;
    if (approaching) {
      stack[top++] = Span{s.t0, tm};
      stack[top++] = Span{tm, s.t1};
    } else {
      stack[top++] = Span{tm, s.t1};
      stack[top++] = Span{s.t0, tm};
    }
  }
  return true;
}

}  // namespace scara_planner
