// Jerk-limited timing. Two building blocks and one trajectory:
//   UnitRamp:     a velocity change from 0 to 1 with bounded rate (alpha) and bounded second
//                 derivative (beta), time-optimal: jerk +beta, 0, -beta;
//   SCurve:       the time-optimal rest-to-rest move of one axis over a distance under
//                 velocity, acceleration and jerk limits (ramp up, cruise, ramp down);
//   ViaTrajectory: a joint-space polyline followed at constant velocity along each segment,
//                 the velocity changing from one segment's to the next's in a jerk-limited
//                 blend centred on the vertex (linear segments with symmetric blends). Each
//                 blend lies in the corner triangle of its vertex, is certified free by chords,
//                 and keeps every joint's velocity, acceleration and jerk within its limits at
//                 every instant (by construction: the velocity is a convex combination of the
//                 two segment velocities, its derivatives the velocity change times the ramp's).
// No exceptions, no clocks; growable storage (Buffer<., 0>) unless sized.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "scara_planner/clearance.hpp"
#include "scara_planner/status.hpp"
#include "scara_planner/storage.hpp"
#include "scara_planner/types.hpp"

namespace scara_planner {

/// Limits of one axis: velocity, acceleration and jerk (units of the axis: rad or m), all > 0.
struct AxisLimits {
  double velocity = 1.0;      ///< per second
  double acceleration = 1.0;  ///< per second squared
  double jerk = 1.0;          ///< per second cubed
};

/// kOk, or kInvalidArgument for a non-finite or non-positive limit.
[[nodiscard]] inline Status validate(const AxisLimits& l) {
  for (double v : {l.velocity, l.acceleration, l.jerk})
    if (!isFinite(v) || !(v > 0.0)) return Status::kInvalidArgument;
  return Status::kOk;
}

/// State of a jerk-limited quantity at one instant: value and its first three derivatives.
struct Derivatives {
  double x = 0.0;  ///< value
  double v = 0.0;  ///< first derivative
  double a = 0.0;  ///< second derivative
  double j = 0.0;  ///< third derivative (right limit at phase boundaries)
};

/// psi(tau) going from 0 to 1 in duration() with 0 <= psi' <= alpha and |psi''| <= beta,
/// time-optimal: psi'' is +beta, 0, -beta on [0, tj), [tj, tj + ta), [tj + ta, 2 tj + ta].
/// evaluate() gives Psi = integral of psi (x), psi (v), psi' (a) and psi'' (j). The ramp is
/// symmetric: psi(tau) + psi(b - tau) = 1, so Psi(b) = b / 2.
class UnitRamp {
 public:
  UnitRamp() = default;
  /// The optimal ramp for rate bound alpha and second-derivative bound beta (both > 0).
  UnitRamp(double alpha, double beta) {
    if (alpha * alpha >= beta) {  // the rate bound is not reached
      tj_ = std::sqrt(1.0 / beta);
      ta_ = 0.0;
    } else {
      tj_ = alpha / beta;
      ta_ = 1.0 / alpha - alpha / beta;
    }
    beta_ = beta;
  }
  /// Total duration 2 tj + ta, seconds.
  double duration() const { return 2.0 * tj_ + ta_; }
  /// Largest psi' reached (beta tj), per second.
  double peakRate() const { return beta_ * tj_; }
  /// Psi, psi, psi', psi'' at tau (clamped to [0, duration()]; Psi grows by tau - b/2 after).
  Derivatives evaluate(double tau) const {
    Derivatives d;
    const double b = duration();
    if (!(tau > 0.0)) return d;
    if (tau >= b) {
      d.x = 0.5 * b + (tau - b);
      d.v = 1.0;
      return d;
    }
    const double r = beta_ * tj_;  // psi' on the middle phase
    if (tau < tj_) {
      d.j = beta_;
      d.a = beta_ * tau;
      d.v = 0.5 * beta_ * tau * tau;
      d.x = beta_ * tau * tau * tau / 6.0;
      return d;
    }
    const double v1 = 0.5 * beta_ * tj_ * tj_, x1 = beta_ * tj_ * tj_ * tj_ / 6.0;
    if (tau < tj_ + ta_) {
      const double h = tau - tj_;
      d.a = r;
      d.v = v1 + r * h;
      d.x = x1 + v1 * h + 0.5 * r * h * h;
      return d;
    }
    // Last phase by symmetry: psi(tau) = 1 - psi(b - tau), Psi(tau) = tau - b/2 + Psi(b - tau).
    const double u = b - tau;
    d.j = -beta_;
    d.a = beta_ * u;
    d.v = 1.0 - 0.5 * beta_ * u * u;
    d.x = tau - 0.5 * b + beta_ * u * u * u / 6.0;
    return d;
  }

