// Checks shared by the property and edge-case tests: the core's C-space and paths audited against
// the independent reference (test/reference/reference.hpp), with the tolerance rules of
// doc/reliability.md.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "reference/reference.hpp"
#include "scara_planner/scara_planner.hpp"

namespace scara_property {

namespace sp = scara_planner;
namespace ref = scara_planner_ref;

/// The reference accepts margins down to -kRefTol (witnesses closer to zero are not trusted).
constexpr double kRefTol = 1e-9;
/// A core-blocked cell is a false block only if the reference proves it free even with this much
/// extra clearance (the core inflates by CSpaceOptions::tolerance = 1e-10 m). kDelta - kRefTol
/// must be positive because the reference's segment check accepts margins down to -kRefTol.
constexpr double kDelta = 3e-9;
/// Reference evaluations per cell on the first attempt (cells whose minimum margin is exactly
/// zero over a region stay ambiguous at any cap, and would cost the full cap each). A core-free
/// cell the first attempt leaves undecided is retried with kCellRetryCap evaluations and the
/// coarser tolerance kRetryTol (a cell whose margin grazes zero along a curve needs ~1/tol
/// boxes); an ambiguous answer then still bounds any collision in the cell to 2 * kRetryTol.
constexpr std::size_t kCellCap = 4000;
constexpr std::size_t kCellRetryCap = 200000;  // the reference's own default
constexpr double kRetryTol = 1e-8;
/// At most this many retries per C-space (a circle whose inflated edge passes within 1e-10 m of
/// the base leaves a whole band of cells at a margin of ~1e-10 m, which no cap decides).
constexpr int kMaxRetries = 8;

/// Seed, case count and first case of a randomised batch.
struct BatchParams {
  std::uint64_t seed;
  int cases;
  int first = 0;
};

/// The mixer that turns (seed, case index) into a case's own seed.
inline std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Reads <prefix>_SEED, <prefix>_CASES, <prefix>_FIRST from the environment, then --seed=S
/// --cases=N --first=F from the arguments left after the gtest flags. False (with a message)
/// for an unknown argument.
inline bool readBatchParams(int argc, char** argv, const std::string& prefix, BatchParams* p) {
  if (const char* e = std::getenv((prefix + "_SEED").c_str())) p->seed = std::strtoull(e, nullptr, 10);
  if (const char* e = std::getenv((prefix + "_CASES").c_str())) p->cases = std::atoi(e);
  if (const char* e = std::getenv((prefix + "_FIRST").c_str())) p->first = std::atoi(e);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) { return a.rfind(name, 0) == 0 ? a.substr(std::strlen(name)) : std::string(); };
    if (!value("--seed=").empty()) p->seed = std::strtoull(value("--seed=").c_str(), nullptr, 10);
    else if (!value("--cases=").empty()) p->cases = std::atoi(value("--cases=").c_str());
    else if (!value("--first=").empty()) p->first = std::atoi(value("--first=").c_str());
    else {
      std::fprintf(stderr, "unknown argument %s (use --seed=S --cases=N --first=F)\n", argv[i]);
      return false;
    }
  }
  return true;
}

inline ref::RefRobot toRef(const sp::Robot& r) {
  return ref::RefRobot{r.link_length[0], r.link_length[1], r.link_radius[0], r.link_radius[1],
                       r.limits[0].lower, r.limits[0].upper, r.limits[1].lower, r.limits[1].upper};
}

inline std::vector<ref::RefCircle> toRef(const std::vector<sp::CircleObstacle>& cs) {
  std::vector<ref::RefCircle> o;
  for (const sp::CircleObstacle& c : cs) o.push_back(ref::RefCircle{c.x, c.y, c.radius});
  return o;
}

template <typename Map>
std::vector<sp::CircleObstacle> circlesOf(const Map& map) {
  std::vector<sp::CircleObstacle> out;
  map.forEachObstacle([&](sp::ObstacleId, const typename Map::ShapeType& s) {
    if (s.kind == sp::ShapeKind::kCircle) out.push_back(s.circle);
  });
  return out;
}

