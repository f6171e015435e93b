// Cell numbering and conversions, against the reference method's own examples.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "scara_planner/grid.hpp"

namespace sp = scara_planner;

namespace {
sp::GridGeometry referenceGrid() {
  sp::GridSpec spec;  // [-120, 120] deg, 6 deg steps
  sp::GridGeometry g;
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kOk);
  return g;
}
double deg(double rad) { return sp::radToDeg(rad); }
}  // namespace

TEST(Grid, ReferenceNumberingMatchesThePaper) {
  const sp::GridGeometry g = referenceGrid();
  ASSERT_EQ(g.cols(), 40);
  ASSERT_EQ(g.rows(), 40);
  ASSERT_EQ(g.cellCount(), 1600u);
  sp::Cell c;
  ASSERT_TRUE(g.cellOfId(1, &c));
  EXPECT_NEAR(deg(g.centre(c).x()), -117.0, 1e-12);
  EXPECT_NEAR(deg(g.centre(c).y()), -117.0, 1e-12);
  ASSERT_TRUE(g.cellOfId(41, &c));  // directly above cell 1
  EXPECT_NEAR(deg(g.centre(c).x()), -117.0, 1e-12);
  EXPECT_NEAR(deg(g.centre(c).y()), -111.0, 1e-12);
  ASSERT_TRUE(g.cellOfId(2, &c));  // right of cell 1
  EXPECT_NEAR(deg(g.centre(c).x()), -111.0, 1e-12);
  EXPECT_NEAR(deg(g.centre(c).y()), -117.0, 1e-12);
  ASSERT_TRUE(g.cellOfId(1600, &c));
  EXPECT_NEAR(deg(g.centre(c).x()), 117.0, 1e-12);
  EXPECT_NEAR(deg(g.centre(c).y()), 117.0, 1e-12);
  EXPECT_FALSE(g.cellOfId(0, &c));
  EXPECT_FALSE(g.cellOfId(1601, &c));
}

TEST(Grid, IdIndexAndCellRoundTrip) {
  const sp::GridGeometry g = referenceGrid();
  for (sp::CellId id = 1; id <= 1600; ++id) {
    sp::Cell c;
    ASSERT_TRUE(g.cellOfId(id, &c));
    EXPECT_EQ(g.id(c), id);
    EXPECT_EQ(id, static_cast<sp::CellId>(c.row * 40 + c.col + 1));  // id = row*n1 + col + 1
    const sp::CellIndex i = g.index(c);
    EXPECT_EQ(g.idOfIndex(i), id);
    sp::Cell back;
    ASSERT_TRUE(g.cellOf(g.centre(c), &back));
    EXPECT_EQ(back.col, c.col);
    EXPECT_EQ(back.row, c.row);
  }
}

TEST(Grid, DivisionByTheRowCountIsExactForEveryIndexAndDivisor) {
  // detail::divideBy against the division: divisors 1 (the division itself), 2, small, powers
  // of two and their neighbours, the largest; numerators at and around multiples of the
  // divisor, at the top of the range, and seeded.
  std::mt19937 engine(20261217);
  auto rng = [&engine] { return static_cast<std::uint32_t>(engine()); };
  std::vector<std::uint32_t> divisors = {1u, 2u, 3u, 7u, 40u, 1200u, 2400u, 65535u, 65536u, 65537u,
                                         0x7FFFFFFFu, 0x80000000u, 0x80000001u, 0xFFFFFFFEu, 0xFFFFFFFFu};
  for (int i = 0; i < 200; ++i) divisors.push_back(std::max<std::uint32_t>(1u, rng() >> (rng() % 32)));
  for (std::uint32_t d : divisors) {
    const std::uint64_t inv = sp::detail::divisionInverse(d);
    std::vector<std::uint32_t> ns = {0u, 1u, d - 1u, d, d + 1u, 0xFFFFFFFFu, 0xFFFFFFFEu};
    for (std::uint64_t k : {2ull, 3ull, 1000ull, 0xFFFFFFFFull / d})
      for (std::int64_t e : {-1, 0, 1}) {
        const std::uint64_t n = k * d + static_cast<std::uint64_t>(e);
        if (n <= 0xFFFFFFFFull) ns.push_back(static_cast<std::uint32_t>(n));
      }
    for (int i = 0; i < 2000; ++i) ns.push_back(rng());
    for (std::uint32_t n : ns) ASSERT_EQ(sp::detail::divideBy(n, d, inv), n / d) << n << " / " << d;
  }
  // And through the grid: every index of a 1 x 10, a 7 x 3 and the reference grid.
  for (const auto& dims : {std::array<int, 2>{1, 10}, std::array<int, 2>{7, 3}, std::array<int, 2>{40, 40}}) {
    sp::GridSpec spec;
    spec.range = {sp::JointRange{0.0, 1.0 * dims[0]}, sp::JointRange{0.0, 1.0 * dims[1]}};
    spec.step = {1.0, 1.0};
    sp::GridGeometry g;
    ASSERT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kOk);
    for (sp::CellIndex i = 0; i < g.cellCount(); ++i) {
      const sp::Cell c = g.cell(i);
      EXPECT_EQ(c.col, static_cast<int>(i) / dims[1]);
      EXPECT_EQ(c.row, static_cast<int>(i) % dims[1]);
    }
  }
}