 private:
  double tj_ = 0.0, ta_ = 0.0, beta_ = 1.0;
};

/// The time-optimal rest-to-rest move of one axis over `distance` (>= 0) under `limits`:
/// velocity ramps up to the peak (the limit, or less when the distance is short), cruises,
/// ramps down. evaluate(t) is exact at both ends: x(0) = 0, x(duration()) = distance.
class SCurve {
 public:
  SCurve() = default;
  /// Status kInvalidArgument for bad limits or a negative or non-finite distance.
  static Status make(double distance, const AxisLimits& limits, SCurve* out) {
    if (validate(limits) != Status::kOk || !isFinite(distance) || distance < 0.0) return Status::kInvalidArgument;
    *out = SCurve{};
    out->distance_ = distance;
    if (distance == 0.0) return Status::kOk;
    const double a = limits.acceleration, j = limits.jerk;
    double vp = limits.velocity;
    if (rampDistance(vp, a, j) * 2.0 > distance) {
      // The peak that just fits: acceleration limit reached, else only jerk phases.
      const double r = a / j;
      vp = 0.5 * a * (-r + std::sqrt(r * r + 4.0 * distance / a));
      if (vp * j < a * a) vp = std::cbrt(0.25 * distance * distance * j);
      vp = std::min(vp, limits.velocity);
    }
    out->peak_ = vp;
    out->ramp_ = UnitRamp(a / vp, j / vp);
    out->cruise_ = std::max(0.0, (distance - vp * out->ramp_.duration()) / vp);
    return Status::kOk;
  }
  /// Seconds from rest to rest (0 for distance 0).
  double duration() const { return distance_ == 0.0 ? 0.0 : 2.0 * ramp_.duration() + cruise_; }
  double distance() const { return distance_; }  ///< the distance covered
  double peakVelocity() const { return peak_; }   ///< the cruise velocity
  /// Position, velocity, acceleration and jerk at t (clamped to [0, duration()]).
  Derivatives evaluate(double t) const {
    Derivatives d;
    const double b = ramp_.duration(), T = duration();
    if (!(t > 0.0) || distance_ == 0.0) return d;
    if (t >= T) {
      d.x = distance_;
      return d;
    }
    if (t <= b + cruise_) {
      const Derivatives r = ramp_.evaluate(t);
      d.x = peak_ * r.x;
      d.v = peak_ * r.v;
      d.a = peak_ * r.a;
      d.j = peak_ * r.j;
      return d;
    }
    // Mirror of the first half: x(t) = distance - x(T - t).
    const Derivatives r = ramp_.evaluate(T - t);
    d.x = distance_ - peak_ * r.x;
    d.v = peak_ * r.v;
    d.a = -peak_ * r.a;
    d.j = peak_ * r.j;
    return d;
  }
  /// Time at which the position first reaches x (0 for x <= 0, duration() for x >= distance).
  double timeAt(double x) const {
    if (!(x > 0.0)) return 0.0;
    if (x >= distance_) return duration();
    double lo = 0.0, hi = duration();
    for (int i = 0; i < 100 && hi - lo > 1e-12 * (1.0 + hi); ++i) {
      const double mid = 0.5 * (lo + hi);
      if (evaluate(mid).x < x) lo = mid;
      else hi = mid;
    }
    return hi;
  }

 private:
  /// Distance covered while ramping from rest to vp (half of vp * ramp duration, by symmetry).
  static double rampDistance(double vp, double a, double j) { return 0.5 * vp * UnitRamp(a / vp, j / vp).duration(); }

