// Bodies of trajectory.hpp: corner blending, the phase-plane time law, evaluation, sampling
// and elbow flips. Included at the bottom of trajectory.hpp only.
#pragma once

#include <algorithm>
#include <cmath>

namespace scara_planner {
namespace detail {

/// Largest |sin| and |cos| over the closed angle interval [lo, hi] (hi - lo < 2 pi).
inline void maxAbsSinCos(double lo, double hi, double* max_sin, double* max_cos) {
  auto contains = [&](double phase) {  // some phase + k pi inside [lo, hi]?
    const double k = std::ceil((lo - phase) / kPi);
    return phase + k * kPi <= hi;
  };
  *max_sin = contains(0.5 * kPi) ? 1.0 : std::max(std::fabs(std::sin(lo)), std::fabs(std::sin(hi)));
  *max_cos = contains(0.0) ? 1.0 : std::max(std::fabs(std::cos(lo)), std::fabs(std::cos(hi)));
}

/// Bounds of |q'_i(sigma)| (t_max) and |q''_i(sigma)| (n_max) over sigma in [lo, hi] of a piece.
inline void derivativeBounds(const PathPiece& p, double lo, double hi, double t_max[2], double n_max[2]) {
  if (p.kind == PieceKind::kLine) {
    const JointVector u = p.tangent(0.0);
    t_max[0] = std::fabs(u.x());
    t_max[1] = std::fabs(u.y());
    n_max[0] = n_max[1] = 0.0;
    return;
  }
  const double sg = p.sweep < 0.0 ? -1.0 : 1.0;
  const double th_a = p.angle0 + sg * lo / p.radius, th_b = p.angle0 + sg * hi / p.radius;
  double ms, mc;
  maxAbsSinCos(std::min(th_a, th_b), std::max(th_a, th_b), &ms, &mc);
  // q' = sg (-sin, cos); q'' = -(cos, sin) / r.
  t_max[0] = ms;
  t_max[1] = mc;
  n_max[0] = mc / p.radius;
  n_max[1] = ms / p.radius;
}

/// Certified check of a circular arc in joint space as chords: every arc point lies within
/// the sagitta of its chord, and a joint displacement d moves no link point more than
/// linkSpeedBound * |d|, so chords free with clearance + bound * sagitta prove the arc free.
template <typename Checker>
bool arcFree(const Checker& checker, const PathPiece& arc, const BlendOptions& o, std::size_t* checks) {
  const double k = linkSpeedBound(checker.robot());
  const double sweep = std::fabs(arc.sweep);
  int m = 1;
  double sag = arc.radius * (1.0 - std::cos(0.5 * sweep));
  while (k * sag > 0.5 * o.check_margin && m < o.max_chords) {
    ++m;
    sag = arc.radius * (1.0 - std::cos(0.5 * sweep / m));
  }
  const double extra = k * sag;
  JointVector prev = arc.a;
  for (int j = 1; j <= m; ++j) {
    const JointVector next = j == m ? arc.b : arc.position(arc.length * j / m);
    ++*checks;
    if (!checker.segmentFree(prev, next, extra, 0.25 * o.check_margin)) return false;
    prev = next;
  }
  return true;
}

/// The arc tangent to the incoming direction u_in (from `prev`) and the outgoing u_out
/// (towards `next`) at distance ell from corner v (turning angle alpha in (0, pi)). The
/// tangent points are clamped into their segments' boxes, so they keep to any joint limit the
/// segments run along.
inline PathPiece cornerArc(const JointVector& prev, const JointVector& v, const JointVector& next,
                           const JointVector& u_in, const JointVector& u_out, double alpha, double ell) {
  PathPiece p;
  p.kind = PieceKind::kArc;
  p.a = (v - ell * u_in).cwiseMax(prev.cwiseMin(v)).cwiseMin(prev.cwiseMax(v));
  p.b = (v + ell * u_out).cwiseMax(next.cwiseMin(v)).cwiseMin(next.cwiseMax(v));
  p.radius = ell / std::tan(0.5 * alpha);
  const double turn = u_in.x() * u_out.y() - u_in.y() * u_out.x();  // > 0: left turn
  const JointVector n = turn > 0.0 ? JointVector(-u_in.y(), u_in.x()) : JointVector(u_in.y(), -u_in.x());
  p.centre = p.a + p.radius * n;
  const JointVector r0 = p.a - p.centre;
  p.angle0 = std::atan2(r0.y(), r0.x());
  p.sweep = turn > 0.0 ? alpha : -alpha;
  p.length = p.radius * alpha;
  p.box_lo = p.a.cwiseMin(v).cwiseMin(p.b);
  p.box_hi = p.a.cwiseMax(v).cwiseMax(p.b);
  return p;
}

/// Constant data of one timing step [s_a, s_b] (one line, or part of an arc).
struct TimingStep {
  double s_a = 0.0, s_b = 0.0;
  double cap = 0.0;                 ///< largest admissible x = sdot^2 anywhere in the step
  double alpha[2] = {0.0, 0.0};     ///< a_i / T_i (inf when joint i does not move)
  double beta[2] = {0.0, 0.0};      ///< N_i / T_i
  bool stop_before = false;         ///< the boundary at s_a is a sharp corner
  std::uint32_t piece = 0;
  // Sweeps: forward rises from f0 with slope 2 uf until f_hit, then flat at cap; backward
  // falls to b1 at s_b with slope -2 ub, flat at cap before b_hit.
  double f0 = 0.0, uf = 0.0, f_hit = 0.0;
  double b1 = 0.0, ub = 0.0, b_hit = 0.0;
};

/// Admissible |sddot| at speed^2 x on a step: min_i (alpha_i - beta_i x).
inline double admissibleAccel(const TimingStep& st, double x) {
  double a = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i)
    if (std::isfinite(st.alpha[i])) a = std::min(a, st.alpha[i] - st.beta[i] * x);
  return a;
}

/// One sweep over a step of length d from x0 with the largest acceleration that is admissible
/// at the speed reached at its end (implicit in x: x1 = x0 + 2 d A(x1), A decreasing in x), so
/// the constant acceleration is admissible over the whole step. Clipped at the cap: then the
/// acceleration is A(cap), the sweep reaches the cap after `reach` (<= d) and true is returned.
inline bool sweepStep(const TimingStep& st, double x0, double d, double* u, double* x1, double* reach) {
  double g = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i)
    if (std::isfinite(st.alpha[i])) g = std::min(g, (x0 + 2.0 * d * st.alpha[i]) / (1.0 + 2.0 * d * st.beta[i]));
  if (g <= st.cap) {
    *u = d > 0.0 ? std::max(0.0, (g - x0) / (2.0 * d)) : 0.0;
    *x1 = std::max(x0, g);
    *reach = d;
    return false;
  }
  const double a = std::max(0.0, admissibleAccel(st, st.cap));
  *u = a;
  *x1 = st.cap;
  *reach = a > 0.0 ? std::max(0.0, std::min(d, (st.cap - x0) / (2.0 * a))) : 0.0;
  return true;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------

template <typename Checker>
bool pieceFree(const Checker& checker, const PathPiece& piece, const BlendOptions& options, std::size_t* checks) {
  std::size_t n = 0;
  bool free = true;
  if (piece.kind == PieceKind::kLine) {
    n = 1;
    free = checker.segmentFree(piece.a, piece.b);
  } else if (piece.length > 0.0) {
    free = detail::arcFree(checker, piece, options, &n);
  }
  if (checks) *checks += n;
  return free;
}

template <typename Points, std::size_t MaxPieces>
Status linearPath(const Points& points, BlendedPath<MaxPieces>* out) {
  const std::size_t n = points.size();
  if (n == 0) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < n; ++i)
    if (!points[i].allFinite()) return Status::kInvalidArgument;
  out->clear(points[0], points[n - 1]);
  std::size_t from = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double len = (points[i] - points[from]).norm();
    if (!(len > 0.0)) continue;
    PathPiece p;
    p.kind = PieceKind::kLine;
    p.a = points[from];
    p.b = points[i];
    p.length = len;
    p.box_lo = p.a.cwiseMin(p.b);
    p.box_hi = p.a.cwiseMax(p.b);
    if (!out->append(p)) return Status::kCapacityExceeded;
    from = i;
  }
  return Status::kOk;
}