struct CSpaceAudit {
  std::string problems;              ///< empty when the C-space agrees with the reference
  std::vector<bool> core_blocked;    ///< by id - 1
  std::vector<bool> ref_blocked;     ///< by id - 1: the reference found a colliding configuration
  long long cells = 0;
  long long ambiguous = 0;           ///< reference undecided (within its tolerance or work cap)
  long long blocked_within_tol = 0;  ///< core blocked, reference free, but not free by kDelta
  long long free_unverified = 0;     ///< core free, reference still undecided at the larger cap
};

/// Compares every cell of the map with the reference. Conservative mode: the closed cell;
/// centre mode: the centre. `step` is the user's step (the reference builds its own cells).
/// `world` is the reference's own description of the obstacles (polygons, fences, circles).
template <typename Map>
CSpaceAudit auditCSpaceWorld(const Map& map, const std::array<double, 2>& step, const ref::RefWorld& world,
                             double ref_tol = kRefTol, double delta = kDelta) {
  CSpaceAudit a;
  const sp::GridGeometry& grid = map.grid();
  const ref::RefRobot robot = toRef(map.robot());
  const double clr = map.options().clearance;
  const bool conservative = map.options().mode == sp::CellMode::kConservative;
  const double s1 = step[0], s2 = step[1];
  const int n1 = grid.cols(), n2 = grid.rows();
  const ref::RefGridDims dims = ref::refGridDims(robot, s1, s2);
  if (dims.n1 != n1 || dims.n2 != n2) {
    a.problems = "grid dimensions differ from the reference";
    return a;
  }
  a.core_blocked.assign(grid.cellCount(), false);
  a.ref_blocked.assign(grid.cellCount(), false);
  std::ostringstream err;
  err.precision(17);
  int reported = 0, retries = 0;
  for (int row = 0; row < n2; ++row) {
    for (int col = 0; col < n1; ++col) {
      const sp::Cell c{col, row};
      const std::size_t id0 = grid.id(c) - 1;
      const bool b = map.blocked(c);
      const double q1a = robot.lo1 + col * s1, q1b = robot.lo1 + (col + 1) * s1;
      const double q2a = robot.lo2 + row * s2, q2b = robot.lo2 + (row + 1) * s2;
      ref::RefCellResult r;
      if (conservative) {
        r = ref::refCellConservativeDetailed(robot, world, clr, q1a, q1b, q2a, q2b, ref_tol, kCellCap);
        if (r.work_cap_hit && !b && retries++ < kMaxRetries) {
          r = ref::refCellConservativeDetailed(robot, world, clr, q1a, q1b, q2a, q2b, std::max(ref_tol, kRetryTol),
                                               kCellRetryCap);
        }
        if (r.work_cap_hit && !b) ++a.free_unverified;
      } else {
        r.verdict = ref::refCellCenter(robot, world, clr, q1a, q1b, q2a, q2b, ref_tol);
      }
      ++a.cells;
      a.core_blocked[id0] = b;
      a.ref_blocked[id0] = r.verdict == ref::RefVerdict::kBlocked;
      if (r.verdict == ref::RefVerdict::kAmbiguous) ++a.ambiguous;
      if (!b && r.verdict == ref::RefVerdict::kBlocked) {
        if (reported++ < 5) {
          err << "FALSE FREE cell id " << id0 + 1 << " (col " << col << ", row " << row << ", q1 in [" << q1a << ", "
              << q1b << "], q2 in [" << q2a << ", " << q2b << "] rad)";
          const double w1 = conservative ? r.witness_q1 : 0.5 * (q1a + q1b);
          const double w2 = conservative ? r.witness_q2 : 0.5 * (q2a + q2b);
          err << " reference witness q=(" << w1 << ", " << w2 << ") margin "
              << ref::refMargin(robot, world, clr, w1, w2) << ", the core's margin there "
              << map.minimumMargin(sp::JointVector(w1, w2));
          err << "\n";
        }
      } else if (b && r.verdict == ref::RefVerdict::kFree) {
        const ref::RefVerdict strict = conservative
            ? ref::refCellConservative(robot, world, clr + delta, q1a, q1b, q2a, q2b, ref_tol)
            : ref::refCellCenter(robot, world, clr + delta, q1a, q1b, q2a, q2b, ref_tol);
        if (strict == ref::RefVerdict::kFree) {
          if (reported++ < 5)
            err << "FALSE BLOCKED cell id " << id0 + 1 << " (col " << col << ", row " << row << ", q1 in [" << q1a
                << ", " << q1b << "], q2 in [" << q2a << ", " << q2b << "] rad"
                << "): free by more than " << delta << " m\n";
        } else {
          ++a.blocked_within_tol;
        }
      }
    }
  }
  if (reported > 5) err << "... " << reported << " C-space mismatches in total\n";
  a.problems = err.str();
  return a;
}