  double distance_ = 0.0, peak_ = 0.0, cruise_ = 0.0;
  UnitRamp ramp_{};
};

/// Seconds of the time-optimal rest-to-rest move of one axis over |distance|: a lower bound on
/// any motion that moves that axis by that much, starting and ending at rest.
inline double restToRestTime(double distance, const AxisLimits& limits) {
  SCurve s;
  if (SCurve::make(std::fabs(distance), limits, &s) != Status::kOk) return std::numeric_limits<double>::quiet_NaN();
  return s.duration();
}

/// Per-joint limits with jerk. Defaults: the MR-401-600 class arm (J1 360 deg/s, 1440 deg/s^2,
/// 28 800 deg/s^3; J2 540 deg/s, 2160 deg/s^2, 43 200 deg/s^3: full acceleration in 0.05 s).
struct JerkLimits {
  std::array<double, 2> max_velocity{degToRad(360.0), degToRad(540.0)};          ///< rad/s
  std::array<double, 2> max_acceleration{degToRad(1440.0), degToRad(2160.0)};    ///< rad/s^2
  std::array<double, 2> max_jerk{degToRad(28800.0), degToRad(43200.0)};          ///< rad/s^3
  /// Joint i's limits as an AxisLimits.
  AxisLimits axis(int i) const { return AxisLimits{max_velocity[i], max_acceleration[i], max_jerk[i]}; }
};

/// kOk, or kInvalidArgument for a non-finite or non-positive limit.
[[nodiscard]] inline Status validate(const JerkLimits& l) {
  for (int i = 0; i < 2; ++i)
    if (validate(l.axis(i)) != Status::kOk) return Status::kInvalidArgument;
  return Status::kOk;
}

/// The limits of the parameter sigma in [0, 1] of the straight joint move q = a + sigma d:
/// each joint's limit over |d_i|, the least over the joints that move (an infinite limit when
/// d is zero). A rest-to-rest SCurve of distance 1 under them is the time-optimal straight move.
inline AxisLimits straightMoveLimits(const JointVector& d, const JerkLimits& l) {
  const double inf = std::numeric_limits<double>::infinity();
  AxisLimits s{inf, inf, inf};
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0.0) continue;
    const double m = std::fabs(d[i]);
    s.velocity = std::min(s.velocity, l.max_velocity[i] / m);
    s.acceleration = std::min(s.acceleration, l.max_acceleration[i] / m);
    s.jerk = std::min(s.jerk, l.max_jerk[i] / m);
  }
  return s;
}

/// Options of timeViaPath.
struct ViaOptions {
  /// Metres: each blend is checked as chords with the checker's clearance plus the chords'
  /// deviation bound plus this margin.
  double check_margin = 2e-5;
  int max_chords = 64;  ///< chords per blend at most (a blend needing more gets a larger margin)
  /// A corner whose blend fails its check is passed slower: its speed scale (1 at first) is
  /// multiplied by `slow_factor`, and approach vertices on its two segments let the rest of
  /// each segment keep its speed. After `max_slowdowns` failures the arm stops there.
  int max_slowdowns = 16;
  double slow_factor = 0.7;  ///< in (0, 1)
};

/// kOk, or kInvalidArgument for a non-positive margin, fewer than one chord, a negative count
/// or a slow factor outside (0, 1).
[[nodiscard]] inline Status validate(const ViaOptions& o) {
  if (!isFinite(o.check_margin) || !(o.check_margin > 0.0) || o.max_chords < 1 || o.max_slowdowns < 0)
    return Status::kInvalidArgument;
  if (!isFinite(o.slow_factor) || !(o.slow_factor > 0.0) || !(o.slow_factor < 1.0)) return Status::kInvalidArgument;
  return Status::kOk;
}

/// What timeViaPath did.
struct ViaStats {
  std::size_t corners = 0;       ///< interior vertices of the polyline
  std::size_t stops = 0;         ///< vertices where the arm stops (blend never certified)
  std::size_t slowdowns = 0;     ///< segment slowdowns made for blends that failed their check
  std::size_t chord_checks = 0;  ///< certified segment checks of blends
};

template <std::size_t MaxPoints = 0>
class ViaTrajectory;

namespace detail {
template <typename Checker, std::size_t MaxPoints>
Status timeVia(const Checker& checker, const Buffer<JointVector, MaxPoints>& D,
               const Buffer<std::uint8_t, MaxPoints>& original, const JerkLimits& limits, const ViaOptions& options,
               ViaTrajectory<MaxPoints>* out, ViaStats* stats);
}  // namespace detail