template <typename Checker, typename Points, std::size_t MaxPieces>
Status blendPath(const Checker& checker, const Points& points, const BlendOptions& options,
                 BlendedPath<MaxPieces>* out, BlendStats* stats) {
  BlendStats local;
  BlendStats& st = stats ? *stats : local;
  st = BlendStats{};
  Status s = validate(options);
  if (s != Status::kOk) return s;
  const std::size_t n = points.size();
  if (n == 0) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < n; ++i)
    if (!points[i].allFinite()) return Status::kInvalidArgument;
  out->clear(points[0], points[n - 1]);
  // Indices of distinct consecutive points (zero-length segments carry no direction).
  auto nextDistinct = [&](std::size_t i) {
    std::size_t j = i + 1;
    while (j < n && points[j] == points[i]) ++j;
    return j;
  };
  std::size_t prev = 0;
  std::size_t cur = nextDistinct(0);
  if (cur >= n) return Status::kOk;  // one point: no pieces
  JointVector cursor = points[0];     // start of the pending line
  double used_in = 0.0;               // part of segment (prev, cur) taken by the previous arc
  auto pushLine = [&](const JointVector& a, const JointVector& b) {
    const double len = (b - a).norm();
    if (!(len > 1e-12)) return true;
    PathPiece p;
    p.kind = PieceKind::kLine;
    p.a = a;
    p.b = b;
    p.length = len;
    p.box_lo = a.cwiseMin(b);
    p.box_hi = a.cwiseMax(b);
    return out->append(p);
  };
  while (true) {
    const std::size_t next = nextDistinct(cur);
    if (next >= n) break;
    ++st.corners;
    const JointVector v = points[cur];
    const double len_in = (v - points[prev]).norm();
    const double len_out = (points[next] - v).norm();
    const JointVector u_in = (v - points[prev]) / len_in;
    const JointVector u_out = (points[next] - v) / len_out;
    const double alpha = std::acos(std::max(-1.0, std::min(1.0, u_in.dot(u_out))));
    if (alpha <= options.straight_angle) {  // collinear: nothing to blend, nothing to stop for
      prev = cur;
      cur = next;
      used_in = 0.0;
      continue;
    }
    // Share of each adjacent segment: half when its other end is blended too, most of it
    // when its other end is the start or the goal (never blended).
    const double endpoint_share = 1.9 * options.segment_share;
    const double cap_in = prev == 0 ? endpoint_share * len_in : std::min(len_in - used_in, options.segment_share * len_in);
    const double cap_out = nextDistinct(next) >= n ? endpoint_share * len_out : options.segment_share * len_out;
    double ell = std::min(cap_in, cap_out);
    if (alpha < kPi - 1e-9) ell = std::min(ell, options.max_deviation / std::tan(0.25 * alpha));
    else ell = 0.0;  // a reversal has no tangent arc
    bool blended = false;
    for (int k = 0; k <= options.max_shrinks && ell > 1e-12; ++k, ell *= 0.5) {
      const PathPiece arc = detail::cornerArc(points[prev], v, points[next], u_in, u_out, alpha, ell);
      if (!(arc.length > 0.0) || !std::isfinite(arc.radius)) break;
      if (!detail::arcFree(checker, arc, options, &st.chord_checks)) continue;
      if (!pushLine(cursor, arc.a) || !out->append(arc)) return Status::kCapacityExceeded;
      cursor = arc.b;
      used_in = ell;
      blended = true;
      break;
    }
    if (blended) {
      ++st.blended;
    } else {
      ++st.sharp;
      if (!pushLine(cursor, v)) return Status::kCapacityExceeded;
      cursor = v;
      used_in = 0.0;
    }
    prev = cur;
    cur = next;
  }
  if (!pushLine(cursor, points[n - 1])) return Status::kCapacityExceeded;
  // The last line ends on the exact goal (pushLine copies it); the first starts on the start.
  return Status::kOk;
}

