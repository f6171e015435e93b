// Self-tests of the reference's polygon and fence geometry (test/reference/reference.hpp) on
// hand-computed cases and against dense sampling. If these fail, the oracle (not the library)
// is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "reference/reference.hpp"

namespace ref = scara_planner_ref;
using ref::RefPolygon;
using ref::RefRobot;
using ref::RefVerdict;
using ref::RefWorld;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

RefPolygon square(double cx, double cy, double half, bool keep_in = false) {
  return RefPolygon{{{cx - half, cy - half}, {cx + half, cy - half}, {cx + half, cy + half}, {cx - half, cy + half}},
                    keep_in};
}

// An L: the square [0, 2]^2 without (1, 2]^2 (reflex vertex at (1, 1)).
RefPolygon lShape(bool keep_in = false) {
  return RefPolygon{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, keep_in};
}

// Star-shaped about (cx, cy): n vertices at increasing angles, radii in [r0, r1].
RefPolygon star(std::mt19937_64& rng, double cx, double cy, double r0, double r1, int n, bool keep_in = false) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RefPolygon p;
  p.keep_in = keep_in;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * (i + 0.1 + 0.8 * u(rng)) / n, r = r0 + (r1 - r0) * u(rng);
    p.vertices.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return p;
}

// Brute force: min over n + 1 points of the signed distance from the forbidden region,
// computed from first principles (distance to every edge, containment by dense ray casting).
double sampledSigned(const RefPolygon& poly, double ax, double ay, double bx, double by, int n) {
  double m = std::numeric_limits<double>::infinity();
  const std::size_t nv = poly.vertices.size();
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const double px = ax + t * (bx - ax), py = ay + t * (by - ay);
    double e = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (std::size_t i = 0, j = nv - 1; i < nv; j = i++) {
      const auto& a = poly.vertices[i];
      const auto& b = poly.vertices[j];
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      double s = ((px - a[0]) * dx + (py - a[1]) * dy) / (dx * dx + dy * dy);
      s = std::min(1.0, std::max(0.0, s));
      e = std::min(e, std::hypot(px - a[0] - s * dx, py - a[1] - s * dy));
      if ((a[1] > py) != (b[1] > py) && px < a[0] + (py - a[1]) * dx / dy) inside = !inside;
    }
    const double sd = inside ? -e : e;
    m = std::min(m, poly.keep_in ? -sd : sd);
  }
  return m;
}

}  // namespace

TEST(RefPolygonGeometry, SquareObstacleByHand) {
  const RefPolygon sq = square(0, 0, 1);
  // Through the middle: the deepest point is the centre, 1 from the boundary.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(sq, -3, 0, 3, 0), -1.0, 1e-15);
  // Ending inside at (0.5, 0), past the centre: depth 1 (at the centre).
  EXPECT_NEAR(ref::refSegmentPolygonSigned(sq, -3, 0, 0.5, 0), -1.0, 1e-15);
  // Ending at (-0.5, 0): depth 0.5.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(sq, -3, 0, -0.5, 0), -0.5, 1e-15);
  // Above it: distance 1.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(sq, -3, 2, 3, 2), 1.0, 1e-15);
  // Diagonal miss of the corner (1, 1): the line x + y = 3 is sqrt(2)/2 from it.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(sq, 3, 0, 0, 3), std::sqrt(0.5), 1e-15);
  // Touching an edge along its length, and touching a vertex: 0 (not a collision).
  EXPECT_EQ(ref::refSegmentPolygonSigned(sq, -3, 1, 3, 1), 0.0);
  EXPECT_EQ(ref::refSegmentPolygonSigned(sq, 0, 2, 2, 0), 0.0);
  // Distance with containment: a segment wholly inside is at distance 0.
  EXPECT_EQ(ref::refSegmentPolygonDistance(sq, -0.1, 0, 0.1, 0), 0.0);
  EXPECT_NEAR(ref::refSegmentPolygonDistance(sq, 2, 0, 3, 0), 1.0, 1e-15);
  EXPECT_TRUE(ref::refPointInPolygon(sq, 1, 0.3));
  EXPECT_TRUE(ref::refPointInPolygon(sq, 0, 0));
  EXPECT_FALSE(ref::refPointInPolygon(sq, 1.0000001, 0));
}

