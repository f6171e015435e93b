// Closed-form C-space of one circle, one joint-1 column at a time (see doc/cspace.md).
//
// Upper arm: collides for q1 in one open arc (q2-independent), so it blocks whole columns.
// Forearm: for a fixed q1 the forearm is a segment pivoting at the elbow, so its colliding q2
// set is one open arc with closed-form ends. For a column [a, b] (conservative mode) the cells to block come from
// the projection P = {q2 : some q1 in [a, b] collides}. P can only change membership where
// (i) the fixed-q1 set at q1 = a or q1 = b starts or ends, or (ii) the inflated forearm
// capsule at fixed q2, rotated rigidly about the base, becomes tangent to the circle of radius
// |centre| -- which happens at closed-form q2 values (tip at distance d +- rho, or the
// forearm's line at distance d +- rho from the base). Between consecutive breakpoints P is
// constant, so one exact arc-to-segment distance per uncovered gap decides it.
// Most columns need none of that: when no tangency of type (ii) has its q1 in the column (for
// any q2, in the range or not), the ends of the fixed-q1 arc move monotonically across the
// column, so P is the hull of the two edge arcs (ColumnRasterizer::hullColumn).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "scara_planner/cell_mode.hpp"
#include "scara_planner/collision.hpp"
#include "scara_planner/detail/trig.hpp"
#include "scara_planner/grid.hpp"