/// The circles of the map, as the reference sees them.
template <typename Map>
CSpaceAudit auditCSpace(const Map& map, const std::array<double, 2>& step, double ref_tol = kRefTol,
                        double delta = kDelta) {
  return auditCSpaceWorld(map, step, ref::RefWorld{toRef(circlesOf(map)), {}}, ref_tol, delta);
}

/// A returned path: exactly from start to goal, every waypoint within the limits, every segment
/// certified collision-free by the reference. A segment the reference can neither certify nor
/// refute within its work cap (it grazes an obstacle within ~1e-8 m) is not a failure: it is
/// counted in *uncertified (when given) after a dense search for a collision witness found
/// none. Returns "" or the first problem.
template <typename Points>
std::string auditPathWorld(const sp::Robot& robot, const ref::RefWorld& rc, double clearance, const Points& w,
                           const sp::JointVector& start, const sp::JointVector& goal,
                           long long* uncertified = nullptr, double ref_tol = kRefTol) {
  if (w.size() < 1) return "empty path";
  if (w[0] != start) return "path does not start exactly at the start";
  if (w[w.size() - 1] != goal) return "path does not end exactly at the goal";
  for (std::size_t i = 0; i < w.size(); ++i)
    if (!w[i].allFinite() || !robot.withinLimits(w[i])) return "waypoint " + std::to_string(i) + " outside the joint limits";
  const ref::RefRobot rr = toRef(robot);
  for (std::size_t i = 0; i + 1 < w.size() || (w.size() == 1 && i == 0); ++i) {
    const sp::JointVector a = w[i], b = w.size() == 1 ? w[0] : w[i + 1];
    const ref::RefSegmentCheck c = ref::refCheckSegment(rr, rc, clearance, a.x(), a.y(), b.x(), b.y(), ref_tol, 200000);
    if (c.collision_free) continue;
    std::ostringstream o;
    o.precision(17);
    if (!c.work_cap_hit) {
      o << "segment " << i << " collides at t=" << c.witness_t << " (margin " << c.witness_margin << ")";
      return o.str();
    }
    for (int k = 0; k <= 20000; ++k) {
      const sp::JointVector q = a + (k / 20000.0) * (b - a);
      const double m = ref::refMargin(rr, rc, clearance, q.x(), q.y());
      if (m < -ref_tol) {
        o << "segment " << i << " collides at t=" << k / 20000.0 << " (margin " << m << ")";
        return o.str();
      }
    }
    if (uncertified) ++*uncertified;
  }
  return "";
}

template <typename Points>
std::string auditPath(const sp::Robot& robot, const std::vector<sp::CircleObstacle>& circles, double clearance,
                      const Points& w, const sp::JointVector& start, const sp::JointVector& goal,
                      long long* uncertified = nullptr, double ref_tol = kRefTol) {
  return auditPathWorld(robot, ref::RefWorld{toRef(circles), {}}, clearance, w, start, goal, uncertified, ref_tol);
}

/// Centre-mode move checks on the reference's cell centres: lenient accepts a move unless the
/// reference finds a collision witness (margin < -ref_tol); strict needs a certificate with
/// clearance + delta.
inline std::function<bool(int, int)> refCentreMoveCheckWorld(const sp::Robot& robot, const ref::RefWorld& rc,
                                                             double clearance, double s1, double s2, bool strict,
                                                             double delta = kDelta, double ref_tol = kRefTol) {
  const ref::RefRobot rr = toRef(robot);
  const ref::RefGridDims dims = ref::refGridDims(rr, s1, s2);
  const double clr = clearance + (strict ? delta : 0.0);
  return [rr, rc, dims, s1, s2, clr, strict, ref_tol](int from_id, int to_id) {
    auto centre = [&](int id, double* q1, double* q2) {
      *q1 = rr.lo1 + ((id - 1) % dims.n1 + 0.5) * s1;
      *q2 = rr.lo2 + ((id - 1) / dims.n1 + 0.5) * s2;
    };
    double a1, a2, b1, b2;
    centre(from_id, &a1, &a2);
    centre(to_id, &b1, &b2);
    const ref::RefSegmentCheck c = ref::refCheckSegment(rr, rc, clr, a1, a2, b1, b2, ref_tol, 200000);
    return strict ? c.collision_free : (c.collision_free || c.work_cap_hit);
  };
}

