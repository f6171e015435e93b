// Randomised property tests of polygons, boxes and the keep-in fence against the independent
// reference (test/reference/reference.hpp). Each case is a random robot (link lengths, link
// radii), clearance, cell mode, grid step (6, 3, 2, 1 or 0.5 deg; the finer steps on fewer
// cases and smaller joint windows) and scene: convex polygons, star-shaped and L-shaped
// (non-convex) polygons, rotated boxes, circles, and in 40% of the cases a fence (a rectangle,
// star or L around the base), some cases a fence alone, and boundary cases (a box along a link
// at a random configuration, touching it; a vertex on a link's axis; a polygon enclosing the
// base; 64 vertices; a tiny box). Checked for every case:
//  1. C-space: an ObstacleMap<> filled by add() in a random order (with decoys added and
//     removed again, and shapes moved into place), cell for cell against the
//     reference's rigorous subdivision (conservative) or centre test: no false free cell, no
//     false blocked cell beyond the tolerance (see property_support.hpp); the Planner's map
//     built by setObstacles() has the same cells;
//  2. plan(): its status against the exact endpoint margins; every path is certified
//     collision-free by the reference (refCheckSegment per segment), runs through free,
//     8-connected cells, and costs what refDijkstra finds on the core's cells; in conservative
//     mode without ambiguous cells, status and cost also agree with refDijkstra on the
//     reference's own C-space; every no_path has no reference path.
//
// Seed and count: SCARA_POLYGON_SEED / SCARA_POLYGON_CASES / SCARA_POLYGON_FIRST, or
// --seed=S --cases=N --first=F after the gtest flags. Case i of seed S is generated from (S, i)
// alone: replay one with --seed=S --first=i --cases=1. Case i's grid step is the i % 40-th of
// a cycle of 20 x 6 deg, 10 x 3, 6 x 2, 3 x 1 and 1 x 0.5 deg.
#include <gtest/gtest.h>

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "property/polygon_support.hpp"

