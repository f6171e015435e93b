// Named numerical edge cases and input limits, each checked against
// the independent reference (test/reference/reference.hpp) through property_support.hpp, plus the
// regressions found by fuzzing and the property tests (see doc/reliability.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "property/property_support.hpp"
#ifndef SCARA_EDGE_NO_TOOLS
#include "scenario.hpp"
#include "scenario_runner.hpp"
#endif

namespace {

using namespace scara_property;
using sp::degToRad;
using sp::JointVector;
using sp::Status;

/// A configured planner with the given obstacles, plus everything needed to audit it.
struct EdgeCase {
  sp::PlannerConfig cfg;
  std::vector<sp::CircleObstacle> circles;
  std::unique_ptr<sp::Planner<>> planner = std::make_unique<sp::Planner<>>();

  Status build() {
    const Status s = planner->configure(cfg);
    if (s != Status::kOk) return s;
    return planner->setObstacles(circles.data(), circles.size());
  }
  /// "" when the C-space agrees with the reference (both directions, tolerance rules).
  std::string cspaceProblems(double ref_tol = kRefTol) const {
    return auditCSpace(planner->cspace(), cfg.step, ref_tol).problems;
  }
  /// Plans and audits: "" for a valid outcome, else the problem. *status receives the status.
  std::string planAndAudit(const JointVector& start, const JointVector& goal, Status* status,
                           sp::PathResult<>* out = nullptr) {
    sp::PathResult<> local;
    sp::PathResult<>* r = out ? out : &local;
    *status = planner->plan(start, goal, r);
    if (*status != Status::kOk) return "";
    return auditPath(cfg.robot, circles, cfg.cspace.clearance, r->waypoints, start, goal);
  }
  double margin(const JointVector& q) const {
    return ref::refMargin(toRef(cfg.robot), toRef(circles), cfg.cspace.clearance, q.x(), q.y());
  }
};

sp::PlannerConfig config(double l1, double l2, double lo1_deg, double hi1_deg, double lo2_deg, double hi2_deg,
                         double step1_deg, double step2_deg, sp::CellMode mode = sp::CellMode::kConservative) {
  sp::PlannerConfig c;
  c.robot.link_length = {l1, l2};
  c.robot.link_radius = {0.0, 0.0};
  c.robot.limits = {sp::JointRange{degToRad(lo1_deg), degToRad(hi1_deg)},
                    sp::JointRange{degToRad(lo2_deg), degToRad(hi2_deg)}};
  c.step = {degToRad(step1_deg), degToRad(step2_deg)};
  c.cspace.mode = mode;
  return c;
}

const sp::CellMode kModes[] = {sp::CellMode::kConservative, sp::CellMode::kCenter};

// ------------------------------------------------------------------------------------------
// Item 4: numerical edge cases.

TEST(EdgeCases, ObstacleTangentToUpperArm) {
  // At q1 = 0 the upper arm is the segment (0,0)-(0.35,0); the circle touches it from above.
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -60, 60, -120, 120, 3, 3, mode);
    s.circles = {{0.2, 0.05, 0.05}};
    ASSERT_EQ(s.build(), Status::kOk);
    const JointVector touching(0.0, degToRad(-90.0));  // forearm turned away from the circle
    EXPECT_EQ(s.margin(touching), 0.0);
    EXPECT_TRUE(s.planner->cspace().configurationFree(touching)) << "touching is not a collision";
    EXPECT_EQ(s.cspaceProblems(), "") << sp::toString(mode);
    Status st;
    EXPECT_EQ(s.planAndAudit(touching, JointVector(degToRad(-55.5), degToRad(-100.5)), &st), "");
    EXPECT_NE(st, Status::kStartInCollision) << sp::toString(mode);
  }
}

TEST(EdgeCases, ObstacleTangentToForearm) {
  // At q = (0, 0) the forearm is (0.35,0)-(0.6,0); the circle touches it from below.
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -90, 90, -90, 90, 2, 2, mode);
    s.circles = {{0.5, -0.03, 0.03}};
    ASSERT_EQ(s.build(), Status::kOk);
    const JointVector touching(0.0, 0.0);
    EXPECT_EQ(s.margin(touching), 0.0);
    EXPECT_TRUE(s.planner->cspace().configurationFree(touching));
    EXPECT_EQ(s.cspaceProblems(), "") << sp::toString(mode);
    Status st;
    EXPECT_EQ(s.planAndAudit(touching, JointVector(degToRad(80.0), degToRad(60.0)), &st), "");
    EXPECT_NE(st, Status::kStartInCollision);
  }
}

