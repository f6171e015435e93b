// Time parameterisation of a shortened joint path. Two steps, timed separately by callers:
//   blendPath():         polyline -> BlendedPath: straight lines joined by circular arcs
//                        (joint space) at the corners, each arc certified collision-free,
//                        corners whose arc cannot be certified stay sharp (the arm stops there);
//   timeParameterize():  BlendedPath -> Trajectory: rest to rest, per-joint velocity and
//                        acceleration limits never exceeded at any instant, near time-optimal.
// The timing works on the path parameter s (joint-space arc length, radians) with x = sdot^2.
// On every step of s the path acceleration sddot is constant and proven admissible for every
// point of the step and every speed it reaches (bounds on |q'(s)|, |q''(s)| over the step), so
// limits hold exactly between knots, not only at them. Steps are lines (one step) or arc
// pieces of at most `arc_step` radians; the profile is min(forward max-acceleration sweep,
// backward max-deceleration sweep), the phase-plane time-optimal scheme for these bounds.
// Invariants of a Trajectory: knot times increase, sdot >= 0, q(0) = start and q(duration) =
// goal exactly, sdot = 0 at both ends. No exceptions, no clocks; MaxPieces / MaxKnots > 0 give
// fixed storage and no allocation.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "scara_planner/clearance.hpp"
#include "scara_planner/storage.hpp"
#include "scara_planner/types.hpp"

namespace scara_planner {

/// Per-joint limits of the trajectory, radians based. Defaults: the MR-401-600 class arm, see
/// doc/trajectory.md (J1 360 deg/s, J2 540 deg/s; each joint reaches full speed in 0.25 s).
struct JointLimits {
  std::array<double, 2> max_velocity{degToRad(360.0), degToRad(540.0)};        ///< rad/s, > 0
  std::array<double, 2> max_acceleration{degToRad(1440.0), degToRad(2160.0)};  ///< rad/s^2, > 0
};

/// kOk, or kInvalidArgument for a non-finite or non-positive limit.
[[nodiscard]] inline Status validate(const JointLimits& l) {
  for (int i = 0; i < 2; ++i) {
    if (!isFinite(l.max_velocity[i]) || !(l.max_velocity[i] > 0.0)) return Status::kInvalidArgument;
    if (!isFinite(l.max_acceleration[i]) || !(l.max_acceleration[i] > 0.0)) return Status::kInvalidArgument;
  }
  return Status::kOk;
}

/// Shape of a PathPiece.
enum class PieceKind : std::uint8_t { kLine, kArc };

namespace detail {
struct TimingStep;
}  // namespace detail

/// One piece of a BlendedPath, parameterised by arc length sigma in [0, length] (radians).
/// Line: from `a` to `b`. Arc: centre, radius, start angle and signed sweep; a and b are its
/// tangent points (the arc starts and ends on them up to rounding).
struct PathPiece {
  PieceKind kind = PieceKind::kLine;  ///< line or arc
  double s0 = 0.0;      ///< path parameter at the start of the piece
  double length = 0.0;  ///< radians of joint-space arc length, > 0
  /// Line: start point; arc: first tangent point (radians, joint space).
  JointVector a{0.0, 0.0};
  /// Line: end point; arc: second tangent point.
  JointVector b{0.0, 0.0};
  /// Arc only: centre (radians, joint space).
  JointVector centre{0.0, 0.0};
  /// Arc only: radius (radians, joint space).
  double radius = 0.0;
  /// Arc only: angle of the start point seen from the centre, radians.
  double angle0 = 0.0;
  double sweep = 0.0;  ///< signed, radians; |sweep| * radius == length
  /// Box holding the piece (line: its end points; arc: its corner triangle). Positions are
  /// clamped into it, so rounding can never carry a point past a joint limit the piece touches.
  JointVector box_lo{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  JointVector box_hi{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};  ///< upper corner of that box

  /// q at sigma; exact at both ends of a line (interpolation weights 0 and 1).
  JointVector position(double sigma) const {
    if (kind == PieceKind::kLine) {
      const double lambda = sigma / length;
      return ((1.0 - lambda) * a + lambda * b).cwiseMax(box_lo).cwiseMin(box_hi);
    }
    const double th = angle0 + (sweep < 0.0 ? -sigma : sigma) / radius;
    return (centre + radius * JointVector(std::cos(th), std::sin(th))).cwiseMax(box_lo).cwiseMin(box_hi);
  }
  /// dq/ds (a unit vector).
  JointVector tangent(double sigma) const {
    if (kind == PieceKind::kLine) return (b - a) / length;
    const double sg = sweep < 0.0 ? -1.0 : 1.0;
    const double th = angle0 + sg * sigma / radius;
    return sg * JointVector(-std::sin(th), std::cos(th));
  }
  /// d^2q/ds^2 (zero on lines, |.| = 1 / radius on arcs, pointing to the centre).
  JointVector curvature(double sigma) const {
    if (kind == PieceKind::kLine) return JointVector::Zero();
    const double th = angle0 + (sweep < 0.0 ? -sigma : sigma) / radius;
    return -JointVector(std::cos(th), std::sin(th)) / radius;
  }
  /// position(), tangent() and curvature() at sigma, bit for bit, with one cosine and sine.
  void frame(double sigma, JointVector* q, JointVector* dq, JointVector* ddq) const {
    if (kind == PieceKind::kLine) {
      *q = position(sigma);
      *dq = tangent(sigma);
      *ddq = JointVector::Zero();
      return;
    }
    const double sg = sweep < 0.0 ? -1.0 : 1.0;
    const double th = angle0 + (sweep < 0.0 ? -sigma : sigma) / radius;
    const double c = std::cos(th), s = std::sin(th);
    *q = (centre + radius * JointVector(c, s)).cwiseMax(box_lo).cwiseMin(box_hi);
    *dq = sg * JointVector(-s, c);
    *ddq = -JointVector(c, s) / radius;
  }
};

/// The geometric path a trajectory follows: pieces in order, contiguous in s. Where two
/// consecutive pieces meet with different tangents (an unblended corner) the arm must stop.
template <std::size_t MaxPieces = 0>
class BlendedPath {
 public:
  /// The pieces' storage: growable when MaxPieces is 0, static otherwise.
  using Pieces = Buffer<PathPiece, MaxPieces>;

