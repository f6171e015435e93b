// The shape seam inside the map: incremental and deferred polygon maps against a fresh eager
// build, the bounding-circle hierarchy against a plain scan of every obstacle, heights under
// the links, and boxes.
#include <gtest/gtest.h>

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

}  // namespace