namespace {

using namespace scara_property;

BatchParams g_params{20261220, 80};

double stepOfCase(int i) {
  const int k = i % 40;
  return k < 20 ? 6.0 : k < 30 ? 3.0 : k < 36 ? 2.0 : k < 39 ? 1.0 : 0.5;
}

struct Case {
  sp::PlannerConfig cfg;
  PolygonScene scene;
  sp::JointVector start, goal;
  double step_deg = 6.0;
};

Case makeCase(std::uint64_t seed, double step_deg) {
  ShapeGen g(seed);
  Case k;
  k.step_deg = step_deg;
  sp::Robot& r = k.cfg.robot;
  r.link_length = {g.u(0.2, 0.5), g.u(0.15, 0.45)};
  r.link_radius = {g.p(0.5) ? 0.0 : g.u(0.002, 0.03), g.p(0.5) ? 0.0 : g.u(0.002, 0.03)};
  k.cfg.cspace.clearance = g.p(0.3) ? g.u(0.001, 0.02) : 0.0;
  k.cfg.cspace.mode = g.p(0.6) ? sp::CellMode::kConservative : sp::CellMode::kCenter;
  k.cfg.search.corner_cutting = g.p(0.7);
  // Joint windows: multiples of 6 deg (so of every step), smaller for the fine steps.
  for (int j = 0; j < 2; ++j) {
    const int units = step_deg >= 2.0 ? g.i(20, 50) : step_deg >= 1.0 ? g.i(10, 16) : g.i(8, 12);
    const double width = 6.0 * units;
    const double centre = step_deg >= 2.0 ? g.u(-30.0, 30.0) : g.u(-150.0, 150.0);
    double lo = std::max(-180.0, std::min(centre - 0.5 * width, 180.0 - width));
    r.limits[j] = sp::JointRange{sp::degToRad(lo), sp::degToRad(lo + width)};
    k.cfg.step[j] = sp::degToRad(step_deg);
  }
  const double reach = r.reach();
  const bool fence = g.p(0.4);
  const int n_obs = fence && g.p(0.25) ? 0 : g.i(1, 6);
  for (int o = 0; o < n_obs; ++o)
    k.scene.shapes.push_back(g.p(0.15) ? g.special(r, k.cfg.cspace.clearance) : g.obstacle(reach));
  if (fence) k.scene.shapes.push_back(g.fence(reach));
  // Mostly collision-free endpoints.
  const ref::RefRobot rr = toRef(r);
  const ref::RefWorld world = k.scene.world();
  auto endpoint = [&]() {
    sp::JointVector q;
    for (int tries = 0; tries < 100; ++tries) {
      q = sp::JointVector(g.u(r.limits[0].lower, r.limits[0].upper), g.u(r.limits[1].lower, r.limits[1].upper));
      if (g.p(0.05) || ref::refMargin(rr, world, k.cfg.cspace.clearance, q.x(), q.y()) > 0.0) break;
    }
    return q;
  };
  k.start = endpoint();
  k.goal = endpoint();
  return k;
}

std::string describe(const Case& k) {
  std::ostringstream o;
  o.precision(17);
  const sp::Robot& r = k.cfg.robot;
  o << "robot L=(" << r.link_length[0] << ", " << r.link_length[1] << ") r=(" << r.link_radius[0] << ", "
    << r.link_radius[1] << ") limits_deg=[[" << sp::radToDeg(r.limits[0].lower) << ", "
    << sp::radToDeg(r.limits[0].upper) << "], [" << sp::radToDeg(r.limits[1].lower) << ", "
    << sp::radToDeg(r.limits[1].upper) << "]] step_deg=" << k.step_deg << " mode=" << sp::toString(k.cfg.cspace.mode)
    << " clearance=" << k.cfg.cspace.clearance << " corner_cutting=" << k.cfg.search.corner_cutting << "\n"
    << "  shapes (" << k.scene.kinds() << "):\n" << k.scene.describe() << "  start=(" << k.start.x() << ", "
    << k.start.y() << ") goal=(" << k.goal.x() << ", " << k.goal.y() << ") rad";
  return o.str();
}

struct Stats {
  int cases = 0;
  std::map<std::string, int> status;
  std::map<double, int> steps;
  std::map<char, int> kinds;
  long long cells = 0, blocked = 0, ambiguous = 0, blocked_within_tol = 0, free_unverified = 0;
  long long paths = 0, ref_set_checks = 0, uncertified = 0;
  double t_ref = 0.0;
};

std::string checkCase(const Case& k, std::uint64_t case_seed, Stats* st) {
  std::ostringstream err;
  err.precision(17);
  const std::vector<sp::Shape> shapes = k.scene.coreShapes();
  const ref::RefWorld world = k.scene.world();
  const ref::RefRobot robot = toRef(k.cfg.robot);
  const double clr = k.cfg.cspace.clearance;
  const bool conservative = k.cfg.cspace.mode == sp::CellMode::kConservative;

  // 1. The map, filled one shape at a time in a random order.
  sp::GridSpec spec = sp::GridSpec::fromRobot(k.cfg.robot, 0.0);
  spec.step = k.cfg.step;
  sp::GridGeometry grid;
  if (sp::GridGeometry::make(spec, &grid) != sp::Status::kOk) return "grid";
  sp::ObstacleMap<> map;
  if (map.configure(k.cfg.robot, grid, k.cfg.cspace) != sp::Status::kOk) return "map configure";
  ShapeGen g(splitmix(case_seed ^ 0x77));
  std::vector<std::size_t> order(shapes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[static_cast<std::size_t>(g.i(0, static_cast<int>(i) - 1))]);
  // Decoys added and removed again, and some shapes first placed as another shape and moved,
  // so that the cells are the product of the incremental code.
  std::vector<sp::ObstacleId> decoys;
  const double reach = k.cfg.robot.reach();
  for (std::size_t i : order) {
    if (g.p(0.3)) {
      sp::ObstacleId d;
      if (map.add(g.obstacle(reach).core, &d) != sp::Status::kOk) return "decoy add failed";
      decoys.push_back(d);
    }
    sp::Status s;
    if (g.p(0.3)) {
      sp::ObstacleId id;
      if (map.add(g.obstacle(reach).core, &id) != sp::Status::kOk) return "add before move failed";
      s = map.move(id, shapes[i]);
    } else {
      s = map.add(shapes[i]);
    }
    if (s != sp::Status::kOk) {
      err << "add or move of shape " << i << " (" << k.scene.shapes[i].kind << "): " << sp::toKey(s)
          << " (shape error " << sp::toString(sp::shapeError(shapes[i])) << ")\n";
      return err.str();
    }
  }
  for (sp::ObstacleId d : decoys)
    if (map.remove(d) != sp::Status::kOk) return "decoy remove failed";
  if (map.obstacleCount() != shapes.size()) return "obstacle count";
  const auto t0 = std::chrono::steady_clock::now();
  const CSpaceAudit audit = auditCSpaceWorld(map, k.cfg.step, world);
  st->t_ref += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  st->cells += audit.cells;
  st->ambiguous += audit.ambiguous;
  st->blocked_within_tol += audit.blocked_within_tol;
  st->free_unverified += audit.free_unverified;
  for (bool b : audit.core_blocked) st->blocked += b;
  if (!audit.problems.empty()) return audit.problems;

  // 2. The planner, from setObstacles().
  sp::Planner<> planner;
  if (planner.configure(k.cfg) != sp::Status::kOk) return "planner configure";
  std::size_t bad = 0;
  const sp::Status ss = planner.setObstacles(shapes.data(), shapes.size(), &bad);
  if (ss != sp::Status::kOk) {
    err << "setObstacles: " << sp::toKey(ss) << " at " << bad << "\n";
    return err.str();
  }
  sp::PathResult<> res;
  const sp::Status status = planner.plan(k.start, k.goal, &res);
  ++st->status[sp::toKey(status)];
  const auto& pmap = planner.cspace();
  for (int row = 0; row < grid.rows(); ++row) {
    for (int col = 0; col < grid.cols(); ++col) {
      const sp::Cell c{col, row};
      if (pmap.blocked(grid.index(c)) != audit.core_blocked[grid.id(c) - 1]) {
        err << "the planner's cell " << grid.id(c) << " differs from the map filled by add()\n";
        return err.str();
      }
    }
  }
  const double m_start = ref::refMargin(robot, world, clr, k.start.x(), k.start.y());
  const double m_goal = ref::refMargin(robot, world, clr, k.goal.x(), k.goal.y());
  if (m_start < -kRefTol && status != sp::Status::kStartInCollision)
    err << "start collides (reference margin " << m_start << ") but status " << sp::toKey(status) << "\n";
  if (m_start >= -kRefTol && m_goal < -kRefTol && status != sp::Status::kStartInCollision &&
      status != sp::Status::kGoalInCollision)
    err << "goal collides (reference margin " << m_goal << ") but status " << sp::toKey(status) << "\n";
  const int n1 = grid.cols(), n2 = grid.rows();
  const double s1 = k.cfg.step[0], s2 = k.cfg.step[1];
  std::function<bool(int, int)> lenient, strict;
  if (!conservative) {
    lenient = refCentreMoveCheckWorld(k.cfg.robot, world, clr, s1, s2, false);
    strict = refCentreMoveCheckWorld(k.cfg.robot, world, clr, s1, s2, true);
  }
  auto dijkstra = [&](const std::vector<bool>& blocked, const std::function<bool(int, int)>& ok) {
    return ref::refDijkstra(n1, n2, s1, s2, blocked, static_cast<int>(res.start_cell), static_cast<int>(res.goal_cell),
                            k.cfg.search.corner_cutting, ok);
  };
  const bool ref_set_usable = conservative && audit.ambiguous == 0 && audit.blocked_within_tol == 0;
  switch (status) {
    case sp::Status::kStartInCollision:
      if (m_start >= kRefTol) err << "start reported in collision, reference margin " << m_start << "\n";
      break;
    case sp::Status::kGoalInCollision:
      if (m_goal >= kRefTol) err << "goal reported in collision, reference margin " << m_goal << "\n";
      break;
    case sp::Status::kStartCellBlocked:
    case sp::Status::kGoalCellBlocked: {
      const sp::JointVector& q = status == sp::Status::kStartCellBlocked ? k.start : k.goal;
      sp::Cell cells[4];
      const int nc = grid.cellsContaining(q, cells);
      for (int i = 0; i < nc; ++i) {
        if (audit.core_blocked[grid.id(cells[i]) - 1]) continue;
        if (conservative) {
          err << sp::toKey(status) << " but containing cell " << grid.id(cells[i]) << " is free\n";
        } else {
          const sp::JointVector c = grid.centre(cells[i]);
          if (ref::refCheckSegment(robot, world, clr + kDelta, q.x(), q.y(), c.x(), c.y()).collision_free)
            err << sp::toKey(status) << " but the join to free cell " << grid.id(cells[i]) << " is free\n";
        }
      }
      break;
    }
    case sp::Status::kNoPath: {
      const ref::RefDijkstraResult d = dijkstra(audit.core_blocked, lenient);
      if (d.found && (conservative || dijkstra(audit.core_blocked, strict).found))
        err << "no_path but the reference finds a path of cost " << d.cost << "\n";
      if (conservative && d.reachable != res.reachable_cells)
        err << "no_path reachable cells " << res.reachable_cells << " vs flood fill " << d.reachable << "\n";
      if (ref_set_usable && !audit.ref_blocked[res.start_cell - 1] && !audit.ref_blocked[res.goal_cell - 1]) {
        ++st->ref_set_checks;
        const ref::RefDijkstraResult dr = dijkstra(audit.ref_blocked, nullptr);
        if (dr.found) err << "no_path but Dijkstra on the reference's C-space finds cost " << dr.cost << "\n";
      }
      break;
    }
    case sp::Status::kOk: {
      ++st->paths;
      const std::string pp = auditPathWorld(k.cfg.robot, world, clr, res.waypoints, k.start, k.goal, &st->uncertified);
      if (!pp.empty()) err << pp << "\n";
      for (std::size_t i = 0; i < res.cell_ids.size(); ++i) {
        if (audit.core_blocked[res.cell_ids[i] - 1]) err << "path through blocked cell " << res.cell_ids[i] << "\n";
        if (i == 0) continue;
        const int a = static_cast<int>(res.cell_ids[i - 1]) - 1, b = static_cast<int>(res.cell_ids[i]) - 1;
        const int dc = b % n1 - a % n1, dr = b / n1 - a / n1;
        if (std::abs(dc) > 1 || std::abs(dr) > 1 || (dc == 0 && dr == 0)) err << "path cells not adjacent\n";
      }
      const double tol = 1e-9 * (1.0 + res.cost);
      const ref::RefDijkstraResult d = dijkstra(audit.core_blocked, lenient);
      if (!d.found) {
        err << "path found but the reference finds none\n";
      } else if (conservative) {
        if (std::fabs(d.cost - res.cost) > tol) err << "cost " << res.cost << " vs Dijkstra " << d.cost << "\n";
        if (ref_set_usable && !audit.ref_blocked[res.start_cell - 1] && !audit.ref_blocked[res.goal_cell - 1]) {
          ++st->ref_set_checks;
          const ref::RefDijkstraResult dr = dijkstra(audit.ref_blocked, nullptr);
          if (!dr.found || std::fabs(dr.cost - res.cost) > tol)
            err << "cost " << res.cost << " vs Dijkstra on the reference's C-space " << dr.cost << "\n";
        }
      } else if (std::fabs(d.cost - res.cost) > tol) {
        const ref::RefDijkstraResult ds = dijkstra(audit.core_blocked, strict);
        if (res.cost < d.cost - tol || (ds.found && res.cost > ds.cost + tol))
          err << "cost " << res.cost << " outside [lenient " << d.cost << ", strict " << (ds.found ? ds.cost : -1.0)
              << "]\n";
      }
      break;
    }
    default:
      err << "unexpected status " << sp::toKey(status) << "\n";
  }
  return err.str();
}

TEST(PolygonProperty, RandomPolygonScenesAgreeWithReference) {
  const BatchParams prm = g_params;
  std::printf("[ polygon ] SCARA_POLYGON_SEED=%" PRIu64 " SCARA_POLYGON_FIRST=%d SCARA_POLYGON_CASES=%d\n", prm.seed,
              prm.first, prm.cases);
  Stats st;
  int failures = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = prm.first; i < prm.first + prm.cases; ++i) {
    const std::uint64_t case_seed = splitmix(prm.seed * 0x100000001B3ull + static_cast<std::uint64_t>(i));
    const Case k = makeCase(case_seed, stepOfCase(i));
    ++st.steps[k.step_deg];
    for (char c : k.scene.kinds()) ++st.kinds[c];
    if (std::getenv("SCARA_POLYGON_VERBOSE")) std::printf("case %d\n  %s\n", i, describe(k).c_str());
    const std::string problem = checkCase(k, case_seed, &st);
    ++st.cases;
    if (!problem.empty()) {
      ++failures;
      ADD_FAILURE() << "case " << i << " (replay: --seed=" << prm.seed << " --first=" << i << " --cases=1)\n  "
                    << describe(k) << "\n" << problem;
      if (failures >= 10) {
        ADD_FAILURE() << "stopping after 10 failing cases";
        break;
      }
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ polygon ] %d cases in %.1f s (reference C-space %.1f s): %lld cells, %lld blocked, %lld ambiguous, "
              "%lld core-blocked within tolerance, %lld core-free cells the reference could not decide\n",
              st.cases, secs, st.t_ref, st.cells, st.blocked, st.ambiguous, st.blocked_within_tol, st.free_unverified);
  std::printf("[ polygon ] %lld paths, %lld Dijkstra runs on the reference's own C-space, %lld segments neither "
              "certified nor refuted\n[ polygon ] statuses:",
              st.paths, st.ref_set_checks, st.uncertified);
  for (const auto& kv : st.status) std::printf(" %s=%d", kv.first.c_str(), kv.second);
  std::printf("\n[ polygon ] steps (deg):");
  for (const auto& kv : st.steps) std::printf(" %g x %d", kv.first, kv.second);
  std::printf("\n[ polygon ] shapes:");
  for (const auto& kv : st.kinds) std::printf(" %c=%d", kv.first, kv.second);
  std::printf("  (c convex, s star, l L-shaped, b box, o circle, k fence, v vertex on a link, e enclosing the base, "
              "g 64 vertices, t tiny box)\n");
  if (prm.cases >= 40) {  // the generator must reach paths and refusals alike
    EXPECT_GT(st.status["ok"], prm.cases / 10);
    EXPECT_GT(st.blocked, 0);
  }
}