/// Joint state with jerk at one instant (radians, rad/s, rad/s^2, rad/s^3, seconds).
struct JerkState {
  double t = 0.0;               ///< seconds from the start
  JointVector q{0.0, 0.0};      ///< radians
  JointVector qd{0.0, 0.0};     ///< rad/s
  JointVector qdd{0.0, 0.0};    ///< rad/s^2
  JointVector qddd{0.0, 0.0};   ///< rad/s^3
};

/// A polyline followed with jerk-limited blends at its vertices (see the file comment). Vertex
/// k (0..n) is passed, nominally, at via time t_k; segment k (1..n) runs at velocity
/// (P_k - P_{k-1}) / T_k; blend k spans [t_k - b_k / 2, t_k + b_k / 2] and changes the velocity
/// from segment k's to segment k + 1's (from rest at vertex 0, to rest at vertex n). A stop at a
/// vertex is a repeated vertex (a segment of zero length and velocity). Made by timeViaPath.
template <std::size_t MaxPoints>
class ViaTrajectory {
 public:
  /// Total time, seconds (0 for an empty or one-point trajectory).
  double duration() const { return points_.size() < 2 ? 0.0 : via_time_.back() + 0.5 * ramp_.back().duration(); }
  /// The vertices, a stop being a repeated vertex.
  const Buffer<JointVector, MaxPoints>& points() const { return points_; }
  /// The limits it was timed under.
  const JerkLimits& limits() const { return limits_; }
  /// Nominal time of vertex k.
  double viaTime(std::size_t k) const { return via_time_[k]; }
  /// Duration of blend k (0 at a vertex with no velocity change).
  double blendTime(std::size_t k) const { return ramp_[k].duration(); }
  /// Velocity of segment k (1..n), rad/s; zero outside 1..n.
  JointVector segmentVelocity(std::size_t k) const {
    if (k == 0 || k >= points_.size() || seg_time_[k] == 0.0) return JointVector::Zero();
    return (points_[k] - points_[k - 1]) / seg_time_[k];
  }
  /// Number of vertices where the arm comes to rest, the two ends excluded.
  std::size_t stops() const {
    std::size_t n = 0;
    for (std::size_t k = 1; k + 1 < points_.size(); ++k) n += (points_[k] - points_[k - 1]).isZero(0.0) ? 1u : 0u;
    return n;
  }

  /// State at t (clamped to [0, duration()]); exact start and goal at the ends.
  JerkState evaluate(double t) const {
    JerkState s;
    const std::size_t n = points_.size();
    if (n == 0) return s;
    const double T = duration();
    if (n == 1 || !(t > 0.0)) {
      s.t = n == 1 ? 0.0 : std::max(0.0, t);
      s.q = points_[0];
      return s;
    }
    if (t >= T) {
      s.t = T;
      s.q = points_[n - 1];
      return s;
    }
    s.t = t;
    // The last vertex whose blend starts at or before t.
    std::size_t lo = 0, hi = n;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (via_time_[mid] - 0.5 * ramp_[mid].duration() <= t) lo = mid;
      else hi = mid;
    }
    const std::size_t k = lo;
    const double b = ramp_[k].duration();
    const double begin = via_time_[k] - 0.5 * b;
    const JointVector v_in = segmentVelocity(k), v_out = segmentVelocity(k + 1);
    if (t <= begin + b) {
      const Derivatives r = ramp_[k].evaluate(t - begin);
      const JointVector dv = v_out - v_in;
      const double tau = t - begin;
      s.q = points_[k] - 0.5 * b * v_in + tau * v_in + r.x * dv;
      s.qd = v_in + r.v * dv;
      s.qdd = r.a * dv;
      s.qddd = r.j * dv;
    } else {
      s.q = points_[k] + (t - via_time_[k]) * v_out;
      s.qd = v_out;
    }
    s.q = s.q.cwiseMax(box_lo_).cwiseMin(box_hi_);
    return s;
  }

 private:
  template <typename C, std::size_t M>
  friend Status detail::timeVia(const C&, const Buffer<JointVector, M>&, const Buffer<std::uint8_t, M>&,
                                const JerkLimits&, const ViaOptions&, ViaTrajectory<M>*, ViaStats*);

  Buffer<JointVector, MaxPoints> points_;
  Buffer<double, MaxPoints> seg_time_;  ///< T_k, index 1..n (index 0 unused)
  Buffer<double, MaxPoints> via_time_;  ///< t_k
  Buffer<UnitRamp, MaxPoints> ramp_;    ///< blend k
  JointVector box_lo_{0.0, 0.0}, box_hi_{0.0, 0.0};  ///< the vertices' box (positions stay in it)
  JerkLimits limits_{};
};

