// The shape seam inside the map: incremental and deferred polygon maps against a fresh eager
// build, the bounding-circle hierarchy against a plain scan of every obstacle, heights under
// the links, boxes, and the closed forms of a polygon's column (detail/shape_column.hpp)
// against the exact segment test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "core/test_support.hpp"

namespace {

namespace sp = scara_planner;
using scara_test::testSeed;

sp::GridGeometry gridOf(const sp::Robot& robot, double step_deg) {
  sp::GridSpec spec = sp::GridSpec::fromRobot(robot, 0.0);
  spec.step = {sp::degToRad(step_deg), sp::degToRad(step_deg)};
  sp::GridGeometry g;
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kOk);
  return g;
}

/// A random obstacle within reach: a circle, a rotated box or a star-shaped polygon.
sp::Shape randomShape(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const sp::Point2 c(-0.6 + 1.2 * u(rng), -0.6 + 1.2 * u(rng));
  switch (rng() % 3) {
    case 0: return sp::Shape::makeCircle(c.x(), c.y(), 0.01 + 0.06 * u(rng));
    case 1: return sp::Shape::makeBox(c.x(), c.y(), 0.02 + 0.2 * u(rng), 0.02 + 0.1 * u(rng), 6.0 * u(rng));
    default: {
      const int n = 6 + static_cast<int>(rng() % 8);
      std::vector<sp::Point2> v;
      for (int i = 0; i < n; ++i) {
        const double a = sp::kTwoPi * i / n, r = (i % 2 ? 0.02 : 0.08) * (0.6 + 0.4 * u(rng));
        v.push_back(c + r * sp::Point2(std::cos(a), std::sin(a)));
      }
      return sp::Shape::makePolygon(v.data(), v.size());
    }
  }
}

std::vector<bool> cellsOf(const sp::ObstacleMap<>& map) {
  std::vector<bool> out(map.grid().cellCount());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = map.blocked(static_cast<sp::CellIndex>(i));
  return out;
}

TEST(ShapeMap, IncrementalAndDeferredPolygonMapsEqualAFreshEagerBuild) {
  std::mt19937 rng(testSeed(17));
  for (int trial = 0; trial < 6; ++trial) {
    sp::Robot robot;
    robot.link_radius = {0.01 * (trial % 3), 0.015 * (trial % 2)};
    const sp::GridGeometry grid = gridOf(robot, trial % 2 ? 6.0 : 4.0);
    sp::CSpaceOptions opt;
    opt.mode = trial % 3 == 2 ? sp::CellMode::kCenter : sp::CellMode::kConservative;
    sp::ObstacleMap<> inc, fresh;
    ASSERT_EQ(inc.configure(robot, grid, opt), sp::Status::kOk);
    ASSERT_EQ(fresh.configure(robot, grid, opt), sp::Status::kOk);
    inc.setDeferred(trial % 2 == 0);
    std::vector<sp::Shape> live;
    std::vector<sp::ObstacleId> ids;
    const sp::Point2 fence[4] = {{-0.5, -0.55}, {0.55, -0.5}, {0.5, 0.55}, {-0.55, 0.5}};
    for (int step = 0; step < 25; ++step) {
      const unsigned op = rng() % 4;
      if (op <= 1 || live.empty()) {
        sp::Shape s = step == 3 ? sp::Shape::makeKeepIn(fence, 4) : randomShape(rng);
        sp::ObstacleId id = 0;
        ASSERT_EQ(inc.add(s, &id), sp::Status::kOk);
        live.push_back(s);
        ids.push_back(id);
      } else if (op == 2) {
        const std::size_t k = rng() % live.size();
        live[k] = randomShape(rng);
        ASSERT_EQ(inc.move(ids[k], live[k]), sp::Status::kOk);
      } else {
        const std::size_t k = rng() % live.size();
        ASSERT_EQ(inc.remove(ids[k]), sp::Status::kOk);
        live.erase(live.begin() + static_cast<std::ptrdiff_t>(k));
        ids.erase(ids.begin() + static_cast<std::ptrdiff_t>(k));
      }
      ASSERT_EQ(fresh.assign(live.data(), live.size()), sp::Status::kOk);
      inc.rasterizeAll();
      ASSERT_EQ(cellsOf(inc), cellsOf(fresh)) << "trial " << trial << " step " << step;
    }
  }
}