TEST(EdgeCases, ObstacleTouchingTheBase) {
  // The base (origin) on the circle's boundary: the upper arm collides at every q1 except the
  // one pointing straight away (q1 = 180 deg), where it only touches.
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -180, 180, -120, 120, 10, 10, mode);
    s.circles = {{0.1, 0.0, 0.1}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_EQ(s.cspaceProblems(), "") << sp::toString(mode);
    EXPECT_EQ(s.planner->cspace().blockedCount(), s.planner->grid().cellCount()) << sp::toString(mode);
    const JointVector away(s.cfg.robot.limits[0].upper, 0.0);  // 180 deg
    EXPECT_GE(s.margin(away), 0.0);
    Status st;
    EXPECT_EQ(s.planAndAudit(away, JointVector(away.x(), 0.5), &st), "");
    EXPECT_EQ(st, Status::kStartCellBlocked) << sp::toKey(st);
    EXPECT_EQ(s.planAndAudit(JointVector(1.0, 0.0), away, &st), "");
    EXPECT_EQ(st, Status::kStartInCollision);
  }
}

TEST(EdgeCases, ObstacleCentredOnTheBase) {
  EdgeCase s;
  s.cfg = config(0.35, 0.25, -120, 120, -120, 120, 6, 6);
  s.circles = {{0.0, 0.0, 0.01}};
  ASSERT_EQ(s.build(), Status::kOk);
  EXPECT_EQ(s.planner->cspace().blockedCount(), s.planner->grid().cellCount());
  Status st;
  EXPECT_EQ(s.planAndAudit(JointVector(0.1, 0.1), JointVector(0.2, 0.2), &st), "");
  EXPECT_EQ(st, Status::kStartInCollision);
}

TEST(EdgeCases, ZeroRadiusObstacleWithZeroLinkRadius) {
  // A point never collides (distance < 0 is impossible); the core may only block the cells a
  // link passes within its 1e-10 m tolerance of, which the reference calls ambiguous.
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -120, 120, -120, 120, 4, 4, mode);
    s.circles = {{0.4, 0.1, 0.0}, {0.1, 0.0, 0.0}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_EQ(s.cspaceProblems(), "") << sp::toString(mode);
    Status st;
    EXPECT_EQ(s.planAndAudit(JointVector(-2.0, -2.0), JointVector(2.0, 2.0), &st), "");
    EXPECT_TRUE(st == Status::kOk || st == Status::kNoPath) << sp::toKey(st);
  }
}

TEST(EdgeCases, ZeroRadiusObstacleWithZeroToleranceBlocksNothing) {
  EdgeCase s;
  s.cfg = config(0.35, 0.25, -120, 120, -120, 120, 4, 4);
  s.cfg.cspace.tolerance = 0.0;
  s.circles = {{0.4, 0.1, 0.0}, {0.1, 0.0, 0.0}};
  ASSERT_EQ(s.build(), Status::kOk);
  EXPECT_EQ(s.planner->cspace().blockedCount(), 0u);
  Status st;
  EXPECT_EQ(s.planAndAudit(JointVector(-2.0, -2.0), JointVector(2.0, 2.0), &st), "");
  EXPECT_EQ(st, Status::kOk);
}

TEST(EdgeCases, ZeroRadiusObstacleWithCapsuleLinks) {
  // With link radii the point is a real obstacle of radius r_link.
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -120, 120, -120, 120, 3, 3, mode);
    s.cfg.robot.link_radius = {0.03, 0.02};
    s.circles = {{0.3, 0.3, 0.0}, {-0.2, -0.35, 0.0}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_GT(s.planner->cspace().blockedCount(), 0u);
    EXPECT_EQ(s.cspaceProblems(), "") << sp::toString(mode);
  }
}

TEST(EdgeCases, ObstacleCoveringTheWholeWorkspace) {
  for (const sp::CircleObstacle& c : {sp::CircleObstacle{0.0, 0.0, 10.0}, sp::CircleObstacle{0.3, -0.2, 2.0}}) {
    for (sp::CellMode mode : kModes) {
      EdgeCase s;
      s.cfg = config(0.35, 0.25, -180, 180, -180, 180, 12, 12, mode);
      s.circles = {c};
      ASSERT_EQ(s.build(), Status::kOk);
      EXPECT_EQ(s.planner->cspace().blockedCount(), s.planner->grid().cellCount());
      Status st;
      EXPECT_EQ(s.planAndAudit(JointVector(0.0, 0.0), JointVector(1.0, 1.0), &st), "");
      EXPECT_EQ(st, Status::kStartInCollision);
    }
  }
}

TEST(EdgeCases, AnnulusObstacleRingAroundTheArm) {
  // Many small circles just outside the reach: nothing may be blocked beyond the tolerance.
  EdgeCase s;
  s.cfg = config(0.35, 0.25, -180, 180, -180, 180, 6, 6);
  for (int i = 0; i < 36; ++i) {
    const double a = degToRad(10.0 * i), d = 0.6 + 0.02;
    s.circles.push_back({d * std::cos(a), d * std::sin(a), 0.02});
  }
  ASSERT_EQ(s.build(), Status::kOk);
  EXPECT_EQ(s.cspaceProblems(), "");
}

