// Independent reference implementations ("test oracles") for the SCARA
// motion-planning library.
//
// This header deliberately depends on nothing but the C++17 standard library
// and shares no code with the library under test: its purpose is to catch the
// library's bugs, so it must not inherit them.  Speed matters only as far as
// it keeps tests quick; correctness and rigour come first.
//
// Conventions (mirroring the problem statement):
//   * q1 = upper-arm angle from +X, q2 = forearm angle relative to the upper
//     arm.  Elbow E = l1 (cos q1, sin q1), tip T = E + l2 (cos(q1+q2),
//     sin(q1+q2)).  Link 1 = segment O-E (capsule half-width r1), link 2 =
//     segment E-T (half-width r2).
//   * margin = min over circles and links of
//       dist(circle centre, link segment) - (R + r_k + clearance),
//     and over polygons (RefPolygon: obstacles, and keep-in fences whose
//     outside is forbidden) and links of
//       min over axis points p of sd(p) - (r_k + clearance),
//     sd(p) = signed distance of p from the forbidden region (negative in
//     its open part).  A configuration collides iff margin < 0 (touching is
//     not a collision); with r_k + clearance = 0 a link collides with a
//     polygon iff its axis meets the polygon's interior (a fence: iff some
//     axis point lies strictly outside).  Every pair margin is 1-Lipschitz in
//     the Hausdorff distance of the link axes, which is what the subdivision
//     classifiers below rely on.
//   * Grid: n1 = (hi1-lo1)/s1 columns, n2 = (hi2-lo2)/s2 rows; cell (col,row)
//     is the closed box [lo1+col*s1, lo1+(col+1)*s1] x [lo2+row*s2,
//     lo2+(row+1)*s2]; id = row*n1 + col + 1.
//
// Tolerance semantics used throughout: results that hinge on the sign of a
// margin within `tol` of zero are reported as "ambiguous" (or, for segment
// checks, resolved leniently as documented), because an exact-arithmetic
// answer there depends on floating-point rounding that the library may
// legitimately do differently.  Tests should skip or accept either answer in
// those cases.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace scara_planner_ref {

// ---------------------------------------------------------------------------
// Public data types
// ---------------------------------------------------------------------------

struct RefRobot {
  double l1, l2, r1 = 0, r2 = 0;
  double lo1, hi1, lo2, hi2;
};

struct RefCircle {
  double x, y, r;
};

// A simple polygon (edges do not cross), vertices in either orientation.
// keep_in = false: an obstacle, its interior and boundary forbidden;
// keep_in = true: a fence, its outside forbidden (every link must stay in).
struct RefPolygon {
  std::vector<std::array<double, 2>> vertices;
  bool keep_in = false;
};

// Everything the arm must avoid: circles, polygon obstacles and fences.
struct RefWorld {
  std::vector<RefCircle> circles;
  std::vector<RefPolygon> polygons;
};

enum class RefVerdict { kFree, kBlocked, kAmbiguous };

// Detailed outcome of the rigorous conservative cell classifier.
struct RefCellResult {
  RefVerdict verdict = RefVerdict::kFree;
  // Configuration with margin < -tol inside the cell (valid iff kBlocked).
  double witness_q1 = std::numeric_limits<double>::quiet_NaN();
  double witness_q2 = std::numeric_limits<double>::quiet_NaN();
  double witness_margin = std::numeric_limits<double>::quiet_NaN();
  std::size_t evaluations = 0;  // boxes/points evaluated
  bool work_cap_hit = false;    // kAmbiguous because the cap was reached
};

struct RefSegmentCheck {
  // true  => proven: margin >= -tol at every t in [0,1] (up to fp rounding).
  // false => either a point with margin < -tol was found (witness_t is set),
  //          or the work cap was reached before either could be shown
  //          (work_cap_hit, witness_t is NaN): "not proven free".
  bool collision_free;
  // Rigorous lower bound on min_t margin(q(t)).  When the search stopped
  // early (witness or cap) it covers the unexplored pieces with their
  // parent's bound, so it stays rigorous but may be loose.
  double min_margin_lower_bound;
  // t of the collision witness, NaN if none was found.
  double witness_t;
  // Margin at witness_t (NaN if no witness).
  double witness_margin = std::numeric_limits<double>::quiet_NaN();
  std::size_t evaluations = 0;
  bool work_cap_hit = false;
};

struct RefDijkstraResult {
  bool found;
  double cost;                // +inf if not found
  std::size_t reachable;      // cells reachable from start (start included)
  std::vector<int> ids;       // start ... goal, empty if not found
};

struct RefGridDims {
  int n1, n2;
};

// ---------------------------------------------------------------------------
// Internals
// ---------------------------------------------------------------------------
namespace detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Work caps.  Cells: the brief's 200000 evaluations.  Segments get more
// because an exactly grazing contact (margin touching 0 with zero slope)
// costs ~ l/(sqrt(curvature * tol)) pieces with a first-order bound
// (~1e5 for tol = 1e-9 in the self-test); 1e6 pieces is still ~50 ms.
constexpr std::size_t kCellWorkCap = 200000;
constexpr std::size_t kSegmentWorkCap = 1000000;

// Chord length of a unit-radius arc of angle h: 2 sin(h/2) <= h.  Clamped at
// h >= pi where the chord reaches the diameter (2) -- larger rotations cannot
// move a point further than the diameter of its circle.  Monotone in |h|, so
// the chord of the box half-width bounds the chord of every rotation inside.
inline double chordFactor(double h) {
  return 2.0 * std::sin(0.5 * std::min(std::fabs(h), kPi));
}

// Largest distance from the origin of any link-2 point over q2 in [q2lo,q2hi]
// (any q1).  A link-2 point is E + u l2 dir with u in [0,1]; its norm is a
// convex function of u, so the max is at an endpoint: |E| = l1 or
// |T| = sqrt(l1^2 + l2^2 + 2 l1 l2 cos q2).  cos has its maxima at 2*pi*k,
// so over an interval it is maximal either at such a point inside or at an
// endpoint.
inline double maxRadiusLink2(double l1, double l2, double q2lo, double q2hi) {
  double cmax;
  const double k = std::ceil(q2lo / (2.0 * kPi));
  if (2.0 * kPi * k <= q2hi) {
    cmax = 1.0;
  } else {
    cmax = std::max(std::cos(q2lo), std::cos(q2hi));
  }
  const double tip2 = l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * cmax;
  return std::max(l1, std::sqrt(std::max(0.0, tip2)));
}

