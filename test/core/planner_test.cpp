// Planning end to end against independent references: grid optimality versus a plain Dijkstra,
// exact continuous collision-freedom of every returned path, exact endpoints, limits, every
// "no path" confirmed by a flood fill, and precise statuses.
#include <random>

#include "test_support.hpp"

namespace {
using namespace scara_test;

struct Outcome {
  sp::Status status;
  sp::PathResult<> path;
  std::vector<bool> blocked;
  sp::GridGeometry grid;
};

Outcome planScenario(const sp::Scenario& s, sp::CellMode mode, bool corner_cutting = true,
                     sp::SearchAlgorithm algorithm = sp::SearchAlgorithm::kAuto) {
  sp::PlannerConfig cfg;
  cfg.search.algorithm = algorithm;
  cfg.robot = s.robot;
  cfg.step = s.step;
  cfg.cspace.mode = mode;
  cfg.cspace.clearance = s.clearance;
  cfg.search.corner_cutting = corner_cutting;
  sp::Planner<> p;
  Outcome o;
  EXPECT_EQ(p.configure(cfg), sp::Status::kOk);
  EXPECT_EQ(p.setObstacles(s.obstacles.data(), s.obstacles.size()), sp::Status::kOk);
  o.status = p.plan(s.start, *s.goal, &o.path);
  o.blocked = blockedById(p.cspace());
  o.grid = p.grid();
  return o;
}

/// Checks one outcome against the references; returns a description of the first problem.
std::string audit(const sp::Scenario& s, sp::CellMode mode, bool corner_cutting, const Outcome& o) {
  const ref::RefRobot robot = toRef(s.robot);
  const auto circles = toRef(s.obstacles);
  const double margin_start = ref::refMargin(robot, circles, s.clearance, s.start.x(), s.start.y());
  const double margin_goal = ref::refMargin(robot, circles, s.clearance, s.goal->x(), s.goal->y());
  const bool conservative = mode == sp::CellMode::kConservative;
  const int n1 = o.grid.cols(), n2 = o.grid.rows();
  const double s1 = o.grid.step(0), s2 = o.grid.step(1);
  switch (o.status) {
    case sp::Status::kStartInCollision:
      return margin_start < 1e-9 ? "" : "start reported in collision but margin " + std::to_string(margin_start);
    case sp::Status::kGoalInCollision:
      if (margin_start < -1e-9) return "start collides but goal reported";
      return margin_goal < 1e-9 ? "" : "goal reported in collision but margin " + std::to_string(margin_goal);
    case sp::Status::kStartCellBlocked:
    case sp::Status::kGoalCellBlocked: {
      const bool is_start = o.status == sp::Status::kStartCellBlocked;
      const sp::CellId id = is_start ? o.path.start_cell : o.path.goal_cell;
      if (id == 0 || !o.blocked[id - 1]) {
        // Only centre mode may refuse a free cell: when the join to its centre is not free.
        if (conservative) return "cell reported blocked but it is free";
      }
      return "";
    }
    case sp::Status::kNoPath: {
      std::function<bool(int, int)> move_ok;
      if (!conservative) move_ok = ref::refCenterSegmentMoveOk(robot, circles, s.clearance, s1, s2);
      const ref::RefDijkstraResult d = ref::refDijkstra(n1, n2, s1, s2, o.blocked, static_cast<int>(o.path.start_cell),
                                                        static_cast<int>(o.path.goal_cell), corner_cutting, move_ok);
      if (d.found) return "no_path reported but Dijkstra finds cost " + std::to_string(d.cost);
      if (conservative && d.reachable != o.path.reachable_cells)
        return "reachable cells " + std::to_string(o.path.reachable_cells) + " vs flood fill " + std::to_string(d.reachable);
      return "";
    }
    case sp::Status::kOk: {
      if (margin_start < -1e-9 || margin_goal < -1e-9) return "path returned for a colliding endpoint";
      const auto& w = o.path.waypoints;
      if (w.size() < 1) return "empty path";
      if ((w[0] - s.start).norm() != 0.0) return "path does not start at the exact start";
      if ((w[w.size() - 1] - *s.goal).norm() != 0.0) return "path does not end at the exact goal";
      std::vector<std::array<double, 2>> pts;
      for (const auto& q : w) pts.push_back({q.x(), q.y()});
      std::string why;
      if (!ref::refPathCollisionFree(robot, circles, s.clearance, pts, 1e-9, &why)) return "path collides: " + why;
      // Optimal on the grid: equal to Dijkstra on the same graph.
      std::function<bool(int, int)> move_ok;
      if (!conservative) move_ok = ref::refCenterSegmentMoveOk(robot, circles, s.clearance, s1, s2);
      const ref::RefDijkstraResult d = ref::refDijkstra(n1, n2, s1, s2, o.blocked, static_cast<int>(o.path.start_cell),
                                                        static_cast<int>(o.path.goal_cell), corner_cutting, move_ok);
      if (!d.found) return "path found but Dijkstra finds none";
      if (std::fabs(d.cost - o.path.cost) > 1e-9 * (1.0 + d.cost))
        return "cost " + std::to_string(o.path.cost) + " vs Dijkstra " + std::to_string(d.cost);
      // The cell sequence is a chain of 8-neighbours over free cells.
      for (std::size_t i = 0; i < o.path.cell_ids.size(); ++i) {
        const sp::CellId id = o.path.cell_ids[i];
        if (o.blocked[id - 1]) return "path crosses blocked cell " + std::to_string(id);
        if (i > 0) {
          sp::Cell a, b;
          o.grid.cellOfId(o.path.cell_ids[i - 1], &a);
          o.grid.cellOfId(id, &b);
          if (std::abs(a.col - b.col) > 1 || std::abs(a.row - b.row) > 1 || (a.col == b.col && a.row == b.row))
            return "non-adjacent cells in the path";
        }
      }
      // The cells returned are a path of exactly the reported cost (jump point search fills in
      // the cells between its jump points).
      double walked = 0.0;
      for (std::size_t i = 1; i < o.path.cell_ids.size(); ++i) {
        sp::Cell a, b;
        o.grid.cellOfId(o.path.cell_ids[i - 1], &a);
        o.grid.cellOfId(o.path.cell_ids[i], &b);
        walked += a.col != b.col && a.row != b.row ? std::sqrt(s1 * s1 + s2 * s2) : (a.col != b.col ? s1 : s2);
      }
      if (std::fabs(walked - o.path.cost) > 1e-9 * (1.0 + walked))
        return "cells walk " + std::to_string(walked) + " but cost " + std::to_string(o.path.cost);
      return "";
    }
    default:
      return std::string("unexpected status ") + sp::toKey(o.status);
  }
}

class ScenarioPlan : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioPlan, EveryModeAgreesWithReferences) {
  const sp::Scenario s = loadScenario(GetParam());
  ASSERT_TRUE(s.goal.has_value());
  for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
    for (bool cc : {true, false}) {
      Outcome by[2];
      int k = 0;
      for (sp::SearchAlgorithm alg : {sp::SearchAlgorithm::kAuto, sp::SearchAlgorithm::kAStar}) {
        const Outcome o = by[k++] = planScenario(s, mode, cc, alg);
        // kAuto runs jump point search exactly where it applies (with corner cutting); with
        // centre cells its path stands when every move passes the check, else A* decides (and
        // always for no path, whose component A* counts).
        const bool jump = cc && alg == sp::SearchAlgorithm::kAuto;
        if (o.status == sp::Status::kOk || o.status == sp::Status::kNoPath) {
          if (!jump || (mode == sp::CellMode::kConservative)) {
            EXPECT_EQ(o.path.algorithm, jump ? sp::SearchAlgorithm::kJumpPoint : sp::SearchAlgorithm::kAStar);
          } else if (o.status == sp::Status::kNoPath) {
            EXPECT_EQ(o.path.algorithm, sp::SearchAlgorithm::kAStar);
          }
        }
        EXPECT_EQ(audit(s, mode, cc, o), "") << sp::toString(mode) << (cc ? "" : " no-corner-cutting") << " "
                                             << sp::toString(alg) << " status " << sp::toKey(o.status);
      }
      // Both searches: the same status and the same optimal cost.
      EXPECT_EQ(by[0].status, by[1].status) << sp::toString(mode) << (cc ? "" : " no-corner-cutting");
      if (by[0].status == sp::Status::kOk && by[1].status == sp::Status::kOk) {
        EXPECT_NEAR(by[0].path.cost, by[1].path.cost, 1e-9 * (1.0 + by[1].path.cost))
            << sp::toString(mode) << (cc ? "" : " no-corner-cutting");
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PublicScenarios, ScenarioPlan, ::testing::ValuesIn(scenarioFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string n = param_info.param.substr(param_info.param.find_last_of('/') + 1);
                           n = n.substr(0, n.size() - 5);
                           for (char& c : n) if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Planner, ReferenceCaseFromCell1ToCell1600) {
  const sp::Scenario s = sp::referenceScenario();
  const Outcome o = planScenario(s, sp::CellMode::kConservative);
  ASSERT_EQ(o.status, sp::Status::kOk);
  EXPECT_EQ(o.path.cell_ids[0], 1u);
  EXPECT_EQ(o.path.cell_ids[o.path.cell_ids.size() - 1], 1600u);
  EXPECT_EQ(o.path.start_cell, 1u);
  EXPECT_EQ(o.path.goal_cell, 1600u);
  // The straight diagonal (39 diagonal moves) is blocked by the obstacles, so the optimum is longer.
  EXPECT_GT(o.path.cost, 39 * std::sqrt(2.0) * sp::degToRad(6.0) + 1e-6);
  EXPECT_EQ(audit(s, sp::CellMode::kConservative, true, o), "");
}

TEST(Planner, RandomScenariosAgreeWithReferences) {
  const unsigned seed = testSeed(4242);
  const auto scenarios = randomScenarios(seed, 150);
  std::map<std::string, int> by_status;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
      for (sp::SearchAlgorithm alg : {sp::SearchAlgorithm::kAuto, sp::SearchAlgorithm::kAStar}) {
        if (mode == sp::CellMode::kCenter && alg == sp::SearchAlgorithm::kAStar) continue;  // kAuto is A* there
        const Outcome o = planScenario(scenarios[i], mode, true, alg);
        ++by_status[sp::toKey(o.status)];
        EXPECT_EQ(audit(scenarios[i], mode, true, o), "") << "scenario #" << i << " seed " << seed << " "
                                                          << sp::toString(mode) << " " << sp::toString(alg)
                                                          << " status " << sp::toKey(o.status);
      }
    }
  }
  // The generator must exercise both successes and failures.
  EXPECT_GT(by_status["ok"], 20);
  EXPECT_GT(by_status["no_path"] + by_status["start_in_collision"] + by_status["goal_in_collision"], 5);
}

TEST(Planner, EndpointStatuses) {
  sp::Planner<> p;
  ASSERT_EQ(p.configure(sp::PlannerConfig{}), sp::Status::kOk);
  const sp::CircleObstacle c[1] = {{0.35, 0.40, 0.08}};
  ASSERT_EQ(p.setObstacles(c, 1), sp::Status::kOk);
  sp::PathResult<> r;
  const sp::JointVector ok(sp::degToRad(-117.0), sp::degToRad(-117.0));
  EXPECT_EQ(p.plan(sp::JointVector(sp::degToRad(121.0), 0.0), ok, &r), sp::Status::kStartOutOfLimits);
  EXPECT_EQ(p.plan(ok, sp::JointVector(0.0, sp::degToRad(-120.5)), &r), sp::Status::kGoalOutOfLimits);
  EXPECT_EQ(p.plan(sp::JointVector(std::nan(""), 0.0), ok, &r), sp::Status::kInvalidArgument);
  // Tip exactly on the obstacle's centre: pick q by IK.
  const sp::IkResult ik = sp::inverseKinematics(p.config().robot, sp::Point2(0.35, 0.40));
  ASSERT_EQ(ik.status, sp::Status::kOk);
  EXPECT_EQ(p.plan(ik.solutions[0].q, ok, &r), sp::Status::kStartInCollision);
  EXPECT_EQ(p.plan(ok, ik.solutions[0].q, &r), sp::Status::kGoalInCollision);
  EXPECT_EQ(r.status, sp::Status::kGoalInCollision);
  sp::Planner<> unconfigured;
  EXPECT_EQ(unconfigured.plan(ok, ok, &r), sp::Status::kNotConfigured);
}

TEST(Planner, StartCellBlockedWhenOnlyTheCellCollides) {
  // An obstacle that the arm at the cell centre clears but some pose in the cell hits.
  sp::PlannerConfig cfg;
  sp::Planner<> p;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  const sp::JointVector q(sp::degToRad(-117.0), sp::degToRad(-117.0));
  const sp::ArmPose pose = sp::forwardKinematics(cfg.robot, sp::JointVector(sp::degToRad(-114.5), sp::degToRad(-117.0)));
  const sp::CircleObstacle c[1] = {{pose.tip.x(), pose.tip.y(), 0.002}};
  ASSERT_EQ(p.setObstacles(c, 1), sp::Status::kOk);
  ASSERT_TRUE(p.cspace().configurationFree(q));
  sp::PathResult<> r;
  EXPECT_EQ(p.plan(q, sp::JointVector(sp::degToRad(117.0), sp::degToRad(117.0)), &r), sp::Status::kStartCellBlocked);
  EXPECT_EQ(r.start_cell, 1u);
}

TEST(Planner, BudgetAndStopPredicateEndTheSearch) {
  // The reference case at 1 deg takes 23 967 A* expansions and 66 jump point ones.
  for (sp::SearchAlgorithm alg : {sp::SearchAlgorithm::kAStar, sp::SearchAlgorithm::kJumpPoint}) {
    SCOPED_TRACE(sp::toString(alg));
    sp::PlannerConfig cfg;
    cfg.step = {sp::degToRad(1.0), sp::degToRad(1.0)};
    cfg.search.algorithm = alg;
    cfg.search.max_expansions = 50;
    sp::Planner<> p;
    ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
    EXPECT_EQ(p.searchAlgorithm(), alg);
    const sp::Scenario s = sp::referenceScenario();
    ASSERT_EQ(p.setObstacles(s.obstacles.data(), 2), sp::Status::kOk);
    sp::PathResult<> r;
    const sp::JointVector a(sp::degToRad(-119.5), sp::degToRad(-119.5)), b(sp::degToRad(119.5), sp::degToRad(119.5));
    EXPECT_EQ(p.plan(a, b, &r), sp::Status::kBudgetExhausted);
    EXPECT_EQ(r.expanded, 50u);
    EXPECT_EQ(r.algorithm, alg);
    cfg.search.max_expansions = 0;
    cfg.search.stop_check_interval = 10;
    ASSERT_EQ(p.configure(cfg), sp::Status::kOk);  // removes the obstacles
    ASSERT_EQ(p.setObstacles(s.obstacles.data(), 2), sp::Status::kOk);
    (void)p.cspace();  // every column rasterised: the polls below are the search's
    int polls = 0;
    sp::PlanHooks hooks;
    hooks.stop.fn = [](void* ctx) { return ++*static_cast<int*>(ctx) >= 3; };
    hooks.stop.ctx = &polls;
    EXPECT_EQ(p.plan(a, b, &r, hooks), sp::Status::kStopped);
    EXPECT_EQ(polls, 3);
    EXPECT_EQ(r.expanded, 30u);
    // Without a stop the same search succeeds, past 30 expansions.
    ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);
    EXPECT_GT(r.expanded, 30u);
  }
}