inline std::function<bool(int, int)> refCentreMoveCheck(const sp::Robot& robot, const std::vector<sp::CircleObstacle>& circles,
                                                        double clearance, double s1, double s2, bool strict,
                                                        double delta = kDelta, double ref_tol = kRefTol) {
  return refCentreMoveCheckWorld(robot, ref::RefWorld{toRef(circles), {}}, clearance, s1, s2, strict, delta, ref_tol);
}

}  // namespace scara_property

#if __has_include("scara_planner/trajectory.hpp")
#include "scara_planner/shortcut.hpp"
#include "scara_planner/trajectory.hpp"
#define SCARA_PROPERTY_HAS_TRAJECTORY 1

namespace scara_property {

/// Joint-space distance dev moves no point of either link by more than this factor times dev
/// (elbow: l1 |dq1|; a forearm point: l1 |dq1| + l2 |dq1 + dq2| <= (l1 + sqrt(2) l2) |dq|).
inline double cartesianPerJoint(const sp::Robot& r) { return r.link_length[0] + 2.0 * r.link_length[1]; }

struct TrajectoryAudit {
  std::string problems;
  long long pieces = 0, arcs = 0, uncertified = 0, samples = 0;
  long long limit_ulp_excursions = 0;  ///< samples beyond a joint limit by at most 1e-12 rad
  double max_gap = 0.0;                ///< largest jump between consecutive pieces, rad
};

/// Consecutive blended pieces must meet within this (radians); the observed gaps at arc
/// junctions are up to ~4e-9 rad (doc/reliability.md, finding 6).
constexpr double kMaxJunctionGap = 1e-8;

/// A blended path and its trajectory: contiguous pieces from the exact start to the exact goal;
/// every line certified collision-free by the reference; every arc covered by chords certified
/// with the clearance inflated by the chord's deviation (a collision witness on the arc itself
/// is a failure, a piece the reference cannot certify is counted); the trajectory starts and
/// ends exactly, and at dense samples stays within the joint limits, the velocity and
/// acceleration limits, and off every obstacle.
template <typename Blended, typename Traj>
TrajectoryAudit auditTrajectory(const sp::Robot& robot, const std::vector<sp::CircleObstacle>& circles, double clearance,
                                const sp::JointVector& start, const sp::JointVector& goal, const Blended& bp,
                                const Traj& traj, const sp::JointLimits& limits, double ref_tol = kRefTol) {
  TrajectoryAudit a;
  std::ostringstream err;
  err.precision(17);
  const ref::RefRobot rr = toRef(robot);
  const std::vector<ref::RefCircle> rc = toRef(circles);
  const double lip = cartesianPerJoint(robot);
  if (bp.start() != start || bp.goal() != goal) err << "blended path endpoints differ from the request\n";
  for (std::size_t i = 0; i < bp.size(); ++i) {
    const sp::PathPiece& p = bp[i];
    ++a.pieces;
    if (i == 0 && (p.position(0.0) - start).norm() > 1e-9) err << "first piece does not start at the start\n";
    if (i + 1 < bp.size()) {
      const double gap = (p.position(p.length) - bp[i + 1].position(0.0)).norm();
      a.max_gap = std::max(a.max_gap, gap);
      if (gap > kMaxJunctionGap)
        err << "pieces " << i << " and " << i + 1 << " do not meet: gap " << gap << " rad ("
            << (p.kind == sp::PieceKind::kArc ? "arc" : "line") << " -> "
            << (bp[i + 1].kind == sp::PieceKind::kArc ? "arc" : "line") << ")\n";
    }
    if (i + 1 == bp.size() && (p.position(p.length) - goal).norm() > 1e-9) err << "last piece does not end at the goal\n";
    if (p.kind == sp::PieceKind::kLine) {
      const ref::RefSegmentCheck c = ref::refCheckSegment(rr, rc, clearance, p.a.x(), p.a.y(), p.b.x(), p.b.y(), ref_tol);
      if (!c.collision_free) {
        if (c.work_cap_hit) ++a.uncertified;
        else err << "line piece " << i << " collides at t=" << c.witness_t << " margin " << c.witness_margin << "\n";
      }
      continue;
    }
    ++a.arcs;
    // Arc: chords over sigma, each inflated by the largest joint-space sag of its sub-arc.
    struct Span { double s0, s1; int depth; };
    std::vector<Span> todo;
    const int n0 = std::max(4, static_cast<int>(std::ceil(p.length / 0.02)));
    for (int k = 0; k < n0; ++k) todo.push_back({p.length * k / n0, p.length * (k + 1) / n0, 0});
    while (!todo.empty()) {
      const Span s = todo.back();
      todo.pop_back();
      const sp::JointVector q0 = p.position(s.s0), q1 = p.position(s.s1);
      const double half_angle = 0.5 * (s.s1 - s.s0) / p.radius;
      const double sag = p.radius * (1.0 - std::cos(half_angle));
      const ref::RefSegmentCheck c =
          ref::refCheckSegment(rr, rc, clearance + lip * sag, q0.x(), q0.y(), q1.x(), q1.y(), ref_tol, 200000);
      if (c.collision_free) continue;
      const double mid = 0.5 * (s.s0 + s.s1);
      const sp::JointVector qm = p.position(mid);
      const double m = ref::refMargin(rr, rc, clearance, qm.x(), qm.y());
      if (m < -ref_tol) {
        err << "arc piece " << i << " collides at sigma " << mid << " margin " << m << "\n";
        break;
      }
      if (s.depth >= 8) {
        ++a.uncertified;
        continue;
      }
      todo.push_back({s.s0, mid, s.depth + 1});
      todo.push_back({mid, s.s1, s.depth + 1});
    }
  }
  // The trajectory.
  const double T = traj.duration();
  if (traj.evaluate(0.0).q != start) err << "trajectory does not start exactly at the start\n";
  if (traj.evaluate(T).q != goal) err << "trajectory does not end exactly at the goal\n";
  std::vector<double> times;
  const int n = 256;
  for (int k = 0; k <= n; ++k) times.push_back(T * k / n);
  for (std::size_t k = 0; k < traj.knots().size(); ++k) times.push_back(traj.knots()[k].t);
  int reported = 0;
  for (double t : times) {
    const sp::TrajectoryState st = traj.evaluate(t);
    ++a.samples;
    std::string what;
    if (!st.q.allFinite() || !st.qd.allFinite() || !st.qdd.allFinite()) what = "non-finite state";
    for (int j = 0; j < 2 && what.empty(); ++j) {
      std::ostringstream o;
      o.precision(17);
      const sp::JointRange& r = robot.limits[j];
      if (!r.contains(st.q[j]) && st.q[j] >= r.lower - 1e-12 && st.q[j] <= r.upper + 1e-12) {
        ++a.limit_ulp_excursions;  // rounding of the line interpolation; see Regression tests
      } else if (!r.contains(st.q[j])) {
        o << "joint " << j + 1 << " outside its limits [" << r.lower << ", " << r.upper << "] by "
          << std::max(r.lower - st.q[j], st.q[j] - r.upper) << " rad";
        what = o.str();
      } else if (std::fabs(st.qd[j]) > limits.max_velocity[j] * (1.0 + 1e-9) + 1e-12) {
        o << "joint " << j + 1 << " velocity " << st.qd[j] << " beyond " << limits.max_velocity[j];
        what = o.str();
      } else if (std::fabs(st.qdd[j]) > limits.max_acceleration[j] * (1.0 + 1e-9) + 1e-12) {
        o << "joint " << j + 1 << " acceleration " << st.qdd[j] << " beyond " << limits.max_acceleration[j];
        what = o.str();
      }
    }
    if (what.empty() && ref::refMargin(rr, rc, clearance, st.q.x(), st.q.y()) < -ref_tol) what = "collides";
    if (!what.empty() && reported++ < 3)
      err << "trajectory at t=" << t << " of " << T << ": " << what << " q=(" << st.q.x() << ", " << st.q.y()
          << ") qd=(" << st.qd.x() << ", " << st.qd.y() << ") qdd=(" << st.qdd.x() << ", " << st.qdd.y() << ")\n";
  }
  a.problems = err.str();
  return a;
}

}  // namespace scara_property
#endif
