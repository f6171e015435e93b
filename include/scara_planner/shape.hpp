// The one seam for what an obstacle is. A Shape is a value (no heap): a circle, a simple
// polygon (a box is a polygon of 4 vertices) or a keep-in polygon (the cell fence, whose
// outside is forbidden), with an optional height. The map, the searches and the planner
// only call the functions below (validate, footprint circle, configuration margin, certified
// motion check, C-space columns in detail/shape_column.hpp) and never look at the kind.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "scara_planner/collision.hpp"
#include "scara_planner/kinematics.hpp"
#include "scara_planner/polygon.hpp"
#include "scara_planner/types.hpp"

namespace scara_planner {

/// Most vertices a polygon may have (the capacity of the default Shape).
constexpr std::size_t kMaxPolygonVertices = 64;

enum class ShapeKind : std::uint8_t {
  kCircle,   ///< a disc: centre and radius
  kPolygon,  ///< a simple polygon, interior and boundary forbidden
  kKeepIn,   ///< a simple polygon every link must stay inside (its outside is forbidden)
};

constexpr const char* toString(ShapeKind k) {
  return k == ShapeKind::kCircle ? "circle" : (k == ShapeKind::kPolygon ? "polygon" : "keep_in");
}

/// An obstacle or fence. MaxVertices is the polygon capacity (3..64). Heights (metres, top of
/// the obstacle above the base plane) are +inf unless given; a map ignores obstacles whose
/// height does not exceed CSpaceOptions::link_underside_z.
template <std::size_t MaxVertices = kMaxPolygonVertices>
struct BasicShape {
  static_assert(MaxVertices >= 3 && MaxVertices <= kMaxPolygonVertices, "polygon capacity must be 3..64");
  static constexpr std::size_t kCapacity = MaxVertices;

  BasicShape() {
    for (Point2& p : vertices) p.setZero();  // Eigen leaves its vectors uninitialised
  }

  ShapeKind kind = ShapeKind::kCircle;
  CircleObstacle circle{};                 ///< kCircle only
  std::array<Point2, MaxVertices> vertices{};  ///< kPolygon / kKeepIn: the first vertex_count
  std::size_t vertex_count = 0;
  double height = std::numeric_limits<double>::infinity();
  bool bad_size = false;  ///< set by makeBox for a width or height that is not positive

  static BasicShape makeCircle(double x, double y, double radius) {
    BasicShape s;
    s.kind = ShapeKind::kCircle;
    s.circle = CircleObstacle{x, y, radius};
    return s;
  }
  static BasicShape makeCircle(const CircleObstacle& c) { return makeCircle(c.x, c.y, c.radius); }
  /// A polygon from n vertices in either orientation; n beyond the capacity keeps the first
  /// MaxVertices and records n, so that validate() reports kTooManyVertices.
  static BasicShape makePolygon(const Point2* v, std::size_t n, ShapeKind kind = ShapeKind::kPolygon) {
    BasicShape s;
    s.kind = kind;
    s.vertex_count = n;
    for (std::size_t i = 0; i < n && i < MaxVertices; ++i) s.vertices[i] = v[i];
    return s;
  }
  static BasicShape makeKeepIn(const Point2* v, std::size_t n) { return makePolygon(v, n, ShapeKind::kKeepIn); }
  /// A rectangle of width w (along its own x) and height h about centre (cx, cy), turned by
  /// yaw radians counter-clockwise.
  static BasicShape makeBox(double cx, double cy, double w, double h, double yaw) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double hx[4] = {-0.5 * w, 0.5 * w, 0.5 * w, -0.5 * w};
    const double hy[4] = {-0.5 * h, -0.5 * h, 0.5 * h, 0.5 * h};
    Point2 v[4];
    for (int i = 0; i < 4; ++i) v[i] = Point2(cx + c * hx[i] - s * hy[i], cy + s * hx[i] + c * hy[i]);
    BasicShape out = makePolygon(v, 4);
    // A degenerate or mirrored box is refused as such (kBadSize), never fixed.
    out.bad_size = !(w > 0.0) || !(h > 0.0);
    return out;
  }