namespace scara_planner {

namespace detail {

constexpr double kInvTwoPi = 1.0 / kTwoPi;

/// An open interval (lo, hi) of q2.
struct Span {
  double lo;
  double hi;
};

/// Fixed-capacity list of spans; overflowing merges into the hull (still conservative).
template <int Capacity>
struct BasicSpanList {
  static constexpr int kCapacity = Capacity;
  Span v[kCapacity];
  int n = 0;
  void add(double lo, double hi) {
    if (!(hi > lo)) return;
    if (n < kCapacity) {
      v[n++] = Span{lo, hi};
      return;
    }
    Span& last = v[kCapacity - 1];
    last.lo = std::min(last.lo, lo);
    last.hi = std::max(last.hi, hi);
  }
  /// Sorts the spans and merges overlapping or touching ones (so each blocked run appears once).
  void normalize() {
    for (int i = 1; i < n; ++i) {  // insertion sort: a column has a span or two, 24 at most
      const Span x = v[i];
      int j = i;
      for (; j > 0 && v[j - 1].lo > x.lo; --j) v[j] = v[j - 1];
      v[j] = x;
    }
    int m = 0;
    for (int i = 0; i < n; ++i) {
      if (m > 0 && v[i].lo <= v[m - 1].hi) {
        v[m - 1].hi = std::max(v[m - 1].hi, v[i].hi);
      } else {
        v[m++] = v[i];
      }
    }
    n = m;
  }
  bool covers(double x) const {
    for (int i = 0; i < n; ++i)
      if (x > v[i].lo && x < v[i].hi) return true;
    return false;
  }
};
/// A circle's column has a span or two (24 at most).
using SpanList = BasicSpanList<24>;

/// Everything about one circle that does not depend on the column; computed once per circle.
struct CircleGeometry {
  static constexpr int kMaxCritical = 48;
  double d = 0.0;      ///< distance of the centre from the base
  double phi = 0.0;    ///< direction of the centre
  double cos_phi = 1.0, sin_phi = 0.0;  ///< of phi, for the per-column arithmetic
  double rho1 = 0.0;   ///< centre-to-upper-arm distance below which it collides
  double rho2 = 0.0;   ///< centre-to-forearm distance below which it collides
  Arc upper;           ///< q1 where the upper arm collides
  Arc elbow_inside;    ///< q1 where the elbow is within rho2 (every q2 collides)
  Arc forearm_reach;   ///< q1 where the forearm can reach the circle at all
  Arc footprint;       ///< union of the above: q1 where this circle can block anything
  int n_critical = 0;
  double critical_q2[kMaxCritical];  ///< q2 breakpoints of type (ii), within the q2 range
  double critical_q1[kMaxCritical];  ///< the q1 of each tangency, wrapped into [q1 lower, +2 pi)
  /// The q1 of every tangency of type (ii) whatever its q2 (also those outside the q2 range),
  /// wrapped like critical_q1: a column holding none of them is a hull column.
  static constexpr int kMaxTangencyQ1 = 32;
  int n_tangency_q1 = 0;
  double tangency_q1[kMaxTangencyQ1];
  /// The least and greatest of critical_q1 and tangency_q1 (an empty range when there are
  /// none), which tell the columns a 2 pi shift of one could land in (see wrapsInto()).
  double critical_min = std::numeric_limits<double>::infinity();
  double critical_max = -std::numeric_limits<double>::infinity();
};

/// Is x, x + 2 pi or x - 2 pi within [a - slack, b + slack]?
inline bool withinColumn(double x, double a, double b, double slack) {
  return (x >= a - slack && x <= b + slack) || (x + kTwoPi >= a - slack && x + kTwoPi <= b + slack) ||
         (x - kTwoPi >= a - slack && x - kTwoPi <= b + slack);
}

/// May x + 2 pi or x - 2 pi be within [a - slack, b + slack] for some x in [lo, hi]? When not,
/// withinColumn(x, a, b, slack) is x's own test: the shifted ones fail by a margin far above
/// their rounding.
inline bool wrapsInto(double lo, double hi, double a, double b, double slack) {
  constexpr double kMargin = 1e-6;
  return (lo + kTwoPi) - kMargin <= b + slack || (hi - kTwoPi) + kMargin >= a - slack;
}

/// Copies x + 2*pi*k for every k that lands in [lo, hi] (with slack) into the critical list.
inline void addCritical(CircleGeometry* g, double q2, double q1, const JointRange& r2, double q1_lower) {
  const double slack = 1e-9;
  q1 = q1_lower + wrapTwoPi(q1 - q1_lower);
  // More tangencies than the list holds can only come from a change elsewhere; then no column
  // is taken for a hull column (see ColumnRasterizer::hullColumn).
  if (g->n_tangency_q1 < CircleGeometry::kMaxTangencyQ1) g->tangency_q1[g->n_tangency_q1] = q1;
  ++g->n_tangency_q1;
  g->critical_min = std::min(g->critical_min, q1);
  g->critical_max = std::max(g->critical_max, q1);
  const double k0 = ceilValue((r2.lower - slack - q2) / kTwoPi);
  for (double k = k0;; k += 1.0) {
    const double v = q2 + k * kTwoPi;
    if (v > r2.upper + slack) break;
    if (g->n_critical < CircleGeometry::kMaxCritical) {
      g->critical_q2[g->n_critical] = v;
      g->critical_q1[g->n_critical] = q1;
      ++g->n_critical;
    }
  }
}

/// inflation: extra metres added to every collision distance (the numerical tolerance that
/// keeps the blocked set conservative against rounding).
/// critical false: the arcs only (d to footprint), without the breakpoints that only the
/// circle rasteriser reads (a polygon's enclosing circle needs just its footprint).
inline void makeCircleGeometry(const Robot& robot, const CircleObstacle& c, double clearance, double inflation,
                               CircleGeometry* out, bool critical = true) {
  CircleGeometry& g = *out;
  g.n_critical = 0;
  g.n_tangency_q1 = 0;
  g.critical_min = std::numeric_limits<double>::infinity();
  g.critical_max = -std::numeric_limits<double>::infinity();
  const double l1 = robot.link_length[0];
  const double l2 = robot.link_length[1];
  g.d = std::hypot(c.x, c.y);
  g.phi = arcTan2(c.y, c.x);
  sinCos(g.phi, &g.sin_phi, &g.cos_phi);
  g.rho1 = c.radius + robot.link_radius[0] + clearance + inflation;
  g.rho2 = c.radius + robot.link_radius[1] + clearance + inflation;
  g.upper = sweptSegmentArc(g.d, g.phi, l1, g.rho1);
  g.elbow_inside = pointOnCircleArc(g.d, g.phi, l1, g.rho2);
  g.forearm_reach = pointOnCircleArc(g.d, g.phi, l1, l2 + g.rho2);
  // All three arcs are centred on phi, so their union is the widest of them.
  g.footprint = g.upper;
  for (const Arc* a : {&g.elbow_inside, &g.forearm_reach})
    if (!a->empty() && a->half > g.footprint.half) g.footprint = *a;
  g.footprint.centre = g.phi;
  if (!critical) return;

  const JointRange& r2 = robot.limits[1];
  const double d = g.d;
  const double rho = g.rho2;
  const double levels[3] = {d - rho, d + rho, rho - d};
  for (int i = 0; i < 3; ++i) {
    const double t = levels[i];
    if (!(t >= 0.0)) continue;
    // (a) tip at distance t from the base, pointing at the centre (or away when t = rho - d).
    const double c2 = (t * t - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    if (c2 >= -1.0 - 1e-12 && c2 <= 1.0 + 1e-12) {
      const double cq = std::max(-1.0, std::min(1.0, c2));
      const double q2 = std::acos(cq);
      // sin and cos of +-q2 without evaluating them: cq and +-sqrt(1 - cq^2), the square
      // written as a product so that it keeps its precision near cq = +-1.
      const double sq = std::sqrt((1.0 - cq) * (1.0 + cq));
      for (int sign : {1, -1}) {
        const double tau = arcTan2(l2 * (sign * sq), l1 + l2 * cq);
        const double q1 = g.phi - tau + (i == 2 ? kPi : 0.0);
        addCritical(&g, sign * q2, q1, r2, robot.limits[0].lower);
      }
    }
    // (b) the forearm's line at distance t from the base (one side of the capsule tangent).
    if (t <= l1) {
      const double u = std::min(1.0, t / l1);
      const double s0 = std::asin(u);
      const double cu = std::sqrt((1.0 - u) * (1.0 + u));  // cos(s0), as above
      // The four angles with sine +-u, each with its sine and cosine.
      const double angles[4][3] = {{s0, u, cu}, {kPi - s0, u, -cu}, {-s0, -u, cu}, {s0 - kPi, -u, -cu}};
      for (const auto& a : angles) {
        const double s = a[0], sn = a[1], cs = a[2];
        // Foot of the perpendicular from the base onto the forearm line, at q1 = 0.
        // Either side of the capsule may be the tangent one: both q1 candidates are kept.
        const double nu_dir = arcTan2(-cs * sn, sn * sn);
        addCritical(&g, s, g.phi - nu_dir, r2, robot.limits[0].lower);
        addCritical(&g, s, g.phi - nu_dir + kPi, r2, robot.limits[0].lower);
      }
    }
  }
}
inline CircleGeometry makeCircleGeometry(const Robot& robot, const CircleObstacle& c, double clearance,
                                         double inflation) {
  CircleGeometry g;
  makeCircleGeometry(robot, c, clearance, inflation, &g);
  return g;
}

/// The forearm's colliding q2 set at one fixed q1 (a column edge, or a centre in kCenter mode).
struct EdgeSpans {
  double cos_q1 = 1.0;
  double sin_q1 = 0.0;
  bool all = false;  ///< every q2 collides (the elbow is inside the circle)
  SpanList spans;    ///< open q2 intervals, clipped near the q2 range
  /// The colliding set as one arc of q2 directions, when it is neither empty nor full:
  /// (m - half, m + half) modulo 2 pi, the centre unwrapped; `reach` is the elbow-to-centre
  /// distance.
  bool arc = false;
  double m = 0.0, half = 0.0, reach = 0.0;
};

/// Computes the forearm's colliding q2 intervals at fixed q1 (closed form: the forearm pivots at
/// the elbow, so the colliding forearm directions are one open arc).
inline void forearmSpansAt(const Robot& robot, const CircleGeometry& g, double q1, EdgeSpans* out) {
  const double l1 = robot.link_length[0];
  sinCos(q1, &out->sin_q1, &out->cos_q1);
  out->all = false;
  out->arc = false;
  out->spans.n = 0;
  const double vx = g.d * g.cos_phi - l1 * out->cos_q1;
  const double vy = g.d * g.sin_phi - l1 * out->sin_q1;
  const double reach = std::sqrt(vx * vx + vy * vy);  // metres: no overflow for hypot to avoid
  const Arc arc = sweptSegmentArc(reach, arcTan2(vy, vx), robot.link_length[1], g.rho2);
  if (arc.empty()) return;
  if (arc.full()) {
    out->all = true;
    return;
  }
  out->arc = true;
  out->m = arc.centre - q1;
  out->half = arc.half;
  out->reach = reach;
  const JointRange& r = robot.limits[1];
  const double m = out->m;
  // The first copy that reaches above r.lower, or the one before it (a multiplication, not a
  // division, may round ceil() up by one; the one before lies below the range and blocks no
  // row).
  const double k0 = ceilValue((r.lower - (m + arc.half)) * kInvTwoPi) - 1.0;
  for (double k = k0;; k += 1.0) {
    const double lo = m - arc.half + k * kTwoPi;
    if (lo >= r.upper) break;
    out->spans.add(std::max(lo, r.lower - 1.0), std::min(lo + 2.0 * arc.half, r.upper + 1.0));
  }
}

/// Blocked q2 set of one circle, column by column. Columns are best visited in ascending order:
/// the fixed-q1 sets at shared column edges are computed once.
class ColumnRasterizer {
 public:
  /// hull_columns = false sends every column through the gap test (projectColumn), which
  /// tests compare the shortcut against.
  ColumnRasterizer(const Robot& robot, const CircleGeometry& g, const GridGeometry& grid, CellMode mode,
                   unsigned links, bool hull_columns = true)
      : robot_(robot), g_(g), grid_(grid), mode_(mode), links_(links), hull_columns_(hull_columns) {}

  /// Columns settled as hull columns so far.
  int hullColumnCount() const { return hull_count_; }

  /// *all = every row blocked; else the open q2 spans of blocked configurations.
  void spans(int col, bool* all, SpanList* out) {
    *all = false;
    out->n = 0;
    const double a = grid_.edge(0, col), b = grid_.edge(0, col + 1);
    if (mode_ == CellMode::kCenter) {
      const double qc = 0.5 * (a + b);
      if ((links_ & kUpperArm) && arcContains(g_.upper, qc)) { *all = true; return; }
      if (!(links_ & kForearm) || !arcContains(g_.forearm_reach, qc)) return;
      EdgeSpans e;
      forearmSpansAt(robot_, g_, qc, &e);
      *all = e.all;
      *out = e.spans;
      return;
    }
    // The three arcs are centred on phi (but when empty or full, which needs no centre).
    const double m = nearestCopy(g_.phi, a, b);
    if ((links_ & kUpperArm) && arcMeetsIntervalAt(g_.upper, m, a, b)) { *all = true; return; }
    if (!(links_ & kForearm)) return;
    if (arcMeetsIntervalAt(g_.elbow_inside, m, a, b)) { *all = true; return; }
    if (!arcMeetsIntervalAt(g_.forearm_reach, m, a, b)) return;
    const EdgeSpans& left = edge(col);
    const EdgeSpans& right = edge(col + 1);
    if (left.all || right.all) { *all = true; return; }
    if (hull_columns_ && hullColumn(a, b, left, right, all, out)) {
      ++hull_count_;
      return;
    }
    projectColumn(a, b, left, right, out);
  }

 private:
  /// Fixed-q1 set at edge i, from a two-entry cache (ascending sweeps hit it every time).
  const EdgeSpans& edge(int i) {
    for (int k = 0; k < 2; ++k)
      if (cache_index_[k] == i) return cache_[k];
    const int slot = cache_index_[0] == i - 1 ? 1 : 0;  // keep the left neighbour of i
    forearmSpansAt(robot_, g_, grid_.edge(0, i), &cache_[slot]);
    // Sorted and disjoint, so that projectColumn() walks their ends in order (the union, which
    // is all that the column's cells depend on, is unchanged).
    cache_[slot].spans.normalize();
    cache_index_[slot] = i;
    return cache_[slot];
  }

  /// The projection P when the column holds no tangency of type (ii) at any q2. Then the
  /// fixed-q1 arc (L(q1), U(q1)) is nonempty and not full over all of [a, b] (both edges in the
  /// open reach arc, the column clear of elbow_inside), L and U are continuous, and an interior
  /// extremum of either would be such a tangency; so both are monotone and P is the hull
  /// (min(L(a), L(b)), max(U(a), U(b))), an interval since the arcs move continuously. The two
  /// edge arcs' centres are matched by the nearest 2 pi branch, which is the continuous one:
  /// the elbow moves l1 (b - a), so the centre's direction seen from it turns by at most
  /// l1 (b - a) / (least elbow-to-centre distance), and m = direction - q1 by b - a more; the
  /// column is taken only when that is below pi / 2. The spans' ends are the edge spans' own
  /// values, so the cells equal projectColumn()'s. Returns false, writing nothing, otherwise.
  bool hullColumn(double a, double b, const EdgeSpans& left, const EdgeSpans& right, bool* all,
                  SpanList* out) const {
    if (!left.arc || !right.arc || g_.n_tangency_q1 > CircleGeometry::kMaxTangencyQ1) return false;
    if (!arcContains(g_.forearm_reach, a) || !arcContains(g_.forearm_reach, b)) return false;
    constexpr double kSlack = 1e-9;  // as for critical_q1 in projectColumn()
    if (wrapsInto(g_.critical_min, g_.critical_max, a, b, kSlack)) {
      for (int i = 0; i < g_.n_tangency_q1; ++i)
        if (withinColumn(g_.tangency_q1[i], a, b, kSlack)) return false;
    } else {
      const double lo = a - kSlack, hi = b + kSlack;
      for (int i = 0; i < g_.n_tangency_q1; ++i)
        if (g_.tangency_q1[i] >= lo && g_.tangency_q1[i] <= hi) return false;
    }
    const double w = b - a;
    const double l1w = robot_.link_length[0] * w;
    // |centre - elbow(q1)| >= reach(a) - l1 (q1 - a) and >= reach(b) - l1 (b - q1).
    const double nearest = 0.5 * (left.reach + right.reach - l1w);
    if (!(nearest > 0.0) || !(w + l1w / nearest < 0.5 * kPi)) return false;
    // Right's branch next to left's: the quotient lies within 1/4 of an integer (see above).
    const double j = roundNearest((left.m - right.m) * kInvTwoPi);
    const double rm = right.m + j * kTwoPi;
    const bool lo_left = left.m - left.half <= rm - right.half;
    const bool hi_left = left.m + left.half >= rm + right.half;
    const double lo_m = lo_left ? left.m : rm, lo_half = lo_left ? left.half : right.half;
    const double hi_m = hi_left ? left.m : rm, hi_half = hi_left ? left.half : right.half;
    if ((hi_m + hi_half) - (lo_m - lo_half) >= kTwoPi) {
      *all = true;
      return true;
    }
    // Copy n of the hull, written with the edge's own expression for its copy (the span list
    // of that edge holds the same doubles): lo = (m - half) + k 2 pi, hi = lo' + 2 half'.
    const double lo_base = lo_left ? left.m - left.half : right.m - right.half;
    const double hi_base = hi_left ? left.m - left.half : right.m - right.half;
    const double lo_k = lo_left ? 0.0 : j, hi_k = hi_left ? 0.0 : j;
    const JointRange& r = robot_.limits[1];
    const double n0 = ceilValue((r.lower - (hi_m + hi_half)) * kInvTwoPi) - 1.0;  // as in forearmSpansAt()
    for (double n = n0;; n += 1.0) {
      const double lo = lo_base + (lo_k + n) * kTwoPi;
      if (lo >= r.upper) break;
      const double hi = (hi_base + (hi_k + n) * kTwoPi) + 2.0 * hi_half;
      out->add(std::max(lo, r.lower - 1.0), std::min(hi, r.upper + 1.0));
    }
    return true;
  }

  /// Projection onto q2 of the forearm's colliding set over the closed column [a, b].
  void projectColumn(double a, double b, const EdgeSpans& left, const EdgeSpans& right, SpanList* out) const {
    const JointRange& r2 = robot_.limits[1];
    // The breakpoints: the range bounds and the critical q2 of the column (sorted here), and the
    // ends of both edges' spans (sorted and disjoint, see edge()), walked in merged order, all
    // clamped to the range; no array of every breakpoint (the firmware's stack).
    double crit[CircleGeometry::kMaxCritical + 2];
    int nc = 0;
    crit[nc++] = r2.lower;
    crit[nc++] = r2.upper;
    // Candidates are wrapped into [q1 lower, q1 lower + 2 pi), which holds [a, b] but for the
    // last column's upper edge of a full-turn joint: test x and x + 2 pi.
    constexpr double kSlack = 1e-9;
    const bool wraps = wrapsInto(g_.critical_min, g_.critical_max, a, b, kSlack);
    for (int i = 0; i < g_.n_critical; ++i) {
      const double q1 = g_.critical_q1[i];
      if (wraps ? withinColumn(q1, a, b, kSlack) : q1 >= a - kSlack && q1 <= b + kSlack)
        crit[nc++] = std::max(r2.lower, std::min(r2.upper, g_.critical_q2[i]));
    }
    std::sort(crit, crit + nc);
    auto clampEnd = [&](const SpanList& l, int k) {  // end k of l: lo of span k / 2, or its hi
      const Span& sp = l.v[k >> 1];
      return std::max(r2.lower, std::min(r2.upper, (k & 1) ? sp.hi : sp.lo));
    };
    int ic = 0, il = 0, ir = 0;
    const int nl = 2 * left.spans.n, nr = 2 * right.spans.n;
    // The next breakpoint in merged order; false when all are taken.
    auto next = [&](double* x) {
      const double inf = std::numeric_limits<double>::infinity();
      const double c = ic < nc ? crit[ic] : inf;
      const double l = il < nl ? clampEnd(left.spans, il) : inf;
      const double r = ir < nr ? clampEnd(right.spans, ir) : inf;
      if (ic >= nc && il >= nl && ir >= nr) return false;
      if (c <= l && c <= r) {
        *x = c;
        ++ic;
      } else if (l <= r) {
        *x = l;
        ++il;
      } else {
        *x = r;
        ++ir;
      }
      return true;
    };

    // Seen from the arm's own frame the centre sweeps the arc psi in [phi - b, phi - a]; its end
    // directions follow from the edges' cos/sin without more trigonometry.
    const double cp = g_.cos_phi, spn = g_.sin_phi;
    CircleArc arc;
    arc.d = g_.d;
    arc.width = b - a;
    double sin_width;
    sinCos(arc.width, &sin_width, &arc.cos_width);
    arc.u_lo = Point2(cp * right.cos_q1 + spn * right.sin_q1, spn * right.cos_q1 - cp * right.sin_q1);
    arc.u_hi = Point2(cp * left.cos_q1 + spn * left.sin_q1, spn * left.cos_q1 - cp * left.sin_q1);
    const double l1 = robot_.link_length[0];
    const double l2 = robot_.link_length[1];
    const Point2 elbow0(l1, 0.0);
    // The arc's midpoint, and a bound on how far the rest of the arc is from it (the chord to
    // an end, 2 d sin(width / 4) <= d width / 2): a gap whose forearm passes nearer than rho2 to
    // the midpoint is hit, one farther than rho2 + that bound is free; only the gaps in
    // between need the exact arc-to-segment distance.
    const Point2 u_sum = arc.u_lo + arc.u_hi;
    const double u_len = u_sum.norm();
    const bool bounded = arc.width < kPi && u_len > 0.0;
    const Point2 arc_mid = bounded ? Point2(g_.d / u_len * u_sum) : Point2::Zero();
    const double spread = 0.5 * g_.d * arc.width;
    double open_lo = 0.0;
    bool open = false;
    double lo = 0.0, hi = 0.0;
    (void)next(&hi);  // r2.lower at least
    while (next(&lo)) {
      std::swap(lo, hi);  // (lo, hi): consecutive breakpoints
      if (!(hi > lo)) continue;
      const double mid = 0.5 * (lo + hi);
      bool hit = left.spans.covers(mid) || right.spans.covers(mid);
      if (!hit) {
        double sin_mid, cos_mid;
        sinCos(mid, &sin_mid, &cos_mid);
        const Point2 tip0 = elbow0 + l2 * Point2(cos_mid, sin_mid);
        const double dm = bounded ? pointSegmentDistance(arc_mid, elbow0, tip0) : 0.0;
        if (bounded && dm < g_.rho2) {
          hit = true;
        } else if (!bounded || dm - spread < g_.rho2) {
          hit = arcSegmentDistance(arc, elbow0, tip0) < g_.rho2;
        }
      }
      if (hit && !open) { open = true; open_lo = lo; }
      if (!hit && open) { open = false; out->add(open_lo, lo); }
    }
    if (open) out->add(open_lo, hi);
    // The edge spans themselves may reach past the range bounds used as breakpoints.
    for (const EdgeSpans* e : {&left, &right})
      for (int i = 0; i < e->spans.n; ++i) out->add(e->spans.v[i].lo, e->spans.v[i].hi);
  }

  const Robot& robot_;
  const CircleGeometry& g_;
  const GridGeometry& grid_;
  CellMode mode_;
  unsigned links_;
  bool hull_columns_;
  int hull_count_ = 0;
  EdgeSpans cache_[2];
  int cache_index_[2] = {-1, -1};
};

}  // namespace detail
}  // namespace scara_planner
