// Jump point search on synthetic grids against the reference Dijkstra (joint-distance costs)
// and against plain A* (any admissible move costs): same optimal cost, a path of free,
// adjacent cells of exactly that cost, the same no-path verdict and component size.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "reference/reference.hpp"
#include "scara_planner/jump_point.hpp"
#include "test_support.hpp"

namespace {

namespace sp = scara_planner;
namespace ref = scara_planner_ref;

/// A cols x rows grid with blocked cells as the C-space bits (col * rows + row).
struct BitGrid {
  sp::GridGeometry geometry;
  std::vector<std::uint64_t> bits;
  std::vector<bool> blocked_by_id;  // the reference's row-major order

  BitGrid(int cols, int rows) {
    sp::GridSpec spec;
    spec.range = {sp::JointRange{0.0, static_cast<double>(cols)}, sp::JointRange{0.0, static_cast<double>(rows)}};
    spec.step = {1.0, 1.0};
    EXPECT_EQ(sp::GridGeometry::make(spec, &geometry), sp::Status::kOk);
    bits.assign((geometry.cellCount() + 63) / 64, 0);
    blocked_by_id.assign(geometry.cellCount(), false);
  }
  void block(int col, int row) {
    const sp::CellIndex i = geometry.index(sp::Cell{col, row});
    bits[i >> 6] |= 1ull << (i & 63);
    blocked_by_id[static_cast<std::size_t>(row) * geometry.cols() + col] = true;
  }
  bool blocked(sp::CellIndex i) const { return (bits[i >> 6] >> (i & 63)) & 1u; }
};

/// Random grids of three kinds: salt-and-pepper, discs, walls with gaps (long straight runs and
/// forced neighbours everywhere).
BitGrid randomGrid(std::mt19937& rng) {
  std::uniform_int_distribution<int> size(1, 70);
  const int cols = size(rng), rows = size(rng);
  BitGrid g(cols, rows);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int kind = static_cast<int>(u(rng) * 3);
  if (kind == 0) {
    const double density = 0.6 * u(rng);
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r)
        if (u(rng) < density) g.block(c, r);
  } else if (kind == 1) {
    const int discs = static_cast<int>(u(rng) * 8);
    for (int k = 0; k < discs; ++k) {
      const double cx = u(rng) * cols, cy = u(rng) * rows, rad = 1.0 + u(rng) * 0.3 * (cols + rows);
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r)
          if (std::hypot(c + 0.5 - cx, r + 0.5 - cy) < rad) g.block(c, r);
    }
  } else {
    const int walls = static_cast<int>(u(rng) * 6);
    for (int k = 0; k < walls; ++k) {
      const bool vertical = u(rng) < 0.5;
      const int at = static_cast<int>(u(rng) * (vertical ? cols : rows));
      const int gap = static_cast<int>(u(rng) * (vertical ? rows : cols));
      const int len = vertical ? rows : cols;
      for (int t = 0; t < len; ++t) {
        if (t == gap) continue;
        if (vertical) g.block(at, t); else g.block(t, at);
      }
    }
  }
  return g;
}

sp::CellIndex randomFreeCell(const BitGrid& g, std::mt19937& rng) {
  std::uniform_int_distribution<std::size_t> pick(0, g.geometry.cellCount() - 1);
  for (int tries = 0; tries < 200; ++tries) {
    const auto i = static_cast<sp::CellIndex>(pick(rng));
    if (!g.blocked(i)) return i;
  }
  return sp::kNoCell;
}

/// Checks the path the workspace holds: free, 8-adjacent cells from start to goal whose moves
/// add up to the search's cost. Returns the first problem, or "".
std::string checkPath(const BitGrid& g, const sp::SearchWorkspace<>& ws, sp::CellIndex start, sp::CellIndex goal,
                      const sp::MoveCosts& c, double cost) {
  std::vector<sp::CellIndex> cells(g.geometry.cellCount());
  const std::size_t len = sp::extractPath(g.geometry, ws, goal, cells.data(), cells.size());
  if (len == 0) return "no path extracted";
  if (cells[0] != start || cells[len - 1] != goal) return "path does not run from start to goal";
  double walked = 0.0;
  for (std::size_t i = 0; i < len; ++i) {
    if (g.blocked(cells[i])) return "path crosses a blocked cell";
    if (i == 0) continue;
    const sp::Cell a = g.geometry.cell(cells[i - 1]), b = g.geometry.cell(cells[i]);
    const int dc = std::abs(a.col - b.col), dr = std::abs(a.row - b.row);
    if (dc > 1 || dr > 1 || dc + dr == 0) return "non-adjacent cells in the path";
    walked += dc && dr ? c.diagonal : (dc ? c.along_q1 : c.along_q2);
  }
  if (std::fabs(walked - cost) > 1e-9 * (1.0 + cost))
    return "cells walk " + std::to_string(walked) + " but cost " + std::to_string(cost);
  return "";
}

sp::MoveCosts randomCosts(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.2, 3.0);
  const double a = u(rng), b = u(rng);
  if (rng() % 2 == 0) return sp::MoveCosts{a, b, std::sqrt(a * a + b * b)};  // joint distance
  return sp::MoveCosts{a, b, a > b ? a : b};                                 // motion time
}