// Lipschitz bounds on |margin_k(q) - margin_k(c)| over the box
// |q1-c1| <= h1, |q2-c2| <= h2 (q2 range [q2lo,q2hi] of that box).
//
// Argument.  dist(p, S) is 1-Lipschitz in the Hausdorff distance between
// segments, and the Hausdorff distance between link k at c and at q is at
// most max_u |P_u(q) - P_u(c)| over corresponding points P_u.  Move from c to
// q in two steps that stay in the (convex) box:
//   (a) change q2 with q1 fixed: link 1 does not move; a link-2 point at
//       fraction u rotates about E on a circle of radius u*l2, so it moves by
//       the chord u*l2*chord(|dq2|) <= l2*chord(h2);
//   (b) change q1: the whole arm rotates rigidly about O; a point at radius
//       rho moves by rho*chord(|dq1|).  Link-1 points have rho <= l1; link-2
//       points have rho <= maxRadiusLink2(q2 range) (<= l1 + l2).
// Triangle inequality:
//   link 1: |dm| <= l1 * chord(h1)
//   link 2: |dm| <= Rmax(q2 range) * chord(h1) + l2 * chord(h2)
// The plain statement |dq1|*(L1+L2) + |dq2|*L2 is the loosest form of this
// (chord(h) <= h, Rmax <= l1+l2).  Capsule radii and clearance are constants
// and do not affect the bound.
inline void boxBounds(const RefRobot& robot, double q2lo, double q2hi,
                      double h1, double h2, double* bound_link1,
                      double* bound_link2) {
  const double c1 = chordFactor(h1);
  const double c2 = chordFactor(h2);
  *bound_link1 = robot.l1 * c1;
  *bound_link2 =
      maxRadiusLink2(robot.l1, robot.l2, q2lo, q2hi) * c1 + robot.l2 * c2;
}

inline double distPointSegment(double px, double py, double ax, double ay,
                               double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double wx = px - ax, wy = py - ay;
  const double len2 = dx * dx + dy * dy;
  double t = 0.0;
  if (len2 > 0.0) t = std::min(1.0, std::max(0.0, (wx * dx + wy * dy) / len2));
  const double ex = wx - t * dx, ey = wy - t * dy;
  return std::sqrt(ex * ex + ey * ey);
}

struct ArmPose {
  double ex, ey, tx, ty;
};

inline ArmPose armPose(const RefRobot& robot, double q1, double q2) {
  ArmPose p;
  p.ex = robot.l1 * std::cos(q1);
  p.ey = robot.l1 * std::sin(q1);
  const double a = q1 + q2;
  p.tx = p.ex + robot.l2 * std::cos(a);
  p.ty = p.ey + robot.l2 * std::sin(a);
  return p;
}

// ---------------------------------------------------------------------------
// Polygon geometry (own implementation: orientation tests, winding number,
// point/segment distances).  Polygon region = interior plus boundary.
// ---------------------------------------------------------------------------

// Twice the signed area of the triangle (a, b, c): > 0 when c lies left of a->b.
inline double orient(double ax, double ay, double bx, double by, double cx,
                     double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// c, known collinear with [a, b], lies within its bounding box.
inline bool withinBox(double ax, double ay, double bx, double by, double cx,
                      double cy) {
  return std::min(ax, bx) <= cx && cx <= std::max(ax, bx) &&
         std::min(ay, by) <= cy && cy <= std::max(ay, by);
}

// Do the closed segments [a, b] and [c, d] share a point?
inline bool segmentsMeet(double ax, double ay, double bx, double by, double cx,
                         double cy, double dx, double dy) {
  const double o1 = orient(ax, ay, bx, by, cx, cy);
  const double o2 = orient(ax, ay, bx, by, dx, dy);
  const double o3 = orient(cx, cy, dx, dy, ax, ay);
  const double o4 = orient(cx, cy, dx, dy, bx, by);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) &&
      ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  if (o1 == 0 && withinBox(ax, ay, bx, by, cx, cy)) return true;
  if (o2 == 0 && withinBox(ax, ay, bx, by, dx, dy)) return true;
  if (o3 == 0 && withinBox(cx, cy, dx, dy, ax, ay)) return true;
  if (o4 == 0 && withinBox(cx, cy, dx, dy, bx, by)) return true;
  return false;
}

// Distance between the closed segments [a, b] and [c, d]: 0 when they meet,
// else the least of the four endpoint-to-segment distances (the closest pair
// of two disjoint segments always involves an endpoint).
inline double distSegmentSegment(double ax, double ay, double bx, double by,
                                 double cx, double cy, double dx, double dy) {
  if (segmentsMeet(ax, ay, bx, by, cx, cy, dx, dy)) return 0.0;
  return std::min(std::min(distPointSegment(ax, ay, cx, cy, dx, dy),
                           distPointSegment(bx, by, cx, cy, dx, dy)),
                  std::min(distPointSegment(cx, cy, ax, ay, bx, by),
                           distPointSegment(dx, dy, ax, ay, bx, by)));
}

// A polygon as the reference stores it: vertices, the sign of its forbidden
// side and an enclosing circle (for culling).
struct PolyData {
  std::vector<double> x, y;
  // +1: obstacle (interior and boundary forbidden); -1: keep-in fence
  // (outside forbidden).
  double sigma = 1.0;
  double cx = 0, cy = 0, rad = 0;
};

inline std::size_t polySize(const PolyData& P) { return P.x.size(); }

// Winding number of the closed vertex chain around p (meaningful off the
// boundary; for a simple polygon 0 outside, +-1 inside).
inline int windingNumber(const PolyData& P, double px, double py) {
  const std::size_t n = polySize(P);
  int w = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    const double x0 = P.x[i], y0 = P.y[i], x1 = P.x[k], y1 = P.y[k];
    if (y0 <= py) {
      if (y1 > py && orient(x0, y0, x1, y1, px, py) > 0) ++w;
    } else if (y1 <= py && orient(x0, y0, x1, y1, px, py) < 0) {
      --w;
    }
  }
  return w;
}

inline double pointBoundaryDist(const PolyData& P, double px, double py) {
  const std::size_t n = polySize(P);
  double d = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    d = std::min(d, distPointSegment(px, py, P.x[i], P.y[i], P.x[k], P.y[k]));
  }
  return d;
}

// Signed distance of p from the forbidden region's boundary, negative inside
// the open forbidden region: sigma * (distance to the boundary, negated inside
// the polygon).  1-Lipschitz in p.
inline double signedForbidden(const PolyData& P, double px, double py) {
  const double e = pointBoundaryDist(P, px, py);
  if (e == 0.0) return 0.0;
  const bool inside = windingNumber(P, px, py) != 0;
  return P.sigma * (inside ? -e : e);
}

inline double segmentBoundaryDist(const PolyData& P, double ax, double ay,
                                  double bx, double by) {
  const std::size_t n = polySize(P);
  double d = kInf;
  for (std::size_t i = 0; i < n && d > 0.0; ++i) {
    const std::size_t k = (i + 1) % n;
    d = std::min(d, distSegmentSegment(ax, ay, bx, by, P.x[i], P.y[i], P.x[k],
                                       P.y[k]));
  }
  return d;
}