/// Compares the map's queries on `shapes` (which go through its broad phase) with a scan of
/// every shape, on random short motions with extra clearance 0 and `extra`; returns how many
/// of the motions are free. The minimum margin counts the obstacles that can block the links,
/// here the first `blocking` shapes.
int expectQueriesEqualAScan(const std::vector<sp::Shape>& shapes, std::size_t blocking, double extra_clearance,
                            std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sp::Robot robot;
  robot.link_radius = {0.01, 0.005};
  const sp::GridGeometry grid = gridOf(robot, 6.0);
  sp::ObstacleMap<> map;
  EXPECT_EQ(map.configure(robot, grid, sp::CSpaceOptions{}), sp::Status::kOk);
  EXPECT_EQ(map.assign(shapes.data(), shapes.size()), sp::Status::kOk);
  int free_motions = 0;
  for (int q = 0; q < 200; ++q) {
    const sp::JointVector a(-2.0 + 4.0 * u(*rng), -2.0 + 4.0 * u(*rng));
    const sp::JointVector b = a + sp::JointVector(0.2 * (u(*rng) - 0.5), 0.2 * (u(*rng) - 0.5));
    const double extra = q % 2 ? extra_clearance : 0.0;
    bool scan_free = true;
    double scan_margin = std::numeric_limits<double>::infinity(), scan_clear = scan_margin;
    std::size_t scan_id = 0;
    const sp::ArmPose pose = sp::forwardKinematics(robot, a);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      scan_free = scan_free && sp::motionFree(robot, shapes[i], extra, a, b);
      if (i < blocking) scan_margin = std::min(scan_margin, sp::configurationMargin(robot, pose, shapes[i], 0.0));
      const double c = std::min(sp::linkMargin(shapes[i], pose, 0, robot.link_radius[0]),
                                sp::linkMargin(shapes[i], pose, 1, robot.link_radius[1]));
      if (c < scan_clear) {
        scan_clear = c;
        scan_id = i;
      }
    }
    free_motions += scan_free;
    EXPECT_EQ(map.motionFree(a, b, extra, 1e-10), scan_free) << q;
    EXPECT_EQ(map.minimumMargin(a), scan_margin) << q;
    sp::ObstacleId id = 0;
    int link = -1;
    EXPECT_EQ(map.clearanceAt(pose, &id, &link), scan_clear) << q;
    // Overlaps tie (a crossing link's depth is a lower bound, the same for several boxes): the
    // obstacle is unique only for a positive clearance.
    if (scan_clear > 0.0) {
      EXPECT_EQ(id, scan_id) << q;
    }
  }
  return free_motions;
}

/// A small box or circle (5 to 20 mm) centred at c.
sp::Shape smallShape(const sp::Point2& c, int i, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return i % 2 ? sp::Shape::makeCircle(c.x(), c.y(), 0.005 + 0.01 * u(*rng))
               : sp::Shape::makeBox(c.x(), c.y(), 0.01 + 0.02 * u(*rng), 0.01 + 0.02 * u(*rng), 6.0 * u(*rng));
}

TEST(ShapeMap, BoundingHierarchyGivesTheAnswersOfAScanOfEveryObstacle) {
  std::mt19937 rng(testSeed(23));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Small obstacles, so that motions are both free and not.
  std::vector<sp::Shape> shapes;
  for (int i = 0; i < 120; ++i) shapes.push_back(smallShape(sp::Point2(-0.65 + 1.3 * u(rng), -0.65 + 1.3 * u(rng)), i, &rng));
  const int free_motions = expectQueriesEqualAScan(shapes, shapes.size(), 0.02, &rng);
  // Both answers occur, so the comparison means something.
  EXPECT_GT(free_motions, 10);
  EXPECT_LT(free_motions, 190);
}

