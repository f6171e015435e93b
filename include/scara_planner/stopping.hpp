// Stopping a running trajectory along its own path: from the state a Trajectory reaches at time
// t, the arm decelerates on the same geometric path (the pieces it was certified on) as hard as
// the per-joint acceleration limits allow, and comes to rest. The result is a Trajectory whose
// path is the part of the original path from the current point to the stopping point, so it is
// evaluated, sampled and executed like any other. Velocity and acceleration limits hold at every
// instant; the stopping point is never past the original's next stop (a sharp corner or the
// goal). No clocks, no exceptions; fixed storage when the Trajectory's is.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "scara_planner/trajectory.hpp"

namespace scara_planner {

/// Builds in *out the stop of `trajectory` from time t (seconds, clamped to [0, duration()]):
/// out->evaluate(0) is trajectory.evaluate(t) (position and velocity), out->path() is the
/// sub-path of trajectory.path() from there to the stopping point out->path().goal(), where the
/// arm is at rest after out->duration() seconds. The speed along the path follows the lower of
/// (a) the largest deceleration the joint limits admit at every point and speed of each step
/// of the original time law (bounds on |q'_i|, |q''_i| over the step, as timeParameterize
/// uses) and (b) the original time law itself, so it never exceeds the original speed and stops
/// no later than the original's next stop. At rest (or at or after the end) the stop is a
/// single point. Statuses: kOk; kInvalidArgument (t not finite, or out is the input);
/// kCapacityExceeded (the sub-path or its knots do not fit fixed storage).
template <std::size_t MaxPieces, std::size_t MaxKnots>
[[nodiscard]] Status stopAlongPath(const Trajectory<MaxPieces, MaxKnots>& trajectory, double t,
                                   Trajectory<MaxPieces, MaxKnots>* out);

/// `first` then `second` as one trajectory (for a new motion that starts where a stop comes
/// to rest): the path is first's pieces then second's, the time law first's then second's
/// shifted by first.duration() (both are at rest at the junction, which becomes a sharp
/// corner). The result keeps first's limits. Statuses: kOk; kInvalidArgument (second does not
/// start within 1e-9 rad of first's end, or out is an input); kCapacityExceeded.
template <std::size_t MaxPieces, std::size_t MaxKnots>
[[nodiscard]] Status joinAtRest(const Trajectory<MaxPieces, MaxKnots>& first, const Trajectory<MaxPieces, MaxKnots>& second,
                                Trajectory<MaxPieces, MaxKnots>* out);

/// Path parameter (radians of joint-space arc length) the trajectory has reached at time t,
/// by the time law of Trajectory::evaluate (clamped to [0, path().length()]).
template <std::size_t MaxPieces, std::size_t MaxKnots>
double pathParameterAt(const Trajectory<MaxPieces, MaxKnots>& trajectory, double t);

// ---------------------------------------------------------------------------------------------

namespace detail {

/// The part [lo, hi] (0 <= lo < hi <= length) of a piece, as a piece of the same kind on the
/// same line or circle, keeping the piece's clamping box.
inline PathPiece subPiece(const PathPiece& p, double lo, double hi) {
  PathPiece q = p;
  q.a = p.position(lo);
  q.b = p.position(hi);
  q.length = hi - lo;
  if (p.kind == PieceKind::kArc) {
    const double sg = p.sweep < 0.0 ? -1.0 : 1.0;
    q.angle0 = p.angle0 + sg * lo / p.radius;
    q.sweep = sg * q.length / p.radius;
  }
  return q;
}

/// Largest |sddot| admissible at every point of [lo, hi] of piece p and every speed^2 up to x:
/// min over moving joints of (a_i - N_i x) / T_i, T_i and N_i the bounds of |q'_i| and |q''_i|
/// over the interval; 0 when that is negative (x above the curvature's speed limit).
inline double brakingDeceleration(const PathPiece& p, double lo, double hi, const JointLimits& limits, double x) {
  double t_max[2], n_max[2];
  derivativeBounds(p, lo, hi, t_max, n_max);
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    const double a = limits.max_acceleration[static_cast<std::size_t>(i)];
    if (t_max[i] > 0.0) d = std::min(d, (a - n_max[i] * x) / t_max[i]);
  }
  return std::isfinite(d) ? std::max(0.0, d) : 0.0;
}

}  // namespace detail

