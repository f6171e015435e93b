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

/// What a Shape is.
enum class ShapeKind : std::uint8_t {
  kCircle,   ///< a disc: centre and radius
  kPolygon,  ///< a simple polygon, interior and boundary forbidden
  kKeepIn,   ///< a simple polygon every link must stay inside (its outside is forbidden)
};

/// "circle", "polygon" or "keep_in".
constexpr const char* toString(ShapeKind k) {
  return k == ShapeKind::kCircle ? "circle" : (k == ShapeKind::kPolygon ? "polygon" : "keep_in");
}

/// An obstacle or fence. MaxVertices is the polygon capacity (3..64, or 0: circles only, which
/// leaves the polygon code out of a firmware image). Heights (metres, top of
/// the obstacle above the base plane) are +inf unless given; a map ignores obstacles whose
/// height does not exceed CSpaceOptions::link_underside_z.
template <std::size_t MaxVertices = kMaxPolygonVertices>
struct BasicShape {
  static_assert(MaxVertices == 0 || (MaxVertices >= 3 && MaxVertices <= kMaxPolygonVertices),
                "polygon capacity must be 0 (circles only) or 3..64");
  static constexpr std::size_t kCapacity = MaxVertices;  ///< most vertices

  BasicShape() {
    for (Point2& p : vertices) p.setZero();  // Eigen leaves its vectors uninitialised
  }

  ShapeKind kind = ShapeKind::kCircle;  ///< circle, polygon or fence
  CircleObstacle circle{};                 ///< kCircle only
  std::array<Point2, MaxVertices> vertices{};  ///< kPolygon / kKeepIn: the first vertex_count
  std::size_t vertex_count = 0;  ///< polygon vertices (in vertices[0, vertex_count))
  double height = std::numeric_limits<double>::infinity();  ///< m, top above the base plane
  bool bad_size = false;  ///< set by makeBox for a width or height that is not positive

  /// A circle of centre (x, y) and radius (metres).
  static BasicShape makeCircle(double x, double y, double radius) {
    BasicShape s;
    s.kind = ShapeKind::kCircle;
    s.circle = CircleObstacle{x, y, radius};
    return s;
  }
  /// The circle c as a shape.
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
  /// The fence: a simple polygon every link must stay inside.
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

