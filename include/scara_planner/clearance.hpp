// Collision queries the trajectory layer needs on top of an ObstacleMap: certified checks of
// straight joint motions with an optional extra clearance, and the actual minimum clearance
// (distance from each link's surface to each obstacle) along a whole curve, with where
// it occurs. Invariant: every "free" answer is certified (never sampled); minimumClearance
// returns a value within `tolerance` metres above the true minimum and a lower bound below it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "scara_planner/collision.hpp"
#include "scara_planner/kinematics.hpp"
#include "scara_planner/obstacle_map.hpp"
#include "scara_planner/shape.hpp"

namespace scara_planner {

/// Read-only view of an ObstacleMap (any capacity) used by shortening and blending. Holds a
/// pointer: the map must outlive the checker and must not change while the checker is used.
template <typename Map>
class MapCollisionChecker {
 public:
  explicit MapCollisionChecker(const Map& map) : map_(&map) {}

  const Robot& robot() const { return map_->robot(); }
  /// The clearance the map was built with, metres.
  double clearance() const { return map_->options().clearance; }

  /// Certified: does the straight joint motion a -> b keep clearance() + extra metres from
  /// every obstacle (extra >= 0)? Conservative: a motion whose margin cannot be proven >= 0
  /// because it comes within `tol` metres of the inflated obstacles is reported as not free,
  /// so a larger tol bounds the work of grazing motions without weakening a "free" answer.
  bool segmentFree(const JointVector& a, const JointVector& b, double extra = 0.0, double tol = 1e-10) const {
    return map_->motionFree(a, b, clearance() + (extra > 0.0 ? extra : 0.0), tol);
  }

  /// Actual clearance of a pose and the obstacle and link attaining it (ObstacleMap::clearanceAt).
  double clearanceAt(const ArmPose& pose, ObstacleId* id, int* link) const { return map_->clearanceAt(pose, id, link); }

  /// Visits every obstacle that can touch the links as f(const Map::ShapeType&).
  template <typename F>
  void forEachObstacle(F&& f) const {
    map_->forEachObstacle([&](ObstacleId, const typename Map::ShapeType& shape) {
      if (map_->blocksLinks(shape)) f(shape);
    });
  }