  /// The pieces, in order of s.
  const Pieces& pieces() const { return pieces_; }
  /// Number of pieces (0 for a path that is one point).
  std::size_t size() const { return pieces_.size(); }
  /// Piece i (i < size()).
  const PathPiece& operator[](std::size_t i) const { return pieces_[i]; }
  /// Total length (radians); 0 for a path that is one point.
  double length() const { return pieces_.empty() ? 0.0 : pieces_.back().s0 + pieces_.back().length; }
  /// The exact start configuration (radians).
  const JointVector& start() const { return start_; }
  /// The exact goal configuration (radians).
  const JointVector& goal() const { return goal_; }

  /// Index of the piece holding s (the last piece for s >= length()).
  std::size_t pieceAt(double s) const {
    std::size_t lo = 0, hi = pieces_.size();
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (pieces_[mid].s0 <= s) lo = mid;
      else hi = mid;
    }
    return lo;
  }
  /// q at path parameter s, clamped to [0, length()]; exact start and goal at the ends.
  JointVector position(double s) const {
    if (pieces_.empty() || !(s > 0.0)) return start_;
    if (s >= length()) return goal_;
    const PathPiece& p = pieces_[pieceAt(s)];
    return p.position(s - p.s0);
  }
  /// True when the pieces i and i + 1 meet at a sharp corner (the trajectory stops there).
  bool cornerAfter(std::size_t i) const {
    if (i + 1 >= pieces_.size()) return false;
    const PathPiece& p = pieces_[i];
    const PathPiece& q = pieces_[i + 1];
    return p.tangent(p.length).dot(q.tangent(0.0)) < 1.0 - 1e-9;
  }
  /// Corners left sharp (stops), for reports.
  std::size_t sharpCorners() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 1 < pieces_.size(); ++i) n += cornerAfter(i) ? 1u : 0u;
    return n;
  }

  // Building (used by blendPath).
  /// Empties the path and sets its end points; a building step of blendPath and linearPath.
  void clear(const JointVector& start, const JointVector& goal) {
    pieces_.clear();
    start_ = start;
    goal_ = goal;
  }
  /// Appends p after the last piece (setting p.s0); false when fixed storage is full.
  [[nodiscard]] bool append(PathPiece p) {
    p.s0 = length();
    return pieces_.pushBack(p);
  }

 private:
  Pieces pieces_;
  JointVector start_{0.0, 0.0};
  JointVector goal_{0.0, 0.0};
};

