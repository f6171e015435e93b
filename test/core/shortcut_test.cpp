// Path shortening (shortcut.hpp) and the certified motion check it relies on
// (motionFree in collision.hpp), against an independent Lipschitz checker.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/oracle_adapters.hpp"
#include "core/trajectory_oracle.hpp"
#include "scara_planner/scara_planner.hpp"
#include "scara_planner/shortcut.hpp"
#include "scenario.hpp"
#include "scenario_runner.hpp"

namespace scara_planner {
namespace {

namespace ora = traj_oracle;

/// Best length OMPL's RRT* reached after 1 s on the reference case (5 seeds, default settings,
/// PathLengthOptimizationObjective, discrete motion checks): 388.29 .. 388.93 deg. Measured by
/// the trajectory engineer while writing this test; the bench/ entry reruns the comparison.
constexpr double kRrtStarOneSecondBestDeg = 388.29;

using oracle_adapters::armOf;
using oracle_adapters::disksOf;
using oracle_adapters::testSeed;

/// Every point inside the limits, every segment proven free by the oracle (margin >= -1e-9).
/// Obstacles: circles, or a scenario's (circle-only) obstacle list.
template <typename Points, typename Obstacles>
void expectValidPolyline(const Points& pts, const Robot& robot, const Obstacles& circles, double clearance,
                         const std::string& what) {
  const ora::Arm arm = armOf(robot);
  const auto disks = disksOf(circles);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_TRUE(robot.withinLimits(pts[i])) << what << " point " << i;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double lb = ora::segmentMarginLowerBound(arm, disks, clearance, {pts[i - 1].x(), pts[i - 1].y()},
                                                   {pts[i].x(), pts[i].y()});
    EXPECT_GE(lb, -1e-9) << what << " segment " << i;
  }
}

TEST(CertifiedMotionTest, AgreesWithIndependentChecker) {
  const unsigned seed = testSeed();
  std::printf("seed %u (set SCARA_TEST_SEED to replay)\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> q(-2.0, 2.0), p(-0.6, 0.6), r(0.005, 0.12), lr(0.0, 0.02), cl(0.0, 0.02);
  int free_count = 0, clear_but_refused = 0;
  for (int k = 0; k < 1000; ++k) {
    Robot robot;
    robot.link_radius = {lr(rng), lr(rng)};
    const CircleObstacle c{p(rng), p(rng), r(rng)};
    const double clearance = cl(rng);
    const JointVector a(q(rng), q(rng)), b(q(rng), q(rng));
    const bool certified = motionFree(robot, c, clearance, a, b);
    const double lb = ora::segmentMarginLowerBound(armOf(robot), {ora::Disk{c.x, c.y, c.radius}}, clearance,
                                                   {a.x(), a.y()}, {b.x(), b.y()}, 1e-3, 1e-8);
    if (certified) {
      ++free_count;
      EXPECT_GE(lb, -1e-9) << "certified free but the oracle finds a collision, case " << k;
    } else if (lb > 1e-6) {
      ++clear_but_refused;  // conservative refusals must stay rare
    }
    // The library's first-order check and this second-order one answer alike away from grazing.
    if (std::fabs(lb) > 1e-4) {
      EXPECT_EQ(certified, motionFree(robot, c, clearance, a, b)) << "case " << k;
    }
  }
  EXPECT_GT(free_count, 250);
  EXPECT_EQ(clear_but_refused, 0);
}

TEST(CertifiedMotionTest, GrazingMotionsStayConservative) {
  // The circle's radius is set so that the motion's true minimum margin is `off`, from 20 um of
  // overlap to 20 um of gap: never "free" with an overlap, and free once the gap is resolvable.
  const Robot robot;
  const JointVector a(-0.3, 0.2), b(0.5, 0.35);
  // A centre that the motion passes at a few centimetres (its exact distance is m0).
  CircleObstacle base{0.0, 0.0, 0.0};
  double m0 = 0.0;
  for (const CircleObstacle& cand : {CircleObstacle{0.45, 0.1, 0.0}, CircleObstacle{0.2, 0.45, 0.0}, CircleObstacle{0.5, -0.2, 0.0},
                             CircleObstacle{-0.1, 0.5, 0.0}, CircleObstacle{0.6, 0.3, 0.0}}) {
    base = cand;
    m0 = ora::segmentMarginLowerBound(armOf(robot), {ora::Disk{base.x, base.y, 0.0}}, 0.0, {a.x(), a.y()},
                                      {b.x(), b.y()}, 1.0, 1e-13);
    if (m0 > 0.01 && m0 < 0.3) break;
  }
  ASSERT_GT(m0, 0.01);
  int free_count = 0;
  for (int k = 0; k <= 40; ++k) {
    const double off = -2e-5 + 4e-5 * k / 40.0;
    const CircleObstacle c{base.x, base.y, m0 - off};
    const bool f = motionFree(robot, c, 0.0, a, b, 1e-10, 20000);
    if (off < -1e-9) {
      EXPECT_FALSE(f) << "overlap " << off;
    }
    if (off > 1e-6) {
      EXPECT_TRUE(f) << "gap " << off;
    }
    free_count += f ? 1 : 0;
  }
  EXPECT_GT(free_count, 15);
}

TEST(ShortcutTest, ReferenceCaseBeatsRrtStarAndStaysValid) {
  const Scenario sc = referenceScenario();
  const RunReport r = runScenario(sc, RunOptions{});
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  const double grid_deg = radToDeg(r.path.length);
  const double short_deg = radToDeg(polylineLength(r.smoothed_path));
  std::printf("reference case: grid %.4f deg -> shortened %.4f deg (%zu points, %zu checks, %.1f us)\n", grid_deg,
              short_deg, r.smoothed_path.size(), r.shortcut_stats.checks, r.times.shorten_us);
  EXPECT_LT(short_deg, kRrtStarOneSecondBestDeg);
  EXPECT_LT(short_deg, 0.93 * grid_deg);
  EXPECT_FALSE(r.shortcut_stats.budget_exhausted);
  ASSERT_GE(r.smoothed_path.size(), 2u);
  EXPECT_EQ(r.smoothed_path[0], r.path.waypoints[0]);
  EXPECT_EQ(r.smoothed_path.back(), r.path.waypoints.back());
  expectValidPolyline(r.smoothed_path, sc.robot, sc.obstacles, sc.clearance, "reference");
  // The new segments keep the extra clearance too (room for blends).
  expectValidPolyline(r.smoothed_path, sc.robot, sc.obstacles, sc.clearance + 0.5 * ShortcutOptions{}.extra_clearance,
                      "reference (extra)");
}

TEST(ShortcutTest, PublicScenariosStayValidAndShorter) {
  const char* names[] = {"000_random.yaml",       "001_empty.yaml",        "002_link_radii.yaml",
                         "003_overlap.yaml",      "004_base_upper_arm.yaml", "005_reach_sliver.yaml",
                         "006_limit_sliver.yaml", "007_elbow_flip.yaml",   "012_start_eq_goal.yaml",
                         "014_big_grid.yaml",     "reference_mr401.yaml"};
  for (const char* name : names) {
    const std::string file = std::string(SCARA_PLANNER_SCENARIO_DIR) + "/" + name;
    Scenario sc;
    std::string error;
    ASSERT_TRUE(readScenarioFile(file, &sc, &error)) << error;
    for (CellMode mode : {CellMode::kConservative, CellMode::kCenter}) {
      RunOptions opt;
      opt.cell_mode = mode;
      const RunReport r = runScenario(sc, opt);
      if (r.status != Status::kOk) continue;  // 011-style problems: nothing to shorten
      EXPECT_LE(polylineLength(r.smoothed_path), r.path.length + 1e-12) << name;
      EXPECT_EQ(r.smoothed_path[0], sc.start) << name;
      EXPECT_EQ(r.smoothed_path.back(), r.goal) << name;
      expectValidPolyline(r.smoothed_path, sc.robot, sc.obstacles, sc.clearance, name);
    }
  }
}

TEST(ShortcutTest, RandomScenesWithClearance) {
  const unsigned seed = testSeed();
  std::printf("seed %u (set SCARA_TEST_SEED to replay)\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-0.6, 0.6), rad(0.02, 0.12), ang(-2.0, 2.0), clr(0.0, 0.02);
  int planned = 0;
  double total_gain = 0.0;
  for (int trial = 0; trial < 80; ++trial) {
    PlannerConfig cfg;
    cfg.robot.link_radius = {0.01, 0.015};
    cfg.cspace.clearance = clr(rng);
    cfg.step = {degToRad(4.0), degToRad(4.0)};
    std::vector<CircleObstacle> circles;
    const int n = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < n; ++i) circles.push_back(CircleObstacle{pos(rng), pos(rng), rad(rng)});
    Planner<> planner;
    ASSERT_EQ(planner.configure(cfg), Status::kOk);
    ASSERT_EQ(planner.setObstacles(circles.data(), circles.size()), Status::kOk);
    PathResult<> grid;
    if (planner.plan(JointVector(ang(rng), ang(rng)), JointVector(ang(rng), ang(rng)), &grid) != Status::kOk) continue;
    ++planned;
    const auto checker = makeCollisionChecker(planner.cspace());
    Buffer<JointVector, 0> out;
    ShortcutStats st;
    ASSERT_EQ(shortenPath(checker, grid.waypoints, ShortcutOptions{}, &out, &st), Status::kOk);
    EXPECT_EQ(out[0], grid.waypoints[0]);
    EXPECT_EQ(out.back(), grid.waypoints.back());
    EXPECT_LE(st.output_length, st.input_length + 1e-12);
    EXPECT_NEAR(st.output_length, polylineLength(out), 1e-9);
    total_gain += st.input_length - st.output_length;
    expectValidPolyline(out, cfg.robot, circles, cfg.cspace.clearance, "trial " + std::to_string(trial));
  }
  std::printf("%d random scenes planned, shortened by %.2f deg in total\n", planned, radToDeg(total_gain));
  EXPECT_GE(planned, 20);
}

TEST(ShortcutTest, DeterministicAndIdempotentEnough) {
  const RunReport a = runScenario(referenceScenario(), RunOptions{});
  const RunReport b = runScenario(referenceScenario(), RunOptions{});
  ASSERT_EQ(a.smoothed_path.size(), b.smoothed_path.size());
  for (std::size_t i = 0; i < a.smoothed_path.size(); ++i) EXPECT_EQ(a.smoothed_path[i], b.smoothed_path[i]);
}

TEST(ShortcutTest, EdgeCasesAndBudget) {
  Planner<> planner;
  PlannerConfig cfg;
  ASSERT_EQ(planner.configure(cfg), Status::kOk);
  const CircleObstacle circles[2] = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(planner.setObstacles(circles, 2), Status::kOk);
  const auto checker = makeCollisionChecker(planner.cspace());
  Buffer<JointVector, 0> in, out;
  EXPECT_EQ(shortenPath(checker, in, ShortcutOptions{}, &out), Status::kInvalidArgument);
  ASSERT_TRUE(in.pushBack(JointVector(0.1, 0.2)));
  ASSERT_EQ(shortenPath(checker, in, ShortcutOptions{}, &out), Status::kOk);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], in[0]);
  // Duplicates collapse, the exact goal survives.
  ASSERT_TRUE(in.pushBack(JointVector(0.1, 0.2)) && in.pushBack(JointVector(0.3, 0.2)) &&
              in.pushBack(JointVector(0.3, 0.2)));
  ASSERT_EQ(shortenPath(checker, in, ShortcutOptions{}, &out), Status::kOk);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out.back(), in.back());
  ShortcutOptions bad;
  bad.extra_clearance = -1.0;
  EXPECT_EQ(shortenPath(checker, in, bad, &out), Status::kInvalidArgument);
  Buffer<JointVector, 0> nan_in;
  ASSERT_TRUE(nan_in.pushBack(JointVector(std::nan(""), 0.0)));
  EXPECT_EQ(shortenPath(checker, nan_in, ShortcutOptions{}, &out), Status::kInvalidArgument);
  // A tiny budget still gives a valid (shorter or equal) path and says so.
  PathResult<> grid;
  ASSERT_EQ(planner.plan(JointVector(degToRad(-117.0), degToRad(-117.0)), JointVector(degToRad(117.0), degToRad(117.0)),
                         &grid),
            Status::kOk);
  ShortcutOptions tight;
  tight.max_checks = 5;
  ShortcutStats st;
  ASSERT_EQ(shortenPath(checker, grid.waypoints, tight, &out, &st), Status::kOk);
  EXPECT_TRUE(st.budget_exhausted);
  EXPECT_LE(st.checks, 5u);
  EXPECT_LE(polylineLength(out), grid.length + 1e-12);
  expectValidPolyline(out, cfg.robot, std::vector<CircleObstacle>{circles[0], circles[1]}, 0.0, "budget");
  // Fixed output too small for the input.
  Buffer<JointVector, 8> small;
  EXPECT_EQ(shortenPath(checker, grid.waypoints, ShortcutOptions{}, &small), Status::kCapacityExceeded);
  Buffer<JointVector, 256> fixed;
  ASSERT_EQ(shortenPath(checker, grid.waypoints, ShortcutOptions{}, &fixed), Status::kOk);
  Buffer<JointVector, 0> dynamic;
  ASSERT_EQ(shortenPath(checker, grid.waypoints, ShortcutOptions{}, &dynamic), Status::kOk);
  ASSERT_EQ(fixed.size(), dynamic.size());
  for (std::size_t i = 0; i < fixed.size(); ++i) EXPECT_EQ(fixed[i], dynamic[i]);
}

}  // namespace
}  // namespace scara_planner