TEST(ShapeMap, FewObstaclesInReachAmongManyOutOfReachGiveTheAnswersOfAScan) {
  // 8 obstacles in front of the base and in reach (the near set is scanned) and 100 out of
  // reach, 0.66 to 0.8 m from the base: the extra clearance of 0.1 m brings some of those
  // within the motion checks' reach; the minimum margin leaves them out.
  std::mt19937 rng(testSeed(29));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<sp::Shape> shapes;
  for (int i = 0; i < 8; ++i) {
    const double r = 0.15 + 0.4 * u(rng), a = sp::degToRad(-100.0 + 200.0 * u(rng));
    shapes.push_back(smallShape(sp::Point2(r * std::cos(a), r * std::sin(a)), i, &rng));
  }
  for (int i = 0; i < 100; ++i) {
    const double r = 0.66 + 0.14 * u(rng), a = 2.0 * sp::kPi * u(rng);
    shapes.push_back(smallShape(sp::Point2(r * std::cos(a), r * std::sin(a)), i, &rng));
  }
  const int free_motions = expectQueriesEqualAScan(shapes, 8, 0.1, &rng);
  EXPECT_GT(free_motions, 10);
  EXPECT_LT(free_motions, 199);
}

TEST(ShapeMap, ObstaclesNoTallerThanTheLinksUndersideBlockNothing) {
  sp::Robot robot;
  const sp::GridGeometry grid = gridOf(robot, 6.0);
  sp::CSpaceOptions opt;
  opt.link_underside_z = 0.10;
  sp::ObstacleMap<> map;
  ASSERT_EQ(map.configure(robot, grid, opt), sp::Status::kOk);
  sp::Shape tray = sp::Shape::makeBox(0.35, 0.40, 0.2, 0.2, 0.0);
  tray.height = 0.10;  // its top at the links' underside: the links pass over it
  ASSERT_EQ(map.add(tray), sp::Status::kOk);
  EXPECT_EQ(map.blockedCount(), 0u);
  EXPECT_TRUE(map.configurationFree(sp::JointVector(sp::degToRad(48.0), 0.0)));
  sp::Shape post = tray;
  post.height = 0.1000001;
  ASSERT_EQ(map.add(post), sp::Status::kOk);
  EXPECT_GT(map.blockedCount(), 0u);
  EXPECT_FALSE(map.configurationFree(sp::JointVector(std::atan2(0.40, 0.35), 0.0)));
  sp::Shape bad = tray;
  bad.height = -1.0;
  EXPECT_EQ(map.add(bad), sp::Status::kInvalidObstacle);
  EXPECT_EQ(sp::shapeError(bad), sp::ShapeError::kBadHeight);
}

TEST(ShapeMap, ConfigurationFreeIsANonNegativeMinimumMargin) {
  std::mt19937 rng(testSeed(59));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int blocked = 0, free = 0;
  for (int trial = 0; trial < 40; ++trial) {
    sp::Robot robot;
    robot.link_radius = {0.02 * u(rng), 0.02 * u(rng)};
    sp::CSpaceOptions opt;
    opt.clearance = trial % 2 ? 0.0 : 0.01 * u(rng);
    sp::ObstacleMap<> map;
    ASSERT_EQ(map.configure(robot, gridOf(robot, 6.0), opt), sp::Status::kOk);
    std::vector<sp::Shape> shapes;
    for (int i = 0; i < 1 + trial % 5; ++i) shapes.push_back(randomShape(rng));
    if (trial % 3 == 0) {
      const double w = 0.4 + 0.4 * u(rng);
      const sp::Point2 fence[4] = {{-w, -w}, {w, -w}, {w, w}, {-w, w}};
      shapes.push_back(sp::Shape::makeKeepIn(fence, 4));
    }
    ASSERT_EQ(map.assign(shapes.data(), shapes.size()), sp::Status::kOk);
    for (int k = 0; k < 200; ++k) {
      const sp::JointVector q(sp::degToRad(-120.0 + 240.0 * u(rng)), sp::degToRad(-120.0 + 240.0 * u(rng)));
      const bool expected = map.minimumMargin(q) >= 0.0;
      ASSERT_EQ(map.configurationFree(q), expected) << "trial " << trial << " q " << q.transpose();
      (expected ? free : blocked) += 1;
    }
  }
  EXPECT_GT(blocked, 500);
  EXPECT_GT(free, 500);
}