namespace detail {

/// The blend ramp of a velocity change dv under joint limits: rate alpha = min A_i / |dv_i|,
/// beta = min J_i / |dv_i| (a zero change gives a ramp of zero duration).
inline UnitRamp blendRamp(const JointVector& dv, const JerkLimits& l) {
  double alpha = std::numeric_limits<double>::infinity(), beta = alpha;
  for (int i = 0; i < 2; ++i) {
    const double d = std::fabs(dv[i]);
    if (d == 0.0) continue;
    alpha = std::min(alpha, l.max_acceleration[i] / d);
    beta = std::min(beta, l.max_jerk[i] / d);
  }
  if (!(alpha < std::numeric_limits<double>::infinity())) return UnitRamp(1.0, 1e300);
  return UnitRamp(alpha, beta);
}

}  // namespace detail

/// Times `points` (radians, start ... goal, each segment collision-free for `checker`, e.g. from
/// shortenPath) as a ViaTrajectory under `limits`, rest to rest. Segments run as fast as the
/// velocity limits and the blends' room allow (each blend takes half of each neighbouring
/// segment's time at most); each blend is checked as chords with the deviation bound (joint
/// acceleration bound times h^2 / 8, times linkSpeedBound) plus options.check_margin; a failing
/// blend slows its segments, and after options.max_slowdowns the arm stops at that vertex.
/// Checker: segmentFree(a, b, extra, tol) and robot(). Statuses: kOk, kInvalidArgument (empty
/// or non-finite points, bad limits or options), kCapacityExceeded, kTrajectoryFailed (the
/// segment times did not settle).
namespace detail {

/// timeViaPath on distinct vertices D; original[i] says whether segment D[i-1] -> D[i] is one of
/// the caller's (certified) segments; the straight parts of the others are checked here.
template <typename Checker, std::size_t MaxPoints>
Status timeVia(const Checker& checker, const Buffer<JointVector, MaxPoints>& D,
               const Buffer<std::uint8_t, MaxPoints>& original, const JerkLimits& limits, const ViaOptions& options,
               ViaTrajectory<MaxPoints>* out, ViaStats* stats) {
  ViaStats st;
  out->limits_ = limits;
  const std::size_t nd = D.size();
  st.corners = nd > 2 ? nd - 2 : 0;
  out->box_lo_ = out->box_hi_ = D[0];
  for (std::size_t i = 0; i < nd; ++i) {
    out->box_lo_ = out->box_lo_.cwiseMin(D[i]);
    out->box_hi_ = out->box_hi_.cwiseMax(D[i]);
  }
  // Per distinct vertex: speed scale of the corner (1: full speed, 0: stop) and the distances
  // of its approach vertices on the incoming and outgoing segments (radians).
  Buffer<double, MaxPoints> scale, reach_in, reach_out;
  Buffer<std::size_t, MaxPoints> at;  // index in P of distinct vertex i
  if (!scale.resize(nd) || !reach_in.resize(nd) || !reach_out.resize(nd) || !at.resize(nd))
    return Status::kCapacityExceeded;
  for (std::size_t i = 0; i < nd; ++i) scale[i] = 1.0, reach_in[i] = reach_out[i] = 0.0;
  Buffer<double, MaxPoints> slow;  // speed factor of each segment of P (ending at that index)
  auto& P = out->points_;
  auto& T = out->seg_time_;
  auto& R = out->ramp_;
  auto fullTime = [&](const JointVector& d) {
    double t = 0.0;
    for (int i = 0; i < 2; ++i) t = std::max(t, std::fabs(d[i]) / limits.max_velocity[i]);
    return t;
  };

  // Builds P (with approach vertices and stops), the segment times and the ramps; settles the
  // times so that each segment holds half of each neighbouring blend.
  auto build = [&]() -> Status {
    P.clear();
    slow.clear();
    for (std::size_t i = 0; i < nd; ++i) {
      if (i > 0) {
        const JointVector d = D[i] - D[i - 1];
        const double len = d.norm();
        double a = scale[i - 1] < 1.0 ? reach_out[i - 1] : 0.0;  // after vertex i - 1
        double b = scale[i] < 1.0 ? reach_in[i] : 0.0;            // before vertex i
        if (a + b > 0.8 * len) {
          const double f = 0.8 * len / (a + b);
          a *= f;
          b *= f;
        }
        if (a > 0.0) {
          if (!P.pushBack(D[i - 1] + (a / len) * d) || !slow.pushBack(scale[i - 1])) return Status::kCapacityExceeded;
        }
        if (b > 0.0) {
          if (!P.pushBack(D[i] - (b / len) * d) || !slow.pushBack(1.0)) return Status::kCapacityExceeded;
        }
        // The segment into vertex i: slow when it is an approach segment of vertex i (or,
        // without approach vertices, of either end).
        double f = b > 0.0 ? scale[i] : (a > 0.0 ? 1.0 : std::min(scale[i - 1], scale[i]));
        if (!P.pushBack(D[i]) || !slow.pushBack(f)) return Status::kCapacityExceeded;
      } else {
        if (!P.pushBack(D[0]) || !slow.pushBack(1.0)) return Status::kCapacityExceeded;
      }
      at[i] = P.size() - 1;
      if (i > 0 && i + 1 < nd && scale[i] == 0.0) {
        if (!P.pushBack(D[i]) || !slow.pushBack(1.0)) return Status::kCapacityExceeded;
      }
    }
    const std::size_t n = P.size();
    if (!T.resize(n) || !R.resize(n) || !out->via_time_.resize(n)) return Status::kCapacityExceeded;
    T[0] = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
      const double f = slow[k] > 0.0 ? slow[k] : 1.0;
      T[k] = fullTime(P[k] - P[k - 1]) / f;
    }
    // Each segment's time: the least at or above its velocity-limited time that holds half of
    // each neighbouring blend, the neighbours' times fixed (bisection), segment after segment
    // until no time changes; then every constraint is checked again.
    Buffer<double, MaxPoints> tmin;
    if (!tmin.resize(n)) return Status::kCapacityExceeded;
    for (std::size_t k = 0; k < n; ++k) tmin[k] = T[k];
    auto needOf = [&](std::size_t k, double tk) {
      const JointVector vk = tk > 0.0 ? JointVector((P[k] - P[k - 1]) / tk) : JointVector::Zero();
      return 0.5 * (detail::blendRamp(vk - out->segmentVelocity(k - 1), limits).duration() +
                    detail::blendRamp(out->segmentVelocity(k + 1) - vk, limits).duration());
    };
    // dirty[k]: a neighbour of segment k changed since k was last solved.
    Buffer<std::uint8_t, MaxPoints> dirty;
    if (!dirty.resize(n + 1)) return Status::kCapacityExceeded;
    for (std::size_t k = 0; k <= n; ++k) dirty[k] = 1;
    bool settled = false;
    for (int sweep = 0; sweep < 50 && !settled; ++sweep) {
      settled = true;
      for (std::size_t k = 1; k < n; ++k) {
        if (!dirty[k]) continue;
        dirty[k] = 0;
        double t = tmin[k];
        if (!(t >= needOf(k, t))) {
          double lo = t, hi = std::max(2.0 * t, needOf(k, t));
          for (int i = 0; i < 200 && !(hi >= needOf(k, hi)); ++i) lo = hi, hi *= 2.0;
          for (int i = 0; i < 100 && hi - lo > 1e-10 * hi; ++i) {
            const double mid = 0.5 * (lo + hi);
            if (mid >= needOf(k, mid)) hi = mid;
            else lo = mid;
          }
          t = hi;
        }
        if (std::fabs(t - T[k]) > 1e-9 * (t + T[k])) {
          settled = false;
          dirty[k - 1] = dirty[k + 1] = 1;
        }
        T[k] = t;
      }
    }
    // Whatever the sweeps left, times only grow from here until every segment holds its blends.
    settled = false;
    for (int it = 0; it < 20000 && !settled; ++it) {
      for (std::size_t k = 0; k < n; ++k) R[k] = detail::blendRamp(out->segmentVelocity(k + 1) - out->segmentVelocity(k), limits);
      settled = true;
      for (std::size_t k = 1; k < n; ++k) {
        const double need = 0.5 * (R[k - 1].duration() + R[k].duration());
        if (T[k] < need) {
          T[k] += std::max(0.5 * (need - T[k]), 1e-12 * need);
          settled = false;
        }
      }
    }
    if (!settled) return Status::kTrajectoryFailed;
    out->via_time_[0] = 0.5 * R[0].duration();
    for (std::size_t k = 1; k < n; ++k) out->via_time_[k] = out->via_time_[k - 1] + T[k];
    return Status::kOk;
  };