TEST(Planner, StartOnCellBoundaryPicksAFreeCell) {
  sp::PlannerConfig cfg;
  sp::Planner<> p;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  const sp::Scenario s = sp::referenceScenario();
  ASSERT_EQ(p.setObstacles(s.obstacles.data(), 2), sp::Status::kOk);
  sp::PathResult<> r;
  const sp::JointVector start(sp::degToRad(-114.0), sp::degToRad(-114.0));  // corner of cells 1, 2, 41, 42
  ASSERT_EQ(p.plan(start, sp::JointVector(sp::degToRad(117.0), sp::degToRad(117.0)), &r), sp::Status::kOk);
  EXPECT_EQ(r.waypoints[0], start);
  const sp::CellId first = r.cell_ids[0];
  EXPECT_TRUE(first == 1 || first == 2 || first == 41 || first == 42);
}

TEST(Planner, MotionTimeCostEqualsDijkstraWithTheSameCosts) {
  const sp::Scenario s = sp::referenceScenario();
  sp::PlannerConfig cfg;
  cfg.cost = sp::CostModel::kMotionTime;
  cfg.max_velocity = {sp::degToRad(200.0), sp::degToRad(400.0)};
  sp::Planner<> p;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  ASSERT_EQ(p.setObstacles(s.obstacles.data(), 2), sp::Status::kOk);
  sp::PathResult<> r;
  ASSERT_EQ(p.plan(s.start, *s.goal, &r), sp::Status::kOk);
  // refDijkstra uses Euclidean costs; scale the axes so that Euclidean == Chebyshev-in-time is
  // not possible, so compute the motion-time optimum with a tiny Dijkstra here.
  const sp::GridGeometry& g = p.grid();
  const std::vector<bool> blocked = blockedById(p.cspace());
  const double t1 = g.step(0) / cfg.max_velocity[0], t2 = g.step(1) / cfg.max_velocity[1];
  std::vector<double> dist(g.cellCount(), 1e300);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[0] = 0.0;
  pq.push({0.0, 0});
  while (!pq.empty()) {
    auto [d, i] = pq.top();
    pq.pop();
    if (d > dist[i]) continue;
    const int col = i % g.cols(), row = i / g.cols();
    for (int dc = -1; dc <= 1; ++dc)
      for (int dr = -1; dr <= 1; ++dr) {
        if (!dc && !dr) continue;
        const int c = col + dc, rr = row + dr;
        if (c < 0 || rr < 0 || c >= g.cols() || rr >= g.rows()) continue;
        const int j = rr * g.cols() + c;
        if (blocked[j]) continue;
        const double step = std::max(dc ? t1 : 0.0, dr ? t2 : 0.0);
        if (d + step < dist[j]) {
          dist[j] = d + step;
          pq.push({dist[j], j});
        }
      }
  }
  EXPECT_NEAR(r.cost, dist[1599], 1e-12);
  // Motion time of the returned waypoints equals the reported cost.
  double t = 0.0;
  for (std::size_t i = 1; i < r.waypoints.size(); ++i) {
    const sp::JointVector d = r.waypoints[i] - r.waypoints[i - 1];
    t += std::max(std::fabs(d.x()) / cfg.max_velocity[0], std::fabs(d.y()) / cfg.max_velocity[1]);
  }
  EXPECT_NEAR(t, r.cost, 1e-12);
}