TEST(ShapeMap, BoxCornersAreTheRotatedRectangle) {
  const sp::Shape b = sp::Shape::makeBox(1.0, 2.0, 0.4, 0.2, 0.5 * sp::kPi);
  ASSERT_EQ(b.vertex_count, 4u);
  // Width 0.4 along +y after a quarter turn, height 0.2 along -x.
  EXPECT_NEAR(b.vertices[0].x(), 1.1, 1e-12);
  EXPECT_NEAR(b.vertices[0].y(), 1.8, 1e-12);
  EXPECT_NEAR(b.vertices[2].x(), 0.9, 1e-12);
  EXPECT_NEAR(b.vertices[2].y(), 2.2, 1e-12);
  EXPECT_NEAR(sp::polygon::doubleArea(b.vertices.data(), 4), 2.0 * 0.08, 1e-12);
  EXPECT_EQ(sp::shapeError(sp::Shape::makeBox(0, 0, 0.0, 1.0, 0.0)), sp::ShapeError::kBadSize);
  EXPECT_EQ(sp::shapeError(sp::Shape::makeBox(0, 0, 1.0, -1.0, 0.0)), sp::ShapeError::kBadSize);
}

/// A random convex polygon about c: n points on an ellipse at increasing angles, turned.
std::vector<sp::Point2> randomConvex(std::mt19937& rng, const sp::Point2& c) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 3 + static_cast<int>(rng() % 9);
  std::vector<double> a;
  for (int i = 0; i < n; ++i) a.push_back(sp::kTwoPi * u(rng));
  std::sort(a.begin(), a.end());
  const double rx = 0.01 + 0.15 * u(rng), ry = 0.01 + 0.15 * u(rng), turn = sp::kTwoPi * u(rng);
  std::vector<sp::Point2> v;
  for (double t : a) {
    const sp::Point2 p(rx * std::cos(t), ry * std::sin(t));
    v.push_back(c + sp::Point2(std::cos(turn) * p.x() - std::sin(turn) * p.y(), std::sin(turn) * p.x() + std::cos(turn) * p.y()));
  }
  return v;
}