TEST(EdgeCases, HugeCoordinates) {
  // A 1e6 m circle whose edge passes 0.2 m from the base, and links of 1e5 m with obstacles
  // at that scale. The reference's tolerance is scaled with the coordinates (an ulp of 1e6 is
  // 1.2e-10 m, the core's inflation is 1e-10 m).
  {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -180, 180, -180, 180, 6, 6);
    s.circles = {{1.0e6, 0.0, 1.0e6 - 0.2}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_EQ(s.cspaceProblems(1e-6), "");
    Status st;
    // The grid does not wrap at +-180 deg and q1 near 0 is blocked: no path across ...
    EXPECT_EQ(s.planAndAudit(JointVector(degToRad(177.0), 0.0), JointVector(degToRad(-177.0), 0.0), &st), "");
    EXPECT_EQ(st, Status::kNoPath);
    // ... but one within the free half-plane.
    EXPECT_EQ(s.planAndAudit(JointVector(degToRad(177.0), 0.0), JointVector(degToRad(100.0), 0.0), &st), "");
    EXPECT_EQ(st, Status::kOk);
  }
  {
    EdgeCase s;
    s.cfg = config(1.0e5, 0.8e5, -120, 120, -120, 120, 4, 4);
    s.circles = {{1.2e5, 0.5e5, 2.0e4}, {-0.5e5, -1.0e5, 3.0e4}, {1.0e6, -1.0e6, 1.0e6}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_EQ(s.cspaceProblems(1e-4), "");
    Status st;
    EXPECT_EQ(s.planAndAudit(JointVector(-2.0, -2.0), JointVector(2.0, 2.0), &st), "");
  }
}

TEST(EdgeCases, CoordinatesAtTheDocumentedMaximumAreAcceptedBeyondRejected) {
  EdgeCase s;
  s.cfg = config(0.35, 0.25, -120, 120, -120, 120, 6, 6);
  ASSERT_EQ(s.build(), Status::kOk);
  auto& map = s.planner->obstacleMap();
  EXPECT_EQ(map.add({sp::kMaxCoordinate, -sp::kMaxCoordinate, sp::kMaxCoordinate}), Status::kOk);
  EXPECT_EQ(map.add({std::nextafter(sp::kMaxCoordinate, 2e6), 0.0, 1.0}), Status::kInvalidObstacle);
  EXPECT_EQ(map.add({0.0, 0.0, std::nextafter(sp::kMaxCoordinate, 2e6)}), Status::kInvalidObstacle);
  EXPECT_EQ(map.add({0.0, 0.0, -0.0}), Status::kOk);
  EXPECT_EQ(map.add({0.0, 0.0, -std::numeric_limits<double>::denorm_min()}), Status::kInvalidObstacle);
  EXPECT_EQ(map.add({std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0}), Status::kInvalidObstacle);
  EXPECT_EQ(map.add({0.0, std::numeric_limits<double>::infinity(), 1.0}), Status::kInvalidObstacle);
  sp::PlannerConfig big = s.cfg;
  big.robot.link_length = {sp::kMaxCoordinate, sp::kMaxCoordinate};
  EXPECT_EQ(s.planner->configure(big), Status::kOk);
  big.robot.link_length[1] = std::nextafter(sp::kMaxCoordinate, 2e6);
  EXPECT_EQ(s.planner->configure(big), Status::kInvalidRobot);
}

TEST(EdgeCases, TinyCoordinates) {
  // Micrometre arm: the core's absolute 1e-10 m inflation is 1e-4 of the link; the reference runs
  // with a tolerance of 1e-13 m so that it still decides nearly every cell.
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(1.0e-6, 0.7e-6, -150, 150, -150, 150, 5, 5, mode);
    s.circles = {{1.2e-6, 0.3e-6, 0.2e-6}, {-0.4e-6, -0.9e-6, 0.1e-6}, {0.0, 1.0e-6, 0.0}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_EQ(s.cspaceProblems(1e-13), "") << sp::toString(mode);
    Status st;
    EXPECT_EQ(s.planAndAudit(JointVector(-2.5, -2.5), JointVector(2.5, 2.5), &st), "");
  }
}

TEST(EdgeCases, OneByOneGrid) {
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -30, 30, 10, 50, 60, 40, mode);
    s.circles = {{-0.3, 0.4, 0.05}};
    ASSERT_EQ(s.build(), Status::kOk);
    ASSERT_EQ(s.planner->grid().cellCount(), 1u);
    EXPECT_EQ(s.cspaceProblems(), "");
    sp::PathResult<> r;
    Status st;
    const JointVector a(degToRad(-29.0), degToRad(11.0)), b(degToRad(29.0), degToRad(49.0));
    EXPECT_EQ(s.planAndAudit(a, b, &st, &r), "");
    if (!s.planner->cspace().blocked(sp::Cell{0, 0})) {
      EXPECT_EQ(st, Status::kOk) << sp::toKey(st);
      EXPECT_EQ(r.cell_ids.size(), 1u);
      EXPECT_EQ(r.cost, 0.0);
    }
  }
}

