// Incremental C-space updates: add / remove / move of one circle gives exactly the blocked set
// of a full rebuild, while re-rasterising only the columns in the circle's footprint.
#include "test_support.hpp"

namespace {
using namespace scara_test;

sp::GridGeometry gridFor(const sp::Robot& robot, double step_deg) {
  sp::GridSpec spec = sp::GridSpec::fromRobot(robot, sp::degToRad(step_deg));
  sp::GridGeometry g;
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kOk);
  return g;
}

std::vector<bool> rebuilt(const sp::Robot& robot, const sp::GridGeometry& g, const std::vector<sp::CircleObstacle>& cs,
                          sp::CellMode mode) {
  sp::ObstacleMap<> m;
  sp::CSpaceOptions o;
  o.mode = mode;
  EXPECT_EQ(m.configure(robot, g, o), sp::Status::kOk);
  EXPECT_EQ(m.assign(cs.data(), cs.size()), sp::Status::kOk);
  return blockedById(m);
}

/// The map's bordered copy (what jump point search scans) holds the same cells as blocked()
/// and a blocked one-cell border, and its band summary says exactly which columns have a
/// blocked cell in which 64-row band. Returns the first difference, or "".
template <typename Map>
std::string borderedMismatch(const Map& m) {
  const sp::GridGeometry& g = m.grid();
  const sp::detail::BorderedBits b{m.borderedBits(), static_cast<std::int64_t>(g.rows()) + 2};
  for (int c = -1; c <= g.cols(); ++c) {
    for (int r = -1; r <= g.rows(); ++r) {
      const bool inside = c >= 0 && c < g.cols() && r >= 0 && r < g.rows();
      const bool want = !inside || m.blocked(sp::Cell{c, r});
      if (b.bit(b.at(c, r)) != want) return "cell (" + std::to_string(c) + ", " + std::to_string(r) + ")";
    }
  }
  const int block_cols = (g.cols() + 63) / 64;
  for (int c = 0; c < g.cols(); ++c) {
    for (int band = 0; band * 64 < g.rows(); ++band) {
      bool any = false;
      for (int r = 64 * band; r < std::min(g.rows(), 64 * band + 64); ++r) any = any || m.blocked(sp::Cell{c, r});
      const bool bit = (m.columnBands()[band * block_cols + c / 64] >> (c % 64)) & 1u;
      if (bit != any) return "band summary of column " + std::to_string(c) + ", band " + std::to_string(band);
    }
  }
  return "";
}

TEST(ObstacleMap, IncrementalUpdatesEqualFullRebuild) {
  const unsigned seed = testSeed(99);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.7, 0.7), ur(0.0, 0.12);
  sp::Robot robot;
  const sp::GridGeometry g = gridFor(robot, 3.0);
  for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
    sp::ObstacleMap<> m;
    sp::CSpaceOptions o;
    o.mode = mode;
    ASSERT_EQ(m.configure(robot, g, o), sp::Status::kOk);
    ASSERT_EQ(borderedMismatch(m), "");
    std::vector<sp::CircleObstacle> circles;
    std::vector<sp::ObstacleId> ids;
    for (int step = 0; step < 200; ++step) {
      const int op = circles.empty() ? 0 : static_cast<int>(rng() % 3);
      if (op == 0 && circles.size() < 12) {
        const sp::CircleObstacle c{u(rng), u(rng), ur(rng)};
        sp::ObstacleId id = sp::kNoObstacle;
        ASSERT_EQ(m.add(c, &id), sp::Status::kOk);
        circles.push_back(c);
        ids.push_back(id);
      } else if (op == 1) {
        const std::size_t k = rng() % circles.size();
        ASSERT_EQ(m.remove(ids[k]), sp::Status::kOk);
        circles.erase(circles.begin() + static_cast<long>(k));
        ids.erase(ids.begin() + static_cast<long>(k));
      } else {
        const std::size_t k = rng() % circles.size();
        const sp::CircleObstacle c{circles[k].x + 0.05 * u(rng), circles[k].y + 0.05 * u(rng), ur(rng)};
        ASSERT_EQ(m.move(ids[k], c), sp::Status::kOk);
        circles[k] = c;
      }
      ASSERT_EQ(m.obstacleCount(), circles.size());
      ASSERT_EQ(blockedById(m), rebuilt(robot, g, circles, mode)) << "step " << step << " seed " << seed;
      ASSERT_EQ(borderedMismatch(m), "") << "step " << step << " seed " << seed;
    }
    m.clear();
    ASSERT_EQ(borderedMismatch(m), "");
    ASSERT_EQ(m.blockedCount(), 0u);
  }
}