/// Options of blendPath; validate() says whether a set is usable.
struct BlendOptions {
  /// Radians: largest distance of a blend arc from its corner (and so from the shortened path).
  double max_deviation = degToRad(10.0);
  /// Share of a segment between two blended corners that each may use (<= 0.5).
  double segment_share = 0.5;
  /// Metres: the arc is checked as chords with clearance + this margin (which covers the
  /// arc's deviation from its chords); smaller is less conservative but needs more chords.
  double check_margin = 2e-5;
  /// Chords per arc at most; an arc needing more is checked with a larger margin.
  int max_chords = 64;
  /// An arc that fails its check is shrunk by half at most this many times, then dropped.
  int max_shrinks = 8;
  /// Corners turning less than this (radians) are treated as straight (no blend, no stop).
  double straight_angle = 1e-9;
};

/// kOk, or kInvalidArgument for a negative or non-finite deviation, margin or angle, a share
/// outside [0, 0.5], fewer than one chord or a negative shrink count.
[[nodiscard]] inline Status validate(const BlendOptions& o) {
  if (!isFinite(o.max_deviation) || o.max_deviation < 0.0) return Status::kInvalidArgument;
  if (!isFinite(o.segment_share) || o.segment_share < 0.0 || o.segment_share > 0.5) return Status::kInvalidArgument;
  if (!isFinite(o.check_margin) || !(o.check_margin > 0.0) || o.max_chords < 1 || o.max_shrinks < 0)
    return Status::kInvalidArgument;
  if (!isFinite(o.straight_angle) || o.straight_angle < 0.0) return Status::kInvalidArgument;
  return Status::kOk;
}

/// What blendPath did with the corners of its polyline.
struct BlendStats {
  std::size_t corners = 0;        ///< interior corners of the input polyline
  std::size_t blended = 0;        ///< corners replaced by a certified arc
  std::size_t sharp = 0;          ///< corners left sharp (stops)
  std::size_t chord_checks = 0;   ///< certified segment checks made for arcs
};

/// Builds the blended path of a polyline (radians, start ... goal, every segment
/// collision-free, e.g. from shortenPath). Each corner gets the largest arc (within
/// options.max_deviation and the segment shares) whose chords, checked with clearance +
/// chord deviation bound + check_margin, are free; halving on failure; a corner whose arc
/// never passes stays sharp. Checker: segmentFree(a, b, extra, tol) and robot(). Statuses:
/// kOk, kInvalidArgument (empty or non-finite input, bad options), kCapacityExceeded.
template <typename Checker, typename Points, std::size_t MaxPieces>
[[nodiscard]] Status blendPath(const Checker& checker, const Points& points, const BlendOptions& options,
                               BlendedPath<MaxPieces>* out, BlendStats* stats = nullptr);

/// Certified check of one piece of a blended path with the checker's clearance: a line by
/// segmentFree, an arc as chords with the certificate blendPath gives its arcs (options'
/// check_margin and max_chords). True only when proven free; it may refuse a piece that is
/// free but closer than the margin (minimumClearance then gives the exact lower bound).
/// *checks (optional) counts the segment checks.
template <typename Checker>
bool pieceFree(const Checker& checker, const PathPiece& piece, const BlendOptions& options = BlendOptions{},
               std::size_t* checks = nullptr);