TEST(Planner, DeferredCSpaceGivesTheEagerResults) {
  // Deferral on (the default) and off: the same statuses, the same optimal costs, the same
  // reachable cells after kNoPath, on random scenes and in every search; and the deferred one
  // must have left columns unrasterised and have had to grow its columns at times.
  const unsigned seed = testSeed(2718);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.65, 0.65), ur(0.02, 0.1);
  const sp::Robot robot;
  std::map<std::string, int> seen;
  for (int i = 0; i < 150; ++i) {
    std::vector<sp::CircleObstacle> circles;
    const int n = 1 + static_cast<int>(rng() % 10);
    for (int k = 0; k < n; ++k) circles.push_back(sp::CircleObstacle{u(rng), u(rng), ur(rng)});
    std::uniform_real_distribution<double> uq(robot.limits[0].lower, robot.limits[0].upper);
    // Half the goals near the start in q1: there the optimal path often leaves the first
    // columns plan() rasterises, while a dearer one inside them exists.
    const sp::JointVector start(uq(rng), uq(rng) * 0.999);
    const double q1 = i % 2 == 0 ? std::clamp(start.x() + 0.1 * uq(rng), robot.limits[0].lower, robot.limits[0].upper)
                                 : uq(rng);
    const sp::JointVector goal(q1, uq(rng) * 0.999);
    const double step = sp::degToRad(i % 3 == 0 ? 0.5 : i % 3 == 1 ? 1.0 : 2.0);
    for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
      for (sp::SearchAlgorithm alg : {sp::SearchAlgorithm::kAuto, sp::SearchAlgorithm::kAStar}) {
        if (mode == sp::CellMode::kCenter && alg == sp::SearchAlgorithm::kAStar) continue;
        sp::PlannerConfig cfg;
        cfg.robot = robot;
        cfg.step = {step, step};
        cfg.cspace.mode = mode;
        cfg.search.algorithm = alg;
        sp::Planner<> lazy, eager;
        ASSERT_EQ(lazy.configure(cfg), sp::Status::kOk);
        cfg.deferred_cspace = false;
        ASSERT_EQ(eager.configure(cfg), sp::Status::kOk);
        ASSERT_EQ(lazy.setObstacles(circles.data(), circles.size()), sp::Status::kOk);
        ASSERT_EQ(eager.setObstacles(circles.data(), circles.size()), sp::Status::kOk);
        sp::PathResult<> a, b;
        const sp::Status sa = lazy.plan(start, goal, &a), sb = eager.plan(start, goal, &b);
        const std::string where = "scene " + std::to_string(i) + " seed " + std::to_string(seed) + " " +
                                  sp::toString(mode) + " " + sp::toString(alg);
        ASSERT_EQ(sa, sb) << where;
        EXPECT_EQ(eager.obstacleMap().pendingColumns(), 0u);
        EXPECT_LE(a.searches, 2u) << where;
        if (sa == sp::Status::kOk) {
          EXPECT_NEAR(a.cost, b.cost, 1e-9 * b.cost) << where;
          EXPECT_EQ(a.start_cell, b.start_cell);
          EXPECT_EQ(a.goal_cell, b.goal_cell);
          EXPECT_EQ(b.searches, 1u);
          if (lazy.obstacleMap().pendingColumns() > 0) ++seen["ok, columns left pending"];
          if (a.searches == 2) ++seen["ok, second search"];
        }
        if (sa == sp::Status::kNoPath) {
          EXPECT_EQ(a.reachable_cells, b.reachable_cells) << where;
          EXPECT_EQ(lazy.obstacleMap().pendingColumns(), 0u) << "no path is only said after all columns";
          ++seen["no path"];
        }
        // Whatever plan() left pending, obstacles() shows the exact C-space.
        EXPECT_EQ(blockedById(lazy.cspace()), blockedById(eager.cspace())) << where;
      }
    }
  }
  EXPECT_GT(seen["ok, columns left pending"], 20);
  EXPECT_GT(seen["ok, second search"], 3);
  EXPECT_GT(seen["no path"], 3);
}