TEST(JumpPoint, AppliesOnlyWithItsCostRule) {
  EXPECT_TRUE(sp::jumpPointApplies(sp::MoveCosts{1.0, 1.0, std::sqrt(2.0)}, true));
  EXPECT_FALSE(sp::jumpPointApplies(sp::MoveCosts{1.0, 1.0, std::sqrt(2.0)}, false));
  EXPECT_TRUE(sp::jumpPointApplies(sp::MoveCosts{1.0, 2.0, 2.0}, true));   // motion time
  EXPECT_TRUE(sp::jumpPointApplies(sp::MoveCosts{1.0, 2.0, 3.0}, true));   // the upper bound
  EXPECT_FALSE(sp::jumpPointApplies(sp::MoveCosts{1.0, 2.0, 1.5}, true));  // diagonal below a straight move
  EXPECT_FALSE(sp::jumpPointApplies(sp::MoveCosts{1.0, 2.0, 3.5}, true));  // diagonal dearer than two moves
}

TEST(JumpPoint, RandomGridsMatchDijkstraAndAStar) {
  const unsigned seed = scara_test::testSeed(20261213);
  std::mt19937 rng(seed);
  sp::SearchWorkspace<> jps_ws, astar_ws;
  int found = 0, none = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const BitGrid g = randomGrid(rng);
    const sp::CellIndex start = randomFreeCell(g, rng), goal = randomFreeCell(g, rng);
    if (start == sp::kNoCell || goal == sp::kNoCell) continue;
    const sp::MoveCosts c = randomCosts(rng);
    const std::string where = "trial " + std::to_string(trial) + " seed " + std::to_string(seed) + " grid " +
                              std::to_string(g.geometry.cols()) + "x" + std::to_string(g.geometry.rows());
    const sp::SearchResult j =
        sp::jumpPointSearch(g.geometry, g.bits.data(), 0, start, goal, c, sp::SearchOptions{}, sp::StopPredicate{}, &jps_ws);
    ASSERT_EQ(j.algorithm, sp::SearchAlgorithm::kJumpPoint);
    auto blocked = [&g](sp::CellIndex i) { return g.blocked(i); };
    const sp::SearchResult a = sp::aStar(g.geometry, blocked, sp::AnyMoveAllowed{}, start, goal, c, sp::SearchOptions{},
                                         sp::StopPredicate{}, &astar_ws);
    ASSERT_EQ(j.status, a.status) << where;
    if (j.status == sp::Status::kOk) {
      ++found;
      ASSERT_NEAR(j.cost, a.cost, 1e-9 * (1.0 + a.cost)) << where;
      ASSERT_EQ(checkPath(g, jps_ws, start, goal, c, j.cost), "") << where;
    } else {
      ++none;
      ASSERT_EQ(j.status, sp::Status::kNoPath) << where;
      ASSERT_EQ(j.reached, a.reached) << where;  // A* closes the start's whole component
    }
    // The independent reference (joint-distance costs on a unit-step grid).
    if (trial % 4 == 0) {
      const sp::Cell sc = g.geometry.cell(start), gc = g.geometry.cell(goal);
      const ref::RefDijkstraResult d =
          ref::refDijkstra(g.geometry.cols(), g.geometry.rows(), 1.0, 1.0, g.blocked_by_id, g.geometry.id(sc),
                           g.geometry.id(gc), true);
      const sp::SearchResult u = sp::jumpPointSearch(g.geometry, g.bits.data(), 0, start, goal,
                                                     sp::MoveCosts{1.0, 1.0, std::sqrt(2.0)}, sp::SearchOptions{},
                                                     sp::StopPredicate{}, &jps_ws);
      ASSERT_EQ(u.status == sp::Status::kOk, d.found) << where;
      if (d.found) ASSERT_NEAR(u.cost, d.cost, 1e-9 * (1.0 + d.cost)) << where;
      else ASSERT_EQ(u.reached, d.reachable) << where;
    }
  }
  // The generator must exercise both outcomes.
  EXPECT_GT(found, 1000);
  EXPECT_GT(none, 100);
}

