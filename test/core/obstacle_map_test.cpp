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

namespace {

/// With deferral: every pending column wholly blocked (in blocked(), the bordered copy and the
/// band summary), every other column exactly as in `eager`, and the pending-column lookups as
/// a scan finds them. Returns the first difference, or "".
std::string deferredMismatch(const sp::ObstacleMap<>& m, const sp::ObstacleMap<>& eager) {
  const sp::GridGeometry& g = m.grid();
  std::size_t pending = 0;
  for (int c = 0; c < g.cols(); ++c) {
    pending += m.pending(c) ? 1u : 0u;
    for (int r = 0; r < g.rows(); ++r) {
      const bool want = m.pending(c) || eager.blocked(sp::Cell{c, r});
      if (m.blocked(sp::Cell{c, r}) != want) return "cell (" + std::to_string(c) + ", " + std::to_string(r) + ")";
    }
    int below = c, above = c;
    while (below >= 0 && !m.pending(below)) --below;
    while (above < g.cols() && !m.pending(above)) ++above;
    if (m.pendingAtOrBelow(c) != below || m.pendingAtOrAbove(c) != above)
      return "pending lookups at column " + std::to_string(c);
  }
  if (pending != m.pendingColumns()) return "pendingColumns() " + std::to_string(m.pendingColumns());
  return borderedMismatch(m);
}

}  // namespace

TEST(ObstacleMap, DeferredUpdatesReadBlockedUntilRasterised) {
  const unsigned seed = testSeed(515);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.7, 0.7), ur(0.0, 0.12);
  sp::Robot robot;
  const sp::GridGeometry g = gridFor(robot, 1.5);  // 160 columns: three words of column bits
  for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
    sp::CSpaceOptions o;
    o.mode = mode;
    sp::ObstacleMap<> lazy, eager;
    ASSERT_EQ(lazy.configure(robot, g, o), sp::Status::kOk);
    ASSERT_EQ(eager.configure(robot, g, o), sp::Status::kOk);
    lazy.setDeferred(true);
    std::vector<sp::ObstacleId> lazy_ids, eager_ids;
    std::size_t rasterised_while_pending = 0;
    for (int step = 0; step < 150; ++step) {
      const int op = lazy_ids.empty() ? 0 : static_cast<int>(rng() % 4);
      if (op == 0 && lazy_ids.size() < 10) {
        const sp::CircleObstacle c{u(rng), u(rng), ur(rng)};
        sp::ObstacleId a = sp::kNoObstacle, b = sp::kNoObstacle;
        ASSERT_EQ(lazy.add(c, &a), sp::Status::kOk);
        ASSERT_EQ(eager.add(c, &b), sp::Status::kOk);
        lazy_ids.push_back(a);
        eager_ids.push_back(b);
      } else if (op == 1) {
        const std::size_t k = rng() % lazy_ids.size();
        ASSERT_EQ(lazy.remove(lazy_ids[k]), sp::Status::kOk);
        ASSERT_EQ(eager.remove(eager_ids[k]), sp::Status::kOk);
        lazy_ids.erase(lazy_ids.begin() + static_cast<long>(k));
        eager_ids.erase(eager_ids.begin() + static_cast<long>(k));
      } else if (op == 2) {
        const std::size_t k = rng() % lazy_ids.size();
        const sp::CircleObstacle c{u(rng), u(rng), ur(rng)};
        ASSERT_EQ(lazy.move(lazy_ids[k], c), sp::Status::kOk);
        ASSERT_EQ(eager.move(eager_ids[k], c), sp::Status::kOk);
      } else {
        // Some of a range, possibly reaching past either end of the grid.
        const int a = static_cast<int>(rng() % 200) - 20, b = a + static_cast<int>(rng() % 60);
        const std::size_t before = lazy.pendingColumns();
        lazy.rasterize(a, b);
        rasterised_while_pending += before - lazy.pendingColumns();
        for (int c = std::max(a, 0); c <= std::min(b, g.cols() - 1); ++c) ASSERT_FALSE(lazy.pending(c));
      }
      // Checked after only some steps, so that columns are also marked pending and rasterised
      // again without a read in between (no fence written).
      if (rng() % 2 == 0) {
        ASSERT_EQ(deferredMismatch(lazy, eager), "") << "step " << step << " seed " << seed;
      }
    }
    EXPECT_GT(rasterised_while_pending, 100u) << "the sequence must rasterise pending columns";
    lazy.setDeferred(false);  // rasterises every pending column
    EXPECT_EQ(lazy.pendingColumns(), 0u);
    ASSERT_EQ(blockedById(lazy), blockedById(eager)) << "seed " << seed;
    ASSERT_EQ(borderedMismatch(lazy), "");
    // Eager again: changes are rasterised at once.
    ASSERT_EQ(lazy.add(sp::CircleObstacle{0.3, 0.3, 0.05}), sp::Status::kOk);
    ASSERT_EQ(eager.add(sp::CircleObstacle{0.3, 0.3, 0.05}), sp::Status::kOk);
    EXPECT_EQ(lazy.pendingColumns(), 0u);
    ASSERT_EQ(blockedById(lazy), blockedById(eager));
    lazy.setDeferred(true);
    ASSERT_EQ(lazy.add(sp::CircleObstacle{-0.3, 0.3, 0.05}), sp::Status::kOk);
    EXPECT_GT(lazy.pendingColumns(), 0u);
    lazy.clear();  // nothing pending after clear(), and deferral stays on
    EXPECT_EQ(lazy.pendingColumns(), 0u);
    EXPECT_EQ(lazy.blockedCount(), 0u);
    EXPECT_TRUE(lazy.deferred());
    // configure() of the same layout clears only the columns written; of another, all words.
    const sp::GridGeometry other = gridFor(robot, 2.5);
    for (const sp::GridGeometry* grid : {&g, &other, &other, &g}) {
      ASSERT_EQ(lazy.add(sp::CircleObstacle{-0.3, 0.3, 0.05}), sp::Status::kOk);
      ASSERT_EQ(lazy.add(sp::CircleObstacle{0.2, -0.4, 0.2}), sp::Status::kOk);
      lazy.rasterize(0, 20);
      ASSERT_GT(lazy.blockedCount(), 0u);
      ASSERT_EQ(lazy.configure(robot, *grid, o), sp::Status::kOk);
      EXPECT_EQ(lazy.blockedCount(), 0u);
      EXPECT_EQ(borderedMismatch(lazy), "");
      lazy.setDeferred(true);
    }
  }
}

TEST(ObstacleMap, DeferredCopyReadsPendingColumnsBlocked) {
  // A copy of a map with pending columns not yet blocked in its bitmaps blocks them in its own
  // (a const copy, read through const accessors only).
  sp::Robot robot;
  const sp::GridGeometry g = gridFor(robot, 3.0);
  sp::ObstacleMap<> m;
  ASSERT_EQ(m.configure(robot, g, sp::CSpaceOptions{}), sp::Status::kOk);
  m.setDeferred(true);
  ASSERT_EQ(m.add(sp::CircleObstacle{0.35, 0.40, 0.08}), sp::Status::kOk);
  const sp::ObstacleMap<> copy = m;
  ASSERT_GT(copy.pendingColumns(), 0u);
  ASSERT_LT(copy.pendingColumns(), static_cast<std::size_t>(g.cols()));
  EXPECT_EQ(copy.blockedCount(), copy.pendingColumns() * static_cast<std::size_t>(g.rows()));
  EXPECT_EQ(borderedMismatch(copy), "");
  EXPECT_EQ(m.columnsRasterized(), 0u);
}