TEST(Planner, StopPredicateEndsTheRasterisationAndLeavesTheMapConsistent) {
  // 3000 small circles over the reference obstacles at 1 deg: the first plan rasterises every
  // column it needs, polling the stop every ObstacleMap::kStopChunk columns.
  sp::PlannerConfig cfg;
  cfg.step = {sp::degToRad(1.0), sp::degToRad(1.0)};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<sp::CircleObstacle> circles;
  for (int i = 0; i < 3000; ++i) {
    const bool first = i % 2 == 0;
    circles.push_back(sp::CircleObstacle{(first ? 0.35 : 0.20) + 0.06 * u(rng), (first ? 0.40 : -0.42) + 0.06 * u(rng), 0.005});
  }
  sp::Planner<> p, fresh;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  ASSERT_EQ(fresh.configure(cfg), sp::Status::kOk);
  ASSERT_EQ(p.setObstacles(circles.data(), circles.size()), sp::Status::kOk);
  ASSERT_EQ(fresh.setObstacles(circles.data(), circles.size()), sp::Status::kOk);
  const sp::JointVector a(sp::degToRad(-119.5), sp::degToRad(-119.5)), b(sp::degToRad(119.5), sp::degToRad(119.5));
  int polls = 0;
  sp::PlanHooks hooks;
  hooks.stop.fn = [](void* ctx) { return ++*static_cast<int*>(ctx) >= 5; };
  hooks.stop.ctx = &polls;
  sp::PathResult<> r, expect;
  EXPECT_EQ(p.plan(a, b, &r, hooks), sp::Status::kStopped);
  EXPECT_EQ(polls, 5);
  EXPECT_EQ(r.expanded, 0u);  // stopped before any search
  const std::size_t done = p.obstacleMap().columnsRasterized();
  EXPECT_GT(done, 0u);
  EXPECT_GT(p.obstacleMap().pendingColumns(), 0u);
  // What is left pending is rasterised by the next plan, which equals a fresh planner's.
  ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);
  ASSERT_EQ(fresh.plan(a, b, &expect), sp::Status::kOk);
  EXPECT_EQ(r.cost, expect.cost);
  EXPECT_EQ(blockedById(p.cspace()), blockedById(fresh.cspace()));
}