TEST(PolygonColumn, ConvexConeHoldsExactlyTheDirectionsInWhichTheSegmentCollides) {
  std::mt19937 rng(testSeed(41));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sp::Robot robot;
  int cones = 0, declined = 0, hit_directions = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const sp::Point2 c(-0.5 + u(rng), -0.5 + u(rng));
    std::vector<sp::Point2> v = rng() % 3 == 0 ? std::vector<sp::Point2>{} : randomConvex(rng, c);
    sp::Shape s;
    if (v.empty()) {
      s = sp::Shape::makeBox(c.x(), c.y(), 0.01 + 0.3 * u(rng), 0.01 + 0.1 * u(rng), sp::kTwoPi * u(rng));
    } else {
      if (rng() % 2) std::reverse(v.begin(), v.end());  // either orientation
      s = sp::Shape::makePolygon(v.data(), v.size());
    }
    if (sp::shapeError(s) != sp::ShapeError::kNone) continue;
    robot.link_radius = {0.0, rng() % 4 == 0 ? 0.0 : 0.04 * u(rng)};
    sp::detail::PolygonGeometry<sp::kMaxPolygonVertices> g;
    sp::detail::makePolygonGeometry(robot, s, 0.0, 0.0, &g);
    ASSERT_TRUE(g.convex);
    const sp::Point2 e(-0.6 + 1.2 * u(rng), -0.6 + 1.2 * u(rng));
    const double inflation = rng() % 2 ? g.delta[1] : 0.1 * u(rng), length = 0.05 + 0.4 * u(rng);
    sp::detail::Arc arc;
    if (!g.convexCone(e, inflation, length, &arc)) {
      ++declined;  // e not clearly outside: the caller takes the per-feature arcs
      continue;
    }
    ++cones;
    ASSERT_LT(arc.half, sp::kPi / 2 + 1e-9) << "trial " << trial;
    for (int k = 0; k < 720; ++k) {
      const double phi = sp::kTwoPi * (k + u(rng)) / 720.0;
      const bool hits = sp::polygon::segmentCollides(g.v, static_cast<std::size_t>(g.n), false, e,
                                                      e + length * sp::Point2(std::cos(phi), std::sin(phi)), inflation);
      const double off = arc.empty() ? sp::kPi : std::fabs(sp::wrapPi(phi - arc.centre));
      if (!arc.empty() && std::fabs(off - arc.half) < 1e-7) continue;  // at an end: touching
      hit_directions += hits;
      ASSERT_EQ(hits, !arc.empty() && off < arc.half)
          << "trial " << trial << " phi " << phi << " arc " << arc.centre << " +- " << arc.half;
    }
  }
  EXPECT_GT(cones, 250);
  EXPECT_GT(declined, 0);
  EXPECT_GT(hit_directions, 1000);
}

TEST(PolygonColumn, ConvexFenceArcsHoldExactlyTheForearmDirectionsThatCollide) {
  std::mt19937 rng(testSeed(47));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int elbows = 0, hit_directions = 0;
  for (int trial = 0; trial < 300; ++trial) {
    sp::Robot robot;
    robot.link_length = {0.2 + 0.3 * u(rng), 0.1 + 0.3 * u(rng)};
    robot.link_radius = {0.0, rng() % 4 == 0 ? 0.0 : 0.04 * u(rng)};
    std::vector<sp::Point2> v = randomConvex(rng, sp::Point2(-0.05 + 0.1 * u(rng), -0.05 + 0.1 * u(rng)));
    const double scale = 3.0 + 3.0 * u(rng);  // about the base, some 0.1 .. 1 m out
    for (sp::Point2& p : v) p *= scale;
    if (rng() % 2) std::reverse(v.begin(), v.end());
    const sp::Shape fence = sp::Shape::makeKeepIn(v.data(), v.size());
    if (sp::shapeError(fence) != sp::ShapeError::kNone) continue;
    sp::detail::PolygonGeometry<sp::kMaxPolygonVertices> g;
    sp::detail::makePolygonGeometry(robot, fence, 0.0, 0.0, &g);
    ASSERT_TRUE(g.convex && g.keep_in);
    for (int k = 0; k < 8; ++k) {
      const double q1 = sp::kTwoPi * u(rng);
      const sp::Point2 e = robot.link_length[0] * sp::Point2(std::cos(q1), std::sin(q1));
      if (sp::polygon::pointCollides(g.v, static_cast<std::size_t>(g.n), true, e, g.delta[1])) continue;
      ++elbows;
      std::vector<sp::detail::Arc> arcs;
      g.fenceArcs(e, 0.0, [&](const sp::detail::Arc& a) { arcs.push_back(a); });
      for (int j = 0; j < 360; ++j) {
        const double phi = sp::kTwoPi * (j + u(rng)) / 360.0;
        const bool hits = sp::polygon::segmentCollides(
            g.v, static_cast<std::size_t>(g.n), true, e, e + robot.link_length[1] * sp::Point2(std::cos(phi), std::sin(phi)), g.delta[1]);
        bool in = false, at_end = false;
        for (const sp::detail::Arc& a : arcs) {
          const double off = std::fabs(sp::wrapPi(phi - a.centre));
          in = in || a.full() || off < a.half;
          at_end = at_end || std::fabs(off - a.half) < 1e-7;
        }
        if (at_end) continue;
        hit_directions += hits;
        ASSERT_EQ(hits, in) << "trial " << trial << " q1 " << q1 << " phi " << phi;
      }
    }
  }
  EXPECT_GT(elbows, 200);
  EXPECT_GT(hit_directions, 1000);
}