TEST(RefPolygonGeometry, FenceByHand) {
  const RefPolygon fence = square(0, 0, 1, true);
  // Inside, the clearance is the distance to the fence.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(fence, 0, 0, 0.5, 0), 0.5, 1e-15);
  EXPECT_NEAR(ref::refSegmentPolygonSigned(fence, -0.25, 0, 0.25, 0.25), 0.75, 1e-15);
  // Reaching out to (1.5, 0): 0.5 outside.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(fence, 0, 0, 1.5, 0), -0.5, 1e-15);
  // Reaching exactly to the fence: touching, not a collision.
  EXPECT_EQ(ref::refSegmentPolygonSigned(fence, 0, 0, 1, 0), 0.0);
  // Wholly outside, 2 .. 3 away.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(fence, 3, 0, 4, 0), -3.0, 1e-15);
}

TEST(RefPolygonGeometry, LShapeReflexVertex) {
  const RefPolygon l = lShape();
  // The horizontal line y = 1.5 from x = -1 to 0.5 is inside the upper arm of the L
  // (x in [0, 1]); the deepest point is at x = 0.5, 0.5 from the walls x = 0 and x = 1.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(l, -1, 1.5, 0.5, 1.5), -0.5, 1e-15);
  // Through the notch, y = 1.5 from x = 1.2 to 3: outside, 0.2 from the edge x = 1.
  EXPECT_NEAR(ref::refSegmentPolygonSigned(l, 1.2, 1.5, 3, 1.5), 0.2, 1e-15);
  // A segment in the notch ending at (1.1, 1.1), 0.1 above the edge y = 1 and 0.1 right of
  // the edge x = 1 (0.1 sqrt 2 from the reflex vertex itself).
  EXPECT_NEAR(ref::refSegmentPolygonSigned(l, 1.1, 3, 1.1, 1.1), 0.1, 1e-15);
  // The same line continued into the L: depth is the largest distance to the boundary along
  // x = 1.1 for y < 1, which is 0.5 at y = 0.5 (between y = 0 and y = 1, 0.9 from x = 2).
  EXPECT_NEAR(ref::refSegmentPolygonSigned(l, 1.1, 3, 1.1, -1), -0.5, 1e-15);
}

TEST(RefPolygonGeometry, ExactDepthAgreesWithDenseSampling) {
  // Random star-shaped (non-convex) polygons and fences, random segments: the exact value is
  // never above the sampled minimum and never below it by more than the sampling step (the
  // signed distance is 1-Lipschitz along the segment).
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int crossing = 0, deep = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const RefPolygon p = star(rng, 0.2 * u(rng), 0.2 * u(rng), 0.2, 1.0, 3 + trial % 10, trial % 3 == 0);
    const double ax = 3 * u(rng) - 1.5, ay = 3 * u(rng) - 1.5;
    const double bx = 3 * u(rng) - 1.5, by = 3 * u(rng) - 1.5;
    const int n = 2000;
    const double exact = ref::refSegmentPolygonSigned(p, ax, ay, bx, by);
    const double sampled = sampledSigned(p, ax, ay, bx, by, n);
    const double step = std::hypot(bx - ax, by - ay) / n;
    EXPECT_LE(exact, sampled + 1e-12) << "trial " << trial;
    EXPECT_GE(exact, sampled - step - 1e-12) << "trial " << trial;
    crossing += exact < 0;
    deep += exact < -0.1;
  }
  EXPECT_GT(crossing, 250);
  EXPECT_GT(deep, 100);
  std::printf("[ info ] %d of 1500 segments enter the forbidden region, %d by more than 0.1\n", crossing, deep);
}

TEST(RefPolygonGeometry, LinkMarginIsLipschitzOnBoxes) {
  // The classifier's box bound must hold for polygon pairs too.
  std::mt19937_64 rng(4321);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 6000; ++trial) {
    const RefRobot robot{0.2 + u(rng), 0.2 + u(rng), 0.0, 0.0, -kPi, kPi, -kPi, kPi};
    RefWorld w;
    w.polygons.push_back(star(rng, 2 * u(rng) - 1, 2 * u(rng) - 1, 0.1, 0.6, 3 + trial % 8, trial % 4 == 0));
    const ref::detail::Scene scene = ref::detail::makeScene(robot, w, 0.01);
    const double c1 = 8 * u(rng) - 4, c2 = 8 * u(rng) - 4;
    const double h1 = 0.3 * u(rng), h2 = 0.3 * u(rng);
    const double q1 = c1 + h1 * (2 * u(rng) - 1), q2 = c2 + h2 * (2 * u(rng) - 1);
    double b1, b2;
    ref::detail::boxBounds(robot, c2 - h2, c2 + h2, h1, h2, &b1, &b2);
    const auto pc = ref::detail::armPose(robot, c1, c2);
    const auto pq = ref::detail::armPose(robot, q1, q2);
    for (std::uint32_t pair = 0; pair < 2; ++pair) {
      // Exact margins (no quick estimate) on both sides.
      ref::detail::Scene exact = scene;
      exact.quick_below = -std::numeric_limits<double>::infinity();
      const double dm = std::fabs(ref::detail::pairMargin(exact, pq, pair) - ref::detail::pairMargin(exact, pc, pair));
      const double bound = pair == 0 ? b1 : b2;
      EXPECT_LE(dm, bound + 1e-12) << "trial " << trial << " pair " << pair;
      if (bound > 0) worst = std::max(worst, dm / bound);
    }
  }
  std::printf("[ info ] worst |dm| / bound = %.4f\n", worst);
}

