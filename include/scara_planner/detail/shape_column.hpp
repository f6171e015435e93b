// Exact C-space of one polygon or fence, one joint-1 column at a time (see doc/cspace.md,
// "Polygons and the fence").
//
// Every set below is found the same way: list every angle at which the answer can change
// (an "event": a link end on the inflated boundary, a link tangent to a vertex disc, a link
// through a vertex or an offset-edge end), sort them, and decide each open arc between two
// consecutive events with one exact test at its middle (polygon.hpp). Between events the
// distance from the link to the region cannot cross the inflation, so the answer is exact.
//
// Upper arm: the colliding q1 set (open arcs) blocks whole columns, as does the set of q1
// whose elbow is within the forearm's inflation of the region. Forearm, conservative mode:
// the projection over a column [a, b] of the colliding set is constant between (i) the ends of
// the fixed-q1 sets at q1 = a and q1 = b and (ii) the q2 of the configurations where the
// boundary of the colliding set is stationary under a rotation of the whole arm about the base
// (its only interior extremes): the tip at the foot of the base's perpendicular on an offset
// edge, the tip on a vertex disc on the line through the base and the vertex, the forearm's
// line perpendicular to that line at the vertex's distance +- the inflation. Each gap left by
// (i) is cut at the values of (ii) whose q1 lies in the column, and every piece is decided by
// one exact test: does the rigid arm at that q2 collide anywhere in [a, b] (again by events,
// this time in the rotation angle).
//
// Convex shapes: a convex obstacle's fixed-q1 set is one arc (convexCone), a convex fence's
// one arc per edge (fenceArcs), and a column's whole set is closed-form (sweepSpans): the sets
// at its ends and, per sweep point (where the boundary is tangent to a circle about the base),
// the directions in which the forearm meets that point's orbit over the column. Where that
// does not apply, the same forms at the column's middle, widened by how far the arm moves over
// the half column, bound every q2 that can collide in the column, so that gap pieces reaching
// outside the bound are free untested. Pieces whose rows are all blocked already (by the edge
// spans, or by shapes rasterised before) are not tested either.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "scara_planner/detail/bordered_bits.hpp"
#include "scara_planner/detail/cspace_column.hpp"
#include "scara_planner/detail/trig.hpp"
#include "scara_planner/grid.hpp"
#include "scara_planner/polygon.hpp"
#include "scara_planner/shape.hpp"
#include "scara_planner/status.hpp"