TEST(Planner, SwapObstacleMapSwitchesToAPreparedSetThatPlansWithoutRasterising) {
  // The node's way of taking new obstacles: a map built and prepared apart, then swapped in.
  sp::PlannerConfig cfg;
  cfg.step = {sp::degToRad(2.0), sp::degToRad(2.0)};
  sp::Planner<> p, fresh;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  ASSERT_EQ(fresh.configure(cfg), sp::Status::kOk);
  const std::vector<sp::CircleObstacle> ref = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(p.setObstacles(ref.data(), ref.size()), sp::Status::kOk);
  const sp::JointVector a(sp::degToRad(-119.0), sp::degToRad(-119.0)), b(sp::degToRad(119.0), sp::degToRad(119.0));
  sp::PathResult<> r, expect;
  ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);  // the search keeps copies of these cells

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<sp::CircleObstacle> circles;
  for (int i = 0; i < 200; ++i) circles.push_back(sp::CircleObstacle{0.3 * u(rng), 0.3 + 0.2 * u(rng), 0.01});
  sp::Planner<>::Map staged;
  const auto& live = p.obstacleMap();
  ASSERT_EQ(staged.configure(live.robot(), live.grid(), live.options()), sp::Status::kOk);
  staged.setDeferred(true);
  ASSERT_EQ(staged.assign(circles.data(), circles.size()), sp::Status::kOk);
  staged.prepare();
  EXPECT_EQ(staged.pendingColumns(), 0u);
  const std::uint64_t before = p.obstacleMap().revision();
  ASSERT_EQ(p.swapObstacleMap(staged), sp::Status::kOk);
  EXPECT_GT(p.obstacleMap().revision(), before);
  EXPECT_EQ(p.obstacleMap().obstacleCount(), circles.size());
  EXPECT_EQ(staged.obstacleCount(), ref.size());  // the previous set, to reuse or drop
  EXPECT_TRUE(p.obstacleMap().deferred());                  // the planner's setting

  const std::size_t rasterized = p.obstacleMap().columnsRasterized();
  ASSERT_EQ(fresh.setObstacles(circles.data(), circles.size()), sp::Status::kOk);
  const sp::Status got = p.plan(a, b, &r), want = fresh.plan(a, b, &expect);
  EXPECT_EQ(got, want);
  EXPECT_EQ(p.obstacleMap().columnsRasterized(), rasterized);  // nothing left to rasterise
  EXPECT_EQ(r.cost, expect.cost);
  EXPECT_EQ(r.cell_ids.size(), expect.cell_ids.size());
  EXPECT_EQ(blockedById(p.cspace()), blockedById(fresh.cspace()));

  // Another configuration is refused and leaves both maps as they were.
  sp::Planner<>::Map other;
  sp::GridGeometry coarse;
  ASSERT_EQ(sp::GridGeometry::make(sp::GridSpec::fromRobot(live.robot(), sp::degToRad(6.0)), &coarse), sp::Status::kOk);
  ASSERT_EQ(other.configure(live.robot(), coarse, live.options()), sp::Status::kOk);
  EXPECT_EQ(p.swapObstacleMap(other), sp::Status::kInvalidArgument);
  EXPECT_EQ(p.obstacleMap().obstacleCount(), circles.size());
  sp::CSpaceOptions wider = live.options();
  wider.clearance = 0.01;
  ASSERT_EQ(other.configure(live.robot(), live.grid(), wider), sp::Status::kOk);
  EXPECT_EQ(p.swapObstacleMap(other), sp::Status::kInvalidArgument);
}