TEST(EdgeCases, OneByNAndNByOneGrids) {
  for (int transpose = 0; transpose < 2; ++transpose) {
    for (sp::CellMode mode : kModes) {
      EdgeCase s;
      s.cfg = transpose ? config(0.35, 0.25, 20, 22, -180, 180, 2, 1, mode)
                        : config(0.35, 0.25, -180, 180, 20, 22, 1, 2, mode);
      s.circles = {{0.1, 0.45, 0.04}, {-0.5, 0.0, 0.03}};
      ASSERT_EQ(s.build(), Status::kOk);
      EXPECT_EQ(s.planner->grid().cellCount(), 360u);
      EXPECT_EQ(s.cspaceProblems(), "");
      const JointVector a = transpose ? JointVector(degToRad(21.0), degToRad(-179.5)) : JointVector(degToRad(-179.5), degToRad(21.0));
      const JointVector b = transpose ? JointVector(degToRad(21.0), degToRad(179.5)) : JointVector(degToRad(179.5), degToRad(21.0));
      Status st;
      sp::PathResult<> r;
      EXPECT_EQ(s.planAndAudit(a, b, &st, &r), "");
      if (st == Status::kNoPath) {
        const std::vector<bool> blocked = auditCSpace(s.planner->cspace(), s.cfg.step).core_blocked;
        const ref::RefDijkstraResult d =
            ref::refDijkstra(s.planner->grid().cols(), s.planner->grid().rows(), s.cfg.step[0], s.cfg.step[1],
                             blocked, static_cast<int>(r.start_cell), static_cast<int>(r.goal_cell), true);
        EXPECT_FALSE(d.found);
      }
    }
  }
}

TEST(EdgeCases, StepsThatAreNotExactInBinary) {
  // 0.1 deg, 1/3 deg and 0.7 deg: accepted when n * step equals the range to 1e-9 of a cell.
  {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, 10, 14, -2, 2, 0.1, 0.1);
    s.circles = {{0.5, 0.13, 0.02}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_EQ(s.planner->grid().cols(), 40);
    EXPECT_EQ(s.planner->grid().rows(), 40);
    for (int i = 0; i <= 40; ++i) EXPECT_NEAR(s.planner->grid().edge(0, i), degToRad(10.0 + 0.1 * i), 1e-15);
    EXPECT_EQ(s.cspaceProblems(), "");
    Status st;
    EXPECT_EQ(s.planAndAudit(JointVector(degToRad(10.0), degToRad(-2.0)), JointVector(degToRad(14.0), degToRad(2.0)), &st), "");
  }
  sp::Planner<> p;
  EXPECT_EQ(p.configure(config(0.35, 0.25, -120, 120, -120, 120, 1.0 / 3.0, 1.0 / 3.0)), Status::kOk);
  EXPECT_EQ(p.grid().cols(), 720);
  EXPECT_EQ(p.configure(config(0.35, 0.25, -120, 120, -120, 120, 0.7, 0.7)), Status::kInvalidGrid);
  EXPECT_EQ(p.configure(config(0.35, 0.25, -120, 120, -120, 120, 0.1, 0.1)), Status::kOk);  // 2400 x 2400
  EXPECT_EQ(p.grid().cellCount(), 5760000u);
}

TEST(EdgeCases, StartEqualToGoal) {
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -120, 120, -120, 120, 6, 6, mode);
    s.circles = {{0.35, 0.40, 0.08}};
    ASSERT_EQ(s.build(), Status::kOk);
    for (const JointVector& q : {JointVector(degToRad(-117.0), degToRad(-117.0)),   // a cell centre
                                 JointVector(degToRad(-100.3), degToRad(33.3)),     // inside a cell
                                 JointVector(degToRad(-114.0), degToRad(-114.0))}) {  // a corner
      sp::PathResult<> r;
      Status st;
      EXPECT_EQ(s.planAndAudit(q, q, &st, &r), "");
      ASSERT_EQ(st, Status::kOk);
      EXPECT_EQ(r.cost, 0.0);
      EXPECT_EQ(r.cell_ids.size(), 1u);
      EXPECT_EQ(r.expanded, 1u);
    }
  }
}

