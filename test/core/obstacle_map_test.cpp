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

namespace {

/// n circles of radius r with centres uniform in the disc (cx, cy, R - r): a dense blob, as a
/// depth sensor gives.
std::vector<sp::CircleObstacle> blob(std::mt19937* rng, double cx, double cy, double big, double r, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<sp::CircleObstacle> out;
  while (static_cast<int>(out.size()) < n) {
    const double x = u(*rng), y = u(*rng);
    if (x * x + y * y > 1.0) continue;
    out.push_back(sp::CircleObstacle{cx + (big - r) * x, cy + (big - r) * y, r});
  }
  return out;
}

/// The same circles added one by one (add() never culls): the reference cells and queries.
sp::ObstacleMap<> addedOneByOne(const sp::Robot& robot, const sp::GridGeometry& g, const sp::CSpaceOptions& o,
                                const std::vector<sp::CircleObstacle>& cs) {
  sp::ObstacleMap<> m;
  EXPECT_EQ(m.configure(robot, g, o), sp::Status::kOk);
  for (const sp::CircleObstacle& c : cs) EXPECT_EQ(m.add(c), sp::Status::kOk);
  EXPECT_EQ(m.coveredCount(), 0u);
  return m;
}

}  // namespace

TEST(ObstacleMap, CulledCirclesChangeNoCellNoMotionCheckAndNoDistance) {
  const unsigned seed = testSeed(31);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uq(-2.0, 2.0);
  sp::Robot robot;
  robot.link_radius = {0.02, 0.01};
  for (sp::CellMode mode : {sp::CellMode::kConservative, sp::CellMode::kCenter}) {
    for (double clearance : {0.0, 0.004}) {
      sp::CSpaceOptions o;
      o.mode = mode;
      o.clearance = clearance;
      const sp::GridGeometry g = gridFor(robot, 2.0);
      std::vector<sp::CircleObstacle> cs = blob(&rng, 0.35, 0.40, 0.08, 0.005, 1500);
      for (const auto& c : blob(&rng, 0.20, -0.42, 0.06, 0.005, 800)) cs.push_back(c);
      for (const auto& c : blob(&rng, -0.30, 0.10, 0.05, 0.012, 150)) cs.push_back(c);  // another size
      sp::ObstacleMap<> culled;
      ASSERT_EQ(culled.configure(robot, g, o), sp::Status::kOk);
      ASSERT_EQ(culled.assign(cs.data(), cs.size()), sp::Status::kOk);
      // Dense blobs: most circles are inside the others, the ones on the rim are not.
      EXPECT_GT(culled.coveredCount(), cs.size() / 3) << "seed " << seed;
      EXPECT_LT(culled.coveredCount(), cs.size() - 50) << "seed " << seed;
      EXPECT_EQ(culled.obstacleCount(), cs.size());
      const sp::ObstacleMap<> full = addedOneByOne(robot, g, o, cs);
      ASSERT_EQ(blockedById(culled), blockedById(full)) << "seed " << seed;
      ASSERT_EQ(borderedMismatch(culled), "");
      for (int i = 0; i < 300; ++i) {
        const sp::JointVector a(uq(rng), uq(rng)), b(uq(rng), uq(rng));
        ASSERT_EQ(culled.motionFree(a, b), full.motionFree(a, b)) << a.transpose() << " -> " << b.transpose();
        ASSERT_EQ(culled.motionFree(a, b, clearance + 0.01, 1e-10), full.motionFree(a, b, clearance + 0.01, 1e-10));
        ASSERT_EQ(culled.configurationFree(a), full.configurationFree(a));
        const double m_culled = culled.minimumMargin(a), m_full = full.minimumMargin(a);
        if (m_full >= 0.0) ASSERT_EQ(m_culled, m_full) << a.transpose();  // a distance: the same
        else ASSERT_LT(m_culled, 0.0);  // a depth: only its sign is promised
        const sp::ArmPose pose = sp::forwardKinematics(robot, a);
        const double c_culled = culled.clearanceAt(pose), c_full = full.clearanceAt(pose);
        if (c_full > 0.0) ASSERT_EQ(c_culled, c_full) << a.transpose();
        else ASSERT_LE(c_culled, 0.0);
      }
    }
  }
}

