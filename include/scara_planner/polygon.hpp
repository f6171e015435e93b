// Exact planar geometry of simple polygons for the collision model: validation, containment,
// distances from the links' axes, and the rule that decides a collision. A polygon obstacle
// forbids its interior and boundary; a keep-in polygon (the cell fence) forbids its outside.
// A link (axis segment, inflation delta = link radius + clearance) collides when its axis
// comes closer than delta to the forbidden region; with delta = 0, when the axis meets the
// forbidden region's open part (the interior of an obstacle, the outside of a fence), so that
// touching is never a collision.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "scara_planner/collision.hpp"
#include "scara_planner/types.hpp"

namespace scara_planner {

/// Why a polygon (or box) is refused; kNone when it is valid.
enum class ShapeError : std::uint8_t {
  kNone = 0,
  kTooFewVertices,     ///< fewer than 3 vertices
  kTooManyVertices,    ///< more than the compile-time vertex capacity
  kNonFinite,          ///< a NaN or infinite coordinate, radius, size or angle
  kOutOfRange,         ///< a coordinate or size beyond kMaxCoordinate
  kNegativeRadius,     ///< a circle with a negative radius
  kRepeatedVertex,     ///< two consecutive vertices (also the last and the first) coincide
  kZeroArea,           ///< all vertices on one line (or an area below 1e-12 of the extent squared)
  kSelfIntersecting,   ///< two edges cross or touch away from their shared vertex
  kBadSize,            ///< a box with a width or height that is not positive
  kBadHeight,          ///< a height that is NaN or negative
};

/// Sentence for a shape error, for messages that also name the offending key and vertex.
constexpr const char* toString(ShapeError e) {
  switch (e) {
    case ShapeError::kNone: return "valid";
    case ShapeError::kTooFewVertices: return "a polygon needs at least 3 vertices";
    case ShapeError::kTooManyVertices: return "more vertices than the polygon capacity";
    case ShapeError::kNonFinite: return "a value is not finite";
    case ShapeError::kOutOfRange: return "a coordinate or size exceeds 1e6 m";
    case ShapeError::kNegativeRadius: return "the radius is negative";
    case ShapeError::kRepeatedVertex: return "two consecutive vertices are equal";
    case ShapeError::kZeroArea: return "the polygon has zero area";
    case ShapeError::kSelfIntersecting: return "two edges of the polygon cross (it is not simple)";
    case ShapeError::kBadSize: return "box width and height must be positive";
    case ShapeError::kBadHeight: return "the height must be a non-negative number";
  }
  return "invalid shape";
}

namespace polygon {

inline double cross(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Twice the signed area (positive: counter-clockwise).
inline double doubleArea(const Point2* v, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += cross(v[i], v[(i + 1) % n]);
  return s;
}

/// Do the closed segments [a, b] and [c, d] share a point?
inline bool segmentsTouch(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return detail::segmentSegmentDistance(a, b, c, d) == 0.0;
}

/// Checks a vertex list: count, finiteness, range, repeated consecutive vertices, area and
/// simplicity (no two edges meet except adjacent edges at their shared vertex). *bad_vertex
/// (optional) receives the index of the first vertex involved.
inline ShapeError validate(const Point2* v, std::size_t n, std::size_t capacity, std::size_t* bad_vertex = nullptr) {
  auto fail = [&](ShapeError e, std::size_t i) {
    if (bad_vertex) *bad_vertex = i;
    return e;
  };
  if (n < 3) return fail(ShapeError::kTooFewVertices, 0);
  if (n > capacity) return fail(ShapeError::kTooManyVertices, capacity);
  double extent = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isFinite(v[i].x()) || !isFinite(v[i].y())) return fail(ShapeError::kNonFinite, i);
    if (std::fabs(v[i].x()) > kMaxCoordinate || std::fabs(v[i].y()) > kMaxCoordinate)
      return fail(ShapeError::kOutOfRange, i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] == v[(i + 1) % n]) return fail(ShapeError::kRepeatedVertex, (i + 1) % n);
    extent = std::max(extent, (v[i] - v[0]).norm());
  }
  // All vertices on one line: zero area (before the simplicity test, which would call its
  // folded-back edges crossing).
  {
    std::size_t far = 1;
    for (std::size_t i = 1; i < n; ++i)
      if ((v[i] - v[0]).norm() > (v[far] - v[0]).norm()) far = i;
    const Point2 axis = v[far] - v[0];
    bool collinear = true;
    for (std::size_t i = 1; i < n && collinear; ++i)
      collinear = std::fabs(cross(axis, v[i] - v[0])) <= 1e-12 * axis.squaredNorm();
    if (collinear) return fail(ShapeError::kZeroArea, 0);
  }
  // Any two non-adjacent edges must be disjoint; adjacent edges may share only their vertex.
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = v[i];
    const Point2& b = v[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point2& c = v[j];
      const Point2& d = v[(j + 1) % n];
      const bool next = j == i + 1, prev = (j + 1) % n == i;
      if (next || prev) {
        // Adjacent: they overlap beyond the shared vertex only when folded back on each other.
        const Point2 shared = next ? b : a;
        const Point2 u = (next ? a : b) - shared, w = (next ? d : c) - shared;
        if (cross(u, w) == 0.0 && u.dot(w) > 0.0) return fail(ShapeError::kSelfIntersecting, next ? j : i);
        continue;
      }
      if (segmentsTouch(a, b, c, d)) return fail(ShapeError::kSelfIntersecting, j);
    }
  }
  if (std::fabs(doubleArea(v, n)) <= 2e-12 * extent * extent) return fail(ShapeError::kZeroArea, 0);
  return ShapeError::kNone;
}