TEST(ObstacleMap, MovingOneCircleTouchesOnlyItsColumns) {
  sp::Robot robot;
  const sp::GridGeometry g = gridFor(robot, 0.5);  // 480 columns
  sp::ObstacleMap<> m;
  ASSERT_EQ(m.configure(robot, g, sp::CSpaceOptions{}), sp::Status::kOk);
  sp::ObstacleId far_id = sp::kNoObstacle, near_id = sp::kNoObstacle;
  ASSERT_EQ(m.add(sp::CircleObstacle{0.45, -0.30, 0.03}, &far_id), sp::Status::kOk);   // around q1 = -34 deg
  ASSERT_EQ(m.add(sp::CircleObstacle{-0.05, 0.50, 0.03}, &near_id), sp::Status::kOk);  // around q1 = 96 deg
  const std::size_t before = m.columnsRasterized();
  ASSERT_EQ(m.move(near_id, sp::CircleObstacle{-0.06, 0.50, 0.03}), sp::Status::kOk);
  const std::size_t touched = m.columnsRasterized() - before;
  // The circle subtends well under 120 deg of q1: far fewer than all 480 columns.
  EXPECT_GT(touched, 0u);
  EXPECT_LT(touched, 2u * 480u / 3u);
  // The untouched circle's columns were not re-rasterised: its own re-add would show up as
  // extra work equal to its footprint, which is disjoint from the moved one's.
  EXPECT_EQ(blockedById(m), rebuilt(robot, g, {sp::CircleObstacle{0.45, -0.30, 0.03}, sp::CircleObstacle{-0.06, 0.50, 0.03}},
                                    sp::CellMode::kConservative));
  // The count is per configuration.
  ASSERT_EQ(m.configure(robot, g, sp::CSpaceOptions{}), sp::Status::kOk);
  EXPECT_EQ(m.columnsRasterized(), 0u);
}

TEST(ObstacleMap, RejectsBadInputAndKeepsState) {
  sp::Robot robot;
  const sp::GridGeometry g = gridFor(robot, 6.0);
  sp::ObstacleMap<> m;
  EXPECT_EQ(m.add(sp::CircleObstacle{0.3, 0.3, 0.05}), sp::Status::kNotConfigured);
  ASSERT_EQ(m.configure(robot, g, sp::CSpaceOptions{}), sp::Status::kOk);
  ASSERT_EQ(m.add(sp::CircleObstacle{0.3, 0.3, 0.05}), sp::Status::kOk);
  const std::vector<bool> before = blockedById(m);
  EXPECT_EQ(m.add(sp::CircleObstacle{std::nan(""), 0.3, 0.05}), sp::Status::kInvalidObstacle);
  EXPECT_EQ(m.add(sp::CircleObstacle{0.3, std::numeric_limits<double>::infinity(), 0.05}), sp::Status::kInvalidObstacle);
  EXPECT_EQ(m.add(sp::CircleObstacle{0.3, 0.3, -0.01}), sp::Status::kInvalidObstacle);
  EXPECT_EQ(m.remove(17), sp::Status::kInvalidArgument);
  EXPECT_EQ(m.move(17, sp::CircleObstacle{0.3, 0.3, 0.05}), sp::Status::kInvalidArgument);
  EXPECT_EQ(m.move(0, sp::CircleObstacle{0.3, 0.3, -1.0}), sp::Status::kInvalidObstacle);
  EXPECT_EQ(blockedById(m), before);
  EXPECT_EQ(m.obstacleCount(), 1u);
  // A grid that does not span the robot's limits is refused.
  sp::GridSpec spec;
  spec.range[0] = sp::JointRange{-1.0, 1.0};
  spec.step = {0.1, sp::degToRad(6.0)};
  sp::GridGeometry other;
  ASSERT_EQ(sp::GridGeometry::make(spec, &other), sp::Status::kOk);
  EXPECT_EQ(m.configure(robot, other, sp::CSpaceOptions{}), sp::Status::kInvalidGrid);
  sp::CSpaceOptions bad;
  bad.clearance = -0.1;
  EXPECT_EQ(m.configure(robot, g, bad), sp::Status::kInvalidArgument);
}

TEST(ObstacleMap, CapacityOfFixedStorageIsEnforced) {
  sp::Robot robot;
  const sp::GridGeometry g = gridFor(robot, 6.0);  // 1600 cells
  sp::ObstacleMap<1600, 2> m;
  ASSERT_EQ(m.configure(robot, g, sp::CSpaceOptions{}), sp::Status::kOk);
  EXPECT_EQ(m.add(sp::CircleObstacle{0.3, 0.3, 0.05}), sp::Status::kOk);
  EXPECT_EQ(m.add(sp::CircleObstacle{0.3, -0.3, 0.05}), sp::Status::kOk);
  EXPECT_EQ(borderedMismatch(m), "");
  EXPECT_EQ(m.add(sp::CircleObstacle{-0.3, 0.3, 0.05}), sp::Status::kCapacityExceeded);
  sp::ObstacleMap<100, 2> small;
  EXPECT_EQ(small.configure(robot, g, sp::CSpaceOptions{}), sp::Status::kCapacityExceeded);
}

}  // namespace