 private:
  const Map* map_;
};

template <typename Map>
MapCollisionChecker<Map> makeCollisionChecker(const Map& map) {
  return MapCollisionChecker<Map>(map);
}

/// Where a clearance is attained. link: 0 upper arm, 1 forearm; obstacle: its ObstacleId (the
/// obstacle's index for maps filled by assign/setObstacles).
struct ClearanceWitness {
  double value = std::numeric_limits<double>::infinity();  ///< metres; +inf without obstacles
  JointVector q{0.0, 0.0};
  double s = 0.0;  ///< curve parameter (joint-space arc length, radians)
  std::uint32_t obstacle = 0;
  int link = 0;
};

/// Actual clearance of one configuration: min over obstacles and links of the distance from
/// the link's surface to the obstacle's forbidden region (linkMargin with the link radius),
/// metres; +inf without obstacles. Negative = overlap (for a polygon, a lower bound on the
/// depth). Checker: robot() and clearanceAt(pose, &id, &link), e.g. MapCollisionChecker.
template <typename Checker>
ClearanceWitness configurationClearance(const Checker& checker, const JointVector& q) {
  const Robot& robot = checker.robot();
  const ArmPose pose = forwardKinematics(robot, q);
  ClearanceWitness w;
  w.q = q;
  ObstacleId id = 0;
  w.value = checker.clearanceAt(pose, &id, &w.link);
  w.obstacle = id;
  return w;
}

struct ClearanceOptions {
  double tolerance = 1e-7;              ///< metres between the reported value and the lower bound
  std::size_t max_evaluations = 400000;  ///< configurations evaluated before giving up exactness
};

struct ClearanceResult {
  ClearanceWitness min;  ///< smallest clearance found (an upper bound on the true minimum)
  double lower_bound = std::numeric_limits<double>::infinity();  ///< proven: true minimum >= this
  std::size_t evaluations = 0;
  bool exact = true;  ///< false when max_evaluations ran out (lower_bound is still proven)
};

/// Lipschitz constant of any link point's speed with respect to joint-space arc length: a
/// forearm point moves at most L1 |dq1| + L2 |dq1 + dq2| <= sqrt((L1 + L2)^2 + L2^2) |dq|.
inline double linkSpeedBound(const Robot& robot) {
  const double l1 = robot.link_length[0], l2 = robot.link_length[1];
  return std::sqrt((l1 + l2) * (l1 + l2) + l2 * l2);
}

/// Minimum actual clearance along a curve parameterised by joint-space arc length s in
/// [0, curve.length()] (Curve: double length() const, JointVector position(double s) const,
/// with |dq/ds| <= 1). Branch and bound with the link-speed bound: exact to options.tolerance.
/// Without obstacles the result is +inf. No allocation.
template <typename Checker, typename Curve>
ClearanceResult minimumClearance(const Checker& checker, const Curve& curve,
                                 const ClearanceOptions& options = ClearanceOptions{}) {
  ClearanceResult out;
  bool any = false;
  checker.forEachObstacle([&](const auto&) { any = true; });
  if (!any) return out;
  const double k = linkSpeedBound(checker.robot());
  const double length = curve.length();
  auto eval = [&](double s) {
    ClearanceWitness w = configurationClearance(checker, curve.position(s));
    w.s = s;
    ++out.evaluations;
    if (w.value < out.min.value) out.min = w;
    return w.value;
  };
  eval(0.0);
  eval(length);
  if (!(length > 0.0)) {
    out.lower_bound = out.min.value;
    return out;
  }
  struct Span { double s0, s1, bound; };
  Span stack[96];
  int top = 0;
  {
    const double m = eval(0.5 * length);
    stack[top++] = Span{0.0, length, m - k * 0.5 * length};
  }
  double pending_bound = std::numeric_limits<double>::infinity();  // bounds of spans given up
  while (top > 0) {
    const Span sp = stack[--top];
    if (sp.bound >= out.min.value - options.tolerance) continue;
    if (out.evaluations + 2 > options.max_evaluations || top + 2 > 96) {
      out.exact = false;
      pending_bound = std::min(pending_bound, sp.bound);
      continue;
    }
    const double mid = 0.5 * (sp.s0 + sp.s1);
    const double q0 = 0.5 * (sp.s0 + mid), q1 = 0.5 * (mid + sp.s1);
    const double quarter = 0.25 * (sp.s1 - sp.s0);
    const double m0 = eval(q0), m1 = eval(q1);
    // Push the worse child last so that it is refined first (tightens the incumbent early).
    const Span a{sp.s0, mid, m0 - k * quarter}, b{mid, sp.s1, m1 - k * quarter};
    if (m0 < m1) { stack[top++] = b; stack[top++] = a; }
    else { stack[top++] = a; stack[top++] = b; }
  }
  out.lower_bound = std::min(out.min.value - options.tolerance, pending_bound);
  if (out.lower_bound > out.min.value) out.lower_bound = out.min.value;
  return out;
}

/// A polyline seen as a curve parameterised by joint-space arc length (for minimumClearance).
/// Holds a pointer to the points (Points: size(), operator[] -> JointVector).
template <typename Points>
class PolylineCurve {
 public:
  explicit PolylineCurve(const Points& pts) : pts_(&pts) {
    for (std::size_t i = 1; i < pts.size(); ++i) length_ += (pts[i] - pts[i - 1]).norm();
  }
  double length() const { return length_; }
  JointVector position(double s) const {
    const Points& p = *pts_;
    if (p.size() == 1 || !(s > 0.0)) return p[0];
    double acc = 0.0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      const double len = (p[i] - p[i - 1]).norm();
      if (s <= acc + len && len > 0.0) {
        const double lambda = (s - acc) / len;
        return (1.0 - lambda) * p[i - 1] + lambda * p[i];
      }
      acc += len;
    }
    return p[p.size() - 1];
  }

 private:
  const Points* pts_;
  double length_ = 0.0;
};

}  // namespace scara_planner