TEST(JumpPoint, ReusedCopiesFillTheRowBlocksLaterSearchesNeed) {
  // With an unchanged revision the copies are taken up again, row-major blocks included: each
  // search fills only the 64 x 64 blocks its runs along q1 cross, and a later search between
  // other cells must fill the ones it needs. Grids of many blocks, sparse discs, many searches
  // on the same bits, each checked against plain A*. The sizes share one workspace, the last
  // returning to the first: its row-major words then hold another grid's blocks.
  std::mt19937 rng(11);
  sp::SearchWorkspace<> jps_ws, astar_ws;
  std::uint64_t revision = 1;
  for (auto [cols, rows] : {std::pair<int, int>{300, 200}, {129, 257}, {400, 65}, {300, 200}}) {
    BitGrid g(cols, rows);
    for (int k = 0; k < 12; ++k) {
      const double cx = static_cast<double>(rng() % static_cast<unsigned>(cols));
      const double cy = static_cast<double>(rng() % static_cast<unsigned>(rows));
      const double rad = 3.0 + static_cast<double>(rng() % 25);
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r)
          if (std::hypot(c + 0.5 - cx, r + 0.5 - cy) < rad) g.block(c, r);
    }
    ++revision;
    for (int trial = 0; trial < 30; ++trial) {
      const sp::CellIndex start = randomFreeCell(g, rng), goal = randomFreeCell(g, rng);
      if (start == sp::kNoCell || goal == sp::kNoCell) continue;
      const sp::MoveCosts c = randomCosts(rng);
      const sp::SearchResult j = sp::jumpPointSearch(g.geometry, g.bits.data(), revision, start, goal, c,
                                                     sp::SearchOptions{}, sp::StopPredicate{}, &jps_ws);
      auto blocked = [&g](sp::CellIndex i) { return g.blocked(i); };
      const sp::SearchResult a = sp::aStar(g.geometry, blocked, sp::AnyMoveAllowed{}, start, goal, c,
                                           sp::SearchOptions{}, sp::StopPredicate{}, &astar_ws);
      const std::string where = std::to_string(cols) + "x" + std::to_string(rows) + " trial " + std::to_string(trial);
      ASSERT_EQ(j.status, a.status) << where;
      if (j.status == sp::Status::kOk) {
        ASSERT_NEAR(j.cost, a.cost, 1e-9 * (1.0 + a.cost)) << where;
        ASSERT_EQ(checkPath(g, jps_ws, start, goal, c, j.cost), "") << where;
      } else {
        ASSERT_EQ(j.reached, a.reached) << where;
      }
    }
    // The blocks filled so far are counted, never more than the grid has.
    const std::size_t blocks = static_cast<std::size_t>((cols + 63) / 64) * static_cast<std::size_t>((rows + 63) / 64);
    EXPECT_GT(jps_ws.rowBlocksFilled(), 0u);
    EXPECT_LE(jps_ws.rowBlocksFilled(), blocks);
  }
}

TEST(JumpPoint, LargeOpenGridsScanAcrossWordBoundaries) {
  // Long runs along q2 cross many 64-bit words; obstacles placed so that forced neighbours sit
  // just before and after word boundaries of the bordered copy.
  std::mt19937 rng(7);
  sp::SearchWorkspace<> jps_ws, astar_ws;
  for (int rows : {63, 64, 65, 127, 128, 129, 300}) {
    BitGrid g(97, rows);
    for (int k = 0; k < 40; ++k) g.block(static_cast<int>(rng() % 97), static_cast<int>(rng() % rows));
    for (int r = 5; r < rows - 5; ++r) g.block(48, r);  // a wall with both ends open
    const sp::CellIndex start = g.geometry.index(sp::Cell{0, 0});
    const sp::CellIndex goal = g.geometry.index(sp::Cell{96, rows - 1});
    if (g.blocked(start) || g.blocked(goal)) continue;
    const sp::MoveCosts c{1.0, 1.0, std::sqrt(2.0)};
    const sp::SearchResult j =
        sp::jumpPointSearch(g.geometry, g.bits.data(), 0, start, goal, c, sp::SearchOptions{}, sp::StopPredicate{}, &jps_ws);
    auto blocked = [&g](sp::CellIndex i) { return g.blocked(i); };
    const sp::SearchResult a = sp::aStar(g.geometry, blocked, sp::AnyMoveAllowed{}, start, goal, c, sp::SearchOptions{},
                                         sp::StopPredicate{}, &astar_ws);
    ASSERT_EQ(j.status, sp::Status::kOk) << rows;
    ASSERT_EQ(a.status, sp::Status::kOk) << rows;
    EXPECT_NEAR(j.cost, a.cost, 1e-9 * a.cost) << rows;
    EXPECT_EQ(checkPath(g, jps_ws, start, goal, c, j.cost), "") << rows;
    EXPECT_LT(j.expanded * 10, a.expanded) << rows;
    EXPECT_GT(j.scanned, 0u);
  }
}

/// The bordered column-major copy and the band summary of a BitGrid, as ObstacleMap keeps
/// them (borderedBits(), columnBands()), for the overload that scans the caller's copy.
struct CallerCopies {
  std::vector<std::uint64_t> bordered, bands;
  explicit CallerCopies(const BitGrid& g) {
    const int cols = g.geometry.cols(), rows = g.geometry.rows();
    const sp::detail::BorderedBits b{nullptr, rows + 2};
    bordered.assign(sp::detail::borderedWords(cols, rows), 0);
    bands.assign(sp::detail::blockCount(cols, rows), 0);
    for (int c = -1; c <= cols; ++c) {
      for (int r = -1; r <= rows; ++r) {
        const bool inside = c >= 0 && c < cols && r >= 0 && r < rows;
        if (inside && !g.blocked(g.geometry.index(sp::Cell{c, r}))) continue;
        const std::int64_t i = b.at(c, r);
        bordered[static_cast<std::size_t>(i >> 6)] |= 1ull << (i & 63);
        if (inside)
          bands[static_cast<std::size_t>(r / 64) * sp::detail::blockColumns(cols) + static_cast<std::size_t>(c / 64)] |=
              1ull << (c % 64);
      }
    }
  }
};

