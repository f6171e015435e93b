// Self-tests of the reference oracles on hand-computed cases.  If these fail,
// the oracle (not the library) is wrong.
//
// Build stand-alone:
//   g++ -std=c++17 -O2 -Itest test/reference/reference_test.cpp
//       -lgtest -lgtest_main -pthread
#include "reference/reference.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

namespace ref = scara_planner_ref;
using ref::RefCircle;
using ref::RefRobot;
using ref::RefVerdict;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

RefRobot makeRobot(double l1, double l2, double r1, double r2, double lo1,
                   double hi1, double lo2, double hi2) {
  RefRobot r{l1, l2, r1, r2, lo1, hi1, lo2, hi2};
  return r;
}

// Dense sampling of a closed cell (corners included).  Used only as a
// necessary-condition cross-check of the rigorous classifier.
double sampledMinMargin(const RefRobot& robot, const std::vector<RefCircle>& c,
                        double clearance, double q1a, double q1b, double q2a,
                        double q2b, int n) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      m = std::min(m, ref::refMargin(robot, c, clearance,
                                     q1a + (q1b - q1a) * i / n,
                                     q2a + (q2b - q2a) * j / n));
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------
// refMargin
// ---------------------------------------------------------------------------

TEST(RefMargin, StraightArmKnownPose) {
  // q = (0,0): link 1 = [0,1] x {0}, link 2 = [1,2] x {0}.  CircleObstacle (1,1):
  // nearest point of both links is (1,0), distance 1.
  // link 1: 1 - (0.5 + 0.1 + 0.05) = 0.35; link 2: 1 - (0.5 + 0.2 + 0.05) = 0.25.
  const RefRobot robot = makeRobot(1, 1, 0.1, 0.2, -kPi, kPi, -kPi, kPi);
  EXPECT_NEAR(ref::refMargin(robot, {{1, 1, 0.5}}, 0.05, 0, 0), 0.25, 1e-15);
}

TEST(RefMargin, BentArmKnownPose) {
  // q = (pi/2, -pi/2): E = (0,1), T = (1,1).  CircleObstacle (2,1,0.5): link 2 is
  // nearest at T (distance 1 -> 0.5), link 1 at E (distance 2 -> 1.5).
  const RefRobot robot = makeRobot(1, 1, 0, 0, -kPi, kPi, -kPi, kPi);
  EXPECT_NEAR(ref::refMargin(robot, {{2, 1, 0.5}}, 0, kPi / 2, -kPi / 2), 0.5,
              1e-12);
  // Second obstacle closer to link 1: (-0.3, 0.5) is 0.3 from link 1.
  EXPECT_NEAR(ref::refMargin(robot, {{2, 1, 0.5}, {-0.3, 0.5, 0.1}}, 0,
                             kPi / 2, -kPi / 2),
              0.2, 1e-12);
}

TEST(RefMargin, CircleCentredOnTip) {
  const RefRobot robot = makeRobot(1, 0.7, 0.02, 0.02, -kPi, kPi, -kPi, kPi);
  const double q1 = 0.3, q2 = 0.4;
  const double tx = std::cos(q1) + 0.7 * std::cos(q1 + q2);
  const double ty = std::sin(q1) + 0.7 * std::sin(q1 + q2);
  // Distance 0 to link 2 -> margin = -(R + r2 + clearance) = -0.13.
  EXPECT_NEAR(ref::refMargin(robot, {{tx, ty, 0.1}}, 0.01, q1, q2), -0.13,
              1e-12);
}

TEST(RefMargin, NoObstaclesIsInfinite) {
  const RefRobot robot = makeRobot(1, 1, 0, 0, -kPi, kPi, -kPi, kPi);
  EXPECT_EQ(ref::refMargin(robot, std::vector<RefCircle>{}, 0.1, 0.3, 0.2),
            std::numeric_limits<double>::infinity());
}

TEST(RefMargin, TouchingIsNotACollision) {
  // Straight arm reaches (2,0); circle (3,0,1) touches the tip exactly.
  const RefRobot robot = makeRobot(1, 1, 0, 0, -kPi, kPi, -kPi, kPi);
  EXPECT_EQ(ref::refMargin(robot, {{3, 0, 1}}, 0, 0, 0), 0.0);
  EXPECT_EQ(ref::refCellCenter(robot, {{3, 0, 1}}, 0, -0.01, 0.01, -0.01, 0.01),
            RefVerdict::kAmbiguous);
  EXPECT_EQ(ref::refCellCenter(robot, {{3.5, 0, 1}}, 0, -0.01, 0.01, -0.01, 0.01),
            RefVerdict::kFree);
  EXPECT_EQ(ref::refCellCenter(robot, {{2.5, 0, 1}}, 0, -0.01, 0.01, -0.01, 0.01),
            RefVerdict::kBlocked);
}