// Long straight motions (up to 120 deg per joint, what shortening tries), each shape on its
// own: a motion the core proves free is proven free by the reference, and a motion the
// reference finds a collision on is refused. Motions the reference proves clear by 1 mm are
// also proven free by the core (its bounds are not hopelessly loose).
TEST(PolygonProperty, LongMotionsTheCoreProvesFreeAreFreeByTheReference) {
  const BatchParams prm = g_params;
  int proven = 0, refused = 0, clear_by_a_mm = 0, clear_proven = 0, failures = 0;
  for (int i = prm.first; i < prm.first + prm.cases && failures < 10; ++i) {
    const std::uint64_t case_seed = splitmix(prm.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(i));
    const Case k = makeCase(case_seed, 6.0);
    const sp::Robot& r = k.cfg.robot;
    const double clr = k.cfg.cspace.clearance;
    const ref::RefRobot rr = toRef(r);
    ShapeGen g(case_seed ^ 0xA5A5A5A5ull);
    for (const SceneShape& s : k.scene.shapes) {
      if (s.kind == 'o') continue;  // circles have their own closed-form check and tests
      ref::RefWorld one;
      one.polygons.push_back(s.poly);
      for (int m = 0; m < 8; ++m) {
        const sp::JointVector a(g.u(r.limits[0].lower, r.limits[0].upper), g.u(r.limits[1].lower, r.limits[1].upper));
        const sp::JointVector d(sp::degToRad(g.u(-120.0, 120.0)), sp::degToRad(g.u(-120.0, 120.0)));
        const sp::JointVector b = a + d;
        const bool core_free = sp::motionFree(r, s.core, clr, a, b);
        const ref::RefSegmentCheck c = ref::refCheckSegment(rr, one, clr, a.x(), a.y(), b.x(), b.y());
        const bool witness = !c.collision_free && !c.work_cap_hit;
        if (core_free) ++proven;
        else ++refused;
        if (c.collision_free && c.min_margin_lower_bound > 1e-3) {
          ++clear_by_a_mm;
          if (core_free) ++clear_proven;
        }
        if (core_free && witness) {
          ++failures;
          ADD_FAILURE() << "case " << i << " motion " << m << ": the core proves free what collides at t = "
                        << c.witness_t << " (margin " << c.witness_margin << ")\n  " << describe(k) << "\n  a=("
                        << a.x() << ", " << a.y() << ") b=(" << b.x() << ", " << b.y() << ") shape " << s.kind;
        }
      }
    }
  }
  std::printf("[ polygon ] long motions: %d proven free, %d refused; of %d the reference proves clear by 1 mm, the "
              "core proves %d free\n",
              proven, refused, clear_by_a_mm, clear_proven);
  if (prm.cases >= 40) {
    EXPECT_GT(proven, 0);
    EXPECT_GT(refused, 0);
    EXPECT_EQ(clear_proven, clear_by_a_mm);
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (!scara_property::readBatchParams(argc, argv, "SCARA_POLYGON", &g_params)) return 2;
  return RUN_ALL_TESTS();
}
