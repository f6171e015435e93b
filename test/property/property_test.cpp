// Randomised property tests of the whole core against the independent reference
// (test/reference/reference.hpp). Each case is a random robot (link lengths and radii), random
// asymmetric or +-180 deg joint limits, a step of 0.1 to 15 deg, 0-10 obstacles of many kinds
// (random, overlapping, tangent to a link, enclosing or touching the base, far away, zero
// radius, tangent to the reach circle), a random clearance, cell mode, corner cutting and cost,
// and random starts and goals (anywhere, cell centres, cell boundaries, limits, start == goal).
// The obstacle map is built incrementally (adds, decoys removed again, moves) so the map the
// planner uses is the product of the incremental code. Every case is checked for:
//  1. C-space: no false free cell (core free, reference finds a colliding configuration in the
//     closed cell / at the centre) and no false blocked cell beyond the tolerance (core blocked,
//     reference proves the cell free even with clearance + kDelta);
//  2. the plan's status against the exact endpoint margins;
//  3. every path: exact start and goal, within the limits, an 8-connected chain of free cells,
//     continuously collision-free (refPathCollisionFree), cost equal to refDijkstra's optimum
//     (on the core's blocked set, and on the reference's own set when it has no ambiguous cell;
//     centre mode: with a certified move check, sandwiched between a lenient and a strict one);
//  4. every kNoPath: refDijkstra's flood fill from the start cell does not reach the goal cell
//     (and, in conservative mode, reaches exactly as many cells as the core reports).
//
// Count and seed: SCARA_PROPERTY_CASES / SCARA_PROPERTY_SEED / SCARA_PROPERTY_FIRST, or
// --cases=N --seed=S --first=F after the gtest flags. Case i of seed S is generated from
// (S, i) alone, so one failing case replays with --seed=S --first=i --cases=1.
// Quick batch (default, CI): 3000 cases, ~12 s in Release on one free core. Long batch: see doc/reliability.md.
#include <gtest/gtest.h>

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "property/property_support.hpp"