// ---------------------------------------------------------------------------
// Lipschitz bound, checked empirically (if the derivation were wrong, the
// "rigorous" classifier would silently be unsound).
// ---------------------------------------------------------------------------

TEST(RefLipschitz, BoxBoundHoldsOnRandomSamples) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst_ratio = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const RefRobot robot = makeRobot(0.2 + 1.5 * u(rng), 0.2 + 1.5 * u(rng), 0,
                                     0, -kPi, kPi, -kPi, kPi);
    const std::vector<RefCircle> circles{
        {4 * u(rng) - 2, 4 * u(rng) - 2, 0.3 * u(rng)}};
    const ref::detail::Scene scene = ref::detail::makeScene(robot, circles, 0);
    const double c1 = 8 * u(rng) - 4, c2 = 8 * u(rng) - 4;
    const double h1 = (trial % 3 == 0 ? 2.0 : 0.2) * u(rng);
    const double h2 = (trial % 5 == 0 ? 2.0 : 0.2) * u(rng);
    const double q1 = c1 + h1 * (2 * u(rng) - 1);
    const double q2 = c2 + h2 * (2 * u(rng) - 1);
    double b1, b2;
    ref::detail::boxBounds(robot, c2 - h2, c2 + h2, h1, h2, &b1, &b2);
    const auto pc = ref::detail::armPose(robot, c1, c2);
    const auto pq = ref::detail::armPose(robot, q1, q2);
    for (std::uint32_t pair = 0; pair < 2; ++pair) {
      const double dm = std::fabs(ref::detail::pairMargin(scene, pq, pair) -
                                  ref::detail::pairMargin(scene, pc, pair));
      const double b = pair == 0 ? b1 : b2;
      ASSERT_LE(dm, b * (1 + 1e-12) + 1e-14) << "trial " << trial;
      if (b > 1e-9) worst_ratio = std::max(worst_ratio, dm / b);
    }
  }
  std::printf("[ info ] max observed |dm|/bound = %.4f\n", worst_ratio);
}

// ---------------------------------------------------------------------------
// Cell classification
// ---------------------------------------------------------------------------

// Obstacle that only the upper arm can reach: centre (0.6, 0), inflated
// radius rho = 0.6 sin(phi).  Link 1 (length 1) comes within rho of it iff
// |q1| < phi (the projection 0.6 cos q1 is inside the link for |q1| < 90deg).
// Link 2 with |q2| <= 90deg stays outside the unit disc (|E + u l2 dir|^2 =
// 1 + u^2 l2^2 + 2 u l2 cos q2 >= 1), i.e. >= 0.4 away from the centre.
class UpperArmBand : public ::testing::Test {
 protected:
  RefRobot robot = makeRobot(1.0, 0.5, 0.02, 0.01, -30 * kDeg, 30 * kDeg,
                             -90 * kDeg, 90 * kDeg);
  const double clearance = 0.03;
  std::vector<RefCircle> circlesForBand(double phi) const {
    return {{0.6, 0.0, 0.6 * std::sin(phi) - robot.r1 - clearance}};
  }
};

TEST_F(UpperArmBand, ConservativeBlocksWholeColumnsCenterFewer) {
  // Band |q1| < 9.3deg.  1-degree columns, column col covers
  // [-30+col, -29+col] deg.  Conservative: columns touching the open band,
  // i.e. col 20 ([-10,-9]) .. col 39 ([9,10]).  Centre mode: centres at
  // -29.5+col deg inside the band: col 21 (-8.5) .. col 38 (8.5).
  const auto circles = circlesForBand(9.3 * kDeg);
  const double s1 = 1 * kDeg, s2 = 10 * kDeg;
  const auto dims = ref::refGridDims(robot, s1, s2);
  ASSERT_EQ(dims.n1, 60);
  ASSERT_EQ(dims.n2, 18);
  const auto cons = ref::refCSpace(robot, circles, clearance, s1, s2, true);
  const auto cent = ref::refCSpace(robot, circles, clearance, s1, s2, false);
  for (int row = 0; row < dims.n2; ++row) {
    for (int col = 0; col < dims.n1; ++col) {
      const std::size_t idx = row * dims.n1 + col;
      EXPECT_EQ(cons[idx], (col >= 20 && col <= 39) ? RefVerdict::kBlocked
                                                    : RefVerdict::kFree)
          << "conservative col " << col << " row " << row;
      EXPECT_EQ(cent[idx], (col >= 21 && col <= 38) ? RefVerdict::kBlocked
                                                    : RefVerdict::kFree)
          << "center col " << col << " row " << row;
    }
  }
}