namespace scara_planner {
namespace detail {

/// Open arcs of angles (absolute, lo < hi, hi - lo < 2 pi) or every angle.
struct AngleSet {
  static constexpr int kCapacity = 64;
  double lo[kCapacity];
  double hi[kCapacity];
  int n = 0;
  bool all = false;
  void add(double a, double b) {
    if (n > 0 && a <= hi[n - 1]) {  // contiguous with the last one
      hi[n - 1] = std::max(hi[n - 1], b);
      return;
    }
    if (n < kCapacity) {
      lo[n] = a;
      hi[n] = b;
      ++n;
      return;
    }
    hi[n - 1] = std::max(hi[n - 1], b);  // overflow: the hull, still conservative
  }
  /// Does some arc meet the closed interval [a, b] (b - a < 2 pi), modulo 2 pi?
  bool meets(double a, double b) const {
    if (all) return true;
    for (int i = 0; i < n; ++i) {
      const double shift = kTwoPi * std::floor((b - lo[i]) / kTwoPi);  // lo + shift <= b
      for (double s = shift; lo[i] + s > a - (hi[i] - lo[i]) - kTwoPi; s -= kTwoPi)
        if (lo[i] + s < b && hi[i] + s > a) return true;
    }
    return false;
  }
  bool contains(double x) const { return meets(x, x); }
};

/// A growing list of event angles.
template <int Capacity>
struct BasicEvents {
  static constexpr int kCapacity = Capacity;
  double v[kCapacity];
  int n = 0;
  void add(double a) {
    if (n < kCapacity && isFinite(a)) v[n++] = a;
  }
};
using Events = BasicEvents<16 * static_cast<int>(kMaxPolygonVertices) + 8>;
using FewEvents = BasicEvents<16>;

/// The unit vector at angle a.
inline Point2 unitAt(double a) {
  double s, c;
  sinCos(a, &s, &c);
  return Point2(c, s);
}

/// Angles about c of the points of the closed segment [p, q] at distance r from c.
template <typename Ev>
void circleSegmentAngles(const Point2& c, double r, const Point2& p, const Point2& q, Ev* ev,
                                double offset = 0.0) {
  const Point2 d = q - p, f = p - c;
  const double A = d.squaredNorm();
  if (!(A > 0.0)) return;
  const double B = f.dot(d), C = f.squaredNorm() - r * r;
  const double disc = B * B - A * C;
  if (disc < 0.0) return;
  const double sq = std::sqrt(disc);
  const double ts[2] = {(-B - sq) / A, (-B + sq) / A};
  for (double t : ts) {
    if (t < -1e-12 || t > 1.0 + 1e-12) continue;
    const Point2 x = f + t * d;
    ev->add(arcTan2(x.y(), x.x()) - offset);
  }
}

/// Angles about c of the points at distance r from c and rho from v.
template <typename Ev>
void circleCircleAngles(const Point2& c, double r, const Point2& v, double rho, Ev* ev,
                               double offset = 0.0) {
  const Point2 w = v - c;
  const double d = w.norm();
  if (!(d > 0.0) || !(rho > 0.0)) return;
  const double x = (r * r - rho * rho + d * d) / (2.0 * d * r);  // cosine of the angle at c
  if (!(x >= -1.0 && x <= 1.0)) return;
  const double base = arcTan2(w.y(), w.x()), h = std::acos(x);
  ev->add(base - h - offset);
  ev->add(base + h - offset);
}

/// Directions from c of the tangents to the disc (v, rho), and of v itself.
inline void tangentAngles(const Point2& c, const Point2& v, double rho, Events* ev) {
  const Point2 w = v - c;
  const double d = w.norm();
  if (!(d > 0.0)) return;
  const double base = arcTan2(w.y(), w.x());
  ev->add(base);
  if (rho > 0.0 && rho < d) {
    const double h = std::asin(rho / d);
    ev->add(base - h);
    ev->add(base + h);
  }
}

/// Decides the open arcs between sorted events with hit(angle) at their middles.
template <typename Hit>
void arcsFromEvents(Events* ev, Hit&& hit, AngleSet* out) {
  out->n = 0;
  out->all = false;
  if (ev->n == 0) {
    out->all = hit(0.0);
    return;
  }
  for (int i = 0; i < ev->n; ++i) ev->v[i] = wrapTwoPi(ev->v[i]);
  std::sort(ev->v, ev->v + ev->n);
  const int m = static_cast<int>(std::unique(ev->v, ev->v + ev->n) - ev->v);
  int hits = 0;
  for (int i = 0; i < m; ++i) {
    const double lo = ev->v[i], hi = i + 1 < m ? ev->v[i + 1] : ev->v[0] + kTwoPi;
    if (!(hi > lo)) continue;
    if (hit(0.5 * (lo + hi))) {
      out->add(lo, hi);
      ++hits;
    }
  }
  if (hits == m) {
    out->all = true;
    out->n = 0;
  }
}

/// Up to two arm configurations putting the tip at p: q1[k], q2[k]; returns how many.
/// q2 = +-acos(c) with sin = sqrt((1 - c)(1 + c)); the two q1 differ only in the sign of the
/// elbow's offset angle, so one arc tangent gives both.
/// min_cos: none when cos q2 lies below it (|q2| beyond what the caller needs).
inline int tipInverse(double l1, double l2, const Point2& p, double* q1, double* q2, double min_cos = -2.0) {
  const double r2 = p.squaredNorm();
  double c = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (c > 1.0 + 1e-12 || c < -1.0 - 1e-12 || c < min_cos) return 0;
  c = std::min(1.0, std::max(-1.0, c));
  const double s = std::sqrt((1.0 - c) * (1.0 + c));
  const double a = arcTan2(s, c), phi = arcTan2(p.y(), p.x());
  const double offset = arcTan2(l2 * s, l1 + l2 * c);
  q2[0] = a;
  q1[0] = phi - offset;
  q2[1] = -a;
  q1[1] = phi + offset;
  return 2;
}

/// Directions from e in which the segment [e, e + length u] properly crosses the segment
/// [p, q] (meets it at an interior point of both, not along it): the open arc between the
/// directions to the ends of the part of [p, q] strictly within `length` of e.
inline Arc crossingArc(const Point2& e, double length, const Point2& p, const Point2& q) {
  const Point2 d = q - p, f = p - e;
  const double A = d.squaredNorm();
  if (!(A > 0.0) || polygon::cross(f, d) == 0.0) return Arc::none();  // e on the line: no proper crossing
  const double B = f.dot(d), C = f.squaredNorm() - length * length;
  const double disc = B * B - A * C;
  if (!(disc > 0.0)) return Arc::none();
  const double sq = std::sqrt(disc);
  const double t0 = std::max(0.0, (-B - sq) / A), t1 = std::min(1.0, (-B + sq) / A);
  if (!(t1 > t0)) return Arc::none();
  const Point2 y0 = f + t0 * d, y1 = f + t1 * d;
  const double a0 = arcTan2(y0.y(), y0.x());
  const double w = wrapPi(arcTan2(y1.y(), y1.x()) - a0);
  return Arc{a0 + 0.5 * w, 0.5 * std::fabs(w)};
}

/// Do the segments [p0, p1] and [q0, q1] cross at a point interior to both, transversally?
inline bool properlyCross(const Point2& p0, const Point2& p1, const Point2& q0, const Point2& q1) {
  const Point2 r = p1 - p0, s = q1 - q0;
  const double den = polygon::cross(r, s);
  if (den == 0.0) return false;
  const Point2 w = q0 - p0;
  const double t = polygon::cross(w, s) / den, u = polygon::cross(w, r) / den;
  return t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0;
}

/// Everything about one polygon or fence that does not depend on the column, for the links'
/// inflations of one robot and clearance. A link whose reference end (the base for the upper
/// arm, the elbow for the forearm) is clear of the inflated region collides exactly when it
/// meets a vertex's disc of radius delta or properly crosses one of the edges moved by delta
/// towards the free side (outwards for an obstacle, inwards for a fence; for delta = 0, the
/// edge itself): those and the discs bound the inflated region. So each fixed-q1 set is a
/// union of closed-form arcs.
template <std::size_t V>
struct PolygonGeometry {
  static constexpr int kMaxSides = static_cast<int>(V);
  static constexpr int kMaxCandidates = 16 * static_cast<int>(V);
  struct Side {
    Point2 a, b;
  };
  const Point2* v = nullptr;
  int n = 0;
  bool keep_in = false;
  double l1 = 0.0, l2 = 0.0;
  double delta[2] = {0.0, 0.0};  ///< inflation of each link (radius + clearance + tolerance)
  Side side[2][kMaxSides];       ///< each edge moved towards the free side by the link's inflation
  int n_side[2] = {0, 0};
  Point2 normal[kMaxSides];      ///< each edge's outward unit normal
  bool convex = false;           ///< convex: convexCone (an obstacle) or fenceArcs (a fence) applies
  double normal_angle[kMaxSides];  ///< a convex fence: the direction of each outward normal
  double line_gap[kMaxSides];      ///< a convex fence: normal . vertex - the forearm's inflation
  bool base_hits = false;  ///< the base itself is within the upper arm's inflation of the region
  AngleSet upper;  ///< q1 where the upper arm collides
  AngleSet elbow;  ///< q1 where the elbow is within the forearm's inflation of the region
  int n_candidates = 0;
  bool candidates_ready = false;  ///< cand holds the stationary configurations (makeCandidates)
  struct Candidate {
    double q1, q2;
  };
  Candidate cand[kMaxCandidates];  ///< stationary configurations (see the file comment), q1 in
                                   ///< [0, 2 pi) ascending
  Point2 centre = Point2::Zero();  ///< a circle holding every vertex (not for a fence)
  double reach = 0.0;              ///< its radius

  /// A point of the inflated convex obstacle's closure where the distance to the base can be
  /// extreme along its boundary (see sweep): its polar coordinates and, in the arm frame of
  /// q1 = 0 (elbow at (l1, 0)), where the forearm reaches its circle.
  struct SweepPoint {
    double x, y;  ///< the point
    double rho, theta;
    double beta;          ///< the circle's points within l2 of the elbow: arm-frame angles in [-beta, beta]
    double reach_x, reach_y;  ///< the point at +beta (at -beta: y negated)
    double tau;           ///< tangent >= 0: the elbow's tangents touch the circle at +-tau
    double tangent_x, tangent_y;  ///< the tangent point at +tau (at -tau: y negated)
  };
  static constexpr int kMaxSweep = 3 * kMaxSides;
  /// The closed form of a column's blocked set applies (a convex shape, l1 >= l2, and for a
  /// fence every edge's line far enough from the base; see PolygonRasterizer::sweepSpans).
  bool sweep = false;
  SweepPoint sweep_point[kMaxSweep];  ///< a convex obstacle's
  int n_sweep = 0;
  /// A convex fence, per edge: the forearm's tip passes the edge's line (moved in by the
  /// forearm's inflation) for |q2| < fence_q2[i] (< 0: never), where the tip's arm-frame
  /// direction is within +-fence_psi[i] of the elbow's.
  double fence_q2[kMaxSides];
  double fence_psi[kMaxSides];
  /// The tip passes edge i's line only for q1 within fence_window[i] of its normal's direction
  /// (fence_psi[i] plus the angle at which the line leaves the reach circle of radius l1 + l2).
  double fence_window[kMaxSides];

  /// Exact test of the forearm with the elbow at e, direction phi.
  bool forearmHits(const Point2& e, double phi) const {
    const Point2 t = e + l2 * unitAt(phi);
    return polygon::segmentCollides(v, static_cast<std::size_t>(n), keep_in, e, t, delta[1]);
  }
  bool elbowHits(double q1) const {
    const Point2 e = l1 * unitAt(q1);
    return polygon::pointCollides(v, static_cast<std::size_t>(n), keep_in, e, delta[1]);
  }