TEST(EdgeCases, StartOnACellBoundaryNextToABlockedCell) {
  // Find an edge between a blocked and a free cell along q1 and start exactly on it, at a
  // configuration that is itself free: the planner must take the free neighbour.
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -120, 120, -120, 120, 6, 6, mode);
    s.circles = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
    ASSERT_EQ(s.build(), Status::kOk);
    const sp::GridGeometry& g = s.planner->grid();
    int tried = 0;
    for (int col = 1; col < g.cols() && tried < 20; ++col) {
      for (int row = 0; row < g.rows() && tried < 20; ++row) {
        const bool left = s.planner->cspace().blocked(sp::Cell{col - 1, row});
        const bool right = s.planner->cspace().blocked(sp::Cell{col, row});
        if (left == right) continue;
        const JointVector q(g.edge(0, col), g.centre(1, row));
        if (s.margin(q) <= 1e-6) continue;
        ++tried;
        sp::PathResult<> r;
        Status st;
        EXPECT_EQ(s.planAndAudit(q, JointVector(degToRad(-117.0), degToRad(-117.0)), &st, &r), "");
        EXPECT_NE(st, Status::kStartInCollision);
        if (mode == sp::CellMode::kConservative) {
          EXPECT_NE(st, Status::kStartCellBlocked) << "col " << col << " row " << row;
        }
        if (st == Status::kOk) {
          sp::Cell first;
          ASSERT_TRUE(g.cellOfId(r.cell_ids[0], &first));
          EXPECT_FALSE(s.planner->cspace().blocked(first));
          EXPECT_EQ(first.col, left ? col : col - 1);
        }
      }
    }
    EXPECT_GT(tried, 0);
  }
}

TEST(EdgeCases, JointLimitExactlyAtABlockedBand) {
  // The upper arm collides with the circle (0, 0.2, r 0.1) for q1 in (60, 120) deg exactly
  // (asin(0.1 / 0.2) = 30 deg). With q1 limited to [-60, 60] the last column touches the band
  // only at its closed edge, where the arm touches (margin 0).
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -60, 60, -120, 120, 6, 6, mode);
    s.circles = {{0.0, 0.2, 0.1}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_EQ(s.cspaceProblems(), "") << sp::toString(mode);
    const JointVector at_limit(degToRad(60.0), degToRad(-90.0));
    EXPECT_NEAR(s.margin(at_limit), 0.0, 1e-15);
    Status st;
    EXPECT_EQ(s.planAndAudit(at_limit, JointVector(degToRad(-57.0), degToRad(-57.0)), &st), "");
    if (st == Status::kStartInCollision) {
      EXPECT_LT(s.margin(at_limit), kRefTol);
    }
    // Band strictly inside the limits on one side: q1 in [60, 120] is entirely blocked.
    EdgeCase t;
    t.cfg = config(0.35, 0.25, 60, 120, -120, 120, 6, 6, mode);
    t.circles = s.circles;
    ASSERT_EQ(t.build(), Status::kOk);
    EXPECT_EQ(t.cspaceProblems(), "") << sp::toString(mode);
    EXPECT_EQ(t.planner->cspace().blockedCount(), t.planner->grid().cellCount());
  }
}

TEST(EdgeCases, FullRevolutionLimitsAtPlusMinus180) {
  for (sp::CellMode mode : kModes) {
    EdgeCase s;
    s.cfg = config(0.35, 0.25, -180, 180, -180, 180, 7.5, 7.5, mode);
    s.circles = {{-0.3, 0.01, 0.05}, {0.1, 0.5, 0.05}};
    ASSERT_EQ(s.build(), Status::kOk);
    EXPECT_EQ(s.cspaceProblems(), "") << sp::toString(mode);
    Status st;
    const sp::Robot& r = s.cfg.robot;
    EXPECT_EQ(s.planAndAudit(JointVector(r.limits[0].lower, r.limits[1].lower),
                             JointVector(r.limits[0].upper, r.limits[1].upper), &st),
              "");
  }
}

// ------------------------------------------------------------------------------------------
// Item 6: input limits and the expansion budget.

TEST(InputLimits, GridBeyondKMaxGridCellsIsInvalidGridWithoutAllocating) {
  sp::GridSpec spec;
  spec.range = {sp::JointRange{0.0, sp::kTwoPi}, sp::JointRange{0.0, sp::kTwoPi}};
  sp::GridGeometry g;
  spec.step = {sp::kTwoPi / 6000, sp::kTwoPi / 6000};  // exactly kMaxGridCells
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), Status::kOk);
  EXPECT_EQ(g.cellCount(), sp::kMaxGridCells);
  spec.step = {sp::kTwoPi / 6000, sp::kTwoPi / 6001};  // one row more
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), Status::kInvalidGrid);
  spec.step = {1e-12, 1e-12};  // 6e12 cells per joint: no overflow, a clean refusal
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), Status::kInvalidGrid);
  spec.step = {std::numeric_limits<double>::denorm_min(), 1.0};
  EXPECT_EQ(sp::GridGeometry::make(spec, &g), Status::kInvalidGrid);
  sp::Planner<> p;
  EXPECT_EQ(p.configure(config(0.35, 0.25, -180, 180, -180, 180, 0.05, 0.05)), Status::kInvalidGrid);  // 51.8 M
  EXPECT_FALSE(p.configured());
}