// Real roots of A t^2 + B t + C in [0, 1] (slightly beyond, clamped), plus the
// parabola's apex (a near-double root that rounding made complex) when it lies
// there.  A superset of candidate points is harmless: each is a real point.
inline void pushRoots(double A, double B, double C, std::vector<double>* out) {
  auto keep = [&](double t) {
    if (std::isfinite(t) && t >= -1e-12 && t <= 1.0 + 1e-12)
      out->push_back(std::min(1.0, std::max(0.0, t)));
  };
  const double scale = std::fabs(A) + std::fabs(B) + std::fabs(C);
  if (!(scale > 0.0)) return;  // identically zero: no isolated root
  if (std::fabs(A) <= 1e-14 * scale) {
    if (B != 0.0) keep(-C / B);
    return;
  }
  keep(-B / (2.0 * A));
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return;
  const double sq = std::sqrt(disc);
  const double qq = -0.5 * (B + (B >= 0 ? sq : -sq));
  keep(qq / A);
  if (qq != 0.0) keep(C / qq);
}

// min over t in [0, 1] of signedForbidden(a + t (b - a)), computed exactly
// (up to rounding): along the segment, the distance to the boundary is the
// lower envelope of the distances d_i(t) to the edges, each convex in t and
// piecewise the root of a quadratic (vertex c, line of the edge, vertex d).
// Within a stretch of the open forbidden region the envelope's maximum (the
// depth) is reached at a segment end, at a point where two d_i are equal, or
// on a flat stretch that ends at such a point or at the end of a quadratic
// piece.  All of those are candidates; the least signed value over them is
// the minimum.  Cost O(n^3): used only where the quick estimate is shallow.
inline double exactSegmentMinSigned(const PolyData& P, double ax, double ay,
                                    double bx, double by) {
  const std::size_t n = polySize(P);
  const double rx = bx - ax, ry = by - ay;
  const double rr = rx * rx + ry * ry;
  // Squared distance to edge i as up to three quadratics in t.
  struct Quad {
    double a, b, c;
  };
  std::vector<std::array<Quad, 3>> q(n);
  std::vector<double> cand{0.0, 1.0};
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    const double cx = P.x[i], cy = P.y[i], dx = P.x[k], dy = P.y[k];
    const double sx = dx - cx, sy = dy - cy, ss = sx * sx + sy * sy;
    const double wx = ax - cx, wy = ay - cy;
    const double vx = ax - dx, vy = ay - dy;
    q[i][0] = {rr, 2.0 * (wx * rx + wy * ry), wx * wx + wy * wy};
    q[i][1] = {rr, 2.0 * (vx * rx + vy * ry), vx * vx + vy * vy};
    const double k0 = sx * wy - sy * wx, k1 = sx * ry - sy * rx;
    q[i][2] = {k1 * k1 / ss, 2.0 * k0 * k1 / ss, k0 * k0 / ss};
    // Ends of the three pieces: projection parameter 0 and 1.
    const double u0 = (wx * sx + wy * sy) / ss, u1 = (rx * sx + ry * sy) / ss;
    if (u1 != 0.0) {
      for (double t : {-u0 / u1, (1.0 - u0) / u1})
        if (t >= 0.0 && t <= 1.0) cand.push_back(t);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (const Quad& qi : q[i])
        for (const Quad& qj : q[j])
          pushRoots(qi.a - qj.a, qi.b - qj.b, qi.c - qj.c, &cand);
  double m = kInf;
  for (double t : cand)
    m = std::min(m, signedForbidden(P, ax + t * rx, ay + t * ry));
  return m;
}

// Quick upper bound of min_t signedForbidden: the segment's ends and the
// middles of the pieces into which the polygon's edges cut it.
inline double quickSegmentMinSigned(const PolyData& P, double ax, double ay,
                                    double bx, double by) {
  const std::size_t n = polySize(P);
  const double rx = bx - ax, ry = by - ay;
  std::vector<double> ts{0.0, 1.0};
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    const double sx = P.x[k] - P.x[i], sy = P.y[k] - P.y[i];
    const double den = rx * sy - ry * sx;
    const double wx = P.x[i] - ax, wy = P.y[i] - ay;
    if (den != 0.0) {
      const double t = (wx * sy - wy * sx) / den, u = (wx * ry - wy * rx) / den;
      if (u >= -1e-9 && u <= 1.0 + 1e-9 && t > 0.0 && t < 1.0) ts.push_back(t);
    }
    const double rr = rx * rx + ry * ry;
    if (rr > 0.0) {  // the vertex's projection: splits near-tangent passes too
      const double t = (wx * rx + wy * ry) / rr;
      if (t > 0.0 && t < 1.0) ts.push_back(t);
    }
  }
  std::sort(ts.begin(), ts.end());
  double m = std::min(signedForbidden(P, ax, ay), signedForbidden(P, bx, by));
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    if (!(ts[k + 1] > ts[k])) continue;
    const double t = 0.5 * (ts[k] + ts[k + 1]);
    m = std::min(m, signedForbidden(P, ax + t * rx, ay + t * ry));
  }
  return m;
}

// Margin of the link axis [a, b] inflated by delta against a polygon or fence:
//   M = min over axis points p of signedForbidden(p) - delta,
// which is dist(axis, forbidden region) - delta where the axis stays out of
// the open forbidden region, and minus (depth + delta) where it enters it.
// M < 0 iff the link collides (for delta = 0: iff the axis meets the open
// forbidden region), and M is 1-Lipschitz in the Hausdorff distance of axes,
// like the circle margin.  Exact (up to rounding) whenever the result is
// >= quick_below; below it the value may be a quick estimate that is still
// >= the exact M (a point of the axis that deep exists).
inline double polygonLinkMargin(const PolyData& P, double ax, double ay,
                                double bx, double by, double delta,
                                double quick_below) {
  const double dB = segmentBoundaryDist(P, ax, ay, bx, by);
  if (dB > 0.0) {
    // The axis misses the boundary, so it lies wholly on one side.
    const double ha = signedForbidden(P, ax, ay);
    if (ha > 0.0) return dB - delta;
    const double u =
        std::min(std::min(ha, signedForbidden(P, bx, by)),
                 signedForbidden(P, 0.5 * (ax + bx), 0.5 * (ay + by))) -
        delta;
    if (u < quick_below) return u;
    return exactSegmentMinSigned(P, ax, ay, bx, by) - delta;
  }
  const double u = std::min(0.0, quickSegmentMinSigned(P, ax, ay, bx, by)) - delta;
  if (u < quick_below) return u;
  return std::min(0.0, exactSegmentMinSigned(P, ax, ay, bx, by)) - delta;
}