TEST(Planner, DeferredPlanRasterisesOnlyTheColumnsItNeeds) {
  // 002_link_radii at 0.25 deg: a short motion on a 1200-column grid.
  sp::Scenario s = loadScenario(std::string(SCARA_PLANNER_SCENARIO_DIR) + "/002_link_radii.yaml");
  sp::PlannerConfig cfg;
  cfg.robot = s.robot;
  cfg.step = {sp::degToRad(0.25), sp::degToRad(0.25)};
  sp::Planner<> lazy, eager;
  ASSERT_EQ(lazy.configure(cfg), sp::Status::kOk);
  cfg.deferred_cspace = false;
  ASSERT_EQ(eager.configure(cfg), sp::Status::kOk);
  ASSERT_EQ(lazy.setObstacles(s.obstacles.data(), s.obstacles.size()), sp::Status::kOk);
  ASSERT_EQ(eager.setObstacles(s.obstacles.data(), s.obstacles.size()), sp::Status::kOk);
  EXPECT_EQ(lazy.obstacleMap().columnsRasterized(), 0u);
  const std::size_t all = eager.obstacleMap().columnsRasterized();
  sp::PathResult<> a, b;
  ASSERT_EQ(lazy.plan(s.start, *s.goal, &a), sp::Status::kOk);
  ASSERT_EQ(eager.plan(s.start, *s.goal, &b), sp::Status::kOk);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.searches, 1u);
  EXPECT_GT(lazy.obstacleMap().columnsRasterized(), 0u);
  EXPECT_LT(lazy.obstacleMap().columnsRasterized(), all / 2);
  EXPECT_GT(lazy.obstacleMap().pendingColumns(), 0u);
  // The same query again: nothing more to rasterise.
  const std::size_t once = lazy.obstacleMap().columnsRasterized();
  ASSERT_EQ(lazy.plan(s.start, *s.goal, &a), sp::Status::kOk);
  EXPECT_EQ(lazy.obstacleMap().columnsRasterized(), once);
  // obstacles() completes the C-space: one rasterisation per column and circle in all.
  EXPECT_EQ(lazy.cspace().columnsRasterized(), all);
  EXPECT_EQ(lazy.obstacleMap().pendingColumns(), 0u);
  // A change through obstacleMap() is deferred too: nothing rasterised until plan(), which
  // then agrees with the eager planner after the same change.
  sp::CircleObstacle moved = s.obstacles[0].circle;
  moved.x += 0.02;
  ASSERT_EQ(lazy.obstacleMap().move(0, moved), sp::Status::kOk);
  ASSERT_EQ(eager.obstacleMap().move(0, moved), sp::Status::kOk);
  EXPECT_EQ(lazy.obstacleMap().columnsRasterized(), all);
  EXPECT_GT(lazy.obstacleMap().pendingColumns(), 0u);
  ASSERT_EQ(lazy.plan(s.start, *s.goal, &a), sp::Status::kOk);
  ASSERT_EQ(eager.plan(s.start, *s.goal, &b), sp::Status::kOk);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(blockedById(lazy.cspace()), blockedById(eager.cspace()));
}