TEST(InputLimits, FixedCapacityPlannerRefusesLargerGridsAndMoreObstacles) {
  auto p = std::make_unique<sp::Planner<400, 3>>();
  EXPECT_EQ(p->configure(config(0.35, 0.25, -120, 120, -120, 120, 12, 12)), Status::kOk);  // 20 x 20
  EXPECT_EQ(p->configure(config(0.35, 0.25, -120, 120, -120, 120, 6, 6)), Status::kCapacityExceeded);
  ASSERT_EQ(p->configure(config(0.35, 0.25, -120, 120, -120, 120, 12, 12)), Status::kOk);
  const sp::CircleObstacle c{0.3, 0.3, 0.02};
  for (int i = 0; i < 3; ++i) EXPECT_EQ(p->obstacleMap().add(c), Status::kOk);
  EXPECT_EQ(p->obstacleMap().add(c), Status::kCapacityExceeded);
  const sp::CircleObstacle four[4] = {c, c, c, c};
  std::size_t bad = 99;
  EXPECT_EQ(p->setObstacles(four, 4, &bad), Status::kCapacityExceeded);
  EXPECT_EQ(bad, 3u);
  EXPECT_EQ(p->cspace().obstacleCount(), 0u);
}

TEST(InputLimits, DynamicMapRefusesObstaclesBeyondKMaxObstacles) {
  // Far-away circles (empty footprints): only the bookkeeping is exercised.
  sp::Planner<> p;
  ASSERT_EQ(p.configure(config(0.35, 0.25, -120, 120, -120, 120, 12, 12)), Status::kOk);
  std::vector<sp::CircleObstacle> cs(sp::kMaxObstacles + 1, sp::CircleObstacle{100.0, 100.0, 0.01});
  std::size_t bad = 0;
  EXPECT_EQ(p.setObstacles(cs.data(), cs.size(), &bad), Status::kCapacityExceeded);
  EXPECT_EQ(bad, sp::kMaxObstacles);
}

TEST(InputLimits, ExpansionBudgetEndsTheSearch) {
  // Plain A* expands every cell it reaches: the straight diagonal of the empty 120 x 120 grid
  // takes exactly 120 expansions.
  for (sp::CellMode mode : kModes) {
    sp::PlannerConfig cfg = config(0.35, 0.25, -120, 120, -120, 120, 2, 2, mode);
    cfg.search.algorithm = sp::SearchAlgorithm::kAStar;
    const JointVector a(degToRad(-119.0), degToRad(-119.0)), b(degToRad(119.0), degToRad(119.0));
    for (std::size_t budget : {std::size_t{1}, std::size_t{7}, std::size_t{119}}) {
      cfg.search.max_expansions = budget;
      sp::Planner<> p;
      ASSERT_EQ(p.configure(cfg), Status::kOk);
      sp::PathResult<> r;
      EXPECT_EQ(p.plan(a, b, &r), Status::kBudgetExhausted);
      EXPECT_EQ(r.expanded, budget);
      EXPECT_TRUE(r.waypoints.empty());
      // The budget counts expansions: start == goal needs one and succeeds within any budget.
      EXPECT_EQ(p.plan(a, a, &r), Status::kOk);
    }
    cfg.search.max_expansions = 120;
    sp::Planner<> p;
    ASSERT_EQ(p.configure(cfg), Status::kOk);
    sp::PathResult<> r;
    EXPECT_EQ(p.plan(a, b, &r), Status::kOk);
    EXPECT_EQ(r.expanded, 120u);
  }
  // Jump point search expands jump points: the start, then the goal at the end of its diagonal.
  sp::PlannerConfig cfg = config(0.35, 0.25, -120, 120, -120, 120, 2, 2);
  cfg.search.algorithm = sp::SearchAlgorithm::kJumpPoint;
  const JointVector a(degToRad(-119.0), degToRad(-119.0)), b(degToRad(119.0), degToRad(119.0));
  for (std::size_t budget : {std::size_t{1}, std::size_t{2}}) {
    cfg.search.max_expansions = budget;
    sp::Planner<> p;
    ASSERT_EQ(p.configure(cfg), Status::kOk);
    sp::PathResult<> r;
    EXPECT_EQ(p.plan(a, b, &r), budget == 1 ? Status::kBudgetExhausted : Status::kOk);
    EXPECT_EQ(r.expanded, budget);
    if (budget == 2) {
      EXPECT_EQ(r.cell_ids.size(), 120u);  // the cells between are filled in
    }
  }
}