// Obstacles with the per-link inflations precomputed, and the list of
// (obstacle, link) "pairs" that can collide at all.  Pair p refers to
// obstacle p/2 and link (p%2)+1; obstacles 0 .. ncircles-1 are the circles,
// the rest the polygons (obstacles and fences).
struct Scene {
  std::vector<double> x, y;
  std::vector<double> rho1, rho2;  // R + r_k + clearance
  std::vector<PolyData> polys;
  double delta1 = 0, delta2 = 0;   // r_k + clearance
  // Polygon margins below this may be quick (non-exact) estimates; it is
  // below -tol wherever a classifier uses the scene (see polygonLinkMargin).
  double quick_below = -1e-7;
  std::vector<std::uint32_t> live_pairs;
  std::size_t obstacleCount() const { return x.size() + polys.size(); }
};

inline PolyData makePolyData(const RefPolygon& poly) {
  PolyData P;
  P.sigma = poly.keep_in ? -1.0 : 1.0;
  for (const auto& v : poly.vertices) {
    P.x.push_back(v[0]);
    P.y.push_back(v[1]);
  }
  const std::size_t n = P.x.size();
  for (std::size_t i = 0; i < n; ++i) {
    P.cx += P.x[i] / static_cast<double>(n);
    P.cy += P.y[i] / static_cast<double>(n);
  }
  for (std::size_t i = 0; i < n; ++i)
    P.rad = std::max(P.rad, std::hypot(P.x[i] - P.cx, P.y[i] - P.cy));
  // The polygon lies in its vertices' convex hull, inside this disc; the
  // slack covers the rounding of the norms.
  P.rad = P.rad * (1.0 + 1e-12) + 1e-12;
  return P;
}

// The quick-estimate threshold for a classifier run with tolerance tol.
inline double quickBelow(double tol) { return std::min(-1e-7, -2.0 * tol); }

inline Scene makeScene(const RefRobot& robot, const RefWorld& world,
                       double clearance, double quick_below = -1e-7) {
  Scene s;
  const std::vector<RefCircle>& circles = world.circles;
  const std::size_t n = circles.size();
  s.x.resize(n);
  s.y.resize(n);
  s.rho1.resize(n);
  s.rho2.resize(n);
  s.delta1 = robot.r1 + clearance;
  s.delta2 = robot.r2 + clearance;
  s.quick_below = quick_below;
  for (std::size_t j = 0; j < n; ++j) {
    s.x[j] = circles[j].x;
    s.y[j] = circles[j].y;
    s.rho1[j] = circles[j].r + robot.r1 + clearance;
    s.rho2[j] = circles[j].r + robot.r2 + clearance;
    // Global culling: link 1 lies in the disc of radius l1, link 2 in the
    // disc of radius l1 + l2, so dist >= |c| - reach.  A pair whose margin
    // is provably >= 0 everywhere never needs evaluating.  (Kept exact: a
    // pair whose inequality is tight is kept.)
    const double cn = std::sqrt(s.x[j] * s.x[j] + s.y[j] * s.y[j]);
    if (cn - robot.l1 - s.rho1[j] <= 0.0)
      s.live_pairs.push_back(static_cast<std::uint32_t>(2 * j));
    if (cn - (robot.l1 + robot.l2) - s.rho2[j] <= 0.0)
      s.live_pairs.push_back(static_cast<std::uint32_t>(2 * j + 1));
  }
  for (std::size_t k = 0; k < world.polygons.size(); ++k) {
    s.polys.push_back(makePolyData(world.polygons[k]));
    const PolyData& P = s.polys.back();
    const std::size_t j = n + k;
    // Same culling with the enclosing disc; a fence can block anywhere.
    const double cn = std::hypot(P.cx, P.cy);
    const bool fence = P.sigma < 0;
    if (fence || cn - robot.l1 - P.rad - s.delta1 <= 0.0)
      s.live_pairs.push_back(static_cast<std::uint32_t>(2 * j));
    if (fence || cn - (robot.l1 + robot.l2) - P.rad - s.delta2 <= 0.0)
      s.live_pairs.push_back(static_cast<std::uint32_t>(2 * j + 1));
  }
  return s;
}

inline Scene makeScene(const RefRobot& robot,
                       const std::vector<RefCircle>& circles,
                       double clearance) {
  return makeScene(robot, RefWorld{circles, {}}, clearance);
}

inline double pairMargin(const Scene& s, const ArmPose& p, std::uint32_t pair) {
  const std::size_t j = pair >> 1;
  const bool link2 = (pair & 1u) != 0u;
  if (j < s.x.size()) {
    if (!link2)
      return distPointSegment(s.x[j], s.y[j], 0.0, 0.0, p.ex, p.ey) - s.rho1[j];
    return distPointSegment(s.x[j], s.y[j], p.ex, p.ey, p.tx, p.ty) - s.rho2[j];
  }
  const PolyData& P = s.polys[j - s.x.size()];
  if (!link2)
    return polygonLinkMargin(P, 0.0, 0.0, p.ex, p.ey, s.delta1, s.quick_below);
  return polygonLinkMargin(P, p.ex, p.ey, p.tx, p.ty, s.delta2, s.quick_below);
}

// Full margin (all obstacles, not just live pairs: culled pairs are >= 0 and
// would not change a negative answer, but refMargin must return the true
// minimum).
inline double fullMargin(const Scene& s, const ArmPose& p) {
  double m = kInf;
  const std::uint32_t npairs = static_cast<std::uint32_t>(2 * s.obstacleCount());
  for (std::uint32_t q = 0; q < npairs; ++q) m = std::min(m, pairMargin(s, p, q));
  return m;
}

// Minimum over live pairs only; enough to decide "is it < 0".
inline double liveMargin(const Scene& s, const ArmPose& p) {
  double m = kInf;
  for (std::uint32_t q : s.live_pairs) m = std::min(m, pairMargin(s, p, q));
  return m;
}

// Reusable buffers so that classifying a whole grid does not reallocate.
struct CellWorkspace {
  struct Box {
    double c1, c2, h1, h2;
    std::uint32_t begin, size;  // slice of `arena`: pairs still undecided
  };
  std::vector<Box> stack;
  std::vector<std::uint32_t> arena;
};