template <std::size_t MaxPieces, std::size_t MaxKnots>
double pathParameterAt(const Trajectory<MaxPieces, MaxKnots>& trajectory, double t) {
  const auto& knots = trajectory.knots();
  if (knots.size() < 2 || !(t > 0.0)) return 0.0;
  if (!(t < trajectory.duration())) return trajectory.path().length();
  std::size_t lo = 0, hi = knots.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (knots[mid].t <= t) lo = mid;
    else hi = mid;
  }
  const TrajectoryKnot& k = knots[lo];
  const double tau = t - k.t;
  const double s = k.s + k.sd * tau + 0.5 * k.sdd * tau * tau;
  return std::max(k.s, std::min(knots[lo + 1].s, s));
}

template <std::size_t MaxPieces, std::size_t MaxKnots>
Status stopAlongPath(const Trajectory<MaxPieces, MaxKnots>& trajectory, double t,
                     Trajectory<MaxPieces, MaxKnots>* out) {
  if (!isFinite(t) || out == &trajectory) return Status::kInvalidArgument;
  const auto& knots = trajectory.knots();
  const BlendedPath<MaxPieces>& path = trajectory.path();
  const JointLimits& limits = trajectory.limits();
  detail::TrajectoryAccess::setLimits(out, limits);
  auto& out_knots = detail::TrajectoryAccess::knots(out);
  auto& out_path = detail::TrajectoryAccess::path(out);
  out_knots.clear();
  const TrajectoryState now = trajectory.evaluate(t);

  // The state reached at t: knot interval k, path parameter s0, speed sd0 (as stateAt).
  std::size_t k = 0;
  double s0 = path.length(), sd0 = 0.0;
  if (knots.size() >= 2 && t < trajectory.duration()) {
    if (!(t > 0.0)) t = 0.0;
    std::size_t lo = 0, hi = knots.size() - 1;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (knots[mid].t <= t) lo = mid;
      else hi = mid;
    }
    k = lo;
    const TrajectoryKnot& kn = knots[k];
    const double tau = t - kn.t;
    sd0 = std::max(0.0, kn.sd + kn.sdd * tau);
    s0 = std::max(kn.s, std::min(knots[k + 1].s, kn.s + kn.sd * tau + 0.5 * kn.sdd * tau * tau));
  }
  if (!(sd0 > 0.0) || path.size() == 0) {  // at rest: the stop is where the arm is
    out_path.clear(now.q, now.q);
    if (!out_knots.pushBack(TrajectoryKnot{})) return Status::kCapacityExceeded;
    return Status::kOk;
  }

  // The time law of the stop, on the original path parameter: intervals of constant sddot.
  // Each original knot interval [s_a, s_b] lies on one piece and one timing step; on it the
  // stop brakes from its speed^2 x at s_a with the deceleration admissible at x (admissible at
  // every lower speed too, so over the whole interval), and follows the original law from
  // where that is lower (the original decelerating harder, e.g. before a sharp corner). The
  // knots hold the original piece numbers until the sub-path is built.
  double x = sd0 * sd0;
  double s_stop = s0;
  double time = 0.0;
  auto emit = [&](double s_a, double s_b, double x_a, double x_b, double sdd, std::uint32_t piece) -> bool {
    if (!(s_b > s_a)) return true;
    TrajectoryKnot kn;
    kn.t = time;
    kn.s = s_a - s0;
    kn.sd = std::sqrt(std::max(0.0, x_a));
    kn.sdd = sdd;
    kn.piece = piece;
    const double vb = std::sqrt(std::max(0.0, x_b));
    time += 2.0 * (s_b - s_a) / (kn.sd + vb);
    s_stop = s_b;
    return out_knots.pushBack(kn);
  };
  for (std::size_t j = k; j + 1 < knots.size() && x > 0.0; ++j) {
    const TrajectoryKnot& kn = knots[j];
    const double s_a = j == k ? s0 : kn.s;
    const double s_b = knots[j + 1].s;
    if (!(s_b > s_a)) continue;
    const PathPiece& p = path[kn.piece];
    // The original law here: x_o(s) = x_oa + 2 sdd_o (s - s_a), and the next knot's own
    // speed at s_b (exactly 0 at a stop).
    const double x_oa = j == k ? sd0 * sd0 : kn.sd * kn.sd;
    const double x_ob = knots[j + 1].sd * knots[j + 1].sd;
    const double sdd_o = kn.sdd;
    const double lo = std::max(0.0, std::min(p.length, s_a - p.s0));
    const double hi = std::max(lo, std::min(p.length, s_b - p.s0));
    const double d = detail::brakingDeceleration(p, lo, hi, limits, x);
    // Braking until the original law's line is lower (only when it falls faster).
    double s_switch = s_b;
    if (sdd_o < -d) s_switch = std::min(s_b, s_a + std::max(0.0, (x_oa - x) / (2.0 * (-d - sdd_o))));
    if (s_switch > s_a) {
      const double x_end = x - 2.0 * d * (s_switch - s_a);
      if (x_end <= 0.0) {  // at rest inside the braking part
        const double s_rest = d > 0.0 ? std::min(s_switch, s_a + x / (2.0 * d)) : s_switch;
        if (!emit(s_a, s_rest, x, 0.0, -d, kn.piece)) return Status::kCapacityExceeded;
        x = 0.0;
        break;
      }
      if (!emit(s_a, s_switch, x, x_end, -d, kn.piece)) return Status::kCapacityExceeded;
      x = x_end;
    }
    if (s_switch < s_b) {  // the rest of the interval on the original law
      const double x_sw = std::max(0.0, std::min(x, x_oa + 2.0 * sdd_o * (s_switch - s_a)));
      if (!emit(s_switch, s_b, x_sw, x_ob, sdd_o, kn.piece)) return Status::kCapacityExceeded;
      x = x_ob;
    }
  }

  // The sub-path [s0, s_stop] of the original path; knots renumbered to its pieces.
  const std::size_t first_piece = knots[k].piece;
  const std::size_t last_piece = std::min(path.size() - 1, std::max(first_piece, path.pieceAt(s_stop)));
  const JointVector goal = s_stop >= path.length() ? path.goal() : path.position(s_stop);
  out_path.clear(now.q, goal);
  std::size_t offset = first_piece;  // original piece number of the sub-path's first piece
  for (std::size_t i = first_piece; i <= last_piece; ++i) {
    const PathPiece& p = path[i];
    const double lo = std::max(0.0, std::min(p.length, s0 - p.s0));
    const double hi = std::min(p.length, s_stop - p.s0);
    if (!(hi > lo)) {
      if (out_path.size() == 0) offset = i + 1;
      continue;
    }
    if (!out_path.append(detail::subPiece(p, lo, hi))) return Status::kCapacityExceeded;
  }
  if (out_path.size() == 0 || out_knots.empty()) {  // moved by nothing measurable
    out_knots.clear();
    out_path.clear(now.q, now.q);
    if (!out_knots.pushBack(TrajectoryKnot{})) return Status::kCapacityExceeded;
    return Status::kOk;
  }
  const std::size_t n = out_path.size();
  for (auto& kn : out_knots)
    kn.piece = static_cast<std::uint32_t>(kn.piece < offset ? 0 : std::min(n - 1, kn.piece - offset));
  TrajectoryKnot last;
  last.t = time;
  last.s = out_path.length();
  last.piece = static_cast<std::uint32_t>(n - 1);
  if (!out_knots.pushBack(last)) return Status::kCapacityExceeded;
  return Status::kOk;
}