  const double kbound = linkSpeedBound(checker.robot());
  for (int round = 0; round <= options.max_slowdowns + 2; ++round) {
    // Approach vertices of slowed corners sit where the slow-down blend and the corner blend
    // just meet: a few passes of placing them from the last build's ramps.
    for (int pass = 0; pass < 4; ++pass) {
      const Status s = build();
      if (s != Status::kOk) return s;
      bool moved = false;
      for (std::size_t i = 1; i + 1 < nd; ++i) {
        if (!(scale[i] < 1.0) || scale[i] == 0.0) continue;
        const std::size_t k = at[i];
        // Incoming approach segment ends at k, outgoing starts at k.
        const double vin = T[k] > 0.0 ? (P[k] - P[k - 1]).norm() / T[k] : 0.0;
        const double vout = T[k + 1] > 0.0 ? (P[k + 1] - P[k]).norm() / T[k + 1] : 0.0;
        const double want_in = vin * 0.5 * (R[k - 1].duration() + R[k].duration()) * 1.0001;
        const double want_out = vout * 0.5 * (R[k].duration() + R[k + 1].duration()) * 1.0001;
        moved |= std::fabs(want_in - reach_in[i]) > 1e-9 || std::fabs(want_out - reach_out[i]) > 1e-9;
        reach_in[i] = want_in;
        reach_out[i] = want_out;
      }
      if (!moved) break;
    }
    const Status s = build();
    if (s != Status::kOk) return s;
    // Certify the blends of the corners (approach vertices are collinear: their blends stay
    // on the segment, like those of stops).
    bool all_free = true;
    for (std::size_t i = 1; i + 1 < nd; ++i) {
      if (scale[i] == 0.0) continue;
      const std::size_t k = at[i];
      const double b = R[k].duration();
      const JointVector dv = out->segmentVelocity(k + 1) - out->segmentVelocity(k);
      if (b == 0.0 || dv.isZero(0.0)) continue;
      const double acc = dv.norm() * R[k].peakRate();  // bound on |q''| in the blend
      int m = 1;
      while (m < options.max_chords && kbound * acc * (b / m) * (b / m) / 8.0 > 0.5 * options.check_margin) ++m;
      const double h = b / m;
      const double margin = kbound * acc * h * h / 8.0 + options.check_margin;
      const double begin = out->via_time_[k] - 0.5 * b;
      JointVector prev = out->evaluate(begin).q;
      bool free = true;
      for (int c = 1; c <= m && free; ++c) {
        const JointVector next = out->evaluate(begin + c * h).q;
        ++st.chord_checks;
        free = checker.segmentFree(prev, next, margin, 1e-10);
        prev = next;
      }
      if (free) continue;
      all_free = false;
      if (round >= options.max_slowdowns) {
        scale[i] = 0.0;
        ++st.stops;
      } else {
        scale[i] *= options.slow_factor;
        ++st.slowdowns;
      }
    }
    // The straight part of each segment that is not the caller's: from the end of the blend at
    // its first vertex to the start of the blend at its last (collinear blends between).
    for (std::size_t i = 1; i < nd && all_free; ++i) {
      if (original[i]) continue;
      const std::size_t k0 = at[i - 1], k1 = at[i];
      const JointVector qa = out->evaluate(out->via_time_[k0] + 0.5 * R[k0].duration()).q;
      const JointVector qb = out->evaluate(out->via_time_[k1] - 0.5 * R[k1].duration()).q;
      ++st.chord_checks;
      if (!checker.segmentFree(qa, qb, options.check_margin, 1e-10)) return Status::kTrajectoryFailed;
    }
    if (all_free) break;
    if (round == options.max_slowdowns + 2) return Status::kTrajectoryFailed;
  }
  if (stats) *stats = st;
  return Status::kOk;
}

}  // namespace detail