TEST(InputLimits, ExpansionBudgetEndsAnUnsolvableSearchEarly) {
  // A wall with no gap: without a budget A* floods the start's component.
  sp::PlannerConfig cfg = config(0.35, 0.25, -120, 120, -120, 120, 2, 2);
  cfg.search.algorithm = sp::SearchAlgorithm::kAStar;
  sp::Planner<> p;
  ASSERT_EQ(p.configure(cfg), Status::kOk);
  const sp::CircleObstacle wall{0.0, 0.35, 0.05};  // blocks a band of q1 for the upper arm
  ASSERT_EQ(p.setObstacles(&wall, 1), Status::kOk);
  const JointVector a(degToRad(-119.0), 0.0), b(degToRad(119.0), 0.0);
  sp::PathResult<> r;
  ASSERT_EQ(p.plan(a, b, &r), Status::kNoPath);
  const std::size_t full = r.expanded;
  EXPECT_EQ(r.reachable_cells, full);  // A* closes the whole component
  cfg.search.max_expansions = full / 3;
  ASSERT_EQ(p.configure(cfg), Status::kOk);
  ASSERT_EQ(p.setObstacles(&wall, 1), Status::kOk);
  EXPECT_EQ(p.plan(a, b, &r), Status::kBudgetExhausted);
  EXPECT_EQ(r.expanded, full / 3);
  // Jump point search proves the same no_path from the start alone (its jumps all end at the
  // wall) and counts the same component by a flood fill.
  cfg.search.algorithm = sp::SearchAlgorithm::kJumpPoint;
  cfg.search.max_expansions = 0;
  ASSERT_EQ(p.configure(cfg), Status::kOk);
  ASSERT_EQ(p.setObstacles(&wall, 1), Status::kOk);
  ASSERT_EQ(p.plan(a, b, &r), Status::kNoPath);
  EXPECT_EQ(r.expanded, 1u);
  EXPECT_EQ(r.reachable_cells, full);
}

// ------------------------------------------------------------------------------------------
// Regressions found by fuzzing and the property tests (doc/reliability.md). These fail until
// the core / reader is fixed.

TEST(Regression, TinyMaxVelocityGivesFiniteCostOrIsRejected) {
  // fuzz_planner, test/fuzz/regressions/fuzz_planner/infinite_cost_tiny_max_velocity.bin:
  // kMotionTime with max_velocity = denorm_min passes configure(); each move then costs
  // step / v = inf and plan() returns kOk with cost = inf (A* compares inf == inf, so the
  // result is not optimal either).
  sp::PlannerConfig cfg = config(0.35, 0.25, -120, 120, -120, 120, 6, 6);
  cfg.cost = sp::CostModel::kMotionTime;
  cfg.max_velocity = {std::numeric_limits<double>::denorm_min(), 1.0};
  sp::Planner<> p;
  const Status s = p.configure(cfg);
  if (s == Status::kOk) {
    sp::PathResult<> r;
    ASSERT_EQ(p.plan(JointVector(-1.0, -1.0), JointVector(1.0, 1.0), &r), Status::kOk);
    EXPECT_TRUE(std::isfinite(r.cost)) << "cost " << r.cost;
  } else {
    EXPECT_EQ(s, Status::kInvalidArgument);
  }
}

#if SCARA_PROPERTY_HAS_TRAJECTORY
TEST(Regression, TrajectoryStaysWithinJointLimitsAlongALimit) {
  // Property test (seed 20261213, cases 14, 28, 40, ...): a path running along a joint limit is
  // evaluated as (1 - lambda) a + lambda b, which rounds above the limit by up to 4.4e-16 rad.
  sp::Robot robot;
  const double u = robot.limits[1].upper;
  sp::Buffer<JointVector, 0> pts;
  ASSERT_TRUE(pts.pushBack(JointVector(-1.0, u)));
  ASSERT_TRUE(pts.pushBack(JointVector(1.0, u)));
  sp::BlendedPath<> bp;
  sp::Trajectory<> tr;
  ASSERT_EQ(sp::linearPath(pts, &bp), Status::kOk);
  ASSERT_EQ(sp::timeParameterize(bp, sp::JointLimits{}, sp::TimingOptions{}, &tr), Status::kOk);
  int outside = 0;
  double worst = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const JointVector q = tr.evaluate(tr.duration() * k / 1000).q;
    if (!robot.withinLimits(q)) {
      ++outside;
      worst = std::max(worst, q.y() - u);
    }
  }
  EXPECT_EQ(outside, 0) << "samples above q2 <= " << u << " by up to " << worst << " rad";
}