template <std::size_t MaxPieces, std::size_t MaxKnots>
Status timeParameterize(const BlendedPath<MaxPieces>& path, const JointLimits& limits, const TimingOptions& options,
                        Trajectory<MaxPieces, MaxKnots>* out) {
  using detail::TimingStep;
  Status st = validate(limits);
  if (st != Status::kOk) return st;
  st = validate(options);
  if (st != Status::kOk) return st;
  out->path_ = path;
  out->limits_ = limits;
  auto& knots = out->knots_;
  knots.clear();
  const double inf = std::numeric_limits<double>::infinity();

  // Pass 0: count the steps, so that fixed storage can be checked before any work.
  std::size_t n_steps = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathPiece& p = path[i];
    n_steps += p.kind == PieceKind::kLine ? 1u
                                          : static_cast<std::size_t>(std::ceil(std::fabs(p.sweep) / options.arc_step));
  }
  if (n_steps == 0) {  // a single point: one knot at rest
    if (!knots.pushBack(TrajectoryKnot{})) return Status::kCapacityExceeded;
    return Status::kOk;
  }
  auto& steps = out->steps_;  // scratch owned by the trajectory: no allocation when fixed
  steps.clear();
  if (!steps.resize(n_steps)) return Status::kCapacityExceeded;

  // Pass 1: constant bounds of every step.
  std::size_t k = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathPiece& p = path[i];
    const bool corner = i > 0 && path.cornerAfter(i - 1);
    const std::size_t m =
        p.kind == PieceKind::kLine ? 1u : static_cast<std::size_t>(std::ceil(std::fabs(p.sweep) / options.arc_step));
    for (std::size_t j = 0; j < m; ++j, ++k) {
      TimingStep& s = steps[k];
      s = TimingStep{};
      s.piece = static_cast<std::uint32_t>(i);
      s.stop_before = corner && j == 0;
      const double sa = p.length * static_cast<double>(j) / static_cast<double>(m);
      const double sb = j + 1 == m ? p.length : p.length * static_cast<double>(j + 1) / static_cast<double>(m);
      s.s_a = p.s0 + sa;
      s.s_b = p.s0 + sb;
      double t_max[2], n_max[2];
      detail::derivativeBounds(p, sa, sb, t_max, n_max);
      s.cap = inf;
      for (int q = 0; q < 2; ++q) {
        const double v = limits.max_velocity[q], a = limits.max_acceleration[q];
        if (t_max[q] > 0.0) {
          s.cap = std::min(s.cap, (v / t_max[q]) * (v / t_max[q]));
          s.alpha[q] = a / t_max[q];
          s.beta[q] = n_max[q] / t_max[q];
        } else {
          s.alpha[q] = inf;
          s.beta[q] = 0.0;
        }
        if (n_max[q] > 0.0) s.cap = std::min(s.cap, a / n_max[q]);
      }
      if (!(s.cap > 0.0) || !std::isfinite(s.cap)) return Status::kTrajectoryFailed;
    }
  }

  // Pass 2: forward sweep (maximum acceleration from rest), then backward (maximum
  // deceleration to rest); stops force x = 0 at their boundary in both.
  double x = 0.0;
  for (std::size_t i = 0; i < n_steps; ++i) {
    TimingStep& s = steps[i];
    double x0 = std::min(x, s.cap);
    if (s.stop_before) x0 = 0.0;
    double u, x1, reach;
    const bool capped = detail::sweepStep(s, x0, s.s_b - s.s_a, &u, &x1, &reach);
    s.f0 = x0;
    s.uf = u;
    s.f_hit = capped ? s.s_a + reach : inf;
    x = x1;
  }
  x = 0.0;
  for (std::size_t i = n_steps; i-- > 0;) {
    TimingStep& s = steps[i];
    double y1 = std::min(x, s.cap);
    if (i + 1 < n_steps && steps[i + 1].stop_before) y1 = 0.0;
    double u, y0, reach;
    const bool capped = detail::sweepStep(s, y1, s.s_b - s.s_a, &u, &y0, &reach);
    s.b1 = y1;
    s.ub = u;
    s.b_hit = capped ? s.s_b - reach : -inf;
    x = y0;
  }

  // Pass 3: the profile min(forward, backward), cut into intervals of constant sddot.
  double t = 0.0;
  for (std::size_t i = 0; i < n_steps; ++i) {
    const TimingStep& s = steps[i];
    auto fwd = [&](double q) { return q >= s.f_hit ? s.cap : std::min(s.cap, s.f0 + 2.0 * s.uf * (q - s.s_a)); };
    auto bwd = [&](double q) { return q <= s.b_hit ? s.cap : std::min(s.cap, s.b1 + 2.0 * s.ub * (s.s_b - q)); };
    auto prof = [&](double q) { return std::max(0.0, std::min(fwd(q), bwd(q))); };
    double cuts[5];
    int nc = 0;
    cuts[nc++] = s.s_a;
    auto addCut = [&](double q) {
      if (q > s.s_a && q < s.s_b) cuts[nc++] = q;
    };
    addCut(s.f_hit);
    addCut(s.b_hit);
    if (s.uf + s.ub > 0.0)
      addCut((s.b1 - s.f0 + 2.0 * s.ub * s.s_b + 2.0 * s.uf * s.s_a) / (2.0 * (s.uf + s.ub)));
    cuts[nc++] = s.s_b;
    std::sort(cuts, cuts + nc);
    for (int c = 0; c + 1 < nc; ++c) {
      const double qa = cuts[c], qb = cuts[c + 1];
      const double ds = qb - qa;
      if (!(ds > 0.0)) continue;
      const double xa = prof(qa), xb = prof(qb);
      const double va = std::sqrt(xa), vb = std::sqrt(xb);
      if (!(va + vb > 0.0)) return Status::kTrajectoryFailed;
      // The interval follows one branch throughout (its ends include every switch): take that
      // branch's own, proven-admissible sddot rather than (xb - xa) / (2 ds), which rounding
      // would spoil on short intervals.
      const double mid = 0.5 * (qa + qb);
      const double f_mid = fwd(mid), b_mid = bwd(mid);
      double sdd = 0.0;
      if (f_mid <= b_mid) sdd = f_mid < s.cap ? s.uf : 0.0;
      else sdd = b_mid < s.cap ? -s.ub : 0.0;
      TrajectoryKnot kn;
      kn.t = t;
      kn.s = qa;
      kn.sd = va;
      kn.sdd = sdd;
      kn.piece = s.piece;
      if (!knots.pushBack(kn)) return Status::kCapacityExceeded;
      t += 2.0 * ds / (va + vb);
      if (!std::isfinite(t)) return Status::kTrajectoryFailed;
    }
  }
  TrajectoryKnot last;
  last.t = t;
  last.s = path.length();
  last.sd = 0.0;
  last.sdd = 0.0;
  last.piece = static_cast<std::uint32_t>(path.size() - 1);
  if (!knots.pushBack(last)) return Status::kCapacityExceeded;
  return Status::kOk;
}