TEST(PolygonColumn, ConvexConeDeclinesFencesAndNonConvexPolygons) {
  sp::Robot robot;
  robot.link_radius = {0.01, 0.01};
  // The geometry points at the shape's vertices: each shape outlives its uses.
  const sp::Point2 l[6] = {{0.3, 0.3}, {0.5, 0.3}, {0.5, 0.35}, {0.35, 0.35}, {0.35, 0.5}, {0.3, 0.5}};
  const sp::Shape l_shape = sp::Shape::makePolygon(l, 6);
  sp::detail::PolygonGeometry<sp::kMaxPolygonVertices> g;
  sp::detail::makePolygonGeometry(robot, l_shape, 0.0, 0.0, &g);
  EXPECT_FALSE(g.convex);
  sp::detail::Arc arc;
  EXPECT_FALSE(g.convex && g.convexCone(sp::Point2(0.0, 0.0), 0.01, 0.2, &arc));
  const sp::Point2 fence[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const sp::Shape fence_shape = sp::Shape::makeKeepIn(fence, 4);
  sp::detail::makePolygonGeometry(robot, fence_shape, 0.0, 0.0, &g);
  EXPECT_TRUE(g.convex);  // a convex fence takes fenceArcs, never convexCone
  EXPECT_FALSE(g.convexCone(sp::Point2(2.0, 0.0), 0.01, 0.2, &arc));
  const sp::Point2 tri[3] = {{0.3, 0.0}, {0.4, 0.0}, {0.35, 0.1}};
  const sp::Shape triangle = sp::Shape::makePolygon(tri, 3);
  sp::detail::makePolygonGeometry(robot, triangle, 0.0, 0.0, &g);
  EXPECT_TRUE(g.convex);
  EXPECT_FALSE(g.convexCone(sp::Point2(0.35, 0.05), 0.01, 0.2, &arc));  // inside
  EXPECT_FALSE(g.convexCone(sp::Point2(0.35, -0.005), 0.01, 0.2, &arc));  // within the inflation
  ASSERT_TRUE(g.convexCone(sp::Point2(0.35, -0.2), 0.01, 0.1, &arc));
  EXPECT_TRUE(arc.empty());  // out of reach
  ASSERT_TRUE(g.convexCone(sp::Point2(0.35, -0.2), 0.01, 0.3, &arc));
  EXPECT_NEAR(arc.centre, sp::kPi / 2, 1e-12);  // symmetric about the triangle's axis
}

TEST(PolygonColumn, TipInversePutsTheTipAtThePointWithBothElbows) {
  std::mt19937 rng(testSeed(43));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sp::Robot robot;
  robot.link_length = {0.35, 0.25};
  for (int trial = 0; trial < 2000; ++trial) {
    const double r = 0.1 + 0.5 * u(rng), a = sp::kTwoPi * u(rng) - sp::kPi;
    const sp::Point2 p(r * std::cos(a), r * std::sin(a));
    double q1[2], q2[2];
    ASSERT_EQ(sp::detail::tipInverse(0.35, 0.25, p, q1, q2), 2);
    for (int k = 0; k < 2; ++k) {
      const sp::ArmPose pose = sp::forwardKinematics(robot, sp::JointVector(q1[k], q2[k]));
      EXPECT_LT((pose.tip - p).norm(), 1e-12) << "trial " << trial << " elbow " << k;
    }
    EXPECT_DOUBLE_EQ(q2[0], -q2[1]);
    // Beyond a bound on cos q2: none.
    const double c = std::cos(q2[0]);
    EXPECT_EQ(sp::detail::tipInverse(0.35, 0.25, p, q1, q2, c + 1e-6), 0);
  }
  double q1[2], q2[2];
  EXPECT_EQ(sp::detail::tipInverse(0.35, 0.25, sp::Point2(0.7, 0.0), q1, q2), 0);  // out of reach
}

/// The rows of a column that a polygon rasteriser blocks: each closed row meeting an open span.
std::vector<bool> rowsOf(sp::detail::PolygonRasterizer<sp::kMaxPolygonVertices>* raster, const sp::GridGeometry& grid, int col) {
  bool all = false;
  sp::detail::PolygonRasterizer<sp::kMaxPolygonVertices>::Spans spans;
  raster->spans(col, &all, &spans);
  std::vector<bool> rows(static_cast<std::size_t>(grid.rows()), all);
  for (int r = 0; r < grid.rows() && !all; ++r) {
    const double lo = grid.edge(1, r), hi = grid.edge(1, r + 1);
    for (int i = 0; i < spans.n; ++i) rows[static_cast<std::size_t>(r)] = rows[static_cast<std::size_t>(r)] || (spans.v[i].lo < hi && spans.v[i].hi > lo);
  }
  return rows;
}

// The closed form of a convex shape's column (sweepSpans: the end sets and the orbits of the
// sweep points) against the general path on the same geometry (gaps cut at the stationary
// configurations, each piece decided by the exact rigid test). Columns of 4 to 40 deg make
// the parts between the end sets wide (a forearm tangent to an orbit, a tip passing a fence
// line mid-column); rows of 0.25 deg resolve them.
TEST(PolygonColumn, SweptColumnsOfConvexShapesEqualTheDecidedGaps) {
  std::mt19937 rng(testSeed(53));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int swept = 0, swept_fences = 0, blocked_rows = 0;
  for (int trial = 0; trial < 300; ++trial) {
    sp::Robot robot;
    robot.link_length = {0.25 + 0.25 * u(rng), 0.0};
    robot.link_length[1] = robot.link_length[0] * (0.4 + 0.6 * u(rng));
    if (trial % 10 == 0) robot.link_length[1] = robot.link_length[0];
    robot.link_radius = {0.0, rng() % 4 == 0 ? 0.0 : 0.03 * u(rng)};
    const double reach = robot.link_length[0] + robot.link_length[1];
    const bool fence = trial % 3 == 0;
    std::vector<sp::Point2> v;
    if (fence) {
      // Edge lines at distances from about the closed form's least (sqrt(l1^2 - l2^2)) to
      // beyond the reach, normals in ascending order with gaps below pi (a convex polygon).
      const double l1 = robot.link_length[0], l2 = robot.link_length[1];
      const double least = std::sqrt(l1 * l1 - l2 * l2);
      const int n_edges = 3 + static_cast<int>(rng() % 6);
      std::vector<double> normal, dist;
      for (int i = 0; i < n_edges; ++i) {
        normal.push_back(sp::kTwoPi * (i + 0.8 * u(rng)) / n_edges);
        dist.push_back(least + 0.05 + (reach + 0.1 - least) * u(rng));
      }
      for (int i = 0; i < n_edges; ++i) {  // vertex i: lines i and i + 1 meet
        const int j = (i + 1) % n_edges;
        const double a = normal[static_cast<std::size_t>(i)], b = normal[static_cast<std::size_t>(j)];
        const double det = std::sin(b - a);  // (cos a, sin a) . x = c_i, likewise for b
        const double ci = dist[static_cast<std::size_t>(i)], cj = dist[static_cast<std::size_t>(j)];
        v.emplace_back((ci * std::sin(b) - cj * std::sin(a)) / det, (cj * std::cos(a) - ci * std::cos(b)) / det);
      }
    } else {
      const double r = reach * (0.3 + 0.8 * u(rng)), a = sp::kTwoPi * u(rng);
      v = randomConvex(rng, r * sp::Point2(std::cos(a), std::sin(a)));
    }
    if (rng() % 2) std::reverse(v.begin(), v.end());
    const sp::Shape shape = fence ? sp::Shape::makeKeepIn(v.data(), v.size()) : sp::Shape::makePolygon(v.data(), v.size());
    if (sp::shapeError(shape) != sp::ShapeError::kNone) continue;
    sp::GridSpec spec = sp::GridSpec::fromRobot(robot, 0.0);
    const double steps[4] = {4.0, 10.0, 24.0, 40.0};  // each divides the 240 deg range
    spec.step = {sp::degToRad(steps[trial % 4]), sp::degToRad(0.25)};
    sp::GridGeometry grid;
    ASSERT_EQ(sp::GridGeometry::make(spec, &grid), sp::Status::kOk);
    const double clearance = rng() % 2 ? 0.0 : 0.01 * u(rng);
    sp::detail::PolygonGeometry<sp::kMaxPolygonVertices> closed, general;
    sp::detail::makePolygonGeometry(robot, shape, clearance, 1e-9, &closed);
    sp::detail::makePolygonGeometry(robot, shape, clearance, 1e-9, &general);
    ASSERT_TRUE(closed.convex);
    general.sweep = false;
    swept += closed.sweep;
    swept_fences += closed.sweep && fence;
    sp::detail::PolygonRasterizer<sp::kMaxPolygonVertices> a(closed, grid, sp::CellMode::kConservative, sp::kBothLinks);
    sp::detail::PolygonRasterizer<sp::kMaxPolygonVertices> b(general, grid, sp::CellMode::kConservative, sp::kBothLinks);
    for (int col = 0; col < grid.cols(); ++col) {
      const std::vector<bool> x = rowsOf(&a, grid, col), y = rowsOf(&b, grid, col);
      for (std::size_t r = 0; r < x.size(); ++r) {
        ASSERT_EQ(x[r], y[r]) << "trial " << trial << (fence ? " fence" : " obstacle") << " column " << col << " row " << r;
        blocked_rows += x[r];
      }
    }
  }
  EXPECT_GT(swept, 200);
  EXPECT_GT(swept_fences, 40);
  EXPECT_GT(blocked_rows, 1000000);
}

TEST(PolygonColumn, AllBitsSetReadsEveryWordOfTheRange) {
  std::uint64_t w[4] = {~0ull, ~0ull, ~0ull, ~0ull};
  EXPECT_TRUE(sp::detail::allBitsSet(w, 0, 255));
  EXPECT_TRUE(sp::detail::allBitsSet(w, 63, 64));
  for (std::size_t bit : {0u, 63u, 64u, 100u, 191u, 255u}) {
    w[bit >> 6] &= ~(1ull << (bit & 63u));
    EXPECT_FALSE(sp::detail::allBitsSet(w, 0, 255)) << bit;
    EXPECT_FALSE(sp::detail::allBitsSet(w, bit, bit)) << bit;
    if (bit > 0) {
      EXPECT_TRUE(sp::detail::allBitsSet(w, bit == 64 ? 0 : bit - 1, bit - 1)) << bit;
    }
    if (bit < 255) {
      EXPECT_TRUE(sp::detail::allBitsSet(w, bit + 1, bit == 191 ? 254 : bit + 1)) << bit;
    }
    w[bit >> 6] |= 1ull << (bit & 63u);
  }
}

}  // namespace
