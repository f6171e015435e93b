// Path shortening: turns a grid path (a staircase of cell-to-cell moves) into a much shorter
// joint-space polyline. Greedy line-of-sight shortcutting (farthest visible waypoint), then
// passes that slide each vertex along its segments as far as the certified check allows and
// re-shortcut, with corner-cutting rounds that add the vertices a curved wrap needs; together
// they pull the polyline taut around the C-space obstacles. Invariants: the first and last points are the input's, bit for bit; every new
// segment is certified collision-free by the checker's exact continuous motion check with
// (clearance + extra_clearance); every point is a convex combination of input points, so it
// stays inside the (box-shaped) joint limits; the length never increases. Deterministic, no
// allocation beyond the caller's output buffer, no clocks.
#pragma once

#include <cmath>
#include <cstddef>

#include "scara_planner/clearance.hpp"
#include "scara_planner/path.hpp"
#include "scara_planner/storage.hpp"

namespace scara_planner {

/// Options of shortenPath; validate() says whether a set is usable.
struct ShortcutOptions {
  /// Metres beyond the map's clearance that every new segment keeps from every circle. It
  /// leaves room for the corner blends of the trajectory layer (a blend cuts into the corner);
  /// 0 gives the tautest path. Segments of the input are kept as they are.
  double extra_clearance = 1e-4;
  /// Metres: a candidate segment that comes this close to the inflated circles is rejected
  /// rather than resolved further (bounds the cost of grazing checks; never admits a collision).
  double check_tolerance = 2e-5;
  /// Slide-and-shortcut passes after the first greedy shortcut.
  int max_passes = 16;
  /// Work budget: certified motion checks in total (deterministic, not a clock).
  std::size_t max_checks = 2000;
  /// Largest number of points of the result (also bounded by the output's capacity).
  std::size_t max_points = 256;
  /// A pass that shortens the path by less than this (radians) ends the refinement.
  double min_gain = 1e-7;
  /// Radians: how finely a vertex slide locates the farthest free position.
  double slide_resolution = 1e-3;
  /// Corner-cutting rounds (each adds vertices where the path wraps an obstacle).
  int max_cut_rounds = 1;
};

/// kOk, or kInvalidArgument for a negative, non-finite or too large clearance, a tolerance
/// outside (0, 1], a negative pass or round count, fewer than 2 points, or a negative gain or
/// non-positive slide resolution.
[[nodiscard]] inline Status validate(const ShortcutOptions& o) {
  if (!isFinite(o.extra_clearance) || o.extra_clearance < 0.0 || o.extra_clearance > kMaxCoordinate ||
      !isFinite(o.check_tolerance) || !(o.check_tolerance > 0.0) || o.check_tolerance > 1.0)
    return Status::kInvalidArgument;
  if (o.max_passes < 0 || o.max_cut_rounds < 0 || o.max_points < 2 || !isFinite(o.min_gain) || o.min_gain < 0.0 ||
      !isFinite(o.slide_resolution) || !(o.slide_resolution > 0.0))
    return Status::kInvalidArgument;
  return Status::kOk;
}

/// What shortenPath did.
struct ShortcutStats {
  std::size_t checks = 0;        ///< certified motion checks made
  int passes = 0;                ///< refinement passes run
  double input_length = 0.0;     ///< radians
  double output_length = 0.0;    ///< radians
  std::size_t input_points = 0;  ///< points of the input polyline
  std::size_t output_points = 0;  ///< points of the result
  bool budget_exhausted = false;  ///< max_checks ran out (the result is still valid)
};

namespace detail {

/// Working state of one shortening run over the caller's buffer.
template <typename Checker, typename Points>
class Shortener {
 public:
  Shortener(const Checker& checker, const ShortcutOptions& options, Points* pts, ShortcutStats* stats)
      : checker_(checker), options_(options), pts_(*pts), stats_(*stats) {}

  bool budgetLeft() const { return stats_.checks < options_.max_checks; }

