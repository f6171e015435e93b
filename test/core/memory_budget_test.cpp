// The RAM table of doc/firmware.md: prints the bytes of each part of a fixed-size planner and
// fails when the documented per-cell and per-slot figures drift, or when the reference
// planner with its path no longer fits the 32 KiB budget. The obstacle slots belong to the
// obstacle side and may change size: they are measured and reported, and the budget test
// says how many bytes each may take.
#include <gtest/gtest.h>

#include <cstdio>

#include "scara_planner/scara_planner.hpp"

namespace sp = scara_planner;

namespace {

// doc/firmware.md, "RAM". Per cell: the search's state byte and its 16-bit index (cells <
// 65535). Per open slot: g, f, cell, jump length, heap place (24 bytes) and its heap entry (2).
constexpr std::size_t kSearchBytesPerCell = 3;
constexpr std::size_t kSearchBytesPerOpenSlot = 26;
// Path: a waypoint (two doubles) and a cell id per cell, two more waypoints (start, goal).
constexpr std::size_t kPathBytesPerCell = 20;
// The RAM budget of the reference planner with its path (issue 19).
constexpr std::size_t kBudget = 32 * 1024;
constexpr std::size_t kReferencePathCells = 128;

constexpr std::size_t align8(std::size_t n) { return (n + 7) / 8 * 8; }

template <std::size_t M, std::size_t K>
constexpr std::size_t searchVariableBytes() {
  return kSearchBytesPerCell * M + kSearchBytesPerOpenSlot * K + 8 * sp::detail::borderedCapacity(M);
}

// The fixed part of a workspace (pointers, counters, move costs) is the same for every size.
TEST(MemoryBudget, SearchStateIsThreeBytesPerCellPlusOpenSlots) {
  constexpr std::size_t fixed = sizeof(sp::SearchWorkspace<1600, 264>) - searchVariableBytes<1600, 264>();
  EXPECT_LT(fixed, 256u);
  EXPECT_EQ(sizeof(sp::SearchWorkspace<400, 64>), align8(fixed + searchVariableBytes<400, 64>()));
  EXPECT_EQ(sizeof(sp::SearchWorkspace<6400, 864>), align8(fixed + searchVariableBytes<6400, 864>()));
  EXPECT_EQ(sizeof(sp::SearchWorkspace<1600, 1600>), align8(fixed + searchVariableBytes<1600, 1600>()));
  EXPECT_EQ(sizeof(sp::SearchWorkspace<60000, 7564>), align8(fixed + searchVariableBytes<60000, 7564>()));
  EXPECT_EQ(sp::defaultOpenCapacity(1600), 264u);
  std::printf("search state: %zu B/cell + %zu B/open slot + jump point copies 8 x borderedCapacity(M) + %zu fixed\n",
              kSearchBytesPerCell, kSearchBytesPerOpenSlot, fixed);
}

TEST(MemoryBudget, PathIsTwentyBytesPerCell) {
  const std::size_t fixed = sizeof(sp::PathResult<128>) - kPathBytesPerCell * 128;
  EXPECT_EQ(sizeof(sp::PathResult<64>), fixed + kPathBytesPerCell * 64);
  EXPECT_EQ(sizeof(sp::PathResult<1600>), fixed + kPathBytesPerCell * 1600);
  EXPECT_LT(fixed, 192u);
  std::printf("path: %zu B/cell + %zu fixed\n", kPathBytesPerCell, fixed);
}

TEST(MemoryBudget, ReferencePlannerAndPathFit32KiB) {
  using P = sp::Planner<1600, 8>;
  using Map = P::Map;
  const std::size_t slot = sizeof(sp::ObstacleMap<1600, 2>) - sizeof(sp::ObstacleMap<1600, 1>);
  const std::size_t cspace = sizeof(Map) - 8 * slot;  // bit maps, column sets, robot, grid
  const std::size_t search = sizeof(P::Workspace);
  const std::size_t copies = 8 * sp::detail::borderedCapacity(1600);
  const std::size_t planner_rest = sizeof(P) - sizeof(Map) - search;
  const std::size_t path = sizeof(sp::PathResult<kReferencePathCells>);
  const std::size_t total = sizeof(P) + path;
  std::printf("Planner<1600, 8> + PathResult<%zu> on this host (%zu-bit):\n", kReferencePathCells,
              8 * sizeof(void*));
  std::printf("  C-space bits and map state   %6zu\n", cspace);
  std::printf("  obstacle slots (8 x %4zu)    %6zu\n", slot, 8 * slot);
  std::printf("  search state                 %6zu  (jump point copies %zu of it)\n", search, copies);
  std::printf("  planner config and rest      %6zu\n", planner_rest);
  std::printf("  path                         %6zu\n", path);
  std::printf("  total                        %6zu of %zu\n", total, kBudget);
  std::printf("  room for each obstacle slot  %6zu\n", (kBudget - (total - 8 * slot)) / 8);
  EXPECT_LE(total, kBudget);
  // Without the slots the rest is a little over 10 bytes per cell: the C-space bits and the
  // search state must stay near it.
  EXPECT_LE(cspace + search, 11 * 1600u);
}

}  // namespace