TEST_F(UpperArmBand, BandEdgeResolvedToOneTenthMicroradian) {
  // Cell [10deg, 11deg] x [-90deg, -80deg]; its min margin is
  // 0.6 sin(10deg) - rho, linear in (10deg - phi) with slope ~0.59.
  const double a = 10 * kDeg, b = 11 * kDeg, c = -90 * kDeg, d = -80 * kDeg;
  auto classify = [&](double phi) {
    return ref::refCellConservativeDetailed(robot, circlesForBand(phi),
                                            clearance, a, b, c, d);
  };
  const auto free_res = classify(10 * kDeg - 1e-7);
  EXPECT_EQ(free_res.verdict, RefVerdict::kFree);
  const auto blocked_res = classify(10 * kDeg + 1e-7);
  EXPECT_EQ(blocked_res.verdict, RefVerdict::kBlocked);
  EXPECT_LT(ref::refMargin(robot, circlesForBand(10 * kDeg + 1e-7), clearance,
                           blocked_res.witness_q1, blocked_res.witness_q2),
            0.0);
  // Exactly touching along the whole cell edge: min margin is 0 up to
  // rounding -> the oracle must refuse to decide.
  const auto touch_res = classify(10 * kDeg);
  EXPECT_EQ(touch_res.verdict, RefVerdict::kAmbiguous);
  EXPECT_FALSE(touch_res.work_cap_hit);
  std::printf("[ info ] evaluations: free %zu, blocked %zu, touching %zu\n",
              free_res.evaluations, blocked_res.evaluations,
              touch_res.evaluations);
}

TEST(RefCell, ObstacleBeyondReachLeavesEverythingFree) {
  const RefRobot robot = makeRobot(1.0, 0.8, 0.05, 0.05, -kPi, kPi, -kPi, kPi);
  // |c| - R = 5 - 1 = 4 > 1.8 + 0.05 + 0.1.
  const std::vector<RefCircle> circles{{3, 4, 1}};
  for (bool conservative : {true, false}) {
    const auto v = ref::refCSpace(robot, circles, 0.1, 2 * kPi / 36,
                                  2 * kPi / 36, conservative);
    ASSERT_EQ(v.size(), 36u * 36u);
    for (RefVerdict x : v) EXPECT_EQ(x, RefVerdict::kFree);
  }
  // And a whole-joint-space "cell" is also proven free.
  EXPECT_EQ(ref::refCellConservative(robot, circles, 0.1, -kPi, kPi, -kPi, kPi),
            RefVerdict::kFree);
}

TEST(RefCell, CollisionOnlyInsideTheCellIsFound) {
  // A tiny obstacle on the tip position of an interior configuration: the
  // corners and the centre are all free, only subdivision can find it.
  const RefRobot robot = makeRobot(1, 1, 0, 0, -kPi, kPi, -kPi, kPi);
  const double q1 = 0.03, q2 = 0.07;
  const std::vector<RefCircle> circles{
      {std::cos(q1) + std::cos(q1 + q2), std::sin(q1) + std::sin(q1 + q2), 0.001}};
  const double a = 0.0, b = 0.2, c = -0.1, d = 0.1;
  for (double x : {a, b, 0.5 * (a + b)})
    for (double y : {c, d, 0.5 * (c + d)})
      if ((x == 0.5 * (a + b)) == (y == 0.5 * (c + d))) {  // corners + centre
        ASSERT_GT(ref::refMargin(robot, circles, 0, x, y), 0.01);
      }
  const auto res = ref::refCellConservativeDetailed(robot, circles, 0, a, b, c, d);
  EXPECT_EQ(res.verdict, RefVerdict::kBlocked);
  EXPECT_GE(res.witness_q1, a);
  EXPECT_LE(res.witness_q1, b);
  EXPECT_GE(res.witness_q2, c);
  EXPECT_LE(res.witness_q2, d);
  EXPECT_LT(ref::refMargin(robot, circles, 0, res.witness_q1, res.witness_q2),
            -1e-9);
  EXPECT_EQ(ref::refCellCenter(robot, circles, 0, a, b, c, d), RefVerdict::kFree);
}