TEST(ObstacleMap, RemovingOrMovingACoveringCircleRestoresWhatItCovered) {
  const unsigned seed = testSeed(32);
  std::mt19937 rng(seed);
  sp::Robot robot;
  const sp::GridGeometry g = gridFor(robot, 3.0);
  for (bool deferred : {false, true}) {
    sp::CSpaceOptions o;
    std::vector<sp::CircleObstacle> cs = blob(&rng, 0.35, 0.40, 0.05, 0.006, 400);
    sp::ObstacleMap<> m;
    ASSERT_EQ(m.configure(robot, g, o), sp::Status::kOk);
    m.setDeferred(deferred);
    ASSERT_EQ(m.assign(cs.data(), cs.size()), sp::Status::kOk);
    ASSERT_GT(m.coveredCount(), 0u);
    // ids are the input order after assign(); moves and removals of covering and covered
    // circles alike, far away (the covered ones near it are exposed) and back.
    std::vector<bool> alive(cs.size(), true);
    for (int step = 0; step < 60; ++step) {
      const std::size_t k = rng() % cs.size();
      if (!alive[k]) continue;
      if (step % 3 == 0) {
        ASSERT_EQ(m.remove(static_cast<sp::ObstacleId>(k)), sp::Status::kOk);
        alive[k] = false;
      } else {
        std::uniform_real_distribution<double> u(-0.6, 0.6);
        cs[k] = sp::CircleObstacle{u(rng), u(rng), 0.03};
        ASSERT_EQ(m.move(static_cast<sp::ObstacleId>(k), cs[k]), sp::Status::kOk);
      }
      std::vector<sp::CircleObstacle> now;
      for (std::size_t i = 0; i < cs.size(); ++i)
        if (alive[i]) now.push_back(cs[i]);
      ASSERT_EQ(m.obstacleCount(), now.size());
      const sp::ObstacleMap<> full = addedOneByOne(robot, g, o, now);
      m.rasterizeAll();
      ASSERT_EQ(blockedById(m), blockedById(full)) << "step " << step << " seed " << seed;
      ASSERT_EQ(borderedMismatch(m), "");
    }
  }
}

TEST(ObstacleMap, OnlyAsTallCirclesCoverAndSparseSetsAreNotCulled) {
  sp::Robot robot;
  const sp::GridGeometry g = gridFor(robot, 3.0);
  sp::CSpaceOptions o;
  std::mt19937 rng(7);
  std::vector<sp::Shape> shapes;
  for (const auto& c : blob(&rng, 0.35, 0.40, 0.05, 0.006, 300)) shapes.push_back(sp::Shape::makeCircle(c));
  // Low circles among tall ones: a low one may be culled (a taller one holds it), a tall one
  // only by tall ones.
  for (std::size_t i = 0; i < shapes.size(); i += 2) shapes[i].height = 0.1;
  sp::ObstacleMap<> m;
  ASSERT_EQ(m.configure(robot, g, o), sp::Status::kOk);
  ASSERT_EQ(m.assign(shapes.data(), shapes.size()), sp::Status::kOk);
  EXPECT_GT(m.coveredCount(), 0u);
  std::vector<sp::Shape> tall;
  for (std::size_t i = 1; i < shapes.size(); i += 2) tall.push_back(shapes[i]);
  sp::ObstacleMap<> only_tall;
  ASSERT_EQ(only_tall.configure(robot, g, o), sp::Status::kOk);
  ASSERT_EQ(only_tall.assign(tall.data(), tall.size()), sp::Status::kOk);
  // Every low circle culled lies inside the tall ones or other low ones: the union of all is
  // kept, and so are the cells.
  sp::ObstacleMap<> full;
  ASSERT_EQ(full.configure(robot, g, o), sp::Status::kOk);
  for (const sp::Shape& s : shapes) ASSERT_EQ(full.add(s), sp::Status::kOk);
  EXPECT_EQ(blockedById(m), blockedById(full));
  // Fewer than kCullThreshold circles: none culled.
  sp::ObstacleMap<> sparse;
  ASSERT_EQ(sparse.configure(robot, g, o), sp::Status::kOk);
  ASSERT_EQ(sparse.assign(shapes.data(), sp::ObstacleMap<>::kCullThreshold - 1), sp::Status::kOk);
  EXPECT_EQ(sparse.coveredCount(), 0u);
  // A fixed-size map never culls.
  sp::ObstacleMap<1600, 512> fixed;
  ASSERT_EQ(fixed.configure(robot, gridFor(robot, 6.0), o), sp::Status::kOk);
  ASSERT_EQ(fixed.assign(shapes.data(), shapes.size()), sp::Status::kOk);
  EXPECT_EQ(fixed.coveredCount(), 0u);
}