inline RefCellResult classifyCellConservative(const RefRobot& robot,
                                              const Scene& scene, double q1a,
                                              double q1b, double q2a,
                                              double q2b, double tol,
                                              std::size_t max_evaluations,
                                              CellWorkspace& ws) {
  RefCellResult res;
  if (scene.live_pairs.empty()) return res;  // nothing can ever collide

  auto witness = [&](double q1, double q2, double m) {
    res.verdict = RefVerdict::kBlocked;
    res.witness_q1 = q1;
    res.witness_q2 = q2;
    res.witness_margin = m;
    return res;
  };

  // Cheap witness search first: most blocked cells collide at a corner or at
  // the centre, and finding that early skips the subdivision entirely.
  const double c1 = 0.5 * (q1a + q1b), c2 = 0.5 * (q2a + q2b);
  const double probes[5][2] = {{c1, c2}, {q1a, q2a}, {q1b, q2a}, {q1a, q2b}, {q1b, q2b}};
  for (const auto& pr : probes) {
    ++res.evaluations;
    const double m = liveMargin(scene, armPose(robot, pr[0], pr[1]));
    if (m < -tol) return witness(pr[0], pr[1], m);
  }

  // Branch and bound.  Each box carries the pairs not yet proven free on it;
  // a pair proven free on a box is free on all its sub-boxes, so children
  // only re-examine what is still open.  The list is stored in a shared
  // arena (both children reference the parent's filtered slice).
  ws.stack.clear();
  ws.arena.assign(scene.live_pairs.begin(), scene.live_pairs.end());
  ws.stack.push_back({c1, c2, 0.5 * (q1b - q1a), 0.5 * (q2b - q2a), 0u,
                      static_cast<std::uint32_t>(scene.live_pairs.size())});
  bool ambiguous = false;

  while (!ws.stack.empty()) {
    if (res.evaluations >= max_evaluations) {
      res.verdict = RefVerdict::kAmbiguous;
      res.work_cap_hit = true;
      return res;
    }
    const CellWorkspace::Box b = ws.stack.back();
    ws.stack.pop_back();
    ++res.evaluations;

    const ArmPose pose = armPose(robot, b.c1, b.c2);
    double bound1, bound2;
    boxBounds(robot, b.c2 - b.h2, b.c2 + b.h2, b.h1, b.h2, &bound1, &bound2);

    const std::uint32_t new_begin = static_cast<std::uint32_t>(ws.arena.size());
    bool open1 = false, open2 = false;
    for (std::uint32_t i = 0; i < b.size; ++i) {
      const std::uint32_t pair = ws.arena[b.begin + i];
      const double m = pairMargin(scene, pose, pair);
      if (m < -tol) return witness(b.c1, b.c2, m);
      const bool link2 = (pair & 1u) != 0u;
      if (m - (link2 ? bound2 : bound1) >= 0.0) continue;  // proven free here
      ws.arena.push_back(pair);
      (link2 ? open2 : open1) = true;
    }
    const std::uint32_t n_open = static_cast<std::uint32_t>(ws.arena.size()) - new_begin;
    if (n_open == 0) continue;

    const double worst_bound = std::max(open1 ? bound1 : 0.0, open2 ? bound2 : 0.0);
    if (worst_bound <= tol) {
      // Undecided although the box can only vary by <= tol: its minimum
      // margin lies in [-2 tol, tol).  Keep looking elsewhere for a real
      // witness; otherwise the cell ends up ambiguous.
      ambiguous = true;
      continue;
    }

    // Split the dimension that dominates the bound of the open pairs (link-1
    // pairs do not depend on q2 at all, so they never ask for a q2 split).
    const double term1 =
        (open2 ? maxRadiusLink2(robot.l1, robot.l2, b.c2 - b.h2, b.c2 + b.h2)
               : robot.l1) *
        chordFactor(b.h1);
    const double term2 = open2 ? robot.l2 * chordFactor(b.h2) : 0.0;
    if (term1 >= term2) {
      const double h = 0.5 * b.h1;
      ws.stack.push_back({b.c1 - h, b.c2, h, b.h2, new_begin, n_open});
      ws.stack.push_back({b.c1 + h, b.c2, h, b.h2, new_begin, n_open});
    } else {
      const double h = 0.5 * b.h2;
      ws.stack.push_back({b.c1, b.c2 - h, b.h1, h, new_begin, n_open});
      ws.stack.push_back({b.c1, b.c2 + h, b.h1, h, new_begin, n_open});
    }
  }
  res.verdict = ambiguous ? RefVerdict::kAmbiguous : RefVerdict::kFree;
  return res;
}

inline RefVerdict classifyCellCenter(const RefRobot& robot, const Scene& scene,
                                     double q1, double q2, double tol) {
  const double m = liveMargin(scene, armPose(robot, q1, q2));
  if (std::fabs(m) < tol) return RefVerdict::kAmbiguous;
  return m < 0.0 ? RefVerdict::kBlocked : RefVerdict::kFree;
}