/// A polyline as a BlendedPath of lines only (every corner sharp): the "stop at every corner"
/// geometry. Statuses as blendPath.
template <typename Points, std::size_t MaxPieces>
[[nodiscard]] Status linearPath(const Points& points, BlendedPath<MaxPieces>* out);

/// Options of timeParameterize.
struct TimingOptions {
  /// Radians of turn per timing step on arcs: the bounds on q', q'' are taken over each step,
  /// so smaller steps are closer to time-optimal and cost more knots.
  double arc_step = 0.01;
};

/// kOk, or kInvalidArgument when arc_step is not in (0, 1].
[[nodiscard]] inline Status validate(const TimingOptions& o) {
  if (!isFinite(o.arc_step) || !(o.arc_step > 0.0) || o.arc_step > 1.0) return Status::kInvalidArgument;
  return Status::kOk;
}

/// A point of the time law: from this knot to the next, sddot is constant.
struct TrajectoryKnot {
  double t = 0.0;      ///< seconds from the start
  double s = 0.0;      ///< path parameter, radians
  double sd = 0.0;     ///< ds/dt, rad/s (>= 0)
  double sdd = 0.0;    ///< d2s/dt2 until the next knot, rad/s^2
  std::uint32_t piece = 0;  ///< index of the path piece this knot lies on
};

/// Joint state at one instant (radians, rad/s, rad/s^2, seconds).
struct TrajectoryState {
  double t = 0.0;  ///< seconds from the start
  JointVector q{0.0, 0.0};  ///< joint angles, radians
  JointVector qd{0.0, 0.0};  ///< joint velocities, rad/s
  JointVector qdd{0.0, 0.0};  ///< joint accelerations, rad/s^2
};

namespace detail {
struct TrajectoryAccess;
}  // namespace detail

template <std::size_t MaxPieces = 0, std::size_t MaxKnots = 0>
/// A rest-to-rest trajectory: a BlendedPath and a time law s(t) along it, piecewise constant
/// in d2s/dt2 between knots, within per-joint velocity and acceleration limits at every
/// instant. Made only by timeParameterize; read with evaluate(), evaluateForward() or the
/// sampling functions below.
class Trajectory {
 public:
  /// The path type (storage as MaxPieces).
  using Path = BlendedPath<MaxPieces>;
  /// The knots' storage: growable when MaxKnots is 0, static otherwise.
  using Knots = Buffer<TrajectoryKnot, MaxKnots>;

  /// The path the trajectory follows.
  const Path& path() const { return path_; }
  /// The knots of the time law, in order of t.
  const Knots& knots() const { return knots_; }
  /// The limits it was timed under.
  const JointLimits& limits() const { return limits_; }
  /// Total time, seconds (0 before timeParameterize).
  double duration() const { return knots_.empty() ? 0.0 : knots_.back().t; }

  /// State at time t (clamped to [0, duration()]). Accelerations are right limits at knots,
  /// except at t = duration(), which gives the final deceleration (left limit); q(0) and
  /// q(duration()) are the exact start and goal.
  TrajectoryState evaluate(double t) const;

  /// Time at which the path parameter reaches s (inverse of the time law), seconds.
  double timeAt(double s) const;

  /// evaluate(t) for times that do not decrease from call to call: `*knot` (0 before the
  /// first call) remembers the knot reached, so a sweep costs no search. Same result, bit for
  /// bit, as evaluate(t).
  TrajectoryState evaluateForward(double t, std::size_t* knot) const;

 private:
  // Only timeParameterize fills a trajectory (path_, knots_, limits_), so its knots always
  // satisfy the limits it was timed under.
  template <std::size_t P, std::size_t K>
  friend Status timeParameterize(const BlendedPath<P>&, const JointLimits&, const TimingOptions&, Trajectory<P, K>*);
  // The core's other time laws (stopping.hpp: stops along the path) fill one through it.
  friend struct detail::TrajectoryAccess;