TEST(RefCell, AgreesWithDenseSamplingOnRandomScene) {
  // Necessary conditions only: a kFree cell has no sampled collision, a
  // sampled collision deeper than tol implies kBlocked, centre-blocked
  // implies conservative-blocked.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const RefRobot robot = makeRobot(1.0, 0.8, 0.04, 0.03, -kPi, kPi, -kPi, kPi);
  std::vector<RefCircle> circles;
  for (int i = 0; i < 5; ++i) {
    const double rad = 0.4 + 1.4 * u(rng), ang = 2 * kPi * u(rng);
    circles.push_back({rad * std::cos(ang), rad * std::sin(ang), 0.05 + 0.15 * u(rng)});
  }
  const double clearance = 0.02, s = 2 * kPi / 40;
  const auto cons = ref::refCSpace(robot, circles, clearance, s, s, true);
  const auto cent = ref::refCSpace(robot, circles, clearance, s, s, false);
  int n_blocked = 0, n_only_by_proof = 0, n_amb = 0;
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 40; ++col) {
      const std::size_t idx = row * 40 + col;
      const double q1a = -kPi + col * s, q2a = -kPi + row * s;
      const double m = sampledMinMargin(robot, circles, clearance, q1a, q1a + s,
                                        q2a, q2a + s, 8);
      if (cons[idx] == RefVerdict::kFree) {
        EXPECT_GE(m, 0.0) << idx;
      }
      if (m < -1e-9) {
        EXPECT_EQ(cons[idx], RefVerdict::kBlocked) << idx;
      }
      if (cent[idx] == RefVerdict::kBlocked) {
        EXPECT_EQ(cons[idx], RefVerdict::kBlocked) << idx;
      }
      n_blocked += cons[idx] == RefVerdict::kBlocked;
      n_amb += cons[idx] == RefVerdict::kAmbiguous;
      n_only_by_proof += cons[idx] == RefVerdict::kBlocked && m >= 0.0;
    }
  }
  EXPECT_GT(n_blocked, 0);
  EXPECT_EQ(n_amb, 0);
  std::printf("[ info ] blocked %d, of which missed by 9x9 sampling %d\n",
              n_blocked, n_only_by_proof);
}

TEST(RefCell, TinyObstaclesCoarseCellsWitnessesAndProofs) {
  // Coarse cells and tiny obstacles: collisions are mostly invisible to
  // corner/centre probes, so this exercises the subdivision itself.  Every
  // kBlocked must carry a valid in-cell witness; every kFree must survive a
  // very dense sampling.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int n_interior_only = 0, n_blocked = 0;
  for (int scene_no = 0; scene_no < 4; ++scene_no) {
    const RefRobot robot = makeRobot(1.0, 0.7, 0, 0.002 * scene_no, -kPi, kPi,
                                     -kPi, kPi);
    std::vector<RefCircle> circles;
    for (int i = 0; i < 4; ++i) {
      const double rad = 0.2 + 1.4 * u(rng), ang = 2 * kPi * u(rng);
      circles.push_back({rad * std::cos(ang), rad * std::sin(ang), 0.004 * u(rng)});
    }
    const double s = 2 * kPi / 10;
    for (int row = 0; row < 10; ++row) {
      for (int col = 0; col < 10; ++col) {
        const double q1a = -kPi + col * s, q2a = -kPi + row * s;
        const auto res = ref::refCellConservativeDetailed(
            robot, circles, 0.001, q1a, q1a + s, q2a, q2a + s);
        ASSERT_NE(res.verdict, RefVerdict::kAmbiguous);
        if (res.verdict == RefVerdict::kBlocked) {
          ++n_blocked;
          EXPECT_GE(res.witness_q1, q1a);
          EXPECT_LE(res.witness_q1, q1a + s);
          EXPECT_GE(res.witness_q2, q2a);
          EXPECT_LE(res.witness_q2, q2a + s);
          EXPECT_LT(ref::refMargin(robot, circles, 0.001, res.witness_q1,
                                   res.witness_q2),
                    -1e-9);
          n_interior_only += sampledMinMargin(robot, circles, 0.001, q1a, q1a + s,
                                              q2a, q2a + s, 1) >= 0.0;
        } else {
          EXPECT_GE(sampledMinMargin(robot, circles, 0.001, q1a, q1a + s, q2a,
                                     q2a + s, 60),
                    0.0);
        }
      }
    }
  }
  EXPECT_GT(n_interior_only, 0);
  std::printf("[ info ] tiny obstacles: %d blocked cells, %d with free corners\n",
              n_blocked, n_interior_only);
}