  /// The directions from e in which the segment [e, e + length u] comes closer than
  /// `inflation` to a convex obstacle, as one arc: the inflated obstacle is convex and e lies
  /// outside it, so the directions to its part within `length` of e form one arc of less than
  /// pi. That part's extreme points (seen from e) are tangent points of the vertex discs within
  /// reach, or points where the circle of radius `length` about e meets an offset edge or a
  /// vertex disc's circle. Every such point lies in the part, so the two extreme ones among
  /// them bound it (compared by cross products: they all lie in one open half-plane). The same
  /// set as the union of linkArcs, for two arc tangents. False unless e lies beyond some
  /// edge's line by clearly more than the inflation (then linkArcs answers): the inflated
  /// obstacle lies on the other side of that line moved by the inflation, which gives the
  /// half-plane.
  bool convexCone(const Point2& e, double inflation, double length, Arc* out) const {
    if (keep_in) return false;
    double beyond = -1.0;
    for (int i = 0; i < n; ++i) beyond = std::max(beyond, normal[i].dot(e - v[i]));
    if (!(beyond > inflation * (1.0 + 1e-6) + 1e-9)) return false;
    Point2 lo = Point2::Zero(), hi = Point2::Zero();
    bool any = false;
    auto take = [&](const Point2& w) {
      if (!any) {
        lo = hi = w;
        any = true;
        return;
      }
      if (polygon::cross(lo, w) < 0.0) lo = w;
      if (polygon::cross(hi, w) > 0.0) hi = w;
    };
    const double ll = length * length, ii = inflation * inflation;
    const double far = (length + inflation) * (length + inflation);
    for (int i = 0; i < n; ++i) {
      const Point2 w = v[i] - e, wp(-w.y(), w.x());
      const double dd = w.squaredNorm();
      const double tt = dd - ii;  // > 0: e lies outside the vertex disc
      if (tt <= ll) {             // the tangent points, t * w -+ inflation * wp up to scale
        const double t = std::sqrt(tt);
        take(t * w - inflation * wp);
        take(t * w + inflation * wp);
      }
      // The circle about e meets the vertex disc's circle: at x along w and h across it,
      // both times 2 |w| (only the directions count).
      if (inflation > 0.0 && dd <= far && dd >= (length - inflation) * (length - inflation)) {
        const double x = ll - ii + dd;
        const double h = std::sqrt(std::max(0.0, 4.0 * dd * ll - x * x));
        take(x * w - h * wp);
        take(x * w + h * wp);
      }
      // The circle about e meets offset edge i: at f + t g for t = (-B -+ sq) / A in [0, 1],
      // taken times A.
      const Point2 f = v[i] + inflation * normal[i] - e, g = v[(i + 1) % n] - v[i];
      const double A = g.squaredNorm(), B = f.dot(g), C = f.squaredNorm() - ll;
      const double disc = B * B - A * C;
      if (disc >= 0.0 && A > 0.0) {
        const double sq = std::sqrt(disc);
        for (const double t : {-B - sq, -B + sq})
          if (t >= 0.0 && t <= A) take(A * f + t * g);
      }
    }
    *out = Arc::none();
    if (!any) return true;
    const double a0 = arcTan2(lo.y(), lo.x());
    const double w = wrapPi(arcTan2(hi.y(), hi.x()) - a0);
    if (w > 0.0) *out = Arc{a0 + 0.5 * w, 0.5 * w};
    return true;
  }

  /// A convex fence, the forearm from an elbow e clear of it (e at least the inflation inside
  /// every edge's line): the forearm's axis stays inside the fence shrunk by the inflation (a
  /// convex polygon, each edge's line moved inwards) exactly when its tip does, so it collides
  /// exactly in the directions u with normal_i . (e + l2 u) > line_gap_i for some edge i: one
  /// open arc about each outward normal. With `slack` > 0, each line moved out by it (the
  /// directions in which the tip comes within slack of that).
  template <typename F>
  void fenceArcs(const Point2& e, double slack, F&& f) const {
    for (int i = 0; i < n; ++i) {
      const double c = (line_gap[i] - slack - normal[i].dot(e)) / l2;
      if (c >= 1.0) continue;
      if (c <= -1.0) {
        f(Arc::all());
        continue;
      }
      f(Arc{normal_angle[i], arcTan2(std::sqrt((1.0 - c) * (1.0 + c)), c)});
    }
  }

  /// Calls f(Arc) for each closed-form arc of directions in which link k, of length `length`
  /// and pivoting at `pivot` (clear of the region), collides.
  template <typename F>
  void linkArcs(const Point2& pivot, double length, int k, F&& f) const {
    for (int i = 0; i < n && delta[k] > 0.0; ++i) {
      const Point2 w = v[i] - pivot;
      const double d = w.norm();
      if (d - length >= delta[k]) continue;  // out of reach: no arc (as sweptSegmentArc says)
      const Arc arc = sweptSegmentArc(d, d < delta[k] ? 0.0 : arcTan2(w.y(), w.x()), length, delta[k]);
      if (!arc.empty()) f(arc);
    }
    for (int i = 0; i < n_side[k]; ++i) {
      const Arc arc = crossingArc(pivot, length, side[k][i].a, side[k][i].b);
      if (!arc.empty()) f(arc);
    }
  }