/// Large grids holding a few small obstacles, most 64 x 64 blocks free: runs skip the free
/// blocks unread, so obstacles sit at block edges (columns and rows 63, 64 of a block), and
/// goals on the lines runs skip along.
BitGrid sparseGrid(std::mt19937& rng) {
  const int sizes[] = {65, 127, 128, 129, 200, 257, 330};
  const int cols = sizes[rng() % 7], rows = sizes[rng() % 7];
  BitGrid g(cols, rows);
  const int pieces = static_cast<int>(rng() % 7);
  for (int k = 0; k < pieces; ++k) {
    auto near_edge = [&rng](int n) {
      const int at = 64 * static_cast<int>(rng() % static_cast<unsigned>((n + 63) / 64)) +
                     static_cast<int>(rng() % 5) - 2;  // 62 .. 66 of a block pair
      return at < 0 ? 0 : (at >= n ? n - 1 : at);
    };
    const int c0 = rng() % 2 ? near_edge(cols) : static_cast<int>(rng() % static_cast<unsigned>(cols));
    const int r0 = rng() % 2 ? near_edge(rows) : static_cast<int>(rng() % static_cast<unsigned>(rows));
    const int w = 1 + static_cast<int>(rng() % 4), h = 1 + static_cast<int>(rng() % (rng() % 3 == 0 ? 40 : 4));
    for (int c = c0; c < c0 + w && c < cols; ++c)
      for (int r = r0; r < r0 + h && r < rows; ++r) g.block(c, r);
  }
  return g;
}

TEST(JumpPoint, SparseGridsSkipFreeBlocksToTheSameAnswer) {
  // Both block summaries (from the caller's band summary, or built from the copy) let runs
  // jump over free blocks; a skip past a blocked cell, a forced neighbour or the goal would
  // show as another cost, a path through a blocked cell or another number of cells scanned
  // (the same with and without the caller's copies: a skip counts the cells it passes).
  const unsigned seed = scara_test::testSeed(20261217);
  std::mt19937 rng(seed);
  sp::SearchWorkspace<> own_ws, caller_ws, astar_ws;
  int found = 0, skipped_blocks = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const BitGrid g = sparseGrid(rng);
    const CallerCopies copies(g);
    sp::CellIndex start = randomFreeCell(g, rng), goal = randomFreeCell(g, rng);
    if (start == sp::kNoCell || goal == sp::kNoCell) continue;
    if (trial % 3 == 0) {  // the goal on the start's row or column: runs along it must stop there
      const sp::Cell sc = g.geometry.cell(start), gc = g.geometry.cell(goal);
      const sp::CellIndex alt = g.geometry.index(trial % 2 ? sp::Cell{gc.col, sc.row} : sp::Cell{sc.col, gc.row});
      if (!g.blocked(alt)) goal = alt;
    }
    const sp::MoveCosts c = randomCosts(rng);
    const std::string where = "trial " + std::to_string(trial) + " seed " + std::to_string(seed) + " grid " +
                              std::to_string(g.geometry.cols()) + "x" + std::to_string(g.geometry.rows());
    const sp::SearchResult own = sp::jumpPointSearch(g.geometry, g.bits.data(), 0, start, goal, c, sp::SearchOptions{},
                                                     sp::StopPredicate{}, &own_ws);
    const std::size_t blocks = sp::detail::blockCount(g.geometry.cols(), g.geometry.rows());
    const std::size_t filled = own_ws.rowBlocksFilled();
    if (filled < blocks) ++skipped_blocks;
    const std::string own_path = own.status == sp::Status::kOk ? checkPath(g, own_ws, start, goal, c, own.cost) : "";
    const sp::SearchResult caller =
        sp::jumpPointSearch(g.geometry, g.bits.data(), copies.bordered.data(), copies.bands.data(), 0, start, goal, c,
                            sp::SearchOptions{}, sp::StopPredicate{}, &caller_ws);
    auto blocked = [&g](sp::CellIndex i) { return g.blocked(i); };
    const sp::SearchResult a = sp::aStar(g.geometry, blocked, sp::AnyMoveAllowed{}, start, goal, c, sp::SearchOptions{},
                                         sp::StopPredicate{}, &astar_ws);
    ASSERT_EQ(own.status, a.status) << where;
    ASSERT_EQ(caller.status, a.status) << where;
    EXPECT_EQ(own.scanned, caller.scanned) << where;
    EXPECT_EQ(own.expanded, caller.expanded) << where;
    if (a.status == sp::Status::kOk) {
      ++found;
      ASSERT_NEAR(own.cost, a.cost, 1e-9 * (1.0 + a.cost)) << where;
      ASSERT_NEAR(caller.cost, a.cost, 1e-9 * (1.0 + a.cost)) << where;
      ASSERT_EQ(own_path, "") << where;
      ASSERT_EQ(checkPath(g, caller_ws, start, goal, c, caller.cost), "") << where;
    } else {
      ASSERT_EQ(own.reached, a.reached) << where;
      ASSERT_EQ(caller.reached, a.reached) << where;
    }
  }
  EXPECT_GT(found, 500);
  EXPECT_GT(skipped_blocks, 300);  // most searches left free blocks unfilled
}