TEST(RefCell, GridDimsRejectNonIntegralSteps) {
  const RefRobot robot = makeRobot(1, 1, 0, 0, 0, 1.0, 0, 1.0);
  EXPECT_THROW(ref::refGridDims(robot, 0.3, 0.1), std::invalid_argument);
  const auto d = ref::refGridDims(robot, 0.1, 0.25);
  EXPECT_EQ(d.n1, 10);
  EXPECT_EQ(d.n2, 4);
}

// ---------------------------------------------------------------------------
// Dijkstra
// ---------------------------------------------------------------------------

namespace {
// Checks that ids form a valid move sequence and returns its cost.
double pathCost(int n1, double s1, double s2, const std::vector<int>& ids) {
  double cost = 0;
  for (std::size_t i = 1; i < ids.size(); ++i) {
    const int a = ids[i - 1] - 1, b = ids[i] - 1;
    const int dc = std::abs(a % n1 - b % n1), dr = std::abs(a / n1 - b / n1);
    EXPECT_LE(dc, 1);
    EXPECT_LE(dr, 1);
    EXPECT_GT(dc + dr, 0);
    cost += dc && dr ? std::sqrt(s1 * s1 + s2 * s2) : (dc ? s1 : s2);
  }
  return cost;
}
}  // namespace

TEST(RefDijkstra, ThreeByThreeCentreBlocked) {
  // Ids:  7 8 9 / 4 5 6 / 1 2 3, centre 5 blocked, from 1 to 9.
  // Corner cutting: 1-2 (s1), 2-6 diagonal past the blocked centre, 6-9 (s2)
  // => s1 + s2 + sqrt(s1^2+s2^2).  Without: around the border
  // => 2 s1 + 2 s2.  (Through the centre, 2*sqrt(2)*s, is impossible.)
  std::vector<bool> blocked(9, false);
  blocked[4] = true;
  for (auto [s1, s2] : {std::pair<double, double>{1, 1}, {1, 2}}) {
    const auto cut = ref::refDijkstra(3, 3, s1, s2, blocked, 1, 9, true);
    ASSERT_TRUE(cut.found);
    EXPECT_NEAR(cut.cost, s1 + s2 + std::sqrt(s1 * s1 + s2 * s2), 1e-12);
    EXPECT_EQ(cut.reachable, 8u);
    EXPECT_EQ(cut.ids.size(), 4u);
    EXPECT_NEAR(pathCost(3, s1, s2, cut.ids), cut.cost, 1e-12);
    const auto nocut = ref::refDijkstra(3, 3, s1, s2, blocked, 1, 9, false);
    ASSERT_TRUE(nocut.found);
    EXPECT_NEAR(nocut.cost, 2 * s1 + 2 * s2, 1e-12);
    EXPECT_EQ(nocut.ids.size(), 5u);
    EXPECT_EQ(nocut.reachable, 8u);
    EXPECT_NEAR(pathCost(3, s1, s2, nocut.ids), nocut.cost, 1e-12);
  }
}

TEST(RefDijkstra, OpenGridIsOctileDistance) {
  // Without obstacles the optimum uses min(dx,dy) diagonals and the rest
  // straight (sqrt(s1^2+s2^2) <= s1+s2 and >= max(s1,s2)).
  const int n1 = 10, n2 = 7;
  const double s1 = 1.0, s2 = 2.0, dg = std::sqrt(5.0);
  std::vector<bool> blocked(n1 * n2, false);
  for (int goal = 1; goal <= n1 * n2; ++goal) {
    const int dx = (goal - 1) % n1, dy = (goal - 1) / n1;
    const double expect = std::min(dx, dy) * dg +
                          (dx > dy ? (dx - dy) * s1 : (dy - dx) * s2);
    const auto r = ref::refDijkstra(n1, n2, s1, s2, blocked, 1, goal, false);
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.cost, expect, 1e-12) << goal;
    EXPECT_EQ(r.reachable, static_cast<std::size_t>(n1 * n2));
  }
}