  bool isPolygon() const { return kind != ShapeKind::kCircle; }
  bool keepIn() const { return kind == ShapeKind::kKeepIn; }
  const Point2* data() const { return vertices.data(); }
  std::size_t size() const { return vertex_count; }

  /// Copies another capacity's shape; false when its vertices do not fit.
  template <std::size_t V>
  bool assign(const BasicShape<V>& o) {
    if (o.vertex_count > MaxVertices) return false;
    kind = o.kind;
    circle = o.circle;
    vertex_count = o.vertex_count;
    height = o.height;
    bad_size = o.bad_size;
    for (std::size_t i = 0; i < o.vertex_count; ++i) vertices[i] = o.vertices[i];
    return true;
  }
};

using Shape = BasicShape<>;

/// Checks a shape; kNone when valid. *bad_vertex (optional) names the first offending vertex.
template <std::size_t V>
ShapeError shapeError(const BasicShape<V>& s, std::size_t* bad_vertex = nullptr) {
  if (std::isnan(s.height) || s.height < 0.0) return ShapeError::kBadHeight;
  if (s.kind == ShapeKind::kCircle) {
    const CircleObstacle& c = s.circle;
    if (!isFinite(c.x) || !isFinite(c.y) || !isFinite(c.radius)) return ShapeError::kNonFinite;
    if (c.radius < 0.0) return ShapeError::kNegativeRadius;
    if (std::fabs(c.x) > kMaxCoordinate || std::fabs(c.y) > kMaxCoordinate || c.radius > kMaxCoordinate)
      return ShapeError::kOutOfRange;
    return ShapeError::kNone;
  }
  if (s.bad_size) return ShapeError::kBadSize;
  return polygon::validate(s.vertices.data(), s.vertex_count, V, bad_vertex);
}

/// kOk or kInvalidObstacle (shapeError() says why).
template <std::size_t V>
[[nodiscard]] Status validate(const BasicShape<V>& s) {
  return shapeError(s) == ShapeError::kNone ? Status::kOk : Status::kInvalidObstacle;
}

/// A circle that holds the whole forbidden part of the shape within reach: the circle itself,
/// the polygon's enclosing circle; a fence has none (it can block any column): `bounded` false.
template <std::size_t V>
CircleObstacle boundingCircle(const BasicShape<V>& s, bool* bounded = nullptr) {
  if (bounded) *bounded = s.kind != ShapeKind::kKeepIn;
  if (s.kind == ShapeKind::kCircle) return s.circle;
  return polygon::boundingCircle(s.vertices.data(), s.vertex_count);
}

/// Signed distance (metres) from link `link` (0 upper arm, 1 forearm) of pose to the shape's
/// forbidden region, measured from the link's axis and inflated by `inflation` (link radius
/// plus clearance for a collision margin): negative means collision.
template <std::size_t V>
double linkMargin(const BasicShape<V>& s, const ArmPose& pose, int link, double inflation) {
  const Point2 a = link == 0 ? Point2::Zero() : pose.elbow;
  const Point2 b = link == 0 ? pose.elbow : pose.tip;
  if (s.kind == ShapeKind::kCircle) {
    return pointSegmentDistance(Point2(s.circle.x, s.circle.y), a, b) - s.circle.radius - inflation;
  }
  const double d = polygon::segmentSignedDistance(s.vertices.data(), s.vertex_count, s.keepIn(), a, b);
  // With inflation 0 a touching axis (d == 0) is free; only a proper overlap (d < 0) collides.
  return d - inflation;
}