/// Times `points` (radians, start ... goal, each segment collision-free for `checker`, e.g. from
/// shortenPath) as a ViaTrajectory under `limits`, rest to rest. Segments run as fast as the
/// velocity limits and the blends' room allow (each blend takes half of each neighbouring
/// segment's time at most); each blend is checked as chords with the deviation bound (joint
/// acceleration bound times h^2 / 8, times linkSpeedBound) plus options.check_margin; a corner
/// whose blend fails is passed slower (ViaOptions), and after options.max_slowdowns the arm
/// stops there. A pair of close corners (a short segment between) is tried as one corner at
/// the meeting point of its outer segments (inside the joint limits; its straight parts and
/// blend certified like the rest), and kept when the motion is faster. Checker:
/// segmentFree(a, b, extra, tol) and robot(). Statuses: kOk, kInvalidArgument (empty or
/// non-finite points, bad limits or options), kCapacityExceeded, kTrajectoryFailed (the segment
/// times did not settle).
template <typename Checker, typename Points, std::size_t MaxPoints>
[[nodiscard]] Status timeViaPath(const Checker& checker, const Points& points, const JerkLimits& limits,
                                 const ViaOptions& options, ViaTrajectory<MaxPoints>* out, ViaStats* stats = nullptr) {
  if (stats) *stats = ViaStats{};
  if (validate(limits) != Status::kOk || validate(options) != Status::kOk || points.size() == 0)
    return Status::kInvalidArgument;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) return Status::kInvalidArgument;
  // The distinct vertices of the input (a repeat would read as a stop).
  Buffer<JointVector, MaxPoints> D;
  Buffer<std::uint8_t, MaxPoints> original;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!D.empty() && (points[i] - D.back()).isZero(0.0)) continue;
    if (!D.pushBack(points[i]) || !original.pushBack(1)) return Status::kCapacityExceeded;
  }
  ViaStats st;
  Status s = detail::timeVia(checker, D, original, limits, options, out, &st);
  if (s != Status::kOk) return s;
  const Robot& robot = checker.robot();
  // Merge close corner pairs where that is faster; a pass per improvement, a few passes.
  ViaTrajectory<MaxPoints> trial;
  for (int pass = 0; pass < 4; ++pass) {
    bool improved = false;
    for (std::size_t k = 1; k + 2 < D.size(); ++k) {
      // Segment D[k] -> D[k+1] between corners k and k + 1.
      const JointVector u = D[k] - D[k - 1], w = D[k + 2] - D[k + 1];
      const double len = (D[k + 1] - D[k]).norm();
      if (!(len < 0.5 * std::min(u.norm(), w.norm()))) continue;
      // X = D[k] + alpha u = D[k+1] - beta w with alpha, beta >= 0: alpha u + beta w = r.
      const double det = u.x() * w.y() - u.y() * w.x();
      if (std::fabs(det) < 1e-12 * u.norm() * w.norm()) continue;
      const JointVector r = D[k + 1] - D[k];
      const double alpha = (r.x() * w.y() - r.y() * w.x()) / det;
      const double beta = (u.x() * r.y() - u.y() * r.x()) / det;
      if (!(alpha >= 0.0) || !(beta >= 0.0)) continue;
      const JointVector X = D[k] + alpha * u;
      if (!robot.withinLimits(X)) continue;
      Buffer<JointVector, MaxPoints> D2;
      Buffer<std::uint8_t, MaxPoints> o2;
      bool fits = true;
      for (std::size_t i = 0; i < D.size() && fits; ++i) {
        if (i == k + 1) continue;
        fits = D2.pushBack(i == k ? X : D[i]) && o2.pushBack(i == k || i == k + 2 ? 0 : original[i]);
      }
      if (!fits) return Status::kCapacityExceeded;
      ViaStats st2;
      if (detail::timeVia(checker, D2, o2, limits, options, &trial, &st2) != Status::kOk) continue;
      if (!(trial.duration() < out->duration())) continue;
      D = D2;
      original = o2;
      *out = trial;
      st2.chord_checks += st.chord_checks;
      st = st2;
      improved = true;
    }
    if (!improved) break;
  }
  if (stats) *stats = st;
  return Status::kOk;
}

}  // namespace scara_planner