TEST(RefDijkstra, WallDisconnects) {
  // 5x3, column 2 (0-based) fully blocked: only the 6 cells left of it are
  // reachable from id 1.
  std::vector<bool> blocked(15, false);
  for (int row = 0; row < 3; ++row) blocked[row * 5 + 2] = true;
  const auto r = ref::refDijkstra(5, 3, 1, 1, blocked, 1, 5, true);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.cost, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.reachable, 6u);
  EXPECT_TRUE(r.ids.empty());
}

TEST(RefDijkstra, DegenerateStartGoal) {
  std::vector<bool> blocked(4, false);
  blocked[3] = true;
  const auto same = ref::refDijkstra(2, 2, 1, 1, blocked, 2, 2, true);
  EXPECT_TRUE(same.found);
  EXPECT_EQ(same.cost, 0.0);
  EXPECT_EQ(same.ids, std::vector<int>{2});
  EXPECT_EQ(same.reachable, 3u);
  const auto start_blocked = ref::refDijkstra(2, 2, 1, 1, blocked, 4, 1, true);
  EXPECT_FALSE(start_blocked.found);
  EXPECT_EQ(start_blocked.reachable, 0u);
  const auto goal_blocked = ref::refDijkstra(2, 2, 1, 1, blocked, 1, 4, true);
  EXPECT_FALSE(goal_blocked.found);
  EXPECT_EQ(goal_blocked.reachable, 3u);
  EXPECT_THROW(ref::refDijkstra(2, 2, 1, 1, blocked, 0, 1, true),
               std::invalid_argument);
}

TEST(RefDijkstra, MoveOkPredicateIsHonoured) {
  // 3x2 grid (ids 1 2 3 bottom, 4 5 6 top), 1 -> 3.  Normally 1-2-3 (cost
  // 2); forbidding 1->2 leaves 1-5-3 via two diagonals (2 sqrt 2).
  std::vector<bool> blocked(6, false);
  const auto plain = ref::refDijkstra(3, 2, 1, 1, blocked, 1, 3, false);
  EXPECT_NEAR(plain.cost, 2.0, 1e-12);
  const auto r = ref::refDijkstra(3, 2, 1, 1, blocked, 1, 3, false,
                                  [](int a, int b) { return !(a == 1 && b == 2); });
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.cost, 2 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(r.ids, (std::vector<int>{1, 5, 3}));
  // Forbidding every move out of 1 leaves it isolated.
  const auto iso = ref::refDijkstra(3, 2, 1, 1, blocked, 1, 3, true,
                                    [](int a, int) { return a != 1; });
  EXPECT_FALSE(iso.found);
  EXPECT_EQ(iso.reachable, 1u);
}

// ---------------------------------------------------------------------------
// Segment / path checks
// ---------------------------------------------------------------------------

TEST(RefSegment, SweepThroughObstacleIsNotFree) {
  // Straight arm sweeping q1 in [-0.5, 0.5] passes through (1.5, 0).
  const RefRobot robot = makeRobot(1, 1, 0, 0, -kPi, kPi, -kPi, kPi);
  const std::vector<RefCircle> circles{{1.5, 0, 0.2}};
  const auto r = ref::refCheckSegment(robot, circles, 0, -0.5, 0, 0.5, 0);
  EXPECT_FALSE(r.collision_free);
  EXPECT_FALSE(r.work_cap_hit);
  ASSERT_FALSE(std::isnan(r.witness_t));
  const double m = ref::refMargin(robot, circles, 0, -0.5 + r.witness_t, 0);
  EXPECT_LT(m, -1e-9);
  EXPECT_NEAR(m, r.witness_margin, 1e-12);
  EXPECT_LE(r.min_margin_lower_bound, -0.2 + 1e-12);  // true min is -0.2
}

TEST(RefSegment, SegmentThatStaysAwayIsFree) {
  // q1 in [1, 2], q2 = 0: the arm ray is at least 1.5 sin(1) from (1.5, 0),
  // attained at q1 = 1 (projection 1.5 cos 1 = 0.81 lies on the arm).
  const RefRobot robot = makeRobot(1, 1, 0, 0, -kPi, kPi, -kPi, kPi);
  const std::vector<RefCircle> circles{{1.5, 0, 0.2}};
  const auto r = ref::refCheckSegment(robot, circles, 0, 1, 0, 2, 0);
  EXPECT_TRUE(r.collision_free);
  EXPECT_TRUE(std::isnan(r.witness_t));
  EXPECT_GE(r.min_margin_lower_bound, -1e-9);
  EXPECT_LE(r.min_margin_lower_bound, 1.5 * std::sin(1.0) - 0.2 + 1e-12);
}