  /// The state at t in [0, duration()) on the step starting at knots_[k] (k the last knot
  /// with knots_[k].t <= t); the end state for t >= duration().
  TrajectoryState stateAt(double t, std::size_t k) const;

  Path path_;
  Knots knots_;
  Buffer<detail::TimingStep, MaxKnots> steps_;  ///< scratch of timeParameterize
  JointLimits limits_{};
};

namespace detail {
/// Write access to a trajectory's path, knots and limits for the core's own producers of time
/// laws besides timeParameterize (stopAlongPath, joinAtRest), which keep the knots within
/// the limits; not for users.
struct TrajectoryAccess {
  template <std::size_t P, std::size_t K>
  static typename Trajectory<P, K>::Path& path(Trajectory<P, K>* t) { return t->path_; }
  template <std::size_t P, std::size_t K>
  static typename Trajectory<P, K>::Knots& knots(Trajectory<P, K>* t) { return t->knots_; }
  template <std::size_t P, std::size_t K>
  static void setLimits(Trajectory<P, K>* t, const JointLimits& limits) { t->limits_ = limits; }
};
}  // namespace detail

/// Times `path` rest to rest under `limits`. The result copies the path. Statuses: kOk;
/// kInvalidArgument (bad limits or options); kCapacityExceeded (knots or pieces do not fit);
/// kTrajectoryFailed (a piece that cannot be traversed at a positive speed).
template <std::size_t MaxPieces, std::size_t MaxKnots>
[[nodiscard]] Status timeParameterize(const BlendedPath<MaxPieces>& path, const JointLimits& limits,
                                      const TimingOptions& options, Trajectory<MaxPieces, MaxKnots>* out);

/// Bound of the sampling below: duration / period must stay under it.
constexpr double kMaxSamplePeriods = 1e8;

/// Samples every `period` seconds from 0, plus a last sample at duration() when it is not a
/// multiple (so the samples end exactly at the goal, at rest). kInvalidArgument for a
/// non-positive period, kCapacityExceeded when the samples do not fit (or duration / period
/// reaches kMaxSamplePeriods).
template <std::size_t MaxPieces, std::size_t MaxKnots, typename Samples>
[[nodiscard]] Status sampleTrajectory(const Trajectory<MaxPieces, MaxKnots>& trajectory, double period,
                                      Samples* out);

/// The samples of sampleTrajectory, in order, handed to f(const TrajectoryState&) one at a
/// time instead of stored (for writing them straight into a message or a controller's
/// buffer). kInvalidArgument for a non-positive period; kCapacityExceeded, before any call,
/// when duration / period reaches kMaxSamplePeriods.
template <std::size_t MaxPieces, std::size_t MaxKnots, typename F>
[[nodiscard]] Status forEachSample(const Trajectory<MaxPieces, MaxKnots>& trajectory, double period, F&& f);

/// How many samples sampleTrajectory and forEachSample give at this period; 0 when they would
/// return an error.
template <std::size_t MaxPieces, std::size_t MaxKnots>
std::size_t sampleCount(const Trajectory<MaxPieces, MaxKnots>& trajectory, double period);

/// Where the path crosses q2 = 0 (the elbow changes hand).
struct ElbowFlip {
  double s = 0.0;  ///< path parameter, radians
  double t = 0.0;  ///< seconds from the start
  JointVector q{0.0, 0.0};  ///< configuration at the crossing, radians
  bool to_right = true;  ///< q2 goes from < 0 (left) to > 0 (right)
};

/// Every strict sign change of q2 along the trajectory's path, in order (q2 = 0 touched
/// without changing sign is not a flip). Calls f(const ElbowFlip&).
template <std::size_t MaxPieces, std::size_t MaxKnots, typename F>
void forEachElbowFlip(const Trajectory<MaxPieces, MaxKnots>& trajectory, F&& f);

}  // namespace scara_planner

#include "scara_planner/detail/trajectory_impl.hpp"