namespace {

using namespace scara_property;

constexpr int kDefaultCases = 3000;
constexpr std::uint64_t kDefaultSeed = 20261213;
BatchParams g_params{kDefaultSeed, kDefaultCases};

struct Case {
  sp::PlannerConfig cfg;
  std::vector<sp::CircleObstacle> circles;
  std::string kinds;  // one letter per obstacle, for failure messages and statistics
  sp::JointVector start, goal;
  std::string endpoint_kinds;
#if SCARA_PROPERTY_HAS_TRAJECTORY
  sp::JointLimits limits;
#endif
};

class Gen {
 public:
  explicit Gen(std::uint64_t s) : rng_(s) {}
  double u(double a = 0.0, double b = 1.0) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int i(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool p(double prob) { return u() < prob; }

 private:
  std::mt19937_64 rng_;
};

bool divides(double width, double step) {
  const double n = width / step;
  return std::fabs(n - std::round(n)) < 1e-9;
}

/// Joint limits and step of one joint, in degrees: returns (lower, n, step) with n * step <= 360.
void makeJoint(Gen& g, int max_cells, int min_cells, double* lower_deg, int* n, double* step_deg) {
  static const double kNice[] = {0.1, 0.2, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 3.6,
                                 4.0, 4.5, 5.0, 6.0, 7.2, 7.5, 8.0, 9.0, 10.0, 12.0, 15.0};
  *step_deg = g.p(0.8) ? kNice[g.i(0, sizeof(kNice) / sizeof(kNice[0]) - 1)] : g.u(0.1, 15.0);
  const int n_max_range = static_cast<int>(std::floor(360.0 / *step_deg + 1e-9));
  const int n_cap = std::max(1, std::min(n_max_range, max_cells));
  if (g.p(0.15) && divides(360.0, *step_deg) && n_max_range <= max_cells) {
    *n = n_max_range;  // a full revolution, +-180 deg
    *lower_deg = -180.0;
    return;
  }
  *n = g.p(0.06) ? 1 : g.i(std::min(std::max(1, min_cells), n_cap), n_cap);
  const double width = *n * *step_deg;
  const double r = g.u();
  if (r < 0.3) *lower_deg = -0.5 * width;                      // symmetric
  else if (r < 0.9) *lower_deg = g.u(-180.0, 180.0 - width);   // asymmetric inside +-180
  else *lower_deg = g.u(-400.0, 300.0);                        // beyond +-180 (allowed)
}

sp::CircleObstacle tangentToLink(Gen& g, const sp::Robot& r, double clearance, double radius) {
  const sp::JointVector q(g.u(r.limits[0].lower, r.limits[0].upper), g.u(r.limits[1].lower, r.limits[1].upper));
  const sp::ArmPose pose = sp::forwardKinematics(r, q);
  const int link = g.i(0, 1);
  const sp::Point2 a = link == 0 ? sp::Point2::Zero() : pose.elbow;
  const sp::Point2 b = link == 0 ? pose.elbow : pose.tip;
  const sp::Point2 dir = (b - a).normalized();
  const sp::Point2 normal(-dir.y(), dir.x());
  const sp::Point2 foot = a + g.u() * (b - a);
  const double side = g.p(0.5) ? 1.0 : -1.0;
  const sp::Point2 c = foot + side * (radius + r.link_radius[link] + clearance) * normal;
  return sp::CircleObstacle{c.x(), c.y(), radius};
}

Case makeCase(std::uint64_t seed) {
  Gen g(seed);
  Case k;
  sp::Robot& r = k.cfg.robot;
  r.link_length = {g.u(0.05, 1.0), g.p(0.1) ? 0.0 : g.u(0.05, 1.0)};
  if (r.link_length[1] == 0.0) r.link_length[1] = r.link_length[0];  // equal links: the annulus has no hole
  r.link_radius = {g.p(0.5) ? 0.0 : g.u(0.0, 0.05), g.p(0.5) ? 0.0 : g.u(0.0, 0.05)};

  // Obstacle kinds first: an obstacle touching the base makes half the C-space touch zero margin,
  // which the reference can only call ambiguous at its full work cap per cell, so those cases
  // get small grids.
  const int n_obs = g.i(0, 10);
  std::string kinds;
  for (int o = 0; o < n_obs; ++o) {
    const double x = g.u();
    kinds += x < 0.40 ? 'r' : x < 0.55 ? 'o' : x < 0.75 ? 't' : x < 0.765 ? 'e' : x < 0.78 ? 'b'
           : x < 0.89 ? 'f' : x < 0.95 ? 'z' : 'a';
    if (o == 0 && kinds[0] == 'o') kinds[0] = 'r';  // nothing to overlap yet
  }
  const bool center = g.p(0.35);
  k.cfg.cspace.mode = center ? sp::CellMode::kCenter : sp::CellMode::kConservative;
  static const int kBudgets[] = {100, 400, 1600, 4000, 10000, 40000};
  int budget = kBudgets[g.i(0, center ? 3 : 5)];
  if (kinds.find('b') != std::string::npos) budget = std::min(budget, 200);
  double lower[2], step[2];
  int n[2];
  makeJoint(g, budget, 1, &lower[0], &n[0], &step[0]);
  makeJoint(g, std::max(1, budget / n[0]), budget / (4 * n[0]), &lower[1], &n[1], &step[1]);
  if (g.p(0.4)) {  // the same step for both joints
    step[1] = step[0];
    n[1] = std::max(1, std::min(n[1], static_cast<int>(std::floor(360.0 / step[0] + 1e-9))));
    n[1] = std::min(n[1], std::max(1, budget / n[0]));
  }
  for (int j = 0; j < 2; ++j) {
    r.limits[j] = sp::JointRange{sp::degToRad(lower[j]), sp::degToRad(lower[j] + n[j] * step[j])};
    k.cfg.step[j] = sp::degToRad(step[j]);
  }
  k.cfg.cspace.clearance = g.p(0.25) ? g.u(0.0, 0.02 * r.reach()) : 0.0;
  k.cfg.search.corner_cutting = g.p(0.7);
  k.cfg.cost = g.p(0.85) ? sp::CostModel::kJointDistance : sp::CostModel::kMotionTime;
  k.cfg.max_velocity = {g.u(0.5, 10.0), g.u(0.5, 10.0)};
  const double amax[2] = {g.u(1.0, 50.0), g.u(1.0, 50.0)};

  const double reach = r.reach();
  for (int o = 0; o < n_obs; ++o) {
    sp::CircleObstacle c;
    const char kind = kinds[static_cast<std::size_t>(o)];
    if (kind == 'r') {  // anywhere near the arm
      const double d = g.u(0.0, 1.2 * reach), a = g.u(0.0, sp::kTwoPi);
      c = sp::CircleObstacle{d * std::cos(a), d * std::sin(a), g.u(0.005, 0.2) * reach};
    } else if (kind == 'o') {  // overlapping the previous one
      const sp::CircleObstacle& prev = k.circles.back();
      const double a = g.u(0.0, sp::kTwoPi), d = g.u(0.0, 1.5 * prev.radius);
      c = sp::CircleObstacle{prev.x + d * std::cos(a), prev.y + d * std::sin(a), g.u(0.3, 1.2) * prev.radius + 1e-3};
    } else if (kind == 't') {  // tangent to a link at a random configuration
      c = tangentToLink(g, r, k.cfg.cspace.clearance, g.p(0.1) ? 0.0 : g.u(0.005, 0.15) * reach);
    } else if (kind == 'e') {  // enclosing the base
      const double rad = g.u(0.01, 0.5) * reach, d = g.u(0.0, 0.9) * rad, a = g.u(0.0, sp::kTwoPi);
      c = sp::CircleObstacle{d * std::cos(a), d * std::sin(a), rad};
    } else if (kind == 'b') {  // touching the base: the origin on its boundary
      const double rad = g.u(0.01, 0.3) * reach, a = g.u(0.0, sp::kTwoPi);
      c = sp::CircleObstacle{rad * std::cos(a), rad * std::sin(a), rad};
    } else if (kind == 'f') {  // far away
      const double rad = g.u(0.01, 0.5) * reach, d = reach + rad + g.u(0.01, 10.0) * reach, a = g.u(0.0, sp::kTwoPi);
      c = sp::CircleObstacle{d * std::cos(a), d * std::sin(a), rad};
    } else if (kind == 'z') {  // zero radius
      const double d = g.u(0.0, 1.1 * reach), a = g.u(0.0, sp::kTwoPi);
      c = sp::CircleObstacle{d * std::cos(a), d * std::sin(a), 0.0};
    } else {  // tangent to the outer reach circle of the capsule tips
      const double rad = g.u(0.005, 0.2) * reach, a = g.u(0.0, sp::kTwoPi);
      const double d = reach + rad + r.link_radius[1] + k.cfg.cspace.clearance;
      c = sp::CircleObstacle{d * std::cos(a), d * std::sin(a), rad};
    }
    k.circles.push_back(c);
  }
  k.kinds = kinds;

  sp::GridGeometry grid;
  sp::GridSpec spec = sp::GridSpec::fromRobot(r, 0.0);
  spec.step = k.cfg.step;
  const bool grid_ok = sp::GridGeometry::make(spec, &grid) == sp::Status::kOk;
  auto endpoint = [&](char* kind) {
    const double x = g.u();
    sp::JointVector q;
    for (int j = 0; j < 2; ++j) q[j] = g.u(r.limits[j].lower, r.limits[j].upper);
    if (!grid_ok || x < 0.5) {
      *kind = 'r';
    } else if (x < 0.65) {
      q = grid.centre(sp::Cell{g.i(0, grid.cols() - 1), g.i(0, grid.rows() - 1)});
      *kind = 'c';
    } else if (x < 0.85) {  // a boundary or a corner of cells
      const int j = g.i(0, 2);
      if (j != 1) q[0] = grid.edge(0, g.i(0, grid.cols()));
      if (j != 0) q[1] = grid.edge(1, g.i(0, grid.rows()));
      q[0] = std::min(std::max(q[0], r.limits[0].lower), r.limits[0].upper);
      q[1] = std::min(std::max(q[1], r.limits[1].lower), r.limits[1].upper);
      *kind = 'e';
    } else {  // on a joint limit
      const int j = g.i(0, 1);
      q[j] = g.p(0.5) ? r.limits[j].lower : r.limits[j].upper;
      *kind = 'l';
    }
    return q;
  };
  // Mostly collision-free endpoints (else most cases would end at kStartInCollision).
  const ref::RefRobot rr = toRef(r);
  const std::vector<ref::RefCircle> rc = toRef(k.circles);
  auto freeEndpoint = [&](char* kind) {
    sp::JointVector q = endpoint(kind);
    if (g.p(0.15)) return q;
    for (int tries = 0; tries < 40 && ref::refMargin(rr, rc, k.cfg.cspace.clearance, q.x(), q.y()) < 0.0; ++tries)
      q = endpoint(kind);
    return q;
  };
  char ks, kg;
  k.start = freeEndpoint(&ks);
  k.goal = g.p(0.05) ? k.start : freeEndpoint(&kg);
  if (k.goal == k.start) kg = '=';
  k.endpoint_kinds = std::string(1, ks) + kg;
#if SCARA_PROPERTY_HAS_TRAJECTORY
  k.limits.max_velocity = k.cfg.max_velocity;
  k.limits.max_acceleration = {amax[0], amax[1]};
#else
  (void)amax;
#endif
  return k;
}

struct Stats {
  int cases = 0;
  std::map<std::string, int> status;
  std::map<char, int> kinds;
  long long cells = 0, ambiguous = 0, blocked_within_tol = 0, free_unverified = 0;
  long long paths = 0, waypoints = 0, no_paths = 0, dijkstra_ref_set = 0;
  long long trajectories = 0, arcs = 0, traj_uncertified = 0, traj_samples = 0, traj_ulp = 0;
  long long segments_uncertified = 0;
  double max_gap = 0.0;
  int center_cost_sandwich = 0;
  double slowest = 0.0;
  int slowest_case = -1;
  double seconds = 0.0, t_traj = 0.0, t_ref_cspace = 0.0, t_plan = 0.0, t_path = 0.0, t_dijkstra = 0.0;
};

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// Builds the obstacle map incrementally: every circle added in a random order, with decoys
/// that are added and removed again, and some circles first placed elsewhere and moved.
template <typename P>
std::string buildIncrementally(Gen& g, const Case& k, P* planner) {
  auto& map = planner->obstacleMap();
  std::vector<sp::ObstacleId> decoys;
  std::vector<std::size_t> order(k.circles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[static_cast<std::size_t>(g.i(0, static_cast<int>(i) - 1))]);
  const double reach = k.cfg.robot.reach();
  for (std::size_t i : order) {
    if (g.p(0.3)) {
      sp::ObstacleId d;
      const double a = g.u(0.0, sp::kTwoPi), dist = g.u(0.0, reach);
      if (map.add(sp::CircleObstacle{dist * std::cos(a), dist * std::sin(a), g.u(0.01, 0.2) * reach}, &d) != sp::Status::kOk)
        return "decoy add failed";
      decoys.push_back(d);
    }
    sp::ObstacleId id;
    if (g.p(0.3)) {
      const double a = g.u(0.0, sp::kTwoPi), dist = g.u(0.0, reach);
      if (map.add(sp::CircleObstacle{dist * std::cos(a), dist * std::sin(a), g.u(0.01, 0.2) * reach}, &id) != sp::Status::kOk)
        return "add before move failed";
      if (map.move(id, k.circles[i]) != sp::Status::kOk) return "move failed";
    } else if (map.add(k.circles[i], &id) != sp::Status::kOk) {
      return "add failed";
    }
  }
  for (sp::ObstacleId d : decoys)
    if (map.remove(d) != sp::Status::kOk) return "decoy remove failed";
  if (map.obstacleCount() != k.circles.size()) return "obstacle count";
  return "";
}

/// Runs one case; returns "" or a description of every property it violates.
std::string checkCase(const Case& k, std::uint64_t case_seed, Stats* st) {
  std::ostringstream err;
  sp::Planner<> planner;
  const sp::Status cs = planner.configure(k.cfg);
  if (cs != sp::Status::kOk) return std::string("configure: ") + sp::toKey(cs);
  Gen g(splitmix(case_seed ^ 0x5A5A5A5Aull));
  const std::string built = buildIncrementally(g, k, &planner);
  if (!built.empty()) return built;

  const sp::GridGeometry& grid = planner.grid();
  const ref::RefRobot robot = toRef(k.cfg.robot);
  const std::vector<ref::RefCircle> circles = toRef(k.circles);
  const double clr = k.cfg.cspace.clearance;
  const bool conservative = k.cfg.cspace.mode == sp::CellMode::kConservative;
  const double s1 = k.cfg.step[0], s2 = k.cfg.step[1];
  const int n1 = grid.cols(), n2 = grid.rows();

  // 1. C-space.
  auto tp = std::chrono::steady_clock::now();
  const CSpaceAudit cs_audit = auditCSpace(planner.cspace(), k.cfg.step);
  st->t_ref_cspace += since(tp);
  st->cells += cs_audit.cells;
  st->ambiguous += cs_audit.ambiguous;
  st->blocked_within_tol += cs_audit.blocked_within_tol;
  st->free_unverified += cs_audit.free_unverified;
  if (!cs_audit.problems.empty()) return cs_audit.problems;
  const std::vector<bool>& core_blocked = cs_audit.core_blocked;
  const std::vector<bool>& ref_blocked = cs_audit.ref_blocked;
  const bool any_ambiguous = cs_audit.ambiguous > 0;

  // 2. Plan.
  sp::PathResult<> res;
  tp = std::chrono::steady_clock::now();
  const sp::Status status = planner.plan(k.start, k.goal, &res);
  st->t_plan += since(tp);
  ++st->status[sp::toKey(status)];
  const double m_start = ref::refMargin(robot, circles, clr, k.start.x(), k.start.y());
  const double m_goal = ref::refMargin(robot, circles, clr, k.goal.x(), k.goal.y());
  const bool joint_distance = k.cfg.cost == sp::CostModel::kJointDistance;
  auto dijkstra = [&](const std::vector<bool>& blocked, const std::function<bool(int, int)>& move_ok) {
    const auto t = std::chrono::steady_clock::now();
    ref::RefDijkstraResult d = ref::refDijkstra(n1, n2, s1, s2, blocked, static_cast<int>(res.start_cell),
                                                static_cast<int>(res.goal_cell), k.cfg.search.corner_cutting, move_ok);
    st->t_dijkstra += since(t);
    return d;
  };
  std::function<bool(int, int)> lenient, strict;
  if (!conservative) {
    lenient = refCentreMoveCheck(k.cfg.robot, k.circles, clr, s1, s2, false);
    strict = refCentreMoveCheck(k.cfg.robot, k.circles, clr, s1, s2, true);
  }
  if (m_start < -kRefTol && status != sp::Status::kStartInCollision)
    err << "start collides (margin " << m_start << ") but status " << sp::toKey(status) << "\n";
  if (m_start >= -kRefTol && m_goal < -kRefTol && status != sp::Status::kStartInCollision &&
      status != sp::Status::kGoalInCollision)
    err << "goal collides (margin " << m_goal << ") but status " << sp::toKey(status) << "\n";
  switch (status) {
    case sp::Status::kStartInCollision:
      if (m_start >= kRefTol) err << "start reported in collision, margin " << m_start << "\n";
      break;
    case sp::Status::kGoalInCollision:
      if (m_goal >= kRefTol) err << "goal reported in collision, margin " << m_goal << "\n";
      break;
    case sp::Status::kStartCellBlocked:
    case sp::Status::kGoalCellBlocked: {
      const sp::JointVector& q = status == sp::Status::kStartCellBlocked ? k.start : k.goal;
      sp::Cell cells[4];
      const int nc = grid.cellsContaining(q, cells);
      for (int i = 0; i < nc; ++i) {
        if (core_blocked[grid.id(cells[i]) - 1]) continue;
        if (conservative) {
          err << sp::toKey(status) << " but containing cell " << grid.id(cells[i]) << " is free\n";
        } else {
          const sp::JointVector c = grid.centre(cells[i]);
          const ref::RefSegmentCheck j = ref::refCheckSegment(robot, circles, clr + kDelta, q.x(), q.y(), c.x(), c.y());
          if (j.collision_free) err << sp::toKey(status) << " but the join to free cell " << grid.id(cells[i]) << " is free\n";
        }
      }
      break;
    }
    case sp::Status::kNoPath: {
      ++st->no_paths;
      const ref::RefDijkstraResult d = dijkstra(core_blocked, lenient);
      if (d.found) {
        if (conservative || dijkstra(core_blocked, strict).found)
          err << "no_path but the reference finds a path of cost " << d.cost << "\n";
      }
      if (conservative && d.reachable != res.reachable_cells)
        err << "no_path reachable cells " << res.reachable_cells << " vs flood fill " << d.reachable << "\n";
      break;
    }
    case sp::Status::kOk: {
      ++st->paths;
      const auto& w = res.waypoints;
      st->waypoints += static_cast<long long>(w.size());
      tp = std::chrono::steady_clock::now();
      const std::string path_problem = auditPath(k.cfg.robot, k.circles, clr, w, k.start, k.goal, &st->segments_uncertified);
      st->t_path += since(tp);
      if (!path_problem.empty()) err << path_problem << "\n";
      for (std::size_t i = 0; i < res.cell_ids.size(); ++i) {
        sp::Cell c;
        if (!grid.cellOfId(res.cell_ids[i], &c)) { err << "bad cell id\n"; break; }
        if (core_blocked[res.cell_ids[i] - 1]) err << "path through blocked cell " << res.cell_ids[i] << "\n";
        if (i == 0) continue;
        sp::Cell pc;
        grid.cellOfId(res.cell_ids[i - 1], &pc);
        const int dc = c.col - pc.col, dr = c.row - pc.row;
        if (std::abs(dc) > 1 || std::abs(dr) > 1 || (dc == 0 && dr == 0)) err << "path cells not adjacent\n";
        if (!k.cfg.search.corner_cutting && dc != 0 && dr != 0 &&
            (core_blocked[grid.id(sp::Cell{pc.col + dc, pc.row}) - 1] ||
             core_blocked[grid.id(sp::Cell{pc.col, pc.row + dr}) - 1]))
          err << "corner cut with corner_cutting off\n";
      }
#if SCARA_PROPERTY_HAS_TRAJECTORY
      {
        // The trajectory layer on top of the path: shorten, blend, time; all of it audited.
        tp = std::chrono::steady_clock::now();
        const auto checker = sp::makeCollisionChecker(planner.cspace());
        sp::Buffer<sp::JointVector, 0> shortened;
        const sp::Status ss = sp::shortenPath(checker, w, sp::ShortcutOptions{}, &shortened);
        sp::BlendedPath<> blended;
        sp::Trajectory<> traj;
        if (ss != sp::Status::kOk) {
          err << "shortenPath: " << sp::toKey(ss) << "\n";
        } else {
          const std::string sp_problem =
              auditPath(k.cfg.robot, k.circles, clr, shortened, k.start, k.goal, &st->segments_uncertified);
          if (!sp_problem.empty()) err << "shortened " << sp_problem << "\n";
          const sp::Status bs = sp::blendPath(checker, shortened, sp::BlendOptions{}, &blended);
          const sp::Status ts = bs == sp::Status::kOk
                                    ? sp::timeParameterize(blended, k.limits, sp::TimingOptions{}, &traj)
                                    : bs;
          if (ts != sp::Status::kOk) {
            err << "blendPath/timeParameterize: " << sp::toKey(ts) << "\n";
          } else {
            const TrajectoryAudit ta = auditTrajectory(k.cfg.robot, k.circles, clr, k.start, k.goal, blended, traj, k.limits);
            ++st->trajectories;
            st->arcs += ta.arcs;
            st->traj_uncertified += ta.uncertified;
            st->traj_samples += ta.samples;
            st->traj_ulp += ta.limit_ulp_excursions;
            st->max_gap = std::max(st->max_gap, ta.max_gap);
            if (!ta.problems.empty()) err << ta.problems;
          }
        }
        st->t_traj += since(tp);
      }
#endif
      if (!joint_distance) break;  // refDijkstra prices moves by joint distance only
      const double tol = 1e-9 * (1.0 + res.cost);
      const ref::RefDijkstraResult d = dijkstra(core_blocked, lenient);
      if (!d.found) {
        err << "path found but the reference finds none\n";
      } else if (conservative) {
        if (std::fabs(d.cost - res.cost) > tol) err << "cost " << res.cost << " vs Dijkstra " << d.cost << "\n";
        if (!any_ambiguous && cs_audit.blocked_within_tol == 0 && !ref_blocked[res.start_cell - 1] && !ref_blocked[res.goal_cell - 1]) {
          ++st->dijkstra_ref_set;
          const ref::RefDijkstraResult dr = dijkstra(ref_blocked, nullptr);
          if (!dr.found || std::fabs(dr.cost - res.cost) > tol)
            err << "cost " << res.cost << " vs Dijkstra on the reference's C-space " << dr.cost << "\n";
        }
      } else if (std::fabs(d.cost - res.cost) > tol) {
        // Centre mode: the core's certified move check may refuse a move that only grazes
        // within the tolerance; then its cost must lie between the lenient and strict optima.
        ++st->center_cost_sandwich;
        const ref::RefDijkstraResult ds = dijkstra(core_blocked, strict);
        if (res.cost < d.cost - tol || (ds.found && res.cost > ds.cost + tol))
          err << "cost " << res.cost << " outside [lenient " << d.cost << ", strict "
              << (ds.found ? ds.cost : -1.0) << "]\n";
      }
      break;
    }
    default:
      err << "unexpected status " << sp::toKey(status) << "\n";
  }
  return err.str();
}

std::string describe(const Case& k) {
  std::ostringstream o;
  o.precision(17);
  const sp::Robot& r = k.cfg.robot;
  o << "robot L=(" << r.link_length[0] << ", " << r.link_length[1] << ") r=(" << r.link_radius[0] << ", "
    << r.link_radius[1] << ") limits_deg=[[" << sp::radToDeg(r.limits[0].lower) << ", "
    << sp::radToDeg(r.limits[0].upper) << "], [" << sp::radToDeg(r.limits[1].lower) << ", "
    << sp::radToDeg(r.limits[1].upper) << "]] step_deg=(" << sp::radToDeg(k.cfg.step[0]) << ", "
    << sp::radToDeg(k.cfg.step[1]) << ") mode=" << sp::toString(k.cfg.cspace.mode)
    << " clearance=" << k.cfg.cspace.clearance << " corner_cutting=" << k.cfg.search.corner_cutting
    << " cost=" << sp::toString(k.cfg.cost) << " vmax=(" << k.cfg.max_velocity[0] << ", " << k.cfg.max_velocity[1] << ")"
#if SCARA_PROPERTY_HAS_TRAJECTORY
    << " amax=(" << k.limits.max_acceleration[0] << ", " << k.limits.max_acceleration[1] << ")"
#endif
    << "\n  obstacles (" << k.kinds << "):";
  for (const sp::CircleObstacle& c : k.circles) o << " {" << c.x << ", " << c.y << ", " << c.radius << "}";
  o << "\n  start=(" << k.start.x() << ", " << k.start.y() << ") goal=(" << k.goal.x() << ", " << k.goal.y()
    << ") [" << k.endpoint_kinds << "]";
  return o.str();
}

TEST(Property, RandomScenariosAgreeWithReference) {
  const BatchParams prm = g_params;
  std::printf("[ property ] SCARA_PROPERTY_SEED=%" PRIu64 " SCARA_PROPERTY_FIRST=%d SCARA_PROPERTY_CASES=%d\n", prm.seed,
              prm.first, prm.cases);
  Stats st;
  int failures = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = prm.first; i < prm.first + prm.cases; ++i) {
    const std::uint64_t case_seed = splitmix(prm.seed * 0x100000001B3ull + static_cast<std::uint64_t>(i));
    const Case k = makeCase(case_seed);
    for (char c : k.kinds) ++st.kinds[c];
    if (std::getenv("SCARA_PROPERTY_VERBOSE")) std::printf("case %d\n  %s\n", i, describe(k).c_str());
    const auto tc = std::chrono::steady_clock::now();
    const std::string problem = checkCase(k, case_seed, &st);
    const double dt = since(tc);
    if (dt > st.slowest) {
      st.slowest = dt;
      st.slowest_case = i;
    }
    ++st.cases;
    if (!problem.empty()) {
      ++failures;
      ADD_FAILURE() << "case " << i << " (replay: --seed=" << prm.seed << " --first=" << i << " --cases=1)\n  "
                    << describe(k) << "\n" << problem;
      if (failures >= 20) {
        ADD_FAILURE() << "stopping after 20 failing cases";
        break;
      }
    }
  }
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ property ] %d cases in %.1f s (%.1f cases/s), %lld cells, %lld ambiguous, %lld core-blocked within "
              "tolerance, %lld core-free cells the reference could not decide\n",
              st.cases, st.seconds, st.cases / st.seconds, st.cells, st.ambiguous, st.blocked_within_tol,
              st.free_unverified);
  std::printf("[ property ] %lld paths (%lld waypoints), %lld no_path, %lld Dijkstra runs on the reference's own "
              "C-space, %d centre-mode cost sandwiches\n",
              st.paths, st.waypoints, st.no_paths, st.dijkstra_ref_set, st.center_cost_sandwich);
  std::printf("[ property ] %lld path/shortened segments the reference could neither certify nor refute\n",
              st.segments_uncertified);
  std::printf("[ property ] %lld trajectories (%lld arcs, %lld samples), %lld pieces the reference could not certify, "
              "%lld samples beyond a joint limit by <= 1e-12 rad, largest piece junction gap %.3g rad\n",
              st.trajectories, st.arcs, st.traj_samples, st.traj_uncertified, st.traj_ulp, st.max_gap);
  std::printf("[ property ] time: reference C-space %.1f s, plan %.1f s, path checks %.1f s, Dijkstra %.1f s, "
              "trajectory layer + audit %.1f s\n",
              st.t_ref_cspace, st.t_plan, st.t_path, st.t_dijkstra, st.t_traj);
  std::printf("[ property ] slowest case %d: %.2f s\n", st.slowest_case, st.slowest);
  std::printf("[ property ] statuses:");
  for (const auto& kv : st.status) std::printf(" %s=%d", kv.first.c_str(), kv.second);
  std::printf("\n[ property ] obstacle kinds:");
  for (const auto& kv : st.kinds) std::printf(" %c=%d", kv.first, kv.second);
  std::printf("  (r random, o overlapping, t tangent, e enclosing base, b touching base, f far, z zero radius, a reach-tangent)\n");
  if (prm.cases >= 200) {  // the generator must exercise successes and failures alike
    EXPECT_GT(st.status["ok"], prm.cases / 10);
    EXPECT_GT(st.status["no_path"], 0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (!scara_property::readBatchParams(argc, argv, "SCARA_PROPERTY", &g_params)) return 2;
  return RUN_ALL_TESTS();
}