TEST(RefSegment, ThinObstacleBetweenFreeEndpointsIsFound) {
  // Endpoints q1 = +-0.3 are 1.9 sin(0.3) ~ 0.56 away from (1.9, 0); the
  // middle of the sweep runs right through it.
  const RefRobot robot = makeRobot(1, 1, 0, 0, -kPi, kPi, -kPi, kPi);
  const std::vector<RefCircle> circles{{1.9, 0, 0.01}};
  ASSERT_GT(ref::refMargin(robot, circles, 0, -0.3, 0), 0.5);
  ASSERT_GT(ref::refMargin(robot, circles, 0, 0.3, 0), 0.5);
  const auto r = ref::refCheckSegment(robot, circles, 0, -0.3, 0, 0.3, 0);
  EXPECT_FALSE(r.collision_free);
  EXPECT_LT(ref::refMargin(robot, circles, 0, -0.3 + 0.6 * r.witness_t, 0), 0);
}

TEST(RefSegment, GrazingResolvedWithinTolerance) {
  // Tip sweeps the circle of radius 2; obstacle (2.3, 0) with R = 0.3 is
  // touched exactly at q1 = 0.  +-1e-6 on R decides it either way.
  const RefRobot robot = makeRobot(1, 1, 0, 0, -kPi, kPi, -kPi, kPi);
  auto check = [&](double R) {
    return ref::refCheckSegment(robot, {{2.3, 0, R}}, 0, -0.3, 0, 0.3, 0);
  };
  const auto touch = check(0.3);
  EXPECT_TRUE(touch.collision_free);
  EXPECT_GE(touch.min_margin_lower_bound, -1e-9);
  const auto inside = check(0.3 + 1e-6);
  EXPECT_FALSE(inside.collision_free);
  EXPECT_FALSE(inside.work_cap_hit);
  const auto outside = check(0.3 - 1e-6);
  EXPECT_TRUE(outside.collision_free);
  std::printf("[ info ] grazing evaluations: touch %zu, inside %zu, outside %zu\n",
              touch.evaluations, inside.evaluations, outside.evaluations);
}

TEST(RefPath, LimitsAndCollisions) {
  const RefRobot robot = makeRobot(1, 1, 0, 0, -1, 2, -1, 1);
  const std::vector<RefCircle> circles{{1.5, 0, 0.2}};
  std::string why;
  EXPECT_TRUE(ref::refPathCollisionFree(robot, circles, 0,
                                        {{1, 0}, {2, 0}, {2, 1}}, 1e-9, &why))
      << why;
  EXPECT_FALSE(ref::refPathCollisionFree(robot, circles, 0, {{1, 0}, {2.1, 0}},
                                         1e-9, &why));
  EXPECT_NE(why.find("limits"), std::string::npos) << why;
  // Within tol of the limit is accepted.
  EXPECT_TRUE(ref::refPathCollisionFree(robot, circles, 0, {{1, 0}, {2 + 1e-10, 0}},
                                        1e-9, &why));
  EXPECT_FALSE(ref::refPathCollisionFree(robot, circles, 0,
                                         {{1, 0}, {-0.5, 0}, {-0.5, 0.5}}, 1e-9,
                                         &why));
  EXPECT_NE(why.find("segment 0 -> 1 collides"), std::string::npos) << why;
  EXPECT_FALSE(ref::refPathCollisionFree(robot, circles, 0, {}, 1e-9, &why));
  EXPECT_TRUE(ref::refPathCollisionFree(robot, circles, 0, {{1, 0}}, 1e-9, &why));
  EXPECT_FALSE(ref::refPathCollisionFree(robot, circles, 0, {{0, 0}}, 1e-9, &why));
}

// ---------------------------------------------------------------------------
// Performance: 240 x 240 one-degree grid with 6 obstacles.
// ---------------------------------------------------------------------------