TEST(Regression, TrajectoryAccelerationWithinLimitsAtEveryKnot) {
  // Property test, seed 20261213 case 219: at the line -> arc junction the timing has a
  // 2e-16 rad step that keeps the line's sddot (16 rad/s^2) on the arc; evaluate() at that
  // knot gives joint-1 acceleration -24.84 rad/s^2 against a limit of 23.55 (+5.5 %).
  EdgeCase s;
  s.cfg.robot.link_length = {0.6409157832097937, 0.6409157832097937};
  s.cfg.robot.link_radius = {0.0, 0.0};
  s.cfg.robot.limits = {sp::JointRange{degToRad(-180.0), degToRad(180.0)}, sp::JointRange{degToRad(-177.0), degToRad(177.0)}};
  s.cfg.step = {degToRad(3.0000000000000004), degToRad(1.5000000000000002)};
  s.circles = {{-0.65797817759314625, 0.39486641652809795, 0.093665312794887115},
               {-0.36217255403452986, -1.3766002587736075, 0.045759803694872619},
               {-0.41179044530743381, -0.96346642105017244, 0.20741886550218167},
               {0.8234806963039466, 1.0880053941299292, 0.073222203130321059},
               {0.867849216719355, 1.0398096408891897, 0.080019652964166965},
               {-8.0887232858481415, -2.7295975151964993, 0.59049496468859208},
               {0.41713846545129973, -0.66857734289423887, 0.040287378385725263},
               {0.042307268790374802, 0.73732622631476985, 0.055980785991657393},
               {0.12045463623113731, 0.74620300007100149, 0.024083715544782971},
               {0.13961739431214246, 0.76541936509087893, 0.024891257031453725}};
  ASSERT_EQ(s.build(), Status::kOk);
  sp::PathResult<> r;
  ASSERT_EQ(s.planner->plan(JointVector(1.7802358370342155, 0.91629785729702329),
                            JointVector(-0.94051640975595774, 3.0892327760299634), &r),
            Status::kOk);
  const auto checker = sp::makeCollisionChecker(s.planner->cspace());
  sp::Buffer<JointVector, 0> shortened;
  ASSERT_EQ(sp::shortenPath(checker, r.waypoints, sp::ShortcutOptions{}, &shortened), Status::kOk);
  sp::BlendedPath<> bp;
  ASSERT_EQ(sp::blendPath(checker, shortened, sp::BlendOptions{}, &bp), Status::kOk);
  sp::JointLimits lim;
  lim.max_velocity = {7.433771999839764, 3.3565336026601638};
  lim.max_acceleration = {23.554040782379239, 42.337197907548195};
  sp::Trajectory<> tr;
  ASSERT_EQ(sp::timeParameterize(bp, lim, sp::TimingOptions{}, &tr), Status::kOk);
  for (std::size_t i = 0; i < tr.knots().size(); ++i) {
    const sp::TrajectoryState st = tr.evaluate(tr.knots()[i].t);
    for (int j = 0; j < 2; ++j)
      EXPECT_LE(std::fabs(st.qdd[j]), lim.max_acceleration[j] * (1.0 + 1e-9))
          << "knot " << i << " t=" << tr.knots()[i].t << " joint " << j + 1;
  }
}
#endif

#ifndef SCARA_EDGE_NO_TOOLS
TEST(Regression, ReaderRejectsJointRangesTheCoreRejects) {
  // fuzz_scenario_reader, test/fuzz/regressions/fuzz_scenario_reader/
  // reader_accepts_range_core_rejects.yaml: the reader allows a range up to 360 + 1e-9 deg,
  // validate(Robot) only up to 2*pi*(1 + 1e-12) rad (= 360 + 3.6e-10 deg), so this file parses
  // and then fails in the core with an unlocated kInvalidRobot.
  const std::string yaml =
      "robot:\n  link_lengths: [0.35, 0.25]\n  joint_limits_deg: [[0, 360.0000000005], [-120, 120]]\n"
      "grid:\n  step_deg: [36.0000000000005, 6]\nobstacles: []\nstart_deg: [1, 1]\ngoal_deg: [2, 2]\n";
  sp::Scenario s;
  std::string err;
  if (sp::parseScenario(yaml, "range.yaml", &s, &err)) {
    EXPECT_EQ(sp::validate(s.robot), Status::kOk) << "the reader accepted a robot the core rejects";
  } else {
    EXPECT_NE(err.find("joint_limits_deg"), std::string::npos) << err;
  }
}

TEST(InputLimits, ReaderRejectsMoreThanKMaxObstacles) {
  // Parses kMaxObstacles + 1 obstacles.
  std::string yaml = "robot:\n  link_lengths: [0.35, 0.25]\n  joint_limits_deg: [[-120, 120], [-120, 120]]\n"
                     "grid:\n  step_deg: 6\nstart_deg: [0, 0]\ngoal_deg: [1, 1]\nobstacles:\n";
  for (std::size_t i = 0; i <= sp::kMaxObstacles; ++i) yaml += "  - {x: 9, y: 9, radius: 0.1}\n";
  sp::Scenario s;
  std::string err;
  EXPECT_FALSE(sp::parseScenario(yaml, "many.yaml", &s, &err));
  EXPECT_NE(err.find("'obstacles'"), std::string::npos) << err;
}
#endif

}  // namespace