TEST(JumpPoint, BlockSummariesFindTheNextBlockWithABlockedCell) {
  // nextBusy() / prevBusy() against a walk over the cells: the nearest minor coordinate in a
  // block (of the bands or block columns around the line) holding a blocked cell, and no
  // blocked cell in the three lines before it.
  std::mt19937 rng(17);
  for (auto [cols, rows] : {std::pair<int, int>{1, 1}, {64, 64}, {65, 200}, {300, 129}, {4200, 3}, {3, 4200}}) {
    BitGrid g(cols, rows);
    const int n = 1 + static_cast<int>(rng() % 30);
    for (int k = 0; k < n; ++k)
      g.block(static_cast<int>(rng() % static_cast<unsigned>(cols)), static_cast<int>(rng() % static_cast<unsigned>(rows)));
    std::vector<std::uint64_t> words(sp::detail::borderedCopiesWords(cols, rows));
    sp::detail::BorderedCopies b(words.data(), cols, rows, g.bits.data(), nullptr);
    b.build(true, false);
    auto blockBusy = [&](int c0, int r0) {  // the 64 x 64 block holding (c0, r0)
      for (int c = c0 / 64 * 64; c < c0 / 64 * 64 + 64 && c < cols; ++c)
        for (int r = r0 / 64 * 64; r < r0 / 64 * 64 + 64 && r < rows; ++r)
          if (g.blocked(g.geometry.index(sp::Cell{c, r}))) return true;
      return false;
    };
    for (int trial = 0; trial < 300; ++trial) {
      const bool along_rows = trial % 2 == 0;
      const int lines = along_rows ? rows : cols, length = along_rows ? cols : rows;
      const int line = static_cast<int>(rng() % static_cast<unsigned>(lines));
      const int m = static_cast<int>(rng() % static_cast<unsigned>(length));
      int lo = 0, hi = 0;
      if (along_rows) b.groupsAround<true>(line, &lo, &hi); else b.groupsAround<false>(line, &lo, &hi);
      const int next = along_rows ? b.nextBusy<true>(lo, hi, m) : b.nextBusy<false>(lo, hi, m);
      const int prev = along_rows ? b.prevBusy<true>(lo, hi, m) : b.prevBusy<false>(lo, hi, m);
      auto busyAt = [&](int x) {  // a block of the groups around `line` at minor x
        for (int l = line - 1; l <= line + 1; ++l) {
          if (l < 0 || l >= lines) continue;
          if (along_rows ? blockBusy(x, l) : blockBusy(l, x)) return true;
        }
        return false;
      };
      auto cellBlocked = [&](int x) {
        for (int l = line - 1; l <= line + 1; ++l) {
          if (l < 0 || l >= lines) continue;
          if (g.blocked(g.geometry.index(along_rows ? sp::Cell{x, l} : sp::Cell{l, x}))) return true;
        }
        return false;
      };
      int want_next = m;
      while (want_next < length && !busyAt(want_next)) ++want_next;
      int want_prev = m;
      while (want_prev >= 0 && !busyAt(want_prev)) --want_prev;
      const std::string where = std::to_string(cols) + "x" + std::to_string(rows) + " line " + std::to_string(line) +
                                " m " + std::to_string(m) + (along_rows ? " rows" : " cols");
      ASSERT_EQ(next, want_next) << where;
      ASSERT_EQ(prev, want_prev) << where;
      for (int x = m; x < next; ++x) ASSERT_FALSE(cellBlocked(x)) << where << " x " << x;
      for (int x = m; x > prev; --x) ASSERT_FALSE(cellBlocked(x)) << where << " x " << x;
    }
  }
}

TEST(JumpPoint, StartEqualsGoalAndSingleCellGrids) {
  sp::SearchWorkspace<> ws;
  BitGrid one(1, 1);
  sp::SearchResult r = sp::jumpPointSearch(one.geometry, one.bits.data(), 0, 0, 0, sp::MoveCosts{}, sp::SearchOptions{},
                                           sp::StopPredicate{}, &ws);
  EXPECT_EQ(r.status, sp::Status::kOk);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_EQ(r.expanded, 1u);
  BitGrid line(1, 200);  // one column: only runs along q2
  const sp::CellIndex top = line.geometry.index(sp::Cell{0, 199});
  r = sp::jumpPointSearch(line.geometry, line.bits.data(), 0, 0, top, sp::MoveCosts{}, sp::SearchOptions{},
                          sp::StopPredicate{}, &ws);
  ASSERT_EQ(r.status, sp::Status::kOk);
  EXPECT_DOUBLE_EQ(r.cost, 199.0);
  EXPECT_EQ(checkPath(line, ws, 0, top, sp::MoveCosts{}, r.cost), "");
  line.block(0, 100);
  r = sp::jumpPointSearch(line.geometry, line.bits.data(), 0, 0, top, sp::MoveCosts{}, sp::SearchOptions{},
                          sp::StopPredicate{}, &ws);
  EXPECT_EQ(r.status, sp::Status::kNoPath);
  EXPECT_EQ(r.reached, 100u);
}