TEST(RefPerformance, Grid240With6Obstacles) {
  const RefRobot robot = makeRobot(1.0, 0.8, 0.05, 0.04, -120 * kDeg, 120 * kDeg,
                                   -120 * kDeg, 120 * kDeg);
  const std::vector<RefCircle> circles{{1.2, 0.3, 0.15}, {-0.4, 1.1, 0.2},
                                       {0.5, -1.3, 0.1}, {-1.0, -0.6, 0.25},
                                       {0.2, 0.6, 0.08}, {1.6, -0.9, 0.12}};
  const double clearance = 0.02, s = 1 * kDeg;
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  const auto cons = ref::refCSpace(robot, circles, clearance, s, s, true);
  auto t1 = Clock::now();
  const auto cent = ref::refCSpace(robot, circles, clearance, s, s, false);
  auto t2 = Clock::now();
  ASSERT_EQ(cons.size(), 240u * 240u);
  int nb = 0, na = 0, nbc = 0;
  for (std::size_t i = 0; i < cons.size(); ++i) {
    nb += cons[i] == RefVerdict::kBlocked;
    na += cons[i] == RefVerdict::kAmbiguous;
    nbc += cent[i] == RefVerdict::kBlocked;
    if (cent[i] == RefVerdict::kBlocked) {
      EXPECT_EQ(cons[i], RefVerdict::kBlocked);
    }
  }
  const double ms_cons = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double ms_cent = std::chrono::duration<double, std::milli>(t2 - t1).count();
  std::printf("[ info ] 240x240 conservative: %.1f ms (%d blocked, %d ambiguous);"
              " center: %.1f ms (%d blocked)\n",
              ms_cons, nb, na, ms_cent, nbc);
  EXPECT_LT(ms_cons, 30000.0);  // generous: only catches pathological slowness

  // Spot-check 3000 random cells against dense sampling.
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<int> pick(0, 240 * 240 - 1);
  for (int k = 0; k < 3000; ++k) {
    const int idx = pick(rng);
    const double q1a = robot.lo1 + (idx % 240) * s, q2a = robot.lo2 + (idx / 240) * s;
    const double m = sampledMinMargin(robot, circles, clearance, q1a, q1a + s,
                                      q2a, q2a + s, 6);
    if (cons[idx] == RefVerdict::kFree) {
      EXPECT_GE(m, 0.0) << idx;
    }
    if (m < -1e-9) {
      EXPECT_EQ(cons[idx], RefVerdict::kBlocked) << idx;
    }
  }

  // Centre mode search with continuous edge checks, end to end.
  std::vector<bool> blocked(cent.size());
  for (std::size_t i = 0; i < cent.size(); ++i)
    blocked[i] = cent[i] != RefVerdict::kFree;
  auto t3 = Clock::now();
  const auto move_ok = ref::refCenterSegmentMoveOk(robot, circles, clearance, s, s);
  // Goal = highest id in the start's component under the same move rules
  // (no corner cutting + segment check), found by an independent BFS whose
  // size must also match Dijkstra's `reachable`.
  int start_id = 0;
  for (std::size_t i = 0; i < blocked.size() && !start_id; ++i)
    if (!blocked[i]) start_id = static_cast<int>(i) + 1;
  ASSERT_NE(start_id, 0);
  std::vector<char> seen(blocked.size(), 0);
  std::vector<int> todo{start_id - 1};
  seen[start_id - 1] = 1;
  std::size_t component = 0;
  int goal_id = start_id;
  while (!todo.empty()) {
    const int cur = todo.back();
    todo.pop_back();
    ++component;
    goal_id = std::max(goal_id, cur + 1);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int c = cur % 240 + dc, rw = cur / 240 + dr;
        if ((dr == 0 && dc == 0) || c < 0 || c >= 240 || rw < 0 || rw >= 240) continue;
        const int next = rw * 240 + c;
        if (seen[next] || blocked[next]) continue;
        if (dr && dc && (blocked[cur / 240 * 240 + c] || blocked[rw * 240 + cur % 240]))
          continue;
        if (!move_ok(cur + 1, next + 1)) continue;
        seen[next] = 1;
        todo.push_back(next);
      }
    }
  }
  ASSERT_NE(start_id, goal_id);
  const auto r =
      ref::refDijkstra(240, 240, s, s, blocked, start_id, goal_id, false, move_ok);
  auto t4 = Clock::now();
  std::printf("[ info ] center-mode Dijkstra %d -> %d with segment checks: %.1f ms,"
              " found=%d cost=%.6f reachable=%zu\n",
              start_id, goal_id,
              std::chrono::duration<double, std::milli>(t4 - t3).count(),
              int(r.found), r.cost, r.reachable);
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.reachable, component);
  if (r.found) {
    std::vector<std::array<double, 2>> path;
    for (int id : r.ids)
      path.push_back({robot.lo1 + ((id - 1) % 240 + 0.5) * s,
                      robot.lo2 + ((id - 1) / 240 + 0.5) * s});
    std::string why;
    EXPECT_TRUE(ref::refPathCollisionFree(robot, circles, clearance, path, 1e-9, &why))
        << why;
  }
}
