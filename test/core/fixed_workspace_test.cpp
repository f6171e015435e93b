// The fixed-size search workspace (per cell a state byte and a 16-bit index, MaxOpen open
// slots in an exact heap) against the growable one and against independent references: a
// plain Dijkstra for the optimal cost and a breadth-first count of the start's component. Also
// the capacity statuses: too many open cells, a path longer than the result holds.
// Randomised: SCARA_TEST_SEED=<n> replays a run (the seed is printed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "scara_planner/scara_planner.hpp"

namespace sp = scara_planner;

namespace {

unsigned testSeed() {
  const char* s = std::getenv("SCARA_TEST_SEED");
  const unsigned seed = s ? static_cast<unsigned>(std::strtoul(s, nullptr, 10)) : 20261220u;
  std::printf("fixed_workspace_test seed %u (SCARA_TEST_SEED)\n", seed);
  return seed;
}

struct Grid {
  sp::GridGeometry geometry;
  std::vector<std::uint64_t> bits;
  Grid(int cols, int rows) {
    sp::GridSpec spec;
    spec.range = {sp::JointRange{0.0, static_cast<double>(cols)}, sp::JointRange{0.0, static_cast<double>(rows)}};
    spec.step = {1.0, 1.0};
    EXPECT_EQ(sp::GridGeometry::make(spec, &geometry), sp::Status::kOk);
    bits.assign((geometry.cellCount() + 63) / 64, 0);
  }
  void block(sp::CellIndex i) { bits[i >> 6] |= 1ull << (i & 63); }
  bool blocked(sp::CellIndex i) const { return (bits[i >> 6] >> (i & 63)) & 1u; }
};

/// Dijkstra over the 8-connected grid with corner cutting: the optimal cost, +inf if none.
double dijkstra(const Grid& g, sp::CellIndex s, sp::CellIndex t, const sp::MoveCosts& c) {
  const int cols = g.geometry.cols(), rows = g.geometry.rows();
  std::vector<double> d(g.geometry.cellCount(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, sp::CellIndex>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[s] = 0.0;
  q.push({0.0, s});
  while (!q.empty()) {
    const auto [du, u] = q.top();
    q.pop();
    if (du > d[u]) continue;
    if (u == t) return du;
    const sp::Cell cu = g.geometry.cell(u);
    for (int dc = -1; dc <= 1; ++dc)
      for (int dr = -1; dr <= 1; ++dr) {
        if (dc == 0 && dr == 0) continue;
        const int nc = cu.col + dc, nr = cu.row + dr;
        if (nc < 0 || nc >= cols || nr < 0 || nr >= rows) continue;
        const sp::CellIndex v = g.geometry.index(sp::Cell{nc, nr});
        if (g.blocked(v)) continue;
        const double w = dc != 0 && dr != 0 ? c.diagonal : (dc != 0 ? c.along_q1 : c.along_q2);
        if (du + w < d[v]) {
          d[v] = du + w;
          q.push({d[v], v});
        }
      }
  }
  return std::numeric_limits<double>::infinity();
}

/// Cells 8-connected to s (s included).
std::size_t componentSize(const Grid& g, sp::CellIndex s) {
  const int cols = g.geometry.cols(), rows = g.geometry.rows();
  std::vector<bool> seen(g.geometry.cellCount(), false);
  std::vector<sp::CellIndex> stack{s};
  seen[s] = true;
  std::size_t n = 0;
  while (!stack.empty()) {
    const sp::CellIndex u = stack.back();
    stack.pop_back();
    ++n;
    const sp::Cell cu = g.geometry.cell(u);
    for (int dc = -1; dc <= 1; ++dc)
      for (int dr = -1; dr <= 1; ++dr) {
        const int nc = cu.col + dc, nr = cu.row + dr;
        if (nc < 0 || nc >= cols || nr < 0 || nr >= rows) continue;
        const sp::CellIndex v = g.geometry.index(sp::Cell{nc, nr});
        if (!seen[v] && !g.blocked(v)) {
          seen[v] = true;
          stack.push_back(v);
        }
      }
  }
  return n;
}

template <typename Ws>
std::vector<sp::CellIndex> pathOf(const Grid& g, const Ws& ws, sp::CellIndex goal) {
  std::vector<sp::CellIndex> cells(g.geometry.cellCount());
  cells.resize(sp::extractPath(g.geometry, ws, goal, cells.data(), cells.size()));
  return cells;
}

constexpr std::size_t kCells = 48 * 48;

TEST(FixedWorkspace, SameSearchesAsTheGrowableOneAndOptimal) {
  std::mt19937 rng(testSeed());
  // A fixed workspace with room for every open cell: it must never run out here.
  static sp::SearchWorkspace<kCells, kCells> fixed;
  static sp::SearchWorkspace<kCells, 16> small;  // 16 open cells: flood fills need sweeps
  sp::SearchWorkspace<> growable;
  std::uniform_int_distribution<int> size(1, 48);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0, no_path = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Grid g(size(rng), size(rng));
    const double density = 0.45 * u(rng);
    const sp::CellIndex n = static_cast<sp::CellIndex>(g.geometry.cellCount());
    std::uniform_int_distribution<sp::CellIndex> cell(0, n - 1);
    const sp::CellIndex s = cell(rng), t = cell(rng);
    for (sp::CellIndex i = 0; i < n; ++i)
      if (i != s && i != t && u(rng) < density) g.block(i);
    const sp::MoveCosts costs{1.0, 0.5 + u(rng), 0.0};
    const sp::MoveCosts c{costs.along_q1, costs.along_q2, std::sqrt(1.0 + costs.along_q2 * costs.along_q2)};
    const double best = dijkstra(g, s, t, c);
    for (const bool jump : {true, false}) {
      sp::SearchResult rf, rg;
      if (jump) {
        rf = sp::jumpPointSearch(g.geometry, g.bits.data(), 0, s, t, c, sp::SearchOptions{}, sp::StopPredicate{}, &fixed);
        rg = sp::jumpPointSearch(g.geometry, g.bits.data(), 0, s, t, c, sp::SearchOptions{}, sp::StopPredicate{},
                                 &growable);
      } else {
        auto blocked = [&g](sp::CellIndex i) { return g.blocked(i); };
        rf = sp::aStar(g.geometry, blocked, sp::AnyMoveAllowed{}, s, t, c, sp::SearchOptions{}, sp::StopPredicate{},
                       &fixed);
        rg = sp::aStar(g.geometry, blocked, sp::AnyMoveAllowed{}, s, t, c, sp::SearchOptions{}, sp::StopPredicate{},
                       &growable);
      }
      ASSERT_EQ(rf.status, rg.status) << "trial " << trial << " jump " << jump;
      EXPECT_EQ(rf.expanded, rg.expanded) << "trial " << trial;
      EXPECT_EQ(rf.scanned, rg.scanned) << "trial " << trial;
      if (rf.status == sp::Status::kOk) {
        ASSERT_TRUE(std::isfinite(best)) << "trial " << trial;
        EXPECT_EQ(rf.cost, rg.cost) << "trial " << trial;
        EXPECT_NEAR(rf.cost, best, 1e-9 * (1.0 + best)) << "trial " << trial;
        EXPECT_EQ(pathOf(g, fixed, t), pathOf(g, growable, t)) << "trial " << trial << " jump " << jump;
        ++compared;
      } else {
        ASSERT_EQ(rf.status, sp::Status::kNoPath);
        EXPECT_FALSE(std::isfinite(best)) << "trial " << trial;
        if (jump) {
          EXPECT_EQ(rf.reached, componentSize(g, s)) << "trial " << trial;
          EXPECT_EQ(rf.reached, rg.reached) << "trial " << trial;
          const sp::SearchResult rs = sp::jumpPointSearch(g.geometry, g.bits.data(), 0, s, t, c, sp::SearchOptions{},
                                                          sp::StopPredicate{}, &small);
          // With 16 slots the search itself may run out first; where it does not, the flood
          // fill's count is exact however small its queue.
          if (rs.status == sp::Status::kNoPath) {
            EXPECT_EQ(rs.reached, rf.reached) << "trial " << trial;
          }
          ++no_path;
        }
      }
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(no_path, 5);
}

TEST(FixedWorkspace, TooManyOpenCellsIsCapacityExceeded) {
  // A* on an empty 40 x 40 grid from a corner holds a whole front of cells open.
  Grid g(40, 40);
  static sp::SearchWorkspace<1600, 8> tiny;
  auto free_cell = [](sp::CellIndex) { return false; };
  const sp::SearchResult r = sp::aStar(g.geometry, free_cell, sp::AnyMoveAllowed{}, 0, 1599, sp::MoveCosts{1.0, 1.0, 1.5},
                                       sp::SearchOptions{}, sp::StopPredicate{}, &tiny);
  EXPECT_EQ(r.status, sp::Status::kCapacityExceeded);
  static sp::SearchWorkspace<1600, 1600> roomy;
  EXPECT_EQ(sp::aStar(g.geometry, free_cell, sp::AnyMoveAllowed{}, 0, 1599, sp::MoveCosts{1.0, 1.0, 1.5},
                      sp::SearchOptions{}, sp::StopPredicate{}, &roomy)
                .status,
            sp::Status::kOk);
}

TEST(FixedWorkspace, PathLongerThanTheResultIsCapacityExceeded) {
  static sp::Planner<1600, 8> planner;
  ASSERT_EQ(planner.configure(sp::PlannerConfig{}), sp::Status::kOk);
  const sp::CircleObstacle circles[2] = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(planner.setObstacles(circles, 2), sp::Status::kOk);
  const sp::JointVector a(sp::degToRad(-117.0), sp::degToRad(-117.0)), b(sp::degToRad(117.0), sp::degToRad(117.0));
  static sp::PathResult<66> exact;  // the reference path has 66 cells
  ASSERT_EQ(planner.plan(a, b, &exact), sp::Status::kOk);
  EXPECT_EQ(exact.cell_ids.size(), 66u);
  static sp::PathResult<65> short_by_one;
  EXPECT_EQ(planner.plan(a, b, &short_by_one), sp::Status::kCapacityExceeded);
  EXPECT_EQ(short_by_one.status, sp::Status::kCapacityExceeded);
  // The same cells and cost as a growable planner's.
  sp::Planner<> growable;
  ASSERT_EQ(growable.configure(sp::PlannerConfig{}), sp::Status::kOk);
  ASSERT_EQ(growable.setObstacles(circles, 2), sp::Status::kOk);
  sp::PathResult<> r;
  ASSERT_EQ(growable.plan(a, b, &r), sp::Status::kOk);
  EXPECT_EQ(r.cost, exact.cost);
  ASSERT_EQ(r.cell_ids.size(), exact.cell_ids.size());
  for (std::size_t i = 0; i < r.cell_ids.size(); ++i) EXPECT_EQ(r.cell_ids[i], exact.cell_ids[i]) << i;
}

}  // namespace