inline RefSegmentCheck checkSegment(const RefRobot& robot, const Scene& scene,
                                    double qa1, double qa2, double qb1,
                                    double qb2, double tol,
                                    std::size_t max_evaluations) {
  RefSegmentCheck res{true, kInf, kNaN};
  if (scene.live_pairs.empty()) return res;
  const double d1 = qb1 - qa1, d2 = qb2 - qa2;

  // The endpoints are the likeliest witnesses (and the cheapest to check).
  for (double t : {0.0, 1.0}) {
    ++res.evaluations;
    const double m = liveMargin(
        scene, armPose(robot, qa1 + t * d1, qa2 + t * d2));
    if (m < -tol) {
      res.collision_free = false;
      res.witness_t = t;
      res.witness_margin = m;
      res.min_margin_lower_bound = m;  // the true min is <= m; see below
      // A lower bound is still needed: take the crude one of the whole
      // segment (single piece centred at t = 0.5).
      double bound1, bound2;
      const double h1 = 0.5 * std::fabs(d1), h2 = 0.5 * std::fabs(d2);
      const double qc2 = qa2 + 0.5 * d2;
      boxBounds(robot, qc2 - h2, qc2 + h2, h1, h2, &bound1, &bound2);
      const ArmPose pc = armPose(robot, qa1 + 0.5 * d1, qc2);
      double lb = kInf;
      for (std::uint32_t p : scene.live_pairs)
        lb = std::min(lb, pairMargin(scene, pc, p) - ((p & 1u) ? bound2 : bound1));
      res.min_margin_lower_bound = std::min(m, lb);
      return res;
    }
  }

  // 1-D branch and bound over t.  A piece [tc-ht, tc+ht] of the segment lies
  // in the joint box centred at q(tc) with half-widths |d|*ht, so the box
  // bound of boxBounds applies.  A pair is settled on a piece as soon as its
  // lower bound there is >= -tol (the lenient acceptance this check
  // promises); its lower bound is folded into the piece's `settled_lb`.
  struct Piece {
    double tc, ht;
    double settled_lb;  // min lower bound of pairs settled on ancestors
    double parent_lb;   // lower bound of this piece from its parent's data
    std::uint32_t begin, size;
  };
  std::vector<Piece> stack;
  std::vector<std::uint32_t> arena(scene.live_pairs.begin(), scene.live_pairs.end());
  stack.push_back({0.5, 0.5, kInf, -kInf, 0u,
                   static_cast<std::uint32_t>(scene.live_pairs.size())});
  double global_lb = kInf;

  auto stopEarly = [&]() {
    // Unexplored pieces contribute the bound they inherited from their
    // parent, which keeps min_margin_lower_bound rigorous.
    for (const Piece& p : stack)
      global_lb = std::min(global_lb, std::min(p.settled_lb, p.parent_lb));
    res.min_margin_lower_bound = global_lb;
  };

  while (!stack.empty()) {
    if (res.evaluations >= max_evaluations) {
      res.collision_free = false;
      res.work_cap_hit = true;
      stopEarly();
      return res;
    }
    const Piece pc = stack.back();
    stack.pop_back();
    ++res.evaluations;

    const double q1 = qa1 + pc.tc * d1, q2 = qa2 + pc.tc * d2;
    const double h1 = std::fabs(d1) * pc.ht, h2 = std::fabs(d2) * pc.ht;
    double bound1, bound2;
    boxBounds(robot, q2 - h2, q2 + h2, h1, h2, &bound1, &bound2);
    const ArmPose pose = armPose(robot, q1, q2);

    const std::uint32_t new_begin = static_cast<std::uint32_t>(arena.size());
    double settled_lb = pc.settled_lb;
    double open_lb = kInf;
    for (std::uint32_t i = 0; i < pc.size; ++i) {
      const std::uint32_t pair = arena[pc.begin + i];
      const double m = pairMargin(scene, pose, pair);
      if (m < -tol) {
        res.collision_free = false;
        res.witness_t = pc.tc;
        res.witness_margin = m;
        stack.push_back(pc);  // re-cover this piece by its parent's bound
        stopEarly();
        return res;
      }
      const double lb = m - ((pair & 1u) ? bound2 : bound1);
      if (lb >= -tol) {
        settled_lb = std::min(settled_lb, lb);
      } else {
        arena.push_back(pair);
        open_lb = std::min(open_lb, lb);
      }
    }
    const std::uint32_t n_open = static_cast<std::uint32_t>(arena.size()) - new_begin;
    if (n_open == 0) {
      global_lb = std::min(global_lb, settled_lb);
      continue;
    }
    const double h = 0.5 * pc.ht;
    const double child_lb = std::min(settled_lb, open_lb);
    stack.push_back({pc.tc - h, h, settled_lb, child_lb, new_begin, n_open});
    stack.push_back({pc.tc + h, h, settled_lb, child_lb, new_begin, n_open});
  }
  res.min_margin_lower_bound = global_lb;
  return res;
}

}  // namespace detail

// ---------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------

// min over obstacles and links of dist(centre, link) - (R + r_k + clearance);
// +inf without obstacles.  Negative = collision.
//
// With polygons the margin of a link is min over its axis points p of the
// signed distance of p from the forbidden region (negative inside the open
// forbidden region) minus r_k + clearance: dist(axis, region) - r_k - clr
// while the axis stays out of the region's open part, minus the depth of
// penetration otherwise.  Exact (up to rounding) whenever the result is >=
// -1e-7; a deeper collision may be reported by any value between the exact
// one and -1e-7 (a configuration that deep in collision exists either way).
inline double refMargin(const RefRobot& robot,
                        const RefWorld& world,
                        double clearance, double q1, double q2) {
  const detail::Scene scene = detail::makeScene(robot, world, clearance);
  return detail::fullMargin(scene, detail::armPose(robot, q1, q2));
}

// Rigorous conservative classification of the closed box [q1a,q1b]x[q2a,q2b]:
//   kBlocked   : a configuration with margin < -tol was found in the box;
//   kFree      : proven margin >= 0 on the whole box (up to fp rounding of
//                a few ulps, far below any sensible tol);
//   kAmbiguous : neither; without work_cap_hit this guarantees the box's
//                minimum margin lies in [-2 tol, tol), so either answer is
//                acceptable.  With work_cap_hit nothing is guaranteed.
// Witnesses with margin in [-tol, 0) are deliberately not trusted: the
// library may round them to >= 0.  Such cells end up kAmbiguous.
inline RefCellResult refCellConservativeDetailed(
    const RefRobot& robot, const RefWorld& world,
    double clearance, double q1a, double q1b, double q2a, double q2b,
    double tol = 1e-9, std::size_t max_evaluations = detail::kCellWorkCap) {
  const detail::Scene scene = detail::makeScene(robot, world, clearance, detail::quickBelow(tol));
  detail::CellWorkspace ws;
  return detail::classifyCellConservative(robot, scene, q1a, q1b, q2a, q2b, tol,
                                          max_evaluations, ws);
}

inline RefVerdict refCellConservative(const RefRobot& robot,
                                      const RefWorld& world,
                                      double clearance, double q1a, double q1b,
                                      double q2a, double q2b, double tol = 1e-9) {
  return refCellConservativeDetailed(robot, world, clearance, q1a, q1b, q2a,
                                     q2b, tol)
      .verdict;
}

// Centre-mode classification: sign of the margin at the box centre;
// kAmbiguous when |margin| < tol.
inline RefVerdict refCellCenter(const RefRobot& robot,
                                const RefWorld& world,
                                double clearance, double q1a, double q1b,
                                double q2a, double q2b, double tol = 1e-9) {
  const detail::Scene scene = detail::makeScene(robot, world, clearance, detail::quickBelow(tol));
  return detail::classifyCellCenter(robot, scene, 0.5 * (q1a + q1b),
                                    0.5 * (q2a + q2b), tol);
}

// Grid dimensions; throws std::invalid_argument unless both joint ranges are
// (to 1e-9 relative) an integer number of steps.
inline RefGridDims refGridDims(const RefRobot& robot, double s1, double s2) {
  auto count = [](double width, double step, const char* what) {
    if (!(step > 0.0) || !(width > 0.0))
      throw std::invalid_argument(std::string("refGridDims: bad ") + what);
    const double ratio = width / step;
    const double n = std::round(ratio);
    if (n < 1.0 || std::fabs(ratio - n) > 1e-9 * std::max(1.0, n))
      throw std::invalid_argument(std::string("refGridDims: ") + what +
                                  " range is not a whole number of steps");
    return static_cast<int>(n);
  };
  return {count(robot.hi1 - robot.lo1, s1, "q1"),
          count(robot.hi2 - robot.lo2, s2, "q2")};
}