TEST(Planner, DeterministicAcrossRuns) {
  const sp::Scenario s = loadScenario(std::string(SCARA_PLANNER_SCENARIO_DIR) + "/000_random.yaml");
  const Outcome a = planScenario(s, sp::CellMode::kConservative);
  const Outcome b = planScenario(s, sp::CellMode::kConservative);
  ASSERT_EQ(a.status, sp::Status::kOk);
  ASSERT_EQ(a.path.cell_ids.size(), b.path.cell_ids.size());
  for (std::size_t i = 0; i < a.path.cell_ids.size(); ++i) EXPECT_EQ(a.path.cell_ids[i], b.path.cell_ids[i]);
}

}  // namespace

namespace {

TEST(Planner, DetourCostIsTheLeastOverTheColumn) {
  // detail::detourCost against the minimum over every row of the column, for both cost models'
  // kinds of move costs; and it never decreases away from the two cells' columns (the deferred
  // plan() relies on both to bound every path through a column it did not rasterise).
  std::mt19937 rng(testSeed(31));
  for (int t = 0; t < 400; ++t) {
    const int cols = 1 + static_cast<int>(rng() % 90), rows = 1 + static_cast<int>(rng() % 90);
    const double s1 = 0.01 + 0.001 * static_cast<double>(rng() % 100), s2 = 0.01 + 0.001 * static_cast<double>(rng() % 100);
    const sp::MoveCosts costs = t % 2 == 0 ? sp::MoveCosts{s1, s2, std::hypot(s1, s2)} : sp::MoveCosts{s1, s2, std::max(s1, s2)};
    const sp::Cell s{static_cast<int>(rng() % cols), static_cast<int>(rng() % rows)};
    const sp::Cell g{static_cast<int>(rng() % cols), static_cast<int>(rng() % rows)};
    const sp::detail::OctileHeuristic hs{s.col, s.row, costs.along_q1, costs.along_q2, costs.diagonal};
    const sp::detail::OctileHeuristic hg{g.col, g.row, costs.along_q1, costs.along_q2, costs.diagonal};
    std::vector<double> least(static_cast<std::size_t>(cols));
    for (int c = 0; c < cols; ++c) {
      double best = std::numeric_limits<double>::infinity();
      for (int r = 0; r < rows; ++r) best = std::min(best, hs(c, r) + hg(c, r));
      least[static_cast<std::size_t>(c)] = best;
      ASSERT_NEAR(sp::detail::detourCost(costs, s, g, c, rows), best, 1e-12) << "trial " << t << " column " << c;
    }
    const int lo = std::min(s.col, g.col), hi = std::max(s.col, g.col);
    for (int c = lo; c > 0; --c) ASSERT_GE(least[static_cast<std::size_t>(c - 1)], least[static_cast<std::size_t>(c)] - 1e-12);
    for (int c = hi; c + 1 < cols; ++c) ASSERT_GE(least[static_cast<std::size_t>(c + 1)], least[static_cast<std::size_t>(c)] - 1e-12);
  }
}

}  // namespace
