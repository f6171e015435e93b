// The firmware contract: with fixed-size storage, obstacle updates and planning allocate
// nothing. Counted by replacing the global operator new in this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "scara_planner/scara_planner.hpp"

#include "core/counting_new.hpp"

using scara_test::g_allocations;

namespace sp = scara_planner;

namespace {
// Static storage, as firmware would hold it.
sp::Planner<1600, 8> g_planner;
sp::PathResult<1600> g_result;
}  // namespace

TEST(Allocation, FixedSizePlannerNeverAllocates) {
  const long at_start = g_allocations.load();
  ASSERT_EQ(g_planner.configure(sp::PlannerConfig{}), sp::Status::kOk);
  const sp::CircleObstacle circles[2] = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(g_planner.setObstacles(circles, 2), sp::Status::kOk);
  sp::ObstacleId id = sp::kNoObstacle;
  ASSERT_EQ(g_planner.obstacleMap().add(sp::CircleObstacle{-0.3, 0.3, 0.05}, &id), sp::Status::kOk);
  ASSERT_EQ(g_planner.obstacleMap().move(id, sp::CircleObstacle{-0.3, 0.25, 0.05}), sp::Status::kOk);
  ASSERT_EQ(g_planner.obstacleMap().remove(id), sp::Status::kOk);
  const sp::JointVector a(sp::degToRad(-117.0), sp::degToRad(-117.0)), b(sp::degToRad(117.0), sp::degToRad(117.0));
  for (int i = 0; i < 10; ++i) ASSERT_EQ(g_planner.plan(a, b, &g_result), sp::Status::kOk);
  EXPECT_EQ(g_allocations.load() - at_start, 0);
  EXPECT_EQ(g_result.cell_ids[0], 1u);
  EXPECT_EQ(g_result.cell_ids[g_result.cell_ids.size() - 1], 1600u);
}

TEST(Allocation, CenterModeAlsoNeverAllocates) {
  sp::PlannerConfig cfg;
  cfg.cspace.mode = sp::CellMode::kCenter;
  ASSERT_EQ(g_planner.configure(cfg), sp::Status::kOk);
  const long at_start = g_allocations.load();
  const sp::CircleObstacle circles[2] = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(g_planner.setObstacles(circles, 2), sp::Status::kOk);
  const sp::JointVector a(sp::degToRad(-117.0), sp::degToRad(-117.0)), b(sp::degToRad(117.0), sp::degToRad(117.0));
  ASSERT_EQ(g_planner.plan(a, b, &g_result), sp::Status::kOk);
  EXPECT_EQ(g_allocations.load() - at_start, 0);
}

TEST(Allocation, CounterSeesDynamicAllocations) {
  // Guards the test itself: the dynamic planner does allocate, and the counter notices.
  const long at_start = g_allocations.load();
  sp::Planner<> dynamic;
  ASSERT_EQ(dynamic.configure(sp::PlannerConfig{}), sp::Status::kOk);
  EXPECT_GT(g_allocations.load() - at_start, 0);
}

TEST(Allocation, CapacityExceededInsteadOfAllocating) {
  sp::PlannerConfig cfg;
  cfg.step = {sp::degToRad(3.0), sp::degToRad(3.0)};  // 6400 cells > 1600
  const long at_start = g_allocations.load();
  EXPECT_EQ(g_planner.configure(cfg), sp::Status::kCapacityExceeded);
  EXPECT_EQ(g_allocations.load() - at_start, 0);
}