template <std::size_t MaxPieces, std::size_t MaxKnots>
TrajectoryState Trajectory<MaxPieces, MaxKnots>::evaluate(double t) const {
  if (knots_.size() < 2 || !(t < duration())) return stateAt(t, 0);
  if (!(t > 0.0)) t = 0.0;
  std::size_t lo = 0, hi = knots_.size() - 1;  // knots_[lo].t <= t < knots_[hi].t
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (knots_[mid].t <= t) lo = mid;
    else hi = mid;
  }
  return stateAt(t, lo);
}

template <std::size_t MaxPieces, std::size_t MaxKnots>
TrajectoryState Trajectory<MaxPieces, MaxKnots>::evaluateForward(double t, std::size_t* knot) const {
  if (knots_.size() < 2 || !(t < duration())) return stateAt(t, 0);
  if (!(t > 0.0)) t = 0.0;
  std::size_t k = *knot < knots_.size() - 1 ? *knot : 0;
  if (knots_[k].t > t) k = 0;  // times went back: start over
  while (knots_[k + 1].t <= t) ++k;  // stops before the last knot: t < duration()
  *knot = k;
  return stateAt(t, k);
}

template <std::size_t MaxPieces, std::size_t MaxKnots>
TrajectoryState Trajectory<MaxPieces, MaxKnots>::stateAt(double t, std::size_t lo) const {
  TrajectoryState out;
  out.q = path_.start();
  if (knots_.size() < 2) return out;
  const double end = duration();
  if (!(t > 0.0)) t = 0.0;
  if (t >= end) {
    const TrajectoryKnot& k = knots_[knots_.size() - 2];
    const PathPiece& p = path_[path_.size() - 1];
    out.t = end;
    out.q = path_.goal();
    out.qd = JointVector::Zero();
    out.qdd = p.tangent(p.length) * k.sdd;
    return out;
  }
  const TrajectoryKnot& k = knots_[lo];
  const double tau = t - k.t;
  const double sd = std::max(0.0, k.sd + k.sdd * tau);
  double s = k.s + k.sd * tau + 0.5 * k.sdd * tau * tau;
  s = std::max(k.s, std::min(knots_[lo + 1].s, s));
  const PathPiece& p = path_[k.piece];
  const double sigma = std::max(0.0, std::min(p.length, s - p.s0));
  JointVector tan, curv;
  p.frame(sigma, &out.q, &tan, &curv);
  out.t = t;
  if (s <= 0.0) out.q = path_.start();
  out.qd = tan * sd;
  out.qdd = tan * k.sdd + curv * (sd * sd);
  return out;
}