  /// A polygon or a fence?
  bool isPolygon() const { return kind != ShapeKind::kCircle; }
  /// The fence (its outside forbidden)?
  bool keepIn() const { return kind == ShapeKind::kKeepIn; }
  /// The polygon's vertices.
  const Point2* data() const { return vertices.data(); }
  /// How many vertices the polygon has.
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

/// A shape of the full polygon capacity (64 vertices): what front ends build and pass on.
using Shape = BasicShape<>;

/// Checks a shape; kNone when valid. *bad_vertex (optional) names the first offending vertex.
template <std::size_t V>
ShapeError shapeError(const BasicShape<V>& s, std::size_t* bad_vertex = nullptr) {
  if (std::isnan(s.height) || s.height < 0.0) return ShapeError::kBadHeight;
  if (V == 0 || s.kind == ShapeKind::kCircle) {
    const CircleObstacle& c = s.circle;
    if (!isFinite(c.x) || !isFinite(c.y) || !isFinite(c.radius)) return ShapeError::kNonFinite;
    if (c.radius < 0.0) return ShapeError::kNegativeRadius;
    if (std::fabs(c.x) > kMaxCoordinate || std::fabs(c.y) > kMaxCoordinate || c.radius > kMaxCoordinate)
      return ShapeError::kOutOfRange;
    return ShapeError::kNone;
  }
  if (s.bad_size) return ShapeError::kBadSize;
  if constexpr (V > 0) {
    return polygon::validate(s.vertices.data(), s.vertex_count, V, bad_vertex);
  } else {
    return ShapeError::kTooManyVertices;  // a circles-only shape holds no polygon
  }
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
  if (V == 0 || s.kind == ShapeKind::kCircle) return s.circle;
  if constexpr (V > 0) {
    return polygon::boundingCircle(s.vertices.data(), s.vertex_count);
  } else {
    return s.circle;
  }
}

/// Signed distance (metres) from link `link` (0 upper arm, 1 forearm) of pose to the shape's
/// forbidden region, measured from the link's axis and inflated by `inflation` (link radius
/// plus clearance for a collision margin): negative means collision.
template <std::size_t V>
double linkMargin(const BasicShape<V>& s, const ArmPose& pose, int link, double inflation) {
  const Point2 a = link == 0 ? Point2::Zero() : pose.elbow;
  const Point2 b = link == 0 ? pose.elbow : pose.tip;
  if (V == 0 || s.kind == ShapeKind::kCircle) {
    return pointSegmentDistance(Point2(s.circle.x, s.circle.y), a, b) - s.circle.radius - inflation;
  }
  if constexpr (V > 0) {
    const double d = polygon::segmentSignedDistance(s.vertices.data(), s.vertex_count, s.keepIn(), a, b);
    // With inflation 0 a touching axis (d == 0) is free; only a proper overlap (d < 0) collides.
    return d - inflation;
  } else {
    return 0.0;
  }
}

/// Collision margin of a configuration against one shape: min over links of linkMargin with
/// the link radius plus clearance. Negative = collision; 0 = touching (free).
template <std::size_t V>
double configurationMargin(const Robot& robot, const ArmPose& pose, const BasicShape<V>& s, double clearance) {
  if (s.kind == ShapeKind::kCircle) return configurationMargin(robot, pose, s.circle, clearance);
  return std::min(linkMargin(s, pose, 0, robot.link_radius[0] + clearance),
                  linkMargin(s, pose, 1, robot.link_radius[1] + clearance));
}

/// Is the configuration free of the shape (configurationMargin >= 0)? The same answer for
/// less: a link whose axis stays clear of a polygon by more than its inflation (segmentClearBy,
/// which skips the edges whose bounding boxes are far) needs no exact distance.
template <std::size_t V>
bool configurationFree(const Robot& robot, const ArmPose& pose, const BasicShape<V>& s, double clearance) {
  if constexpr (V > 0) {
    if (s.kind != ShapeKind::kCircle) {
      for (int link = 0; link < 2; ++link) {
        const double inflation = robot.link_radius[link] + clearance;
        const Point2 a = link == 0 ? Point2::Zero() : pose.elbow;
        const Point2 b = link == 0 ? pose.elbow : pose.tip;
        if (!polygon::segmentClearBy(s.vertices.data(), s.vertex_count, s.keepIn(), a, b, inflation) &&
            linkMargin(s, pose, link, inflation) < 0.0)
          return false;
      }
      return true;
    }
  }
  return configurationMargin(robot, pose, s, clearance) >= 0.0;
}

namespace detail {

/// Does the straight motion's q1 range [q1_lo, q1_hi] meet the q1 where the upper arm collides
/// with the polygon, or where the elbow comes within the forearm's inflation of it (both exact,
/// closed-form arcs)? Defined in detail/shape_column.hpp.
template <std::size_t V>
bool linkArcsMeet(const Robot& robot, const BasicShape<V>& s, double clearance, double q1_lo, double q1_hi);

}  // namespace detail

/// Certified check of the straight joint motion a -> b against one polygon or fence: true
/// only when proven collision-free along the whole motion. The upper arm, and the elbow coming
/// within the forearm's inflation of the region, are decided exactly (closed-form q1 sets).
/// With the elbow clear, the forearm can only come near the region through an edge, so the
/// rest is interval subdivision on the distance from the forearm to the edges, in the
/// forearm's own frame: there each vertex moves along a curve p(t) with |p''| <= M (as for a
/// circle's centre, see motionFree), so over a span |t - tm| <= h an edge stays within
/// M h^2 / 2 of the hull of its ends' straight sweeps p(tm) +- h p'(tm), whose distance from the
/// forearm is exact; a span is free when that distance minus M h^2 / 2 (or the first-order
/// bound, the margin minus L1 |dq1| + L2 |dq1 + dq2| times h) reaches the inflation. A
/// motion that comes within `tol` metres, or needs more than max_evaluations, is reported as
/// not free (conservative).
template <std::size_t V>
bool polygonMotionFree(const Robot& robot, const BasicShape<V>& s, double clearance, const JointVector& a,
                       const JointVector& b, double tol = 1e-10, int max_evaluations = 200000) {
  if (s.kind != ShapeKind::kKeepIn) {
    // Broad phase: a motion that never comes near the enclosing circle cannot touch the polygon.
    if (motionFree(robot, polygon::boundingCircle(s.vertices.data(), s.vertex_count), clearance, a, b, tol))
      return true;
  }
  const double q1_lo = std::min(a.x(), b.x()), q1_hi = std::max(a.x(), b.x());
  if (detail::linkArcsMeet(robot, s, clearance, q1_lo, q1_hi)) return false;
  const double l1 = robot.link_length[0], l2 = robot.link_length[1];
  const double delta = robot.link_radius[1] + clearance;
  const JointVector dq = b - a;
  const double w = dq.x() + dq.y();
  const double e1 = l1 * std::fabs(dq.x());
  const double speed = e1 + l2 * std::fabs(w);
  const std::size_t n = s.vertex_count;
  const Point2* v = s.vertices.data();
  double far = 0.0;  // |p| <= |v| + L1 for every vertex
  for (std::size_t i = 0; i < n; ++i) far = std::max(far, v[i].norm());
  const double m2 = w * w * (far + l1) + 2.0 * std::fabs(w) * e1 + e1 * std::fabs(dq.x());
  const Point2 f0(0.0, 0.0), f1(l2, 0.0);
  auto cross = [](const Point2& x, const Point2& y) { return x.x() * y.y() - x.y() * y.x(); };
  auto inTriangle = [&](const Point2& p, const Point2& x, const Point2& y, const Point2& z) {
    const double d1 = cross(y - x, p - x), d2 = cross(z - y, p - y), d3 = cross(x - z, p - z);
    return (d1 >= 0.0 && d2 >= 0.0 && d3 >= 0.0) || (d1 <= 0.0 && d2 <= 0.0 && d3 <= 0.0);
  };
  struct Span { double t0, t1; };
  Span stack[64];
  int top = 0;
  stack[top++] = Span{0.0, 1.0};
  int evaluations = 0;
  // Vertex positions and velocities in the forearm's frame at one instant.
  Point2 pos[V > 0 ? V : 1], vel[V > 0 ? V : 1];
  double dist[V > 0 ? V : 1];  // each edge's distance from the forearm at the span's middle
  while (top > 0) {
    const Span sp = stack[--top];
    const double tm = 0.5 * (sp.t0 + sp.t1), h = 0.5 * (sp.t1 - sp.t0);
    if (++evaluations > max_evaluations) return false;
    const double q1 = a.x() + tm * dq.x(), fa = q1 + a.y() + tm * dq.y();
    const double c1 = std::cos(q1), s1 = std::sin(q1), cf = std::cos(fa), sf = std::sin(fa);
    const Point2 elbow = l1 * Point2(c1, s1);
    const Point2 e_dot = (l1 * dq.x()) * Point2(-s1, c1);
    const Point2 r_e(cf * e_dot.x() + sf * e_dot.y(), -sf * e_dot.x() + cf * e_dot.y());
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 rel = v[i] - elbow;
      pos[i] = Point2(cf * rel.x() + sf * rel.y(), -sf * rel.x() + cf * rel.y());
      vel[i] = -w * Point2(-pos[i].y(), pos[i].x()) - r_e;
    }
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      dist[i] = detail::segmentSegmentDistance(f0, f1, pos[i], pos[(i + 1) % n]);
      m = std::min(m, dist[i]);
    }
    m -= delta;
    if (m < 0.0) return false;  // a witness
    if (m - speed * h >= 0.0) continue;
    // The second-order bound, for the edges the first-order one cannot settle (each edge that
    // keeps clear by either bound keeps clear over the whole span).
    double second = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n && second - delta - 0.5 * m2 * h * h >= 0.0; ++i) {
      if (dist[i] - delta - speed * h >= 0.0) continue;
      const std::size_t j = (i + 1) % n;
      // The hull of the four swept ends: the forearm's distance to it (0 when it meets it).
      const Point2 q[4] = {pos[i] - h * vel[i], pos[i] + h * vel[i], pos[j] + h * vel[j], pos[j] - h * vel[j]};
      double d = std::numeric_limits<double>::infinity();
      for (int x = 0; x < 4 && d > 0.0; ++x)
        for (int y = x + 1; y < 4; ++y) d = std::min(d, detail::segmentSegmentDistance(f0, f1, q[x], q[y]));
      for (int x = 0; x < 4 && d > 0.0; ++x)
        if (inTriangle(f0, q[x], q[(x + 1) % 4], q[(x + 2) % 4])) d = 0.0;
      second = std::min(second, d);
    }
    if (second - delta - 0.5 * m2 * h * h >= 0.0) continue;
    if ((speed * h < tol && 0.5 * m2 * h * h < tol) || m < tol || top + 2 > 64) return false;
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
  if constexpr (V > 0) {
    return polygonMotionFree(robot, s, clearance, a, b, tol);
  } else {
    return false;  // not reached: a circles-only shape holds no polygon
  }
}

}  // namespace scara_planner

#include "scara_planner/detail/shape_column.hpp"  // detail::linkArcsMeet