  /// Does the arm held at q2, turned about the base through q1 in [a, b], collide anywhere?
  /// Vertex discs by the exact distance from the vertex's orbit arc to the forearm; offset
  /// edges by their crossings, decided between the rotation angles at which an end of one
  /// segment passes over the other.
  bool rigidHits(double q2, double a, double b) const {
    const Point2 e0(l1, 0.0);
    const Point2 t0 = e0 + l2 * unitAt(q2);
    for (int i = 0; i < n; ++i) {
      if (!(delta[1] > 0.0)) break;
      const double d = v[i].norm(), ang = arcTan2(v[i].y(), v[i].x());
      if (arcSegmentDistance(d, ang - b, b - a, e0, t0) < delta[1]) return true;
    }
    const double rt = t0.norm(), at = arcTan2(t0.y(), t0.x());
    for (int i = 0; i < n_side[1]; ++i) {
      const Point2 p = side[1][i].a, q = side[1][i].b;
      FewEvents ev;
      auto orbit = [&](const Point2& w) {  // w's orbit meeting the forearm (arm frame)
        FewEvents local;
        circleSegmentAngles(Point2::Zero(), w.norm(), e0, t0, &local);
        const double aw = arcTan2(w.y(), w.x());
        for (int j = 0; j < local.n; ++j) ev.add(aw - local.v[j]);
      };
      orbit(p);
      orbit(q);
      circleSegmentAngles(Point2::Zero(), rt, p, q, &ev, at);   // the tip passing over [p, q]
      circleSegmentAngles(Point2::Zero(), l1, p, q, &ev, 0.0);  // the elbow likewise
      double cut[FewEvents::kCapacity + 2];
      int m = 0;
      cut[m++] = a;
      for (int j = 0; j < ev.n; ++j) {
        const double x = a + wrapTwoPi(ev.v[j] - a);
        if (x > a && x < b) cut[m++] = x;
      }
      cut[m++] = b;
      std::sort(cut + 1, cut + m - 1);
      for (int j = 0; j + 1 < m; ++j) {
        const double t = (j + 1 < m && cut[j + 1] > cut[j]) ? 0.5 * (cut[j] + cut[j + 1]) : cut[j];
        double c, s;
        sinCos(t, &s, &c);
        const Point2 e(c * e0.x() - s * e0.y(), s * e0.x() + c * e0.y());
        const Point2 tip(c * t0.x() - s * t0.y(), s * t0.x() + c * t0.y());
        if (properlyCross(e, tip, p, q)) return true;
      }
    }
    return false;
  }
};

/// The sweep data of a convex shape (PolygonGeometry::sweep and what it needs).
/// An obstacle: the points of its inflated region's boundary where the distance to the base
/// can be extreme: the feet of the base's perpendiculars on the offset edges, and on each
/// vertex disc the points on the base-vertex line that belong to the boundary (the vertex
/// itself for a zero inflation). A fence: per edge, where the tip can pass its line.
/// orient: +1 for a counter-clockwise polygon, -1 for a clockwise one.
template <std::size_t V>
void makeSweep(PolygonGeometry<V>* g, double orient) {
  g->sweep = false;
  g->n_sweep = 0;
  const double l1 = g->l1, l2 = g->l2, d1 = g->delta[1];
  if (!g->convex || !(l1 >= l2) || !(l2 > 0.0) || g->base_hits) return;
  if (g->keep_in) {
    // The tip at radius r(q2) = |(l1, 0) + l2 u(q2)| passes line i (distance c from the base)
    // when r > c, i.e. |q2| < acos(kappa). Below q* = acos(-l2 / l1) the tip's direction
    // psi(q2) grows with q2, which the closed form needs: every edge within reach must have
    // acos(kappa) < q*, i.e. c^2 > l1^2 - l2^2.
    for (int i = 0; i < g->n; ++i) {
      const double c = g->line_gap[i];
      const double kappa = (c * c - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
      if (!(c > 0.0) || !(c * c > (l1 * l1 - l2 * l2) * (1.0 + 1e-9) + 1e-12)) return;
      if (kappa >= 1.0) {
        g->fence_q2[i] = -1.0;
        g->fence_psi[i] = 0.0;
        g->fence_window[i] = 0.0;
        continue;
      }
      const double sn = std::sqrt((1.0 - kappa) * (1.0 + kappa));
      g->fence_q2[i] = arcTan2(sn, kappa);
      g->fence_psi[i] = arcTan2(l2 * sn, l1 + l2 * kappa);
      const double reach = l1 + l2;
      g->fence_window[i] = g->fence_psi[i] + arcTan2(std::sqrt(std::max(0.0, (reach - c) * (reach + c))), c);
    }
    g->sweep = true;
    return;
  }
  auto add = [&](const Point2& x) {
    const double rho = x.norm();
    if (!(rho > 0.0) || g->n_sweep >= PolygonGeometry<V>::kMaxSweep) return;
    const double cb = (l1 * l1 + rho * rho - l2 * l2) / (2.0 * l1 * rho);
    if (cb >= 1.0) return;  // the forearm cannot reach this circle (or only touches it)
    typename PolygonGeometry<V>::SweepPoint& p = g->sweep_point[g->n_sweep++];
    p.x = x.x();
    p.y = x.y();
    p.rho = rho;
    p.theta = arcTan2(x.y(), x.x());
    const double sb = std::sqrt(std::max(0.0, (1.0 - cb) * (1.0 + cb)));
    p.beta = arcTan2(sb, cb);
    p.reach_x = rho * cb;
    p.reach_y = rho * sb;
    p.tau = -1.0;
    if (l1 > rho) {
      const double ct = rho / l1, st = std::sqrt((1.0 - ct) * (1.0 + ct));
      p.tau = arcTan2(st, ct);
      p.tangent_x = rho * ct;
      p.tangent_y = rho * st;
    }
  };
  // With the normals turning with the orientation, u lies in vertex i's normal cone (between
  // the normals of edges i - 1 and i) when it turns no further than either; the small margin
  // can only add points, which is harmless (any point of the closed region may be added).
  auto inCone = [&](int i, const Point2& u) {
    const Point2& n0 = g->normal[(i + g->n - 1) % g->n];
    const Point2& n1 = g->normal[i];
    return orient * polygon::cross(n0, u) >= -1e-9 && orient * polygon::cross(u, n1) >= -1e-9;
  };
  for (int i = 0; i < g->n_side[1]; ++i) {
    const Point2 a = g->side[1][i].a, ab = g->side[1][i].b - a;
    const double t = -a.dot(ab) / ab.squaredNorm();
    if (t >= -1e-9 && t <= 1.0 + 1e-9) add(a + std::min(1.0, std::max(0.0, t)) * ab);
  }
  for (int i = 0; i < g->n; ++i) {
    const Point2 w = g->v[i];
    const double r = w.norm();
    if (!(r > 0.0)) return;  // a vertex on the base: the base hits (excluded above)
    if (!(d1 > 0.0)) {
      add(w);
      continue;
    }
    const Point2 u = w / r;
    if (inCone(i, u)) add(w + d1 * u);
    if (inCone(i, -u)) add(w - d1 * u);
  }
  g->sweep = true;
}

/// Builds the geometry of polygon s for robot, clearance and rounding tolerance, all but the
/// stationary configurations (makeCandidates, on a rasteriser's first need).
template <std::size_t V>
void makePolygonGeometry(const Robot& robot, const BasicShape<V>& s, double clearance, double tolerance,
                         PolygonGeometry<V>* g) {
  g->v = s.vertices.data();
  g->n = static_cast<int>(s.vertex_count);
  g->keep_in = s.keepIn();
  g->l1 = robot.link_length[0];
  g->l2 = robot.link_length[1];
  const CircleObstacle bound = polygon::boundingCircle(s.vertices.data(), s.vertex_count);
  g->centre = Point2(bound.x, bound.y);
  g->reach = bound.radius;
  const double orient = polygon::doubleArea(s.vertices.data(), s.vertex_count) > 0.0 ? 1.0 : -1.0;
  for (int k = 0; k < 2; ++k) {
    g->delta[k] = robot.link_radius[k] + clearance + tolerance;
    g->n_side[k] = 0;
    for (int i = 0; i < g->n; ++i) {
      const Point2& a = g->v[i];
      const Point2& b = g->v[(i + 1) % g->n];
      const Point2 d = (b - a).normalized();
      const Point2 out = orient * Point2(d.y(), -d.x());  // outward normal
      g->normal[i] = out;
      if (g->delta[k] > 0.0) {
        // Only the offset towards the free side bounds the inflated region (with the vertex
        // discs): outwards for an obstacle, inwards for a fence. A segment from a clear pivot
        // meets the region only by crossing that boundary; the other offset lies inside it.
        const Point2 shift = (g->keep_in ? -g->delta[k] : g->delta[k]) * out;
        g->side[k][g->n_side[k]++] = {a + shift, b + shift};
      } else {
        g->side[k][g->n_side[k]++] = {a, b};
      }
    }
  }
  // Convex: every turn the same way as the orientation (or none).
  g->convex = true;
  for (int i = 0; i < g->n && g->convex; ++i) {
    const Point2& a = g->v[i];
    const Point2& b = g->v[(i + 1) % g->n];
    const Point2& c = g->v[(i + 2) % g->n];
    if (orient * polygon::cross(b - a, c - b) < 0.0) g->convex = false;
  }
  if (g->convex && g->keep_in) {
    for (int i = 0; i < g->n; ++i) {
      g->normal_angle[i] = arcTan2(g->normal[i].y(), g->normal[i].x());
      g->line_gap[i] = g->normal[i].dot(g->v[i]) - g->delta[1];
    }
  }
  // Upper arm: the base decides everything, or the union of the closed-form arcs.
  g->base_hits = polygon::pointCollides(g->v, s.vertex_count, g->keep_in, Point2::Zero(), g->delta[0]);
  g->upper.n = 0;
  g->upper.all = g->base_hits;
  if (!g->base_hits) {
    // The union of the arcs: their intervals in [0, 2 pi) (an arc across 0 in two), sorted
    // by start and merged.
    constexpr int kMax = 6 * static_cast<int>(V) + 2;
    Span iv[kMax];
    int m = 0;
    g->linkArcs(Point2::Zero(), g->l1, 0, [&](const Arc& arc) {
      if (arc.full()) {
        g->upper.all = true;
        return;
      }
      const double lo = wrapTwoPi(arc.centre - arc.half), hi = lo + 2.0 * arc.half;
      if (m + 2 > kMax) return;
      if (hi <= kTwoPi) {
        iv[m++] = Span{lo, hi};
      } else {
        iv[m++] = Span{lo, kTwoPi};
        iv[m++] = Span{0.0, hi - kTwoPi};
      }
    });
    if (!g->upper.all) {
      std::sort(iv, iv + m, [](const Span& x, const Span& y) { return x.lo < y.lo; });
      for (int i = 0; i < m; ++i) g->upper.add(iv[i].lo, iv[i].hi);
      // The arcs are open: one ending at 2 pi and one starting at 0 still leave 0 itself free,
      // which AngleSet::meets treats as a touch (open ends), so they need no joining.
    }
  }
  // Elbow: within the forearm's inflation of the region (events on the elbow's circle).
  {
    Events ev;
    for (int i = 0; i < g->n_side[1]; ++i) circleSegmentAngles(Point2::Zero(), g->l1, g->side[1][i].a, g->side[1][i].b, &ev);
    for (int i = 0; i < g->n; ++i) {
      circleCircleAngles(Point2::Zero(), g->l1, g->v[i], g->delta[1], &ev);
      circleSegmentAngles(Point2::Zero(), g->l1, g->v[i], g->v[(i + 1) % g->n], &ev);
    }
    arcsFromEvents(&ev, [&](double q1) { return g->elbowHits(q1); }, &g->elbow);
  }
  g->n_candidates = 0;
  g->candidates_ready = false;
  makeSweep(g, orient);
}

/// The stationary configurations of the forearm's colliding set under a rotation about the
/// base (see the file comment), sorted by q1; a rasteriser makes them when a column first
/// needs them, so that shapes whose gaps all settle without them never pay for them. Only
/// those with |q2| <= max_abs_q2 (+ a margin): the others cut no gap of a grid within that.
template <std::size_t V>
void makeCandidates(PolygonGeometry<V>* g, double max_abs_q2) {
  g->candidates_ready = true;
  const double min_cos = max_abs_q2 >= kPi - 1e-6 ? -2.0 : std::cos(max_abs_q2 + 1e-6);
  g->n_candidates = 0;
  auto add = [&](double q1, double q2) {
    if (g->n_candidates < PolygonGeometry<V>::kMaxCandidates && isFinite(q1) && isFinite(q2)) {
      g->cand[g->n_candidates] = {wrapTwoPi(q1), q2};
      ++g->n_candidates;
    }
  };
  auto addTip = [&](const Point2& p) {
    double q1[2], q2[2];
    const int c = tipInverse(g->l1, g->l2, p, q1, q2, min_cos);
    for (int k = 0; k < c; ++k) add(q1[k], q2[k]);
  };
  const double d1 = g->delta[1];
  for (int i = 0; i < g->n_side[1]; ++i) {  // the tip at the foot of the base's perpendicular
    const Point2 a = g->side[1][i].a, b = g->side[1][i].b, ab = b - a;
    const double t = -a.dot(ab) / ab.squaredNorm();
    if (t >= 0.0 && t <= 1.0) addTip(a + t * ab);
    addTip(a);  // and at the offset edge's ends (where the tip's contact changes feature)
    addTip(b);
  }
  for (int i = 0; i < g->n; ++i) {
    const Point2 w = g->v[i];
    const double r = w.norm();
    if (!(r > 0.0)) continue;
    const Point2 u = w / r, perp(-u.y(), u.x());
    addTip(w + d1 * u);  // the tip on the vertex disc, on the base-vertex line
    addTip(w - d1 * u);
    addTip(w);
    for (int sgn = -1; sgn <= 1; sgn += 2) {  // forearm line perpendicular to that line
      const double rho = r + sgn * d1;
      if (std::fabs(rho) > g->l1) continue;
      const double h = std::sqrt(std::max(0.0, g->l1 * g->l1 - rho * rho));
      const Point2 foot = rho * u;
      for (int side = -1; side <= 1; side += 2) {
        const Point2 e = foot + (side * h) * perp;
        const Point2 to = foot - e;
        const double len = to.norm();
        if (len > g->l2) continue;
        if (len > 0.0 && e.dot(to) < min_cos * g->l1 * len) continue;  // cos q2 below min_cos
        const double q1 = arcTan2(e.y(), e.x());
        if (len > 0.0) {
          add(q1, arcTan2(to.y(), to.x()) - q1);
        } else {
          add(q1, arcTan2(perp.y(), perp.x()) - q1);
          add(q1, arcTan2(-perp.y(), -perp.x()) - q1);
        }
      }
    }
  }
  // Sorted by q1 (wrapped into [0, 2 pi) as added), so that a column finds its own by binary search.
  using Candidate = typename PolygonGeometry<V>::Candidate;
  std::sort(g->cand, g->cand + g->n_candidates, [](const Candidate& x, const Candidate& y) { return x.q1 < y.q1; });
}

/// Cells already blocked in a column-major bitmap (`rows` bits a column), which a rasteriser
/// need not prove again; without a bitmap, none.
struct KnownRows {
  const std::uint64_t* bits = nullptr;
  std::size_t rows = 0;
  bool all(int col, int first, int last) const {
    const std::size_t base = static_cast<std::size_t>(col) * rows;
    return bits != nullptr && allBitsSet(bits, base + static_cast<std::size_t>(first), base + static_cast<std::size_t>(last));
  }
};

/// Blocked q2 set of one polygon, column by column (ascending visits reuse the edge sets).
/// With known rows, a gap is left undecided where every row it could add is blocked already:
/// the spans are then a subset of the exact set that, with those rows, blocks the same cells.
template <std::size_t V>
class PolygonRasterizer {
 public:
  using Spans = BasicSpanList<8 * static_cast<int>(V) + 8>;

  PolygonRasterizer(PolygonGeometry<V>& g, const GridGeometry& grid, CellMode mode, unsigned links,
                    KnownRows known = KnownRows{})
      : g_(g), grid_(grid), mode_(mode), links_(links), known_(known) {}

  /// *all = every row blocked; else the open q2 spans of blocked configurations.
  void spans(int col, bool* all, Spans* out) {
    *all = false;
    out->n = 0;
    const double a = grid_.edge(0, col), b = grid_.edge(0, col + 1);
    if (mode_ == CellMode::kCenter) {
      const double qc = 0.5 * (a + b);
      if ((links_ & kUpperArm) && g_.upper.contains(qc)) { *all = true; return; }
      if (!(links_ & kForearm)) return;
      if (g_.elbow.contains(qc)) { *all = true; return; }
      EdgeSet s;
      edgeSet(qc, &s);
      if (s.all) { *all = true; return; }
      addSpans(s, qc, out);
      return;
    }
    if ((links_ & kUpperArm) && g_.upper.meets(a, b)) { *all = true; return; }
    if (!(links_ & kForearm)) return;
    if (g_.elbow.meets(a, b)) { *all = true; return; }
    if (sweepSpans(col, a, b, all, out)) return;
    const Point2 mid_elbow = g_.l1 * unitAt(0.5 * (a + b));
    Spans near;
    bool pruned = false;
    if (g_.convex) {
      if (!columnBound(a, b, mid_elbow, &near, &pruned)) return;  // the column is free of it
      if (pruned) near.normalize();
    }
    // (u, w) clipped to the hull of its overlap with the near spans; false when they do not
    // meet. And: does one near span hold all of (u, w)? A piece of a gap is blocked or free
    // as a whole, so one that reaches outside the near spans is free.
    auto clipNear = [&](double* u, double* w) {
      if (!pruned) return true;
      double lo = *w, hi = *u;
      for (int i = 0; i < near.n; ++i) {
        const double x = std::max(*u, near.v[i].lo), y = std::min(*w, near.v[i].hi);
        if (x < y) {
          lo = std::min(lo, x);
          hi = std::max(hi, y);
        }
      }
      if (!(lo < hi)) return false;
      *u = lo;
      *w = hi;
      return true;
    };
    auto insideNear = [&](double u, double w) {
      if (!pruned) return true;
      for (int i = 0; i < near.n; ++i)
        if (near.v[i].lo <= u && near.v[i].hi >= w) return true;
      return false;
    };
    const EdgeSet& left = edge(col);
    const EdgeSet& right = edge(col + 1);
    if (left.all || right.all) { *all = true; return; }
    addSpans(left, a, out);
    addSpans(right, b, out);
    out->normalize();
    // The gaps between the edge spans, cut at the stationary values inside the column (made
    // when a gap first needs deciding).
    const JointRange r2{grid_.lower(1), grid_.upper(1)};
    double cuts[PolygonGeometry<V>::kMaxCandidates * 3 + 2];
    int m = 0;
    bool cuts_made = false;
    auto makeCuts = [&] {
      cuts_made = true;
      if (!g_.candidates_ready) makeCandidates(&g_, std::max(std::fabs(r2.lower), std::fabs(r2.upper)));
      // The candidates with q1 in [a, b] (mod 2 pi), found in the sorted list with a margin
      // that can only add cuts: a cut splits a gap, whose parts are each decided exactly.
      using Candidate = typename PolygonGeometry<V>::Candidate;
      const Candidate* cs = g_.cand;
      const int nc = g_.n_candidates;
      auto addCuts = [&](double lo, double hi) {
        const Candidate* first =
            std::lower_bound(cs, cs + nc, lo, [](const Candidate& c, double x) { return c.q1 < x; });
        for (int i = static_cast<int>(first - cs); i < nc && cs[i].q1 <= hi; ++i) {
          const double q2 = cs[i].q2;
          for (int k = -1; k <= 1; ++k) {
            const double y = r2.lower + wrapTwoPi(q2 - r2.lower) + k * kTwoPi;
            if (y > r2.lower && y < r2.upper) cuts[m++] = y;
          }
        }
      };
      constexpr double kCandidateMargin = 1e-9;
      const double lo = wrapTwoPi(a) - kCandidateMargin, hi = lo + (b - a) + 2.0 * kCandidateMargin;
      if (b - a + 2.0 * kCandidateMargin >= kTwoPi) {
        addCuts(-1.0, kTwoPi + 1.0);
      } else {
        addCuts(lo, hi);
        if (lo < 0.0) addCuts(lo + kTwoPi, kTwoPi + 1.0);
        if (hi >= kTwoPi) addCuts(-1.0, hi - kTwoPi);
      }
      std::sort(cuts, cuts + m);
    };
    // Does a piece (u, w) of the gap (g0, g1) reach a row that nothing blocks yet? Not the
    // rows that the spans on either side of the gap block (closed rows meeting an open span),
    // nor those known_ holds. Every row bound is widened by kRowMargin rows, so a rounding can
    // only leave a piece to decide, never skip one.
    constexpr double kRowMargin = 1e-6;
    const double row_lo = grid_.lower(1), inv_step = 1.0 / grid_.step(1);
    const int n2 = grid_.rows();
    auto rowAt = [&](double x) { return (x - row_lo) * inv_step; };
    auto undecided = [&](double u, double w, bool left_span, double g0, bool right_span, double g1) {
      if (!clipNear(&u, &w)) return false;
      double first = floorValue(rowAt(u) - kRowMargin), last = ceilValue(rowAt(w) + kRowMargin) - 1.0;
      if (left_span) first = std::max(first, ceilValue(rowAt(g0) - kRowMargin));
      if (right_span) last = std::min(last, floorValue(rowAt(g1) + kRowMargin) - 1.0);
      first = std::max(first, 0.0);
      last = std::min(last, static_cast<double>(n2 - 1));
      return first <= last && !known_.all(col, static_cast<int>(first), static_cast<int>(last));
    };
    Spans found;
    double g0 = r2.lower;
    bool left_span = false;
    int c = 0;
    const int spans_before = out->n;
    for (int i = 0; i <= spans_before; ++i) {
      const bool right_span = i < spans_before;
      const double g1 = right_span ? out->v[i].lo : r2.upper;
      if (g1 > g0 && undecided(g0, g1, left_span, g0, right_span, g1)) {
        if (!cuts_made) makeCuts();
        double u = g0;
        while (c < m && cuts[c] <= g0) ++c;
        while (true) {
          const double w = (c < m && cuts[c] < g1) ? cuts[c] : g1;
          if (w > u && insideNear(u, w) && undecided(u, w, left_span, g0, right_span, g1) && !provenFree(mid_elbow, 0.5 * (u + w), a, b) &&
              g_.rigidHits(0.5 * (u + w), a, b))
            found.add(u == r2.lower ? u - 1.0 : u, w == r2.upper ? w + 1.0 : w);
          if (w >= g1) break;
          u = w;
          ++c;
        }
      }
      if (right_span) {
        g0 = std::max(g0, out->v[i].hi);
        left_span = true;
      }
    }
    for (int i = 0; i < found.n; ++i) out->add(found.v[i].lo, found.v[i].hi);
  }

 private:
  /// The forearm's colliding directions at one q1: arcs (centre +- half) or every direction.
  /// Plain arrays, so that a set costs nothing to make (an arc per vertex and per edge at most).
  struct EdgeSet {
    static constexpr int kCapacity = 2 * static_cast<int>(V);
    double centre[kCapacity];
    double half[kCapacity];
    int n = 0;
    bool all = false;
    double cos_q1 = 1.0, sin_q1 = 0.0;  ///< of the set's q1
    void add(const Arc& a) {
      if (a.full()) {
        all = true;
        return;
      }
      SCARA_PLANNER_ASSERT(n < kCapacity);
      if (n < kCapacity) {
        centre[n] = a.centre;
        half[n] = a.half;
        ++n;
      }
    }
  };

  /// A convex shape whose elbow is clear over the column [a, b]: the blocked set in closed
  /// form, false where that does not apply (then the gaps are decided). In the arm frame
  /// (q1 = 0), turning the arm through [a, b] is turning the region through [-b, -a], and the
  /// forearm collides somewhere in the column exactly when it meets the swept region. The
  /// elbow lies outside it, so a forearm that meets it crosses its boundary: the region at
  /// either end (the fixed-q1 sets at a and b) or the orbit of a point where the boundary is
  /// tangent to a circle about the base (a sweep point), and crossing such an orbit inside
  /// the column is a collision. So the set is the union of the two end sets and, per sweep
  /// point, of the directions from the elbow to the part of its orbit within the forearm's
  /// reach. For the fence, the tip decides (the axis is inside the convex shrunk fence when
  /// both its ends are), and its orbit passes a line inside the column exactly when the
  /// line's normal lies within it and the tip's radius exceeds the line's distance.
  bool sweepSpans(int col, double a, double b, bool* all, Spans* out) {
    if (!g_.sweep || !(b - a <= 0.25 * kPi)) return false;
    const double qm = 0.5 * (a + b), h = 0.5 * (b - a);
    if (g_.keep_in) {  // no line within the tip's reach anywhere in the column: nothing collides
      bool near = false;
      for (int i = 0; i < g_.n && !near; ++i)
        near = g_.fence_q2[i] > 0.0 && std::fabs(wrapPi(g_.normal_angle[i] - qm)) < h + g_.fence_window[i] + 1e-9;
      if (!near) return true;
    }
    const EdgeSet& left = edge(col);
    const EdgeSet& right = edge(col + 1);
    double centre[PolygonGeometry<V>::kMaxSweep], half[PolygonGeometry<V>::kMaxSweep];  // plain: Arc's
    int m = 0;                                                                      // initialisers cost
    auto keep = [&](const Arc& arc) {
      centre[m] = arc.centre;
      half[m] = arc.half;
      ++m;
    };
    if (g_.keep_in) {
      for (int i = 0; i < g_.n; ++i) {
        const double reach = g_.fence_q2[i], psi = g_.fence_psi[i];
        if (!(reach > 0.0)) continue;
        const double c = wrapPi(g_.normal_angle[i] - qm), lo = c - h, hi = c + h;
        if (hi <= -psi || lo >= psi) continue;
        const double u = lo > -psi ? fenceInverse(lo) : -reach;
        const double w = hi < psi ? fenceInverse(hi) : reach;
        if (w > u) keep(Arc{0.5 * (u + w), 0.5 * (w - u)});
      }
    } else {
      // Both end sets one arc each, overlapping, together under pi (in q2): their union holds
      // every direction between a point of one and a point of the other.
      bool ends_join = false;
      if (left.n == 1 && right.n == 1 && !left.all && !right.all) {
        const double off = std::fabs(wrapPi((left.centre[0] - a) - (right.centre[0] - b)));
        ends_join = off < left.half[0] + right.half[0] && off + left.half[0] + right.half[0] < kPi;
      }
      for (int i = 0; i < g_.n_sweep; ++i) {
        Arc arc;
        if (!orbitArc(g_.sweep_point[i], wrapPi(g_.sweep_point[i].theta - qm), h, left, right, ends_join, &arc))
          return false;
        if (!arc.empty()) keep(arc);
      }
    }
    if (left.all || right.all) { *all = true; return true; }
    addSpans(left, a, out);
    addSpans(right, b, out);
    for (int i = 0; i < m; ++i) addArcSpans(Arc{centre[i], half[i]}, 0.0, out);
    return true;  // unsorted: runsOf sorts them
  }

  /// The q2 whose tip (q1 = 0) points in direction t, on the branch where the direction grows
  /// with q2 (|t| below asin(l2 / l1)): the tip at the far root s of |s u(t) - (l1, 0)| = l2.
  double fenceInverse(double t) const {
    double sn, cs;
    sinCos(t, &sn, &cs);
    const double l1 = g_.l1, l2 = g_.l2;
    const double r = l1 * cs + std::sqrt(std::max(0.0, l2 * l2 - l1 * l1 * sn * sn));
    return arcTan2(r * sn, r * cs - l1);
  }

  /// The directions from the elbow (l1, 0) to the points of p's orbit over the column, at
  /// arm-frame angles in (c - h, c + h), within the forearm's reach (|angle| <= beta): one
  /// open arc, from the extreme ones among the ends of that part and the tangent points on it.
  /// The orbit's ends are p turned back by the column's ends (at_b at c - h, at_a at c + h:
  /// their edge sets hold the cosines). False when the elbow lies inside the circle on the
  /// orbit's side of its chord (the directions then need not fit in a half-plane; the general
  /// path decides the column).
  /// ends_join: the end sets' union holds every direction between them. Then a part reaching
  /// the orbit's ends with no tangent point between adds nothing: its extreme directions are
  /// those of the orbit's ends, p turned to a column end and within reach, each in (the closure
  /// of) that end's set.
  bool orbitArc(const typename PolygonGeometry<V>::SweepPoint& p, double c, double h, const EdgeSet& at_a,
                const EdgeSet& at_b, bool ends_join, Arc* out) const {
    *out = Arc::none();
    const double f0 = std::max(c - h, -p.beta), f1 = std::min(c + h, p.beta);
    if (!(f1 > f0)) return true;
    const bool tangent_hi = p.tau >= 0.0 && p.tau > f0 && p.tau < f1;
    const bool tangent_lo = p.tau >= 0.0 && -p.tau > f0 && -p.tau < f1;
    if (ends_join && f0 == c - h && f1 == c + h && !tangent_hi && !tangent_lo) return true;
    const Point2 e(g_.l1, 0.0);
    auto turnedBack = [&](const EdgeSet& s) {
      return Point2(p.x * s.cos_q1 + p.y * s.sin_q1, p.y * s.cos_q1 - p.x * s.sin_q1);
    };
    const Point2 p0 = f0 == -p.beta ? Point2(p.reach_x, -p.reach_y) : turnedBack(at_b);
    const Point2 p1 = f1 == p.beta ? Point2(p.reach_x, p.reach_y) : turnedBack(at_a);
    if (p.tau < 0.0) {  // the elbow inside (or on) the circle: it must be on the base's side of the chord
      const Point2 d = p1 - p0;
      const double side_elbow = polygon::cross(d, e - p0), side_base = polygon::cross(d, -p0);
      if (!(side_elbow * side_base > 0.0)) return false;
    }
    Point2 lo = p0 - e, hi = lo;
    auto take = [&](const Point2& w) {
      if (polygon::cross(lo, w) < 0.0) lo = w;
      if (polygon::cross(hi, w) > 0.0) hi = w;
    };
    take(p1 - e);
    if (tangent_hi) take(Point2(p.tangent_x, p.tangent_y) - e);
    if (tangent_lo) take(Point2(p.tangent_x, -p.tangent_y) - e);
    const double a0 = arcTan2(lo.y(), lo.x());
    const double w = wrapPi(arcTan2(hi.y(), hi.x()) - a0);
    if (w > 0.0) *out = Arc{a0 + 0.5 * w, 0.5 * w};
    return true;
  }

  /// A convex shape: the q2 that can collide anywhere in column [a, b], as spans ("near"),
  /// from the column's middle (elbow mid_elbow). An obstacle: the forearm's directions from the
  /// middle elbow with the inflation widened by how far the elbow moves (at most rho from
  /// there), the arc widened by the half column (q2 = direction - q1). A fence: the tip's
  /// directions with the lines moved out by how far the tip moves when the arm turns by the
  /// half column. False: no q2 at all (the column is free of the shape). *bounded false: no
  /// bound (the middle elbow too near the obstacle, or every direction for the fence).
  bool columnBound(double a, double b, const Point2& mid_elbow, Spans* near, bool* bounded) const {
    *bounded = false;
    const double qm = 0.5 * (a + b);
    if (!g_.keep_in) {
      const double rho = g_.l1 * 0.5 * (b - a) * (1.0 + 1e-9) + 1e-12;
      Arc cone;
      if (!g_.convexCone(mid_elbow, g_.delta[1] + rho, g_.l2, &cone)) return true;
      if (cone.empty()) return false;
      addArcSpans(Arc{cone.centre, cone.half + 0.5 * (b - a) + 1e-9}, qm, near);
      *bounded = true;
      return true;
    }
    const double slack = (g_.l1 + g_.l2) * 0.5 * (b - a) * (1.0 + 1e-9) + 1e-12;
    bool every = false;
    g_.fenceArcs(mid_elbow, slack, [&](const Arc& arc) {
      if (arc.full()) every = true;
      else addArcSpans(Arc{arc.centre, arc.half + 1e-9}, qm, near);
    });
    if (every) return true;
    *bounded = true;
    return near->n != 0;
  }

  /// Is the forearm held at q2 provably clear of the region for every q1 in [a, b]? A turn of
  /// the whole arm by h about the base moves no forearm point by more than (L1 + L2) h, so a
  /// margin above that at the column's middle settles it (one distance instead of the exact
  /// rigid test, for the gaps away from the obstacle).
  /// e: the elbow at the column's middle. Away from a polygon the distance to its bounding
  /// circle settles it first (a lower bound on the distance to the polygon).
  bool provenFree(const Point2& e, double q2, double a, double b) const {
    const double qm = 0.5 * (a + b);
    const Point2 t = e + g_.l2 * unitAt(qm + q2);
    const double need = g_.delta[1] + (g_.l1 + g_.l2) * 0.5 * (b - a) * (1.0 + 1e-9) + 1e-12;
    if (!g_.keep_in && pointSegmentDistance(g_.centre, e, t) - g_.reach > need * (1.0 + 1e-9) + 1e-12)
      return true;
    return polygon::segmentClearBy(g_.v, static_cast<std::size_t>(g_.n), g_.keep_in, e, t, need);
  }

  void edgeSet(double q1, EdgeSet* out) const {
    out->n = 0;
    out->all = false;
    sinCos(q1, &out->sin_q1, &out->cos_q1);
    const Point2 e = g_.l1 * Point2(out->cos_q1, out->sin_q1);
    Arc cone;
    if (g_.convex && g_.keep_in) {  // the elbow is clear (the caller checked it)
      g_.fenceArcs(e, 0.0, [&](const Arc& arc) { out->add(arc); });
      return;
    }
    if (g_.convex && g_.convexCone(e, g_.delta[1], g_.l2, &cone)) {
      if (!cone.empty()) out->add(cone);
      return;
    }
    g_.linkArcs(e, g_.l2, 1, [&](const Arc& arc) { out->add(arc); });
  }

  const EdgeSet& edge(int i) {
    for (int k = 0; k < 2; ++k)
      if (cache_index_[k] == i) return cache_[k];
    const int slot = cache_index_[0] == i - 1 ? 1 : 0;
    edgeSet(grid_.edge(0, i), &cache_[slot]);
    cache_index_[slot] = i;
    return cache_[slot];
  }

  /// Adds the forearm directions s at joint-1 angle q1 as q2 spans, every 2 pi copy that
  /// meets the q2 range (widened a little so that the range's ends are covered).
  void addSpans(const EdgeSet& s, double q1, Spans* out) const {
    for (int i = 0; i < s.n; ++i) addArcSpans(Arc{s.centre[i], s.half[i]}, q1, out);
  }
  void addArcSpans(const Arc& arc, double q1, Spans* out) const {
    const double lo2 = grid_.lower(1), hi2 = grid_.upper(1);
    const double x0 = arc.centre - arc.half - q1, x1 = arc.centre + arc.half - q1;
    const double k0 = std::floor((lo2 - 1.0 - x1) / kTwoPi);
    for (double k = k0; x0 + k * kTwoPi < hi2 + 1.0; k += 1.0) {
      const double u = x0 + k * kTwoPi, w = x1 + k * kTwoPi;
      if (w > lo2 - 1.0 && u < hi2 + 1.0) out->add(u, w);
    }
  }

  PolygonGeometry<V>& g_;  // makes its candidates on first need
  const GridGeometry& grid_;
  CellMode mode_;
  unsigned links_;
  KnownRows known_;
  EdgeSet cache_[2];
  int cache_index_[2] = {-2, -2};
};

template <std::size_t V>
bool linkArcsMeet(const Robot& robot, const BasicShape<V>& s, double clearance, double q1_lo, double q1_hi) {
  PolygonGeometry<V> g;
  makePolygonGeometry(robot, s, clearance, 0.0, &g);
  if (q1_hi - q1_lo >= kTwoPi) return g.upper.all || g.upper.n > 0 || g.elbow.all || g.elbow.n > 0;
  return g.upper.meets(q1_lo, q1_hi) || g.elbow.meets(q1_lo, q1_hi);
}

}  // namespace detail
}  // namespace scara_planner