TEST(CircleCover, EveryCulledDiscIsInsideTheKeptOnesAsSampled) {
  // An independent check of detail::cullCoveredDiscs: points of each culled disc (its rim
  // every 0.25 deg, and a polar grid inside) each lie strictly inside a kept disc at least as
  // tall. Blobs of several sizes and heights, and discs just beyond the rim (out by 0.01 to 2 %
  // of their radius), which the test must not take for covered.
  const unsigned seed = testSeed(33);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  for (int scene = 0; scene < 6; ++scene) {
    std::vector<sp::detail::CoverDisc> discs;
    const double r = 0.002 + 0.01 * u01(rng), big = r * (5.0 + 10.0 * u01(rng));
    const double cx = 0.5 * u(rng), cy = 0.5 * u(rng);
    const int n = std::min(1500, static_cast<int>(4.0 * (big / r) * (big / r)));  // dense
    while (static_cast<int>(discs.size()) < n) {
      const double x = u(rng), y = u(rng);
      if (x * x + y * y > 1.0) continue;
      const double h = scene % 2 == 0 ? std::numeric_limits<double>::infinity() : (rng() % 2 ? 0.1 : 0.3);
      discs.push_back({cx + (big - r) * x, cy + (big - r) * y, r * (0.8 + 0.4 * u01(rng)), h});
    }
    for (int k = 0; k < 40; ++k) {  // just beyond the blob's rim
      const double a = u(rng) * sp::kPi, out = big + 0.2 * r + r * (0.0001 + 0.02 * u01(rng));
      discs.push_back({cx + (out - r) * std::cos(a), cy + (out - r) * std::sin(a), r, std::numeric_limits<double>::infinity()});
    }
    std::vector<char> culled(discs.size(), 0);
    const std::size_t count = sp::detail::cullCoveredDiscs(discs, &culled);
    EXPECT_GT(count, discs.size() / 10) << "scene " << scene << " seed " << seed;
    std::size_t n_culled = 0;
    for (std::size_t i = 0; i < discs.size(); ++i) {
      if (!culled[i]) continue;
      ++n_culled;
      const sp::detail::CoverDisc& d = discs[i];
      std::vector<std::size_t> near;  // the kept discs as tall that meet this one
      for (std::size_t j = 0; j < discs.size(); ++j)
        if (j != i && !culled[j] && discs[j].h >= d.h && std::hypot(d.x - discs[j].x, d.y - discs[j].y) < d.r + discs[j].r)
          near.push_back(j);
      auto held = [&](double x, double y) {
        for (std::size_t j : near)
          if (std::hypot(x - discs[j].x, y - discs[j].y) < discs[j].r) return true;
        return false;
      };
      for (int k = 0; k < 1440; ++k) {
        const double a = k * sp::kPi / 720.0;
        ASSERT_TRUE(held(d.x + d.r * std::cos(a), d.y + d.r * std::sin(a)))
            << "disc " << i << " rim at " << k / 4.0 << " deg, scene " << scene << " seed " << seed;
      }
      for (int ring = 0; ring < 5; ++ring)
        for (int k = 0; k < 36; ++k) {
          const double rr = d.r * ring / 5.0, a = k * sp::kPi / 18.0;
          ASSERT_TRUE(held(d.x + rr * std::cos(a), d.y + rr * std::sin(a))) << "disc " << i << " scene " << scene;
        }
    }
    EXPECT_EQ(n_culled, count);
  }
}