/// Distance from p to the polygon's boundary.
inline double boundaryDistance(const Point2* v, std::size_t n, const Point2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) d = std::min(d, pointSegmentDistance(p, v[i], v[(i + 1) % n]));
  return d;
}

/// Distance from the segment [a, b] to the polygon's boundary (0 when they meet).
inline double boundaryDistance(const Point2* v, std::size_t n, const Point2& a, const Point2& b) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n && d > 0.0; ++i)
    d = std::min(d, detail::segmentSegmentDistance(a, b, v[i], v[(i + 1) % n]));
  return d;
}

/// Crossing-number test for a point known not to lie on the boundary: inside?
inline bool crossingInside(const Point2* v, std::size_t n, const Point2& p) {
  bool in = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = v[i];
    const Point2& b = v[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) in = !in;
    }
  }
  return in;
}

/// Is p strictly inside (not on the boundary)?
inline bool strictlyInside(const Point2* v, std::size_t n, const Point2& p) {
  if (boundaryDistance(v, n, p) == 0.0) return false;
  return crossingInside(v, n, p);
}

/// Is p in the open forbidden region: strictly inside an obstacle, strictly outside a fence?
inline bool inOpenRegion(const Point2* v, std::size_t n, bool keep_in, const Point2& p) {
  if (boundaryDistance(v, n, p) == 0.0) return false;
  return crossingInside(v, n, p) != keep_in;
}

/// Does the segment [a, b] meet the open forbidden region? The boundary cuts the segment into
/// pieces that lie wholly inside or outside; the middle of each piece decides it.
inline bool segmentMeetsOpenRegion(const Point2* v, std::size_t n, bool keep_in, const Point2& a, const Point2& b) {
  if (inOpenRegion(v, n, keep_in, a) || inOpenRegion(v, n, keep_in, b)) return true;
  // Parameters along [a, b] where it meets an edge; 2 per edge (an overlap's ends) at most.
  constexpr std::size_t kMax = 2 * 64 + 2;
  double t[kMax];
  std::size_t m = 0;
  t[m++] = 0.0;
  t[m++] = 1.0;
  const Point2 r = b - a;
  const double rr = r.squaredNorm();
  if (!(rr > 0.0)) return false;
  for (std::size_t i = 0; i < n && m + 2 <= kMax; ++i) {
    const Point2& c = v[i];
    const Point2& d = v[(i + 1) % n];
    const Point2 s = d - c;
    const double den = cross(r, s);
    if (den != 0.0) {
      const double tt = cross(c - a, s) / den, uu = cross(c - a, r) / den;
      if (tt > 0.0 && tt < 1.0 && uu >= 0.0 && uu <= 1.0) t[m++] = tt;
    } else if (cross(c - a, r) == 0.0) {  // collinear: the overlap's ends
      const double t0 = (c - a).dot(r) / rr, t1 = (d - a).dot(r) / rr;
      if (t0 > 0.0 && t0 < 1.0) t[m++] = t0;
      if (t1 > 0.0 && t1 < 1.0) t[m++] = t1;
    }
  }
  if (m == 2) return false;  // no crossing: both ends decided it
  std::sort(t, t + m);
  for (std::size_t k = 0; k + 1 < m; ++k) {
    if (!(t[k + 1] > t[k])) continue;
    if (inOpenRegion(v, n, keep_in, a + (0.5 * (t[k] + t[k + 1])) * r)) return true;
  }
  return false;
}