// Whole C-space grid, indexed by id-1.  Cell bounds are computed as lo +
// index*step (not accumulated) to match the problem statement's definition.
inline std::vector<RefVerdict> refCSpace(const RefRobot& robot,
                                         const RefWorld& world,
                                         double clearance, double s1, double s2,
                                         bool conservative, double tol = 1e-9) {
  const RefGridDims dims = refGridDims(robot, s1, s2);
  const detail::Scene scene = detail::makeScene(robot, world, clearance, detail::quickBelow(tol));
  detail::CellWorkspace ws;
  std::vector<RefVerdict> out(static_cast<std::size_t>(dims.n1) * dims.n2);
  for (int row = 0; row < dims.n2; ++row) {
    const double q2a = robot.lo2 + row * s2, q2b = robot.lo2 + (row + 1) * s2;
    for (int col = 0; col < dims.n1; ++col) {
      const double q1a = robot.lo1 + col * s1, q1b = robot.lo1 + (col + 1) * s1;
      const std::size_t idx = static_cast<std::size_t>(row) * dims.n1 + col;
      out[idx] = conservative
                     ? detail::classifyCellConservative(robot, scene, q1a, q1b,
                                                        q2a, q2b, tol,
                                                        detail::kCellWorkCap, ws)
                           .verdict
                     : detail::classifyCellCenter(robot, scene,
                                                  0.5 * (q1a + q1b),
                                                  0.5 * (q2a + q2b), tol);
    }
  }
  return out;
}

// Certified continuous check of the straight joint-space segment
// q(t) = qa + t (qb - qa), t in [0,1].  See RefSegmentCheck for semantics.
inline RefSegmentCheck refCheckSegment(const RefRobot& robot,
                                       const RefWorld& world,
                                       double clearance, double qa1, double qa2,
                                       double qb1, double qb2,
                                       double tol = 1e-9,
                                       std::size_t max_evaluations =
                                           detail::kSegmentWorkCap) {
  const detail::Scene scene = detail::makeScene(robot, world, clearance, detail::quickBelow(tol));
  return detail::checkSegment(robot, scene, qa1, qa2, qb1, qb2, tol,
                              max_evaluations);
}

// Whole polyline: every waypoint finite and within the joint limits (+-tol),
// every segment certified by refCheckSegment (a single waypoint is checked as
// a zero-length segment).  Straight joint-space segments between in-limit
// waypoints stay in the (convex) limit box, so limits are checked at the
// waypoints only.  On failure `why` (if given) explains the first problem.
inline bool refPathCollisionFree(const RefRobot& robot,
                                 const RefWorld& world,
                                 double clearance,
                                 const std::vector<std::array<double, 2>>& path,
                                 double tol, std::string* why) {
  auto fail = [&](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  if (path.empty()) return fail("empty path");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double q1 = path[i][0], q2 = path[i][1];
    if (!std::isfinite(q1) || !std::isfinite(q2)) {
      std::ostringstream os;
      os << "waypoint " << i << " is not finite";
      return fail(os.str());
    }
    if (q1 < robot.lo1 - tol || q1 > robot.hi1 + tol || q2 < robot.lo2 - tol ||
        q2 > robot.hi2 + tol) {
      std::ostringstream os;
      os.precision(17);
      os << "waypoint " << i << " (" << q1 << ", " << q2
         << ") violates joint limits [" << robot.lo1 << ", " << robot.hi1
         << "] x [" << robot.lo2 << ", " << robot.hi2 << "]";
      return fail(os.str());
    }
  }
  const detail::Scene scene = detail::makeScene(robot, world, clearance, detail::quickBelow(tol));
  const std::size_t nseg = path.size() == 1 ? 1 : path.size() - 1;
  for (std::size_t i = 0; i < nseg; ++i) {
    const auto& a = path[i];
    const auto& b = path.size() == 1 ? path[0] : path[i + 1];
    const RefSegmentCheck c =
        detail::checkSegment(robot, scene, a[0], a[1], b[0], b[1], tol,
                             detail::kSegmentWorkCap);
    if (!c.collision_free) {
      std::ostringstream os;
      os.precision(17);
      os << "segment " << i << " -> " << (path.size() == 1 ? i : i + 1);
      if (c.work_cap_hit)
        os << " could not be proven collision-free (work cap)";
      else
        os << " collides at t=" << c.witness_t << " (margin "
           << c.witness_margin << ")";
      return fail(os.str());
    }
  }
  return true;
}

// Plain Dijkstra on the 8-connected grid of free cells.
//   corner_cutting = true : diagonal moves need only the two end cells free;
//   corner_cutting = false: a diagonal move also needs both orthogonally
//                           adjacent cells free (not blocked; move_ok is not
//                           consulted for them).
//   move_ok(from_id, to_id), if given, must also approve every move (e.g. a
//   continuous segment check in centre mode).
// reachable counts cells reachable from start under the same rules (0 if the
// start is blocked).  Throws std::invalid_argument on inconsistent input.
inline RefDijkstraResult refDijkstra(int n1, int n2, double s1, double s2,
                                     const std::vector<bool>& blocked,
                                     int start_id, int goal_id,
                                     bool corner_cutting,
                                     std::function<bool(int, int)> move_ok = nullptr) {
  const double inf = detail::kInf;
  if (n1 <= 0 || n2 <= 0 || blocked.size() != static_cast<std::size_t>(n1) * n2)
    throw std::invalid_argument("refDijkstra: grid size mismatch");
  const int ncells = n1 * n2;
  if (start_id < 1 || start_id > ncells || goal_id < 1 || goal_id > ncells)
    throw std::invalid_argument("refDijkstra: id out of range");

  const double diag = std::sqrt(s1 * s1 + s2 * s2);
  // Calls f(neighbour_index, step_cost) for every allowed move out of idx.
  auto forEachMove = [&](int idx, auto&& f) {
    const int col = idx % n1, row = idx / n1;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const int c = col + dc, r = row + dr;
        if (c < 0 || c >= n1 || r < 0 || r >= n2) continue;
        const int nb = r * n1 + c;
        if (blocked[nb]) continue;
        const bool is_diag = dr != 0 && dc != 0;
        if (is_diag && !corner_cutting &&
            (blocked[row * n1 + c] || blocked[r * n1 + col]))
          continue;
        if (move_ok && !move_ok(idx + 1, nb + 1)) continue;
        f(nb, is_diag ? diag : (dr == 0 ? s1 : s2));
      }
    }
  };

  RefDijkstraResult res{false, inf, 0, {}};
  const int start = start_id - 1, goal = goal_id - 1;
  if (blocked[start]) return res;

  // Flood fill, independent of the Dijkstra run.
  {
    std::vector<char> seen(ncells, 0);
    std::vector<int> todo{start};
    seen[start] = 1;
    while (!todo.empty()) {
      const int cur = todo.back();
      todo.pop_back();
      ++res.reachable;
      forEachMove(cur, [&](int nb, double) {
        if (!seen[nb]) {
          seen[nb] = 1;
          todo.push_back(nb);
        }
      });
    }
  }
  if (blocked[goal]) return res;

  std::vector<double> dist(ncells, inf);
  std::vector<int> parent(ncells, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[start] = 0.0;
  pq.push({0.0, start});
  while (!pq.empty()) {
    // Plain variables, not structured bindings: clang 14 cannot capture those in a lambda.
    const double d = pq.top().first;
    const int cur = pq.top().second;
    pq.pop();
    if (d > dist[cur]) continue;  // stale entry
    if (cur == goal) break;
    forEachMove(cur, [&](int nb, double w) {
      const double nd = d + w;
      if (nd < dist[nb]) {
        dist[nb] = nd;
        parent[nb] = cur;
        pq.push({nd, nb});
      }
    });
  }
  if (dist[goal] == inf) return res;
  res.found = true;
  res.cost = dist[goal];
  for (int v = goal; v != -1; v = parent[v]) res.ids.push_back(v + 1);
  std::reverse(res.ids.begin(), res.ids.end());
  return res;
}