  /// Certified check of a new segment; false once the budget is spent (conservative).
  bool free(const JointVector& a, const JointVector& b) {
    if (!budgetLeft()) {
      stats_.budget_exhausted = true;
      return false;
    }
    ++stats_.checks;
    return checker_.segmentFree(a, b, options_.extra_clearance, options_.check_tolerance);
  }

  /// Removes consecutive duplicates (zero-length segments), keeping the exact last point.
  void dropDuplicates() {
    const JointVector last = pts_.back();
    std::size_t w = 0;
    for (std::size_t i = 1; i < pts_.size(); ++i)
      if (pts_[i] != pts_[w]) pts_[++w] = pts_[i];
    pts_[w] = w == 0 && pts_.size() > 1 ? pts_[0] : last;
    shrinkTo(w + 1);
  }

  /// One greedy line-of-sight pass: from each anchor jump to the farthest point it sees
  /// (exponential then binary search, the goal first). In place: writes never pass reads.
  void greedy() {
    const std::size_t n = pts_.size();
    if (n < 3) return;
    std::size_t w = 0, i = 0;
    while (i < n - 1) {
      const JointVector anchor = pts_[i];
      std::size_t ok = i + 1;  // an existing segment: free by invariant
      std::size_t bad = n;     // first index known not visible (n: none yet)
      if (ok < n - 1) {
        if (free(anchor, pts_[n - 1])) {
          ok = n - 1;
        } else {
          bad = n - 1;
          for (std::size_t step = 2; i + step < bad; step *= 2) {
            if (free(anchor, pts_[i + step])) ok = i + step;
            else { bad = i + step; break; }
          }
          while (bad - ok > 1) {
            const std::size_t mid = ok + (bad - ok) / 2;
            if (free(anchor, pts_[mid])) ok = mid;
            else bad = mid;
          }
        }
      }
      pts_[++w] = pts_[ok];
      i = ok;
    }
    shrinkTo(w + 1);
  }

  /// Slides interior vertex i towards its neighbours: first along [v, c] as far as a still
  /// sees it, then along the new [a, v] as far as it still sees c. Both moves replace a corner
  /// by a chord of the triangle (a, v, c), so the length never grows, and only the one new
  /// segment of each move needs a check. Galloping search (steps `resolution`, 2x, 4x, ...)
  /// then bisection to `resolution` radians: a converged vertex costs one check per side.
  void slide(std::size_t i) {
    const JointVector a = pts_[i - 1], c = pts_[i + 1];
    JointVector v = pts_[i];
    v = v + farthest(v, c, a) * (c - v);
    pts_[i] = v + farthest(v, a, c) * (a - v);
  }

  /// One corner-cutting pass: each interior corner v (neighbours a, c) is replaced by the two
  /// points u = v + f (a - v) and w = v + f (c - v) for the largest f <= 1/2 (galloping up from
  /// the slide resolution, then bisection) whose chord [u, w] is free. Gives the polyline the
  /// extra vertices it needs to wrap a curved obstacle; the slides then pull them taut.
  void cutCorners() {
    for (std::size_t i = 1; i + 1 < pts_.size(); ++i) {
      if (!budgetLeft() || pts_.size() >= maxPoints()) return;
      const JointVector a = pts_[i - 1], v = pts_[i], c = pts_[i + 1];
      const double len = std::max((a - v).norm(), (c - v).norm());
      if (!(len > 0.0)) continue;
      const double eps = options_.slide_resolution / len;
      if (!(eps < 0.5)) continue;
      auto cut_free = [&](double f) { return free(v + f * (a - v), v + f * (c - v)); };
      double ok = 0.0, bad = 0.5;
      bool capped = true;
      for (double f = eps; f < 0.5; f *= 2.0) {
        if (cut_free(f)) ok = f;
        else { bad = f; capped = false; break; }
      }
      if (capped && cut_free(0.5)) ok = 0.5;
      else
        while (ok > 0.0 && bad - ok > eps) {
          const double mid = 0.5 * (ok + bad);
          if (cut_free(mid)) ok = mid;
          else bad = mid;
        }
      if (!(ok > 0.0)) continue;
      insertAfter(i, v + ok * (c - v));
      pts_[i] = v + ok * (a - v);
      ++i;  // skip w; the next corner to visit is c
    }
  }