TEST(RefPolygonCell, AgreesWithDenseSamplingOnPolygonScene) {
  // Necessary conditions on a scene with a box, an L, a star and a fence: kFree cells have no
  // sampled collision, sampled collisions deeper than tol are kBlocked, centre-blocked cells
  // are conservative-blocked; every witness lies in its cell and collides.
  std::mt19937_64 rng(17);
  const RefRobot robot{1.0, 0.8, 0.03, 0.02, -150 * kDeg, 150 * kDeg, -150 * kDeg, 150 * kDeg};
  RefWorld w;
  w.polygons.push_back(square(1.1, 0.4, 0.15));
  RefPolygon l = lShape();
  for (auto& v : l.vertices) v = {-1.2 + 0.2 * v[0], -0.6 + 0.25 * v[1]};
  w.polygons.push_back(l);
  w.polygons.push_back(star(rng, 0.1, 1.2, 0.05, 0.25, 9));
  w.polygons.push_back(RefPolygon{{{-1.6, -1.5}, {1.7, -1.4}, {1.6, 1.7}, {-1.5, 1.6}}, true});
  w.circles.push_back({0.3, -1.0, 0.1});
  const double clearance = 0.01, s = 10 * kDeg;
  const auto cons = ref::refCSpace(robot, w, clearance, s, s, true);
  const auto cent = ref::refCSpace(robot, w, clearance, s, s, false);
  int n_blocked = 0, n_free = 0, n_amb = 0;
  for (int row = 0; row < 30; ++row) {
    for (int col = 0; col < 30; ++col) {
      const std::size_t idx = row * 30 + col;
      const double q1a = robot.lo1 + col * s, q2a = robot.lo2 + row * s;
      double m = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= 8; ++i)
        for (int j = 0; j <= 8; ++j)
          m = std::min(m, ref::refMargin(robot, w, clearance, q1a + s * i / 8, q2a + s * j / 8));
      if (cons[idx] == RefVerdict::kFree) {
        EXPECT_GE(m, 0.0) << idx;
      }
      if (m < -1e-9) {
        EXPECT_EQ(cons[idx], RefVerdict::kBlocked) << idx;
      }
      if (cent[idx] == RefVerdict::kBlocked) {
        EXPECT_EQ(cons[idx], RefVerdict::kBlocked) << idx;
      }
      if (cons[idx] == RefVerdict::kBlocked) {
        const auto r = ref::refCellConservativeDetailed(robot, w, clearance, q1a, q1a + s, q2a, q2a + s);
        EXPECT_GE(r.witness_q1, q1a);
        EXPECT_LE(r.witness_q1, q1a + s);
        EXPECT_GE(r.witness_q2, q2a);
        EXPECT_LE(r.witness_q2, q2a + s);
        EXPECT_LT(ref::refMargin(robot, w, clearance, r.witness_q1, r.witness_q2), -1e-9);
      }
      n_blocked += cons[idx] == RefVerdict::kBlocked;
      n_free += cons[idx] == RefVerdict::kFree;
      n_amb += cons[idx] == RefVerdict::kAmbiguous;
    }
  }
  EXPECT_GT(n_blocked, 50);
  EXPECT_GT(n_free, 50);
  EXPECT_EQ(n_amb, 0);
  std::printf("[ info ] %d blocked, %d free\n", n_blocked, n_free);
}

TEST(RefPolygonCell, ThinBoxInsideTheCellIsFound) {
  // A 1 mm box on the tip of an interior configuration: corners and centre are free, only the
  // subdivision can find the collision.
  const RefRobot robot{1, 1, 0, 0, -kPi, kPi, -kPi, kPi};
  const double q1 = 0.03, q2 = 0.07;
  const double tx = std::cos(q1) + std::cos(q1 + q2), ty = std::sin(q1) + std::sin(q1 + q2);
  RefWorld w;
  w.polygons.push_back(square(tx + 0.0005, ty, 0.0005));
  const double a = 0.0, b = 0.2, c = -0.1, d = 0.1;
  for (double x : {a, b})
    for (double y : {c, d}) ASSERT_GT(ref::refMargin(robot, w, 0, x, y), 0.01);
  ASSERT_GT(ref::refMargin(robot, w, 0, 0.1, 0.0), 0.001);
  const auto res = ref::refCellConservativeDetailed(robot, w, 0, a, b, c, d);
  EXPECT_EQ(res.verdict, RefVerdict::kBlocked);
  EXPECT_LT(ref::refMargin(robot, w, 0, res.witness_q1, res.witness_q2), -1e-9);
  EXPECT_EQ(ref::refCellCenter(robot, w, 0, a, b, c, d), RefVerdict::kFree);
}