/// Signed clearance of the segment [a, b] from the forbidden region: its distance from the
/// region when it stays out of the open region; else negative: minus its distance from the
/// boundary when it lies wholly in the region, minus the depth of its deeper end when it
/// crosses the boundary (lower bounds on the penetration, never 0: -tiny at least).
inline double segmentSignedDistance(const Point2* v, std::size_t n, bool keep_in, const Point2& a, const Point2& b) {
  const double d = boundaryDistance(v, n, a, b);
  if (d > 0.0) return crossingInside(v, n, a) == keep_in ? d : -d;  // wholly on one side
  if (!segmentMeetsOpenRegion(v, n, keep_in, a, b)) return 0.0;  // touching from outside
  double depth = 0.0;
  if (inOpenRegion(v, n, keep_in, a)) depth = std::max(depth, boundaryDistance(v, n, a));
  if (inOpenRegion(v, n, keep_in, b)) depth = std::max(depth, boundaryDistance(v, n, b));
  return -std::max(depth, std::numeric_limits<double>::min());
}

/// Is segmentSignedDistance(v, n, keep_in, a, b) > need (need >= 0)? The same answer for less:
/// an edge whose bounding box lies farther than need from the segment's is not measured.
inline bool segmentClearBy(const Point2* v, std::size_t n, bool keep_in, const Point2& a, const Point2& b,
                           double need) {
  const Point2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  const double need2 = need * need;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = v[i];
    const Point2& q = v[(i + 1) % n];
    const double gx = std::max({0.0, std::min(p.x(), q.x()) - hi.x(), lo.x() - std::max(p.x(), q.x())});
    const double gy = std::max({0.0, std::min(p.y(), q.y()) - hi.y(), lo.y() - std::max(p.y(), q.y())});
    if (gx * gx + gy * gy > need2) continue;  // the boxes' gap bounds the distance from below
    if (!(detail::segmentSegmentDistance(a, b, p, q) > need)) return false;
  }
  // Every edge is farther than need >= 0: the segment lies wholly on one side.
  return crossingInside(v, n, a) == keep_in;
}

/// Does the link axis [a, b] inflated by delta collide with the polygon (see the file comment)?
inline bool segmentCollides(const Point2* v, std::size_t n, bool keep_in, const Point2& a, const Point2& b,
                            double delta) {
  const double d = boundaryDistance(v, n, a, b);
  if (d < delta) return true;
  if (d > 0.0) return crossingInside(v, n, a) != keep_in;
  return segmentMeetsOpenRegion(v, n, keep_in, a, b);
}

/// Does the point p inflated by delta collide (a link end that decides a whole column)?
inline bool pointCollides(const Point2* v, std::size_t n, bool keep_in, const Point2& p, double delta) {
  const double d = boundaryDistance(v, n, p);
  if (d < delta) return true;
  return d > 0.0 && crossingInside(v, n, p) != keep_in;
}

/// The smallest circle about the vertices' bounding-box centre that holds every vertex.
inline CircleObstacle boundingCircle(const Point2* v, std::size_t n) {
  Point2 lo = v[0], hi = v[0];
  for (std::size_t i = 1; i < n; ++i) {
    lo = lo.cwiseMin(v[i]);
    hi = hi.cwiseMax(v[i]);
  }
  const Point2 c = 0.5 * (lo + hi);
  double r = 0.0;
  for (std::size_t i = 0; i < n; ++i) r = std::max(r, (v[i] - c).norm());
  // Rounding of the norms must never leave a vertex outside.
  return CircleObstacle{c.x(), c.y(), r * (1.0 + 1e-12) + 1e-12};
}

}  // namespace polygon
}  // namespace scara_planner