TEST(JumpPoint, FixedCapacityWorkspaceFitsTheWorstShape) {
  // borderedCapacity(M) must hold the bordered copy of every grid of at most M cells.
  constexpr std::size_t kCells = 96;
  sp::SearchWorkspace<kCells> ws;
  for (std::size_t cols = 1; cols <= kCells; ++cols) {
    const std::size_t rows = kCells / cols;
    EXPECT_EQ(ws.reserveJumpPoint(cols, rows), sp::Status::kOk) << cols << "x" << rows;
  }
  EXPECT_EQ(ws.reserveJumpPoint(10, 10), sp::Status::kCapacityExceeded);
  BitGrid g(96, 1);
  const sp::SearchResult r = sp::jumpPointSearch(g.geometry, g.bits.data(), 0, 0, 95, sp::MoveCosts{}, sp::SearchOptions{},
                                                 sp::StopPredicate{}, &ws);
  EXPECT_EQ(r.status, sp::Status::kOk);
  EXPECT_DOUBLE_EQ(r.cost, 95.0);
}

TEST(JumpPoint, PlannerChoosesItOnlyWhereItApplies) {
  sp::PlannerConfig cfg;
  sp::Planner<> p;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  EXPECT_EQ(p.searchAlgorithm(), sp::SearchAlgorithm::kJumpPoint);  // kAuto, conservative, corners cut
  cfg.search.algorithm = sp::SearchAlgorithm::kAStar;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  EXPECT_EQ(p.searchAlgorithm(), sp::SearchAlgorithm::kAStar);
  cfg.search.algorithm = sp::SearchAlgorithm::kAuto;
  cfg.search.corner_cutting = false;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  EXPECT_EQ(p.searchAlgorithm(), sp::SearchAlgorithm::kAStar);
  cfg.search.algorithm = sp::SearchAlgorithm::kJumpPoint;
  EXPECT_EQ(p.configure(cfg), sp::Status::kInvalidArgument);
  EXPECT_FALSE(p.configured());
  cfg.search.corner_cutting = true;
  cfg.cspace.mode = sp::CellMode::kCenter;  // jump points first, their path's moves checked
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  EXPECT_EQ(p.searchAlgorithm(), sp::SearchAlgorithm::kJumpPoint);
  cfg.search.algorithm = sp::SearchAlgorithm::kAuto;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  EXPECT_EQ(p.searchAlgorithm(), sp::SearchAlgorithm::kJumpPoint);
  // A fixed-size planner keeps A* for centre cells (one search in the firmware's flash).
  sp::Planner<1600, 8> fixed;
  ASSERT_EQ(fixed.configure(cfg), sp::Status::kOk);
  EXPECT_EQ(fixed.searchAlgorithm(), sp::SearchAlgorithm::kAStar);
  cfg.search.algorithm = sp::SearchAlgorithm::kJumpPoint;
  EXPECT_EQ(fixed.configure(cfg), sp::Status::kInvalidArgument);
}

// Centre cells: where a straight run of the jump points' path clips an obstacle between two
// free cell centres, A* with the move checks decides, and both searches give the same cost.
TEST(JumpPoint, CentreCellsTakeTheJumpPathOnlyWhenEveryMoveIsFree) {
  const sp::Scenario s = sp::referenceScenario();
  int jump_kept = 0, astar_decided = 0;
  for (double step_deg : {6.0, 3.0, 2.0, 1.0}) {
    for (double r : {0.0, 0.01, 0.03}) {
      double cost[2];
      sp::SearchAlgorithm ran[2];
      for (int k = 0; k < 2; ++k) {
        sp::PlannerConfig cfg;
        cfg.robot = s.robot;
        cfg.robot.link_radius = {r, r};
        cfg.step = {sp::degToRad(step_deg), sp::degToRad(step_deg)};
        cfg.cspace.mode = sp::CellMode::kCenter;
        cfg.search.algorithm = k == 0 ? sp::SearchAlgorithm::kAStar : sp::SearchAlgorithm::kJumpPoint;
        sp::Planner<> p;
        ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
        ASSERT_EQ(p.setObstacles(s.obstacles.data(), s.obstacles.size()), sp::Status::kOk);
        sp::PathResult<> res;
        const sp::JointVector start = p.grid().centre(sp::Cell{0, 0});
        const sp::JointVector goal = p.grid().centre(sp::Cell{p.grid().cols() - 1, p.grid().rows() - 1});
        ASSERT_EQ(p.plan(start, goal, &res), sp::Status::kOk) << step_deg << " deg, radius " << r;
        cost[k] = res.cost;
        ran[k] = res.algorithm;
        // Every move of the path is one the centre cells allow.
        for (std::size_t i = 1; i < res.cell_ids.size(); ++i) {
          sp::Cell a, b;
          p.grid().cellOfId(res.cell_ids[i - 1], &a);
          p.grid().cellOfId(res.cell_ids[i], &b);
          EXPECT_TRUE(p.obstacleMap().motionFree(p.grid().centre(a), p.grid().centre(b)));
        }
      }
      EXPECT_EQ(ran[0], sp::SearchAlgorithm::kAStar);
      EXPECT_NEAR(cost[0], cost[1], 1e-9 * (1.0 + cost[0])) << step_deg << " deg, radius " << r;
      (ran[1] == sp::SearchAlgorithm::kJumpPoint ? jump_kept : astar_decided)++;
    }
  }
  EXPECT_GT(jump_kept, 0);
}