TEST(Grid, StepMustDivideTheRange) {
  sp::GridSpec spec;
  spec.step = {sp::degToRad(7.0), sp::degToRad(6.0)};  // 240 / 7 is not an integer
  sp::GridGeometry g;
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kInvalidGrid);
  spec.step = {0.0, sp::degToRad(6.0)};
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kInvalidGrid);
  spec.step = {-0.1, sp::degToRad(6.0)};
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kInvalidGrid);
  spec.step = {std::nan(""), sp::degToRad(6.0)};
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kInvalidGrid);
  // 0.1 deg is not exact in binary but divides 240 deg: 2400 cells.
  spec.step = {sp::degToRad(0.1), sp::degToRad(0.1)};
  ASSERT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kOk);
  EXPECT_EQ(g.cols(), 2400);
  EXPECT_NEAR(g.upper(0), sp::degToRad(120.0), 1e-12);
}

TEST(Grid, NonSquareCellsAndOneByN) {
  sp::GridSpec spec;
  spec.range = {sp::JointRange{0.0, 1.0}, sp::JointRange{-0.5, 0.5}};
  spec.step = {1.0, 0.1};
  sp::GridGeometry g;
  ASSERT_EQ(sp::GridGeometry::make(spec, &g), sp::Status::kOk);
  EXPECT_EQ(g.cols(), 1);
  EXPECT_EQ(g.rows(), 10);
  sp::Cell c;
  ASSERT_TRUE(g.cellOfId(10, &c));
  EXPECT_EQ(c.col, 0);
  EXPECT_EQ(c.row, 9);
}

TEST(Grid, CellOfUpperLimitIsLastCellAndOutsideIsRejected) {
  const sp::GridGeometry g = referenceGrid();
  sp::Cell c;
  ASSERT_TRUE(g.cellOf(sp::JointVector(sp::degToRad(120.0), sp::degToRad(-120.0)), &c));
  EXPECT_EQ(c.col, 39);
  EXPECT_EQ(c.row, 0);
  EXPECT_FALSE(g.cellOf(sp::JointVector(sp::degToRad(120.1), 0.0), &c));
  EXPECT_FALSE(g.cellOf(sp::JointVector(std::nan(""), 0.0), &c));
}

TEST(Grid, PointsOnEdgesBelongToEveryAdjacentCell) {
  const sp::GridGeometry g = referenceGrid();
  sp::Cell cells[4];
  // (0, 0) deg is the corner shared by cells in columns 19/20 and rows 19/20.
  EXPECT_EQ(g.cellsContaining(sp::JointVector(0.0, 0.0), cells), 4);
  EXPECT_EQ(g.cellsContaining(sp::JointVector(0.0, sp::degToRad(3.0)), cells), 2);
  EXPECT_EQ(g.cellsContaining(sp::JointVector(sp::degToRad(3.0), sp::degToRad(3.0)), cells), 1);
  EXPECT_EQ(g.cellsContaining(sp::JointVector(sp::degToRad(-120.0), sp::degToRad(3.0)), cells), 1);
}