/// Collision margin of a configuration against one shape: min over links of linkMargin with
/// the link radius plus clearance. Negative = collision; 0 = touching (free).
template <std::size_t V>
double configurationMargin(const Robot& robot, const ArmPose& pose, const BasicShape<V>& s, double clearance) {
  if (s.kind == ShapeKind::kCircle) return configurationMargin(robot, pose, s.circle, clearance);
  return std::min(linkMargin(s, pose, 0, robot.link_radius[0] + clearance),
                  linkMargin(s, pose, 1, robot.link_radius[1] + clearance));
}

namespace detail {

/// q1 where the upper arm, inflated by delta, collides with the polygon: open arcs found from
/// every direction at which its distance to the region can reach delta (the elbow on the
/// inflated boundary, tangents to the vertex discs, rays through vertices and offset-edge
/// ends); between consecutive such directions the answer is constant and one exact test at
/// the middle decides it. Declared in detail/shape_column.hpp.
template <std::size_t V>
bool upperArmMotionHits(const Robot& robot, const BasicShape<V>& s, double clearance, double q1_lo, double q1_hi);

}  // namespace detail

/// Certified check of the straight joint motion a -> b against one polygon or fence: true
/// only when proven collision-free along the whole motion. The upper arm is decided exactly
/// (its colliding q1 set in closed form); the forearm by interval subdivision with the
/// first-order bound (no forearm point moves faster than L1 |dq1| + L2 |dq1 + dq2| per unit of
/// the motion parameter), so a span whose margin exceeds that speed times its half-width is
/// free. A motion that comes within `tol` metres, or needs more than max_evaluations, is
/// reported as not free (conservative).
template <std::size_t V>
bool polygonMotionFree(const Robot& robot, const BasicShape<V>& s, double clearance, const JointVector& a,
                       const JointVector& b, double tol = 1e-10, int max_evaluations = 200000) {
  if (s.kind != ShapeKind::kKeepIn) {
    // Broad phase: a motion that never comes near the enclosing circle cannot touch the polygon.
    if (motionFree(robot, polygon::boundingCircle(s.vertices.data(), s.vertex_count), clearance, a, b, tol))
      return true;
  }
  const double q1_lo = std::min(a.x(), b.x()), q1_hi = std::max(a.x(), b.x());
  if (detail::upperArmMotionHits(robot, s, clearance, q1_lo, q1_hi)) return false;
  const double l1 = robot.link_length[0], l2 = robot.link_length[1];
  const double delta = robot.link_radius[1] + clearance;
  const JointVector dq = b - a;
  const double speed = l1 * std::fabs(dq.x()) + l2 * std::fabs(dq.x() + dq.y());
  struct Span { double t0, t1; };
  Span stack[64];
  int top = 0;
  stack[top++] = Span{0.0, 1.0};
  int evaluations = 0;
  while (top > 0) {
    const Span sp = stack[--top];
    const double tm = 0.5 * (sp.t0 + sp.t1), h = 0.5 * (sp.t1 - sp.t0);
    if (++evaluations > max_evaluations) return false;
    const ArmPose pose = forwardKinematics(robot, a + tm * dq);
    const double m = linkMargin(s, pose, 1, delta);
    if (m < 0.0) return false;  // a witness
    if (m - speed * h >= 0.0) continue;
    if (speed * h < tol || m < tol || top + 2 > 64) return false;
    stack[top++] = Span{tm, sp.t1};
    stack[top++] = Span{sp.t0, tm};
  }
  return true;
}

/// Certified motion check of any shape (circles by their closed-form check).
template <std::size_t V>
bool motionFree(const Robot& robot, const BasicShape<V>& s, double clearance, const JointVector& a,
                const JointVector& b, double tol = 1e-10) {
  if (s.kind == ShapeKind::kCircle) return motionFree(robot, s.circle, clearance, a, b, tol);
  return polygonMotionFree(robot, s, clearance, a, b, tol);
}

}  // namespace scara_planner

#include "scara_planner/detail/shape_column.hpp"  // detail::upperArmMotionHits