template <std::size_t MaxPieces, std::size_t MaxKnots>
Status joinAtRest(const Trajectory<MaxPieces, MaxKnots>& first, const Trajectory<MaxPieces, MaxKnots>& second,
                  Trajectory<MaxPieces, MaxKnots>* out) {
  if (out == &first || out == &second) return Status::kInvalidArgument;
  if (!((first.path().goal() - second.path().start()).norm() <= 1e-9)) return Status::kInvalidArgument;
  const auto& k1 = first.knots();
  const auto& k2 = second.knots();
  if (k2.size() < 2) {  // second is a point: first alone
    *out = first;
    return Status::kOk;
  }
  if (k1.size() < 2 || first.path().size() == 0) {
    *out = second;
    return Status::kOk;
  }
  detail::TrajectoryAccess::setLimits(out, first.limits());
  auto& path = detail::TrajectoryAccess::path(out);
  auto& knots = detail::TrajectoryAccess::knots(out);
  path.clear(first.path().start(), second.path().goal());
  knots.clear();
  for (std::size_t i = 0; i < first.path().size(); ++i)
    if (!path.append(first.path()[i])) return Status::kCapacityExceeded;
  const double s_offset = path.length();
  const auto piece_offset = static_cast<std::uint32_t>(first.path().size());
  for (std::size_t i = 0; i < second.path().size(); ++i)
    if (!path.append(second.path()[i])) return Status::kCapacityExceeded;
  for (std::size_t i = 0; i + 1 < k1.size(); ++i)
    if (!knots.pushBack(k1[i])) return Status::kCapacityExceeded;
  const double t_offset = first.duration();
  for (std::size_t i = 0; i < k2.size(); ++i) {
    TrajectoryKnot kn = k2[i];
    kn.t += t_offset;
    kn.s += s_offset;
    kn.piece += piece_offset;
    if (!knots.pushBack(kn)) return Status::kCapacityExceeded;
  }
  return Status::kOk;
}

}  // namespace scara_planner