TEST(RefPolygonCell, TouchingIsAmbiguousNotBlocked) {
  // Zero radius, a box whose lower edge is the line y = 0 for x in [0.5, 1.5]: the straight arm
  // along +X (q1 = 0) touches it; q1 slightly positive enters it. The cell [-10, 0] deg x any
  // q2 near 0 has minimum margin exactly 0: undecidable at any tolerance -> ambiguous. The cell
  // [-20, -10] deg is free.
  const RefRobot robot{1, 1, 0, 0, -kPi, kPi, -kPi, kPi};
  RefWorld w;
  w.polygons.push_back(RefPolygon{{{0.5, 0}, {1.5, 0}, {1.5, 0.5}, {0.5, 0.5}}, false});
  const auto touch = ref::refCellConservativeDetailed(robot, w, 0, -10 * kDeg, 0, -kDeg, kDeg, 1e-9, 20000);
  EXPECT_NE(touch.verdict, RefVerdict::kFree);
  if (touch.verdict == RefVerdict::kBlocked) {
    // The forearm bent up (q2 = 1 deg) does enter the box: a real witness.
    EXPECT_LT(ref::refMargin(robot, w, 0, touch.witness_q1, touch.witness_q2), -1e-9);
  }
  EXPECT_EQ(ref::refCellConservative(robot, w, 0, -20 * kDeg, -10 * kDeg, -kDeg, 0), RefVerdict::kFree);
  // The straight arm at q1 = 0 exactly: touching, margin 0.
  EXPECT_EQ(ref::refMargin(robot, w, 0, 0, 0), 0.0);
  EXPECT_LT(ref::refMargin(robot, w, 0, 1e-3, 0), -1e-4);
}

TEST(RefPolygonSegment, FenceAndThinPolygonOnMotions) {
  const RefRobot robot{1, 1, 0, 0, -kPi, kPi, -kPi, kPi};
  // A fence of radius ~1.9 (regular 64-gon): the straight arm (reach 2) pokes out, a bent one
  // does not. Motion from bent to bent through straight is not free; bent to bent with the
  // elbow kept bent is.
  RefPolygon fence;
  fence.keep_in = true;
  for (int i = 0; i < 64; ++i) fence.vertices.push_back({1.9 * std::cos(2 * kPi * i / 64), 1.9 * std::sin(2 * kPi * i / 64)});
  RefWorld w;
  w.polygons.push_back(fence);
  EXPECT_LT(ref::refMargin(robot, w, 0, 0.3, 0), -0.05);
  EXPECT_GT(ref::refMargin(robot, w, 0, 0.3, 1.0), 0.1);
  EXPECT_FALSE(ref::refCheckSegment(robot, w, 0, 0, 1.0, 0, -1.0).collision_free);
  EXPECT_TRUE(ref::refCheckSegment(robot, w, 0, 0, 1.0, 2.0, 1.2).collision_free);
  // A thin box crossed only in the middle of a motion whose ends are free.
  RefWorld t;
  t.polygons.push_back(RefPolygon{{{1.5, -0.001}, {2.5, -0.001}, {2.5, 0.001}, {1.5, 0.001}}, false});
  ASSERT_GT(ref::refMargin(robot, t, 0, -0.2, 0), 0.1);
  ASSERT_GT(ref::refMargin(robot, t, 0, 0.2, 0), 0.1);
  const auto c = ref::refCheckSegment(robot, t, 0, -0.2, 0, 0.2, 0);
  EXPECT_FALSE(c.collision_free);
  EXPECT_FALSE(c.work_cap_hit);
  EXPECT_NEAR(c.witness_t, 0.5, 0.01);
  std::string why;
  EXPECT_FALSE(ref::refPathCollisionFree(robot, t, 0, {{-0.2, 0}, {0.2, 0}}, 1e-9, &why));
  EXPECT_TRUE(ref::refPathCollisionFree(robot, t, 0, {{-0.2, 0}, {-0.2, -1.0}, {0.2, -1.0}}, 1e-9, &why)) << why;
}