template <std::size_t MaxPieces, std::size_t MaxKnots>
double Trajectory<MaxPieces, MaxKnots>::timeAt(double s) const {
  if (knots_.size() < 2 || !(s > 0.0)) return 0.0;
  if (s >= knots_.back().s) return duration();
  std::size_t lo = 0, hi = knots_.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (knots_[mid].s <= s) lo = mid;
    else hi = mid;
  }
  const TrajectoryKnot& k = knots_[lo];
  const double ds = s - k.s;
  const double disc = std::max(0.0, k.sd * k.sd + 2.0 * k.sdd * ds);
  const double den = k.sd + std::sqrt(disc);
  return den > 0.0 ? k.t + 2.0 * ds / den : k.t;
}

namespace detail {
/// The sample times of a trajectory of duration `end`: k * period for k < n, then `end` (the
/// exact goal, at rest) as sample n when a remainder of the period is left after n periods
/// (`extra`), or in place of sample n when none is.
struct SampleTimes {
  Status status = Status::kOk;
  std::size_t n = 0;
  bool extra = false;
  std::size_t count() const { return status == Status::kOk ? n + 1 + (extra ? 1 : 0) : 0; }
};

inline SampleTimes sampleTimes(double end, double period) {
  SampleTimes st;
  if (!isFinite(period) || !(period > 0.0)) {
    st.status = Status::kInvalidArgument;
    return st;
  }
  const double periods = std::floor(end / period);
  if (!(periods < kMaxSamplePeriods)) {
    st.status = Status::kCapacityExceeded;
    return st;
  }
  st.n = static_cast<std::size_t>(periods);
  st.extra = end - static_cast<double>(st.n) * period > 1e-9 * period;
  return st;
}
}  // namespace detail