  std::size_t maxPoints() const {
    const std::size_t cap = Points::capacity();
    return options_.max_points < cap ? options_.max_points : cap;
  }

 private:
  /// Largest t in [0, 1] (to options.slide_resolution radians) such that the segment from
  /// `anchor` to v + t (target - v) is free, given that t = 0 is free.
  double farthest(const JointVector& v, const JointVector& target, const JointVector& anchor) {
    const double len = (target - v).norm();
    if (!(len > 0.0)) return 0.0;
    const double eps = options_.slide_resolution / len;
    if (!(eps < 1.0)) return 0.0;
    double ok = 0.0, bad = -1.0;
    for (double t = eps; t < 1.0; t *= 2.0) {
      if (free(anchor, v + t * (target - v))) ok = t;
      else { bad = t; break; }
    }
    if (bad < 0.0) {
      if (free(anchor, target)) return 1.0;
      bad = 1.0;
    }
    while (bad - ok > eps) {
      const double mid = 0.5 * (ok + bad);
      if (free(anchor, v + mid * (target - v))) ok = mid;
      else bad = mid;
    }
    return ok;
  }

  void shrinkTo(std::size_t n) {
    while (pts_.size() > n) pts_.popBack();
  }
  void insertAfter(std::size_t i, const JointVector& q) {
    const bool grown = pts_.pushBack(pts_.back());
    SCARA_PLANNER_ASSERT(grown);
    (void)grown;
    for (std::size_t k = pts_.size() - 1; k > i + 1; --k) pts_[k] = pts_[k - 1];
    pts_[i + 1] = q;
  }

  const Checker& checker_;
  const ShortcutOptions& options_;
  Points& pts_;
  ShortcutStats& stats_;
};

}  // namespace detail

/// Shortens `in` (radians, start ... goal; every segment collision-free, as Planner::plan
/// returns) into *out. Checker: segmentFree(a, b, extra) and robot(), e.g. MapCollisionChecker.
/// The result keeps in's first and last points exactly; new segments keep the map's clearance
/// plus options.extra_clearance. Statuses: kOk; kInvalidArgument (empty input, non-finite
/// point, bad options); kCapacityExceeded (in does not fit out). No allocation when OutPoints
/// is a fixed Buffer; the work is bounded by options.max_checks.
template <typename Checker, typename InPoints, typename OutPoints>
[[nodiscard]] Status shortenPath(const Checker& checker, const InPoints& in, const ShortcutOptions& options,
                                 OutPoints* out, ShortcutStats* stats = nullptr) {
  ShortcutStats local;
  ShortcutStats& st = stats ? *stats : local;
  st = ShortcutStats{};
  out->clear();
  Status s = validate(options);
  if (s != Status::kOk) return s;
  if (in.size() == 0) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (!in[i].allFinite()) return Status::kInvalidArgument;
  if (!out->resize(in.size())) return Status::kCapacityExceeded;
  for (std::size_t i = 0; i < in.size(); ++i) (*out)[i] = in[i];
  st.input_points = in.size();
  st.input_length = polylineLength(*out);

  detail::Shortener<Checker, OutPoints> sh(checker, options, out, &st);
  sh.dropDuplicates();
  sh.greedy();
  double length = polylineLength(*out);
  int cuts = 0;
  for (int pass = 0; pass < options.max_passes && sh.budgetLeft(); ++pass) {
    ++st.passes;
    for (std::size_t i = 1; i + 1 < out->size(); ++i) sh.slide(i);
    sh.greedy();
    const double next = polylineLength(*out);
    const double gain = length - next;
    length = next;
    if (gain < options.min_gain) {
      if (cuts >= options.max_cut_rounds) break;
      ++cuts;
      sh.cutCorners();
    }
  }
  st.output_points = out->size();
  st.output_length = length;
  return Status::kOk;
}

}  // namespace scara_planner