// move_ok predicate for centre mode: the straight joint-space segment between
// the two cell centres must be certified collision-free by refCheckSegment.
inline std::function<bool(int, int)> refCenterSegmentMoveOk(
    const RefRobot& robot, const RefWorld& world,
    double clearance, double s1, double s2, double tol = 1e-9) {
  const RefGridDims dims = refGridDims(robot, s1, s2);
  auto scene = std::make_shared<detail::Scene>(
      detail::makeScene(robot, world, clearance, detail::quickBelow(tol)));
  return [robot, scene, dims, s1, s2, tol](int from_id, int to_id) {
    auto centre = [&](int id, double* q1, double* q2) {
      const int idx = id - 1;
      *q1 = robot.lo1 + (idx % dims.n1 + 0.5) * s1;
      *q2 = robot.lo2 + (idx / dims.n1 + 0.5) * s2;
    };
    double a1, a2, b1, b2;
    centre(from_id, &a1, &a2);
    centre(to_id, &b1, &b2);
    return detail::checkSegment(robot, *scene, a1, a2, b1, b2, tol,
                                detail::kSegmentWorkCap)
        .collision_free;
  };
}

// ---------------------------------------------------------------------------
// Circle-only forms (the original API): a world of circles.
// ---------------------------------------------------------------------------
inline double refMargin(const RefRobot& robot, const std::vector<RefCircle>& circles,
                        double clearance, double q1, double q2) {
  return refMargin(robot, RefWorld{circles, {}}, clearance, q1, q2);
}
inline RefCellResult refCellConservativeDetailed(
    const RefRobot& robot, const std::vector<RefCircle>& circles, double clearance,
    double q1a, double q1b, double q2a, double q2b, double tol = 1e-9,
    std::size_t max_evaluations = detail::kCellWorkCap) {
  return refCellConservativeDetailed(robot, RefWorld{circles, {}}, clearance, q1a,
                                     q1b, q2a, q2b, tol, max_evaluations);
}
inline RefVerdict refCellConservative(const RefRobot& robot,
                                      const std::vector<RefCircle>& circles,
                                      double clearance, double q1a, double q1b,
                                      double q2a, double q2b, double tol = 1e-9) {
  return refCellConservative(robot, RefWorld{circles, {}}, clearance, q1a, q1b,
                             q2a, q2b, tol);
}
inline RefVerdict refCellCenter(const RefRobot& robot,
                                const std::vector<RefCircle>& circles,
                                double clearance, double q1a, double q1b,
                                double q2a, double q2b, double tol = 1e-9) {
  return refCellCenter(robot, RefWorld{circles, {}}, clearance, q1a, q1b, q2a,
                       q2b, tol);
}
inline std::vector<RefVerdict> refCSpace(const RefRobot& robot,
                                         const std::vector<RefCircle>& circles,
                                         double clearance, double s1, double s2,
                                         bool conservative, double tol = 1e-9) {
  return refCSpace(robot, RefWorld{circles, {}}, clearance, s1, s2, conservative,
                   tol);
}
inline RefSegmentCheck refCheckSegment(const RefRobot& robot,
                                       const std::vector<RefCircle>& circles,
                                       double clearance, double qa1, double qa2,
                                       double qb1, double qb2, double tol = 1e-9,
                                       std::size_t max_evaluations =
                                           detail::kSegmentWorkCap) {
  return refCheckSegment(robot, RefWorld{circles, {}}, clearance, qa1, qa2, qb1,
                         qb2, tol, max_evaluations);
}
inline bool refPathCollisionFree(const RefRobot& robot,
                                 const std::vector<RefCircle>& circles,
                                 double clearance,
                                 const std::vector<std::array<double, 2>>& path,
                                 double tol, std::string* why) {
  return refPathCollisionFree(robot, RefWorld{circles, {}}, clearance, path, tol,
                              why);
}
inline std::function<bool(int, int)> refCenterSegmentMoveOk(
    const RefRobot& robot, const std::vector<RefCircle>& circles,
    double clearance, double s1, double s2, double tol = 1e-9) {
  return refCenterSegmentMoveOk(robot, RefWorld{circles, {}}, clearance, s1, s2,
                                tol);
}

// ---------------------------------------------------------------------------
// Planar polygon geometry, for tests of its own.
// ---------------------------------------------------------------------------

// Is p in the polygon region (interior or boundary)?
inline bool refPointInPolygon(const RefPolygon& poly, double px, double py) {
  const detail::PolyData P = detail::makePolyData(poly);
  return detail::pointBoundaryDist(P, px, py) == 0.0 ||
         detail::windingNumber(P, px, py) != 0;
}

// Distance from the segment [a, b] to the polygon region (interior and
// boundary): 0 when they meet.  The fence flag is ignored.
inline double refSegmentPolygonDistance(const RefPolygon& poly, double ax,
                                        double ay, double bx, double by) {
  RefPolygon obstacle = poly;
  obstacle.keep_in = false;
  const detail::PolyData P = detail::makePolyData(obstacle);
  const double d = detail::segmentBoundaryDist(P, ax, ay, bx, by);
  if (d > 0.0 && detail::windingNumber(P, ax, ay) != 0) return 0.0;  // inside
  return d;
}

// Exact signed clearance of the segment [a, b] from the polygon's forbidden
// region (the region itself for an obstacle, its outside for a fence):
// min over segment points of their signed distance from the forbidden
// region, negative inside its open part.  A link with axis [a, b] and
// inflation delta (radius + clearance) collides iff this minus delta is < 0.
inline double refSegmentPolygonSigned(const RefPolygon& poly, double ax,
                                      double ay, double bx, double by) {
  const detail::PolyData P = detail::makePolyData(poly);
  return detail::polygonLinkMargin(P, ax, ay, bx, by, 0.0, -detail::kInf);
}

}  // namespace scara_planner_ref