template <std::size_t MaxPieces, std::size_t MaxKnots, typename F>
Status forEachSample(const Trajectory<MaxPieces, MaxKnots>& trajectory, double period, F&& f) {
  const double end = trajectory.duration();
  const detail::SampleTimes st = detail::sampleTimes(end, period);
  if (st.status != Status::kOk) return st.status;
  std::size_t knot = 0;
  for (std::size_t k = 0; k < st.n || (k == st.n && st.extra); ++k)
    f(trajectory.evaluateForward(std::min(end, static_cast<double>(k) * period), &knot));
  f(trajectory.evaluate(end));
  return Status::kOk;
}

template <std::size_t MaxPieces, std::size_t MaxKnots>
std::size_t sampleCount(const Trajectory<MaxPieces, MaxKnots>& trajectory, double period) {
  return detail::sampleTimes(trajectory.duration(), period).count();
}

template <std::size_t MaxPieces, std::size_t MaxKnots, typename Samples>
Status sampleTrajectory(const Trajectory<MaxPieces, MaxKnots>& trajectory, double period, Samples* out) {
  out->clear();
  const detail::SampleTimes st = detail::sampleTimes(trajectory.duration(), period);
  if (st.status != Status::kOk) return st.status;
  if (!out->resize(st.count())) return Status::kCapacityExceeded;
  std::size_t i = 0;
  return forEachSample(trajectory, period, [out, &i](const TrajectoryState& x) { (*out)[i++] = x; });
}