// A 1 mm circle at the tip of (-114, -114) deg, the corner shared by cells 1 and 42 on the
// empty grid's diagonal: both cell centres are free, the diagonal move between them is not.
// The jump points' straight diagonal fails its check, so A* decides, with A*'s cost.
TEST(JumpPoint, CentreCellsFallBackToAStarWhereAJumpRunClipsAnObstacle) {
  sp::PlannerConfig cfg;
  cfg.robot.link_length = {0.35, 0.25};
  cfg.cspace.mode = sp::CellMode::kCenter;
  const sp::ArmPose corner = sp::forwardKinematics(cfg.robot, sp::JointVector(sp::degToRad(-114.0), sp::degToRad(-114.0)));
  const sp::CircleObstacle pin{corner.tip.x(), corner.tip.y(), 0.001};
  double cost[2];
  for (int k = 0; k < 2; ++k) {
    cfg.search.algorithm = k == 0 ? sp::SearchAlgorithm::kAStar : sp::SearchAlgorithm::kAuto;
    sp::Planner<> p;
    ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
    ASSERT_EQ(p.setObstacles(&pin, 1), sp::Status::kOk);
    const sp::JointVector a = p.grid().centre(sp::Cell{0, 0}), b = p.grid().centre(sp::Cell{39, 39});
    const sp::JointVector c42 = p.grid().centre(sp::Cell{1, 1});
    ASSERT_TRUE(p.obstacleMap().configurationFree(a));
    ASSERT_TRUE(p.obstacleMap().configurationFree(c42));
    ASSERT_FALSE(p.obstacleMap().motionFree(a, c42));
    sp::PathResult<> r;
    ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);
    EXPECT_EQ(r.algorithm, sp::SearchAlgorithm::kAStar);
    ASSERT_GE(r.cell_ids.size(), 2u);
    EXPECT_NE(r.cell_ids[1], 42u);  // not through the clipped diagonal move
    cost[k] = r.cost;
  }
  // Longer than the free diagonal (39 diagonal steps), the same as A*'s.
  EXPECT_GT(cost[1], 39.0 * std::sqrt(2.0) * sp::degToRad(6.0) * (1.0 + 1e-9));
  EXPECT_NEAR(cost[0], cost[1], 1e-9 * cost[0]);
}

TEST(JumpPoint, ReferenceCaseSameCostAsAStarWithFarFewerExpansions) {
  const sp::Scenario s = sp::referenceScenario();
  double cost[2];
  std::size_t expanded[2];
  for (int k = 0; k < 2; ++k) {
    sp::PlannerConfig cfg;
    cfg.robot = s.robot;
    cfg.search.algorithm = k == 0 ? sp::SearchAlgorithm::kAStar : sp::SearchAlgorithm::kJumpPoint;
    sp::Planner<> p;
    ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
    ASSERT_EQ(p.setObstacles(s.obstacles.data(), s.obstacles.size()), sp::Status::kOk);
    sp::PathResult<> r;
    ASSERT_EQ(p.plan(s.start, *s.goal, &r), sp::Status::kOk);
    EXPECT_EQ(r.cell_ids[0], 1u);
    EXPECT_EQ(r.cell_ids[r.cell_ids.size() - 1], 1600u);
    cost[k] = r.cost;
    expanded[k] = r.expanded;
  }
  EXPECT_NEAR(cost[1], cost[0], 1e-12);
  EXPECT_EQ(expanded[0], 666u);  // the plain A* figure of the reference case
  EXPECT_LT(expanded[1] * 10, expanded[0]);
}

}  // namespace

namespace {
TEST(JumpPoint, TransposeIsABitMatrixTranspose) {
  std::mt19937_64 rng(99);
  std::uint64_t a[64], orig[64];
  for (int i = 0; i < 64; ++i) a[i] = orig[i] = rng();
  sp::detail::transpose64(a);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) ASSERT_EQ((a[r] >> c) & 1u, (orig[c] >> r) & 1u) << r << "," << c;
}

TEST(JumpPoint, FunnelShiftsReadThe128BitWindow) {
  // funnel / funnelNext against bit-by-bit reads of hi:lo, at every offset.
  std::mt19937_64 rng(7);
  for (int t = 0; t < 50; ++t) {
    const std::uint64_t lo = rng(), hi = t == 0 ? ~0ull : rng();
    auto bit = [&](int i) -> std::uint64_t { return i < 64 ? (lo >> i) & 1u : (hi >> (i - 64)) & 1u; };
    for (int s = 0; s < 64; ++s) {
      std::uint64_t want0 = 0, want1 = 0;
      for (int i = 0; i < 64; ++i) {
        want0 |= bit(s + i) << i;
        want1 |= bit(s + 1 + i) << i;
      }
      ASSERT_EQ(sp::detail::funnel(lo, hi, s), want0) << "offset " << s;
      ASSERT_EQ(sp::detail::funnelNext(lo, hi, s), want1) << "offset " << s;
    }
  }
}