template <std::size_t MaxPieces, std::size_t MaxKnots, typename F>
void forEachElbowFlip(const Trajectory<MaxPieces, MaxKnots>& trajectory, F&& f) {
  const BlendedPath<MaxPieces>& path = trajectory.path();
  auto sign = [](double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); };
  int last = sign(path.start().y());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathPiece& p = path[i];
    // Zeros of q2 inside the piece, in order of sigma.
    double zeros[2];
    int nz = 0;
    if (p.kind == PieceKind::kLine) {
      if (sign(p.a.y()) * sign(p.b.y()) < 0) zeros[nz++] = p.length * p.a.y() / (p.a.y() - p.b.y());
    } else {
      const double k = -p.centre.y() / p.radius;
      if (std::fabs(k) <= 1.0) {
        const double sg = p.sweep < 0.0 ? -1.0 : 1.0;
        const double base[2] = {std::asin(k), kPi - std::asin(k)};
        for (double b : base) {
          const double d = wrapTwoPi(sg * (b - p.angle0));
          const double sigma = d * p.radius;
          if (sigma > 0.0 && sigma < p.length) zeros[nz++] = sigma;
        }
        if (nz == 2 && zeros[0] > zeros[1]) std::swap(zeros[0], zeros[1]);
      }
    }
    double bounds[4];
    int nb = 0;
    bounds[nb++] = 0.0;
    for (int z = 0; z < nz; ++z) bounds[nb++] = zeros[z];
    bounds[nb++] = p.length;
    for (int b = 0; b + 1 < nb; ++b) {
      const double mid = 0.5 * (bounds[b] + bounds[b + 1]);
      const int sgn = sign(p.position(mid).y());
      if (sgn == 0) continue;
      if (last != 0 && sgn != last) {
        ElbowFlip flip;
        flip.s = p.s0 + bounds[b];
        flip.t = trajectory.timeAt(flip.s);
        flip.q = p.position(bounds[b]);
        flip.to_right = sgn > 0;
        f(flip);
      }
      last = sgn;
    }
  }
}

}  // namespace scara_planner