TEST(JumpPoint, BorderedCopiesHoldEveryCellAndABlockedBorder) {
  // Each size is built several times over the same words, as a reused workspace does: fresh
  // (zeroed) words, then C-spaces whose blocks are partly all free, all blocked or mixed (a
  // block that already holds its content is not rewritten), then words of unknown content.
  std::mt19937 rng(5);
  for (auto [cols, rows] : {std::pair<int, int>{1, 1}, {3, 130}, {130, 3}, {64, 64}, {65, 63}, {200, 129}}) {
    std::vector<std::uint64_t> words(sp::detail::borderedCopiesWords(cols, rows));
    for (int round = 0; round < 6; ++round) {
      BitGrid g(cols, rows);
      // Rounds 1-5: each 64 x 64 block all free, all blocked or a third blocked.
      for (int c = 0; c < cols; ++c) {
        for (int r = 0; r < rows; ++r) {
          const unsigned kind = (static_cast<unsigned>(c / 64) * 7u + static_cast<unsigned>(r / 64) * 13u +
                                 static_cast<unsigned>(round) * 5u) % 3u;
          const bool blocked = round == 0 ? rng() % 3 == 0 : (kind == 1 || (kind == 2 && rng() % 3 == 0));
          if (blocked) g.block(c, r);
        }
      }
      const bool known = round != 5;
      if (!known)
        for (std::uint64_t& w : words) w = (static_cast<std::uint64_t>(rng()) << 32) ^ rng();
      sp::detail::BorderedCopies b(words.data(), cols, rows, g.bits.data(), nullptr);
      b.build(known, known && round > 0);  // the border as round 0 set it, unless overwritten
      // The row-major blocks are filled on demand: fill them in a random order, a few cells'
      // worth at a time, as scans would.
      for (int k = 0; k < 40; ++k) {
        const int c = static_cast<int>(rng() % (cols + 2)) - 1, r = static_cast<int>(rng() % (rows + 2)) - 1;
        b.ensureRows(r - 1, r + 1, c, c + 64);
      }
      b.ensureAllRows();
      for (int c = -1; c <= cols; ++c) {
        for (int r = -1; r <= rows; ++r) {
          const bool inside = c >= 0 && c < cols && r >= 0 && r < rows;
          const bool want = !inside || g.blocked(g.geometry.index(sp::Cell{c, r}));
          ASSERT_EQ(b.byCol().bit(b.at(c, r)), want)
              << cols << "x" << rows << " round " << round << " (" << c << "," << r << ")";
          ASSERT_EQ(b.byRow().bit(b.atByRow(c, r)), want)
              << cols << "x" << rows << " round " << round << " (" << c << "," << r << ")";
        }
      }
    }
  }
}
}  // namespace

namespace {
TEST(JumpPoint, PlannerRebuildsItsCopiesWhenTheObstaclesChange) {
  // The Planner hands the map's revision to the search, which reuses its bordered copies of
  // the C-space only while the revision is unchanged: every change must show in the next plan.
  const sp::Scenario s = sp::referenceScenario();
  sp::PlannerConfig cfg;
  cfg.robot = s.robot;
  cfg.step = {sp::degToRad(2.0), sp::degToRad(2.0)};
  sp::Planner<> p;
  ASSERT_EQ(p.configure(cfg), sp::Status::kOk);
  ASSERT_EQ(p.setObstacles(s.obstacles.data(), s.obstacles.size()), sp::Status::kOk);
  const sp::JointVector a(sp::degToRad(-119.0), sp::degToRad(-119.0)), b(sp::degToRad(119.0), sp::degToRad(119.0));
  auto fresh = [&](const std::vector<sp::CircleObstacle>& cs) {
    sp::Planner<> q;
    EXPECT_EQ(q.configure(cfg), sp::Status::kOk);
    EXPECT_EQ(q.setObstacles(cs.data(), cs.size()), sp::Status::kOk);
    sp::PathResult<> r;
    EXPECT_EQ(q.plan(a, b, &r), sp::Status::kOk);
    return r.cost;
  };
  sp::PathResult<> r;
  ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);
  const double before = r.cost;
  ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);  // unchanged map: copies reused, same answer
  EXPECT_EQ(r.cost, before);
  ASSERT_EQ(s.obstacles.size(), 2u);
  std::vector<sp::CircleObstacle> cs = {s.obstacles[0].circle, s.obstacles[1].circle};
  sp::ObstacleId id = 0;
  const sp::CircleObstacle extra{0.4, -0.2, 0.06};
  ASSERT_EQ(p.obstacleMap().add(extra, &id), sp::Status::kOk);
  cs.push_back(extra);
  ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);
  EXPECT_NEAR(r.cost, fresh(cs), 1e-12);
  const sp::CircleObstacle moved{0.2, 0.4, 0.06};
  ASSERT_EQ(p.obstacleMap().move(id, moved), sp::Status::kOk);
  cs.back() = moved;
  ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);
  EXPECT_NEAR(r.cost, fresh(cs), 1e-12);
  ASSERT_EQ(p.obstacleMap().remove(id), sp::Status::kOk);
  cs.pop_back();
  ASSERT_EQ(p.plan(a, b, &r), sp::Status::kOk);
  EXPECT_NEAR(r.cost, before, 1e-12);
  // Each change moves the optimum, so a stale copy could not have passed.
  const double with_extra = fresh(std::vector<sp::CircleObstacle>{s.obstacles[0].circle, s.obstacles[1].circle, extra});
  const double with_moved = fresh(std::vector<sp::CircleObstacle>{s.obstacles[0].circle, s.obstacles[1].circle, moved});
  EXPECT_GT(with_extra, before + 1e-6);
  EXPECT_GT(with_moved, before + 1e-6);
  EXPECT_GT(std::fabs(with_extra - with_moved), 1e-6);
}
}  // namespace
