// Cartesian goals, elbow choice, the motion-time cost model, and the whole scara_plan run
// (scenario -> grid path -> shortened -> blended -> timed -> sampled) checked end to end
// against independent references.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/oracle_adapters.hpp"
#include "core/trajectory_oracle.hpp"
#include "plan_report.hpp"
#include "scara_planner/scara_planner.hpp"
#include "scenario.hpp"
#include "scenario_runner.hpp"

namespace scara_planner {
namespace {

namespace ora = traj_oracle;

using oracle_adapters::armOf;
using oracle_adapters::disksOf;
using oracle_adapters::testSeed;

Scenario parse(const std::string& yaml) {
  Scenario s;
  std::string error;
  EXPECT_TRUE(parseScenario(yaml, "test", &s, &error)) << error;
  return s;
}

const char* kReferenceYaml = R"(
robot:
  link_lengths: [0.35, 0.25]
  joint_limits_deg: [[-120, 120], [-120, 120]]
grid:
  step_deg: 6.0
obstacles:
  - {x: 0.35, y: 0.40, radius: 0.08}
  - {x: 0.20, y: -0.42, radius: 0.06}
start_deg: [-117, -117]
)";

/// Everything the issue's "done when" asks of a successful run, checked independently.
void expectValidRun(const RunReport& r, const std::string& what) {
  ASSERT_EQ(r.status, Status::kOk) << what << ": " << r.message;
  const Scenario& sc = r.scenario;
  const ora::Arm arm = armOf(sc.robot);
  const auto disks = disksOf(sc.obstacles);
  // Smoothed path: exact ends, within limits, every segment free with the clearance.
  ASSERT_GE(r.smoothed_path.size(), 1u);
  EXPECT_EQ(r.smoothed_path[0], sc.start) << what;
  EXPECT_EQ(r.smoothed_path.back(), r.goal) << what;
  for (std::size_t i = 0; i < r.smoothed_path.size(); ++i) EXPECT_TRUE(sc.robot.withinLimits(r.smoothed_path[i]));
  for (std::size_t i = 1; i < r.smoothed_path.size(); ++i) {
    const JointVector& a = r.smoothed_path[i - 1];
    const JointVector& b = r.smoothed_path[i];
    EXPECT_GE(ora::segmentMarginLowerBound(arm, disks, sc.clearance, {a.x(), a.y()}, {b.x(), b.y()}), -1e-9)
        << what << " segment " << i;
  }
  // Samples: exact ends at rest, within joint and motion limits.
  ASSERT_GE(r.samples.size(), 1u);
  EXPECT_EQ(r.samples[0].q, sc.start) << what;
  EXPECT_EQ(r.samples.back().q, r.goal) << what;
  EXPECT_EQ(r.samples[0].qd.norm(), 0.0);
  EXPECT_EQ(r.samples.back().qd.norm(), 0.0);
  EXPECT_EQ(r.samples.back().t, r.trajectory.duration());
  for (const TrajectoryState& x : r.samples) {
    EXPECT_TRUE(sc.robot.withinLimits(x.q)) << what << " t " << x.t;
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LE(std::fabs(x.qd[static_cast<Eigen::Index>(i)]), r.limits.max_velocity[i] * (1.0 + 1e-9)) << what;
      EXPECT_LE(std::fabs(x.qdd[static_cast<Eigen::Index>(i)]), r.limits.max_acceleration[i] * (1.0 + 1e-9)) << what;
    }
    EXPECT_GE(ora::margin(arm, disks, sc.clearance, {x.q.x(), x.q.y()}), -1e-9) << what << " t " << x.t;
  }
  // The whole trajectory (between samples too), continuous in time.
  EXPECT_GE(ora::motionMarginLowerBound(arm, disks, sc.clearance, r.trajectory.duration(),
                                        {r.limits.max_velocity[0], r.limits.max_velocity[1]},
                                        [&](double t) {
                                          const JointVector q = r.trajectory.evaluate(t).q;
                                          return ora::Q{q.x(), q.y()};
                                        }),
            -1e-9)
      << what;
  // Reported clearance: at least the requested one, and attained where it says.
  if (!sc.obstacles.empty()) {
    EXPECT_GE(r.clearance.min.value, sc.clearance - 1e-9) << what;
    EXPECT_NEAR(ora::margin(arm, disks, 0.0, {r.clearance.min.q.x(), r.clearance.min.q.y()}), r.clearance.min.value,
                1e-12);
    EXPECT_NEAR((r.trajectory.evaluate(r.clearance_time_s).q - r.clearance.min.q).norm(), 0.0, 1e-6);
  }
  // Elbow flips: q2 = 0 there, and their parity matches the signs of q2 at both ends.
  for (const ElbowFlip& f : r.elbow_flips) EXPECT_NEAR(f.q.y(), 0.0, 1e-12) << what;
  if (sc.start.y() != 0.0 && r.goal.y() != 0.0) {
    EXPECT_EQ(r.elbow_flips.size() % 2 == 1, (sc.start.y() < 0.0) != (r.goal.y() < 0.0)) << what;
  }
}

TEST(CartesianGoalTest, EveryElbowReachesTheTipWithin1e9) {
  const Robot robot;
  // A tip both of whose IK solutions are inside the limits and collision-free.
  const Point2 goal = forwardKinematics(robot, JointVector(degToRad(-30.0), degToRad(60.0))).tip;
  const IkResult ik = inverseKinematics(robot, goal);
  ASSERT_EQ(ik.count, 2);
  ASSERT_TRUE(ik.solutions[0].within_limits && ik.solutions[1].within_limits);
  double durations[2] = {0.0, 0.0};
  for (const char* elbow : {"left", "right", "auto"}) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "goal_xy: [%.17g, %.17g]\nelbow: %s\n", goal.x(), goal.y(), elbow);
    const RunReport r = runScenario(parse(std::string(kReferenceYaml) + buf), RunOptions{});
    expectValidRun(r, elbow);
    if (r.status != Status::kOk) continue;
    const Point2 tip = forwardKinematics(robot, r.samples.back().q).tip;
    EXPECT_LE((tip - goal).norm(), 1e-9) << elbow;
    EXPECT_LE(r.tip_error_m, 1e-9);
    ASSERT_TRUE(r.goal_elbow.has_value());
    const std::string e = elbow;
    if (e == "left") {
      EXPECT_EQ(*r.goal_elbow, Elbow::kLeft);
      EXPECT_LT(r.goal.y(), 0.0);
      durations[0] = r.trajectory.duration();
    } else if (e == "right") {
      EXPECT_EQ(*r.goal_elbow, Elbow::kRight);
      EXPECT_GT(r.goal.y(), 0.0);
      durations[1] = r.trajectory.duration();
    } else {
      ASSERT_EQ(r.goal_candidates.size(), 2u);
      // auto took the faster of the two, and planned both.
      EXPECT_EQ(r.trajectory.duration(), std::min(durations[0], durations[1]));
      for (const GoalCandidate& c : r.goal_candidates) EXPECT_EQ(c.status, Status::kOk);
    }
  }
}

TEST(CartesianGoalTest, UnreachableGoalsArePreciseErrors) {
  for (const char* xy : {"[0.7, 0.0]", "[0.0, -0.61]", "[0.05, 0.0]", "[0.0, 0.0]"}) {
    const RunReport r = runScenario(parse(std::string(kReferenceYaml) + "goal_xy: " + xy + "\n"), RunOptions{});
    EXPECT_EQ(r.status, Status::kGoalUnreachable) << xy;
    EXPECT_NE(r.message.find("annulus"), std::string::npos) << r.message;
    EXPECT_EQ(exitCodeOf(r.status), 1);
  }
  // On the outer boundary: one solution (q2 = 0), reachable.
  const RunReport edge = runScenario(parse(std::string(kReferenceYaml) + "goal_xy: [0.6, 0.0]\n"), RunOptions{});
  EXPECT_EQ(edge.status, Status::kOk) << edge.message;
  EXPECT_EQ(edge.goal_candidates.size(), 1u);
}

TEST(CartesianGoalTest, SolutionsOutsideLimitsOrInCollisionAreRejected) {
  // q2 limited to [0, 120]: the left-handed solution (q2 < 0) is outside the limits.
  const std::string right_only = R"(
robot:
  link_lengths: [0.35, 0.25]
  joint_limits_deg: [[-120, 120], [0, 120]]
grid:
  step_deg: 6.0
obstacles: []
start_deg: [0, 60]
goal_xy: [0.3, 0.3]
)";
  const RunReport left = runScenario(parse(right_only + "elbow: left\n"), RunOptions{});
  EXPECT_EQ(left.status, Status::kGoalNoValidSolution);
  EXPECT_NE(left.message.find("outside the joint limits"), std::string::npos) << left.message;
  EXPECT_NE(left.message.find("elbow: auto"), std::string::npos) << left.message;
  const RunReport autoe = runScenario(parse(right_only + "elbow: auto\n"), RunOptions{});
  expectValidRun(autoe, "auto with one valid elbow");
  EXPECT_EQ(*autoe.goal_elbow, Elbow::kRight);
  // The tip inside an obstacle: both solutions collide.
  const std::string inside = std::string(kReferenceYaml) + "goal_xy: [0.35, 0.40]\n";
  const RunReport r = runScenario(parse(inside), RunOptions{});
  EXPECT_EQ(r.status, Status::kGoalNoValidSolution);
  EXPECT_NE(r.message.find("collides"), std::string::npos) << r.message;
  ASSERT_EQ(r.goal_candidates.size(), 2u);
  for (const GoalCandidate& c : r.goal_candidates) EXPECT_EQ(c.status, Status::kGoalInCollision);
}

TEST(CartesianGoalTest, JerkLimitsAreHonouredNotIgnored) {
  const RunReport r = runScenario(parse(std::string(kReferenceYaml) + R"(goal_deg: [117, 117]
limits:
  max_velocity_deg_s: [300, 400]
  max_acceleration_deg_s2: [1000, 1500]
  max_jerk_deg_s3: [10000, 10000]
)"),
                                  RunOptions{});
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  ASSERT_TRUE(r.third_axis.has_value());
  const AxisMotion<>& m = r.third_axis->result.motion;
  const double v[2] = {300, 400}, a[2] = {1000, 1500};
  for (int i = 0; i < 2; ++i) EXPECT_DOUBLE_EQ(m.xy.limits().max_jerk[i], degToRad(10000.0));
  for (double t = 0.0; t <= m.duration(); t += 1e-4) {
    const AxisState s = evaluate(m, t);
    for (int i = 0; i < 2; ++i) {
      ASSERT_LE(std::fabs(radToDeg(s.joints.qd[i])), v[i] * (1 + 1e-9));
      ASSERT_LE(std::fabs(radToDeg(s.joints.qdd[i])), a[i] * (1 + 1e-9));
      ASSERT_LE(std::fabs(radToDeg(s.joints.qddd[i])), 10000.0 * (1 + 1e-9));
    }
  }
  EXPECT_EQ(evaluate(m, m.duration()).joints.q, JointVector(degToRad(117.0), degToRad(117.0)));
}

TEST(CartesianGoalTest, LimitsAndClearanceKeysAreHonoured) {
  const RunReport r = runScenario(parse(std::string(kReferenceYaml) + R"(goal_deg: [117, 117]
clearance: 0.01
sample_period_s: 0.002
limits:
  max_velocity_deg_s: [200, 300]
  max_acceleration_deg_s2: [800, 1000]
)"),
                                  RunOptions{});
  expectValidRun(r, "limits + clearance");
  EXPECT_FALSE(r.default_limits);
  EXPECT_NEAR(r.limits.max_velocity[0], degToRad(200.0), 1e-15);
  EXPECT_GE(r.clearance.min.value, 0.01 - 1e-9);
  ASSERT_GE(r.samples.size(), 3u);
  EXPECT_NEAR(r.samples[1].t - r.samples[0].t, 0.002, 1e-15);
  const RunReport d = runScenario(referenceScenario(), RunOptions{});
  expectValidRun(d, "defaults");
  EXPECT_TRUE(d.default_limits);
  EXPECT_LT(d.trajectory.duration(), r.trajectory.duration());  // faster limits, faster motion
}

/// Motion time of a cell path: sum over moves of max(|dq1| / v1, |dq2| / v2).
double motionTime(const PathResult<>& p, const GridGeometry& g, const std::array<double, 2>& v) {
  double t = 0.0;
  for (std::size_t i = 1; i < p.cell_ids.size(); ++i) {
    Cell a, b;
    EXPECT_TRUE(g.cellOfId(p.cell_ids[i - 1], &a) && g.cellOfId(p.cell_ids[i], &b));
    const JointVector d = g.centre(b) - g.centre(a);
    t += std::max(std::fabs(d.x()) / v[0], std::fabs(d.y()) / v[1]);
  }
  return t;
}

TEST(MotionTimeCostTest, EqualsPlainDijkstraWithTheSameCosts) {
  const unsigned seed = testSeed();
  std::printf("seed %u (set SCARA_TEST_SEED to replay)\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-0.6, 0.6), rad(0.02, 0.12), vel(1.0, 10.0);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    PlannerConfig cfg;
    cfg.step = {degToRad(trial % 2 ? 6.0 : 4.0), degToRad(trial % 3 ? 6.0 : 8.0)};
    cfg.cost = CostModel::kMotionTime;
    cfg.max_velocity = {vel(rng), vel(rng)};
    std::vector<CircleObstacle> circles;
    for (int i = 0; i < 1 + trial % 5; ++i) circles.push_back(CircleObstacle{pos(rng), pos(rng), rad(rng)});
    Planner<> planner;
    ASSERT_EQ(planner.configure(cfg), Status::kOk);
    ASSERT_EQ(planner.setObstacles(circles.data(), circles.size()), Status::kOk);
    const GridGeometry& g = planner.grid();
    const Cell sc{static_cast<int>(rng() % static_cast<unsigned>(g.cols())),
                  static_cast<int>(rng() % static_cast<unsigned>(g.rows()))};
    const Cell gc{static_cast<int>(rng() % static_cast<unsigned>(g.cols())),
                  static_cast<int>(rng() % static_cast<unsigned>(g.rows()))};
    if (planner.cspace().blocked(sc) || planner.cspace().blocked(gc)) continue;
    PathResult<> p;
    const Status s = planner.plan(g.centre(sc), g.centre(gc), &p);
    std::vector<bool> blocked(g.cellCount());
    for (int c = 0; c < g.cols(); ++c)
      for (int r = 0; r < g.rows(); ++r) blocked[g.index(Cell{c, r})] = planner.cspace().blocked(Cell{c, r});
    const double t1 = g.step(0) / cfg.max_velocity[0], t2 = g.step(1) / cfg.max_velocity[1];
    const double ref = ora::dijkstra(g.cols(), g.rows(), blocked, static_cast<int>(g.index(sc)),
                                     static_cast<int>(g.index(gc)), t1, t2, std::max(t1, t2));
    if (!std::isfinite(ref)) {
      EXPECT_EQ(s, Status::kNoPath);
      continue;
    }
    ASSERT_EQ(s, Status::kOk);
    ++compared;
    EXPECT_NEAR(p.cost, ref, 1e-9 * (1.0 + ref)) << "trial " << trial;
    EXPECT_NEAR(motionTime(p, g, cfg.max_velocity), p.cost, 1e-9 * (1.0 + ref));
    // Joint-distance planning on the same map is never faster in motion time.
    PlannerConfig jd = cfg;
    jd.cost = CostModel::kJointDistance;
    Planner<> other;
    ASSERT_EQ(other.configure(jd), Status::kOk);
    ASSERT_EQ(other.setObstacles(circles.data(), circles.size()), Status::kOk);
    PathResult<> q;
    ASSERT_EQ(other.plan(g.centre(sc), g.centre(gc), &q), Status::kOk);
    EXPECT_GE(motionTime(q, g, cfg.max_velocity), p.cost - 1e-9 * (1.0 + ref));
  }
  EXPECT_GE(compared, 20);
}

TEST(MotionTimeCostTest, HeuristicIsTheExactFreeSpaceCost) {
  // Without obstacles A* with a consistent heuristic equal to the exact free-space cost expands
  // only cells on optimal paths; its cost must equal the closed form.
  PlannerConfig cfg;
  cfg.cost = CostModel::kMotionTime;
  cfg.max_velocity = {degToRad(360.0), degToRad(540.0)};
  Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), Status::kOk);
  const GridGeometry& g = planner.grid();
  const double t1 = g.step(0) / cfg.max_velocity[0], t2 = g.step(1) / cfg.max_velocity[1];
  for (int dc = 0; dc < 40; dc += 7)
    for (int dr = 0; dr < 40; dr += 5) {
      PathResult<> p;
      ASSERT_EQ(planner.plan(g.centre(Cell{0, 0}), g.centre(Cell{dc, dr}), &p), Status::kOk);
      const int m = std::min(dc, dr);
      const double expected = m * std::max(t1, t2) + (dc - m) * t1 + (dr - m) * t2;
      EXPECT_NEAR(p.cost, expected, 1e-12);
      EXPECT_LE(p.expanded, static_cast<std::size_t>(std::max(dc, dr) + 1) * 40u);
    }
}

TEST(MotionTimeCostTest, ScenarioKeySelectsTheCostModel) {
  const RunReport r = runScenario(parse(std::string(kReferenceYaml) + "goal_deg: [117, 117]\ncost: motion_time\n"),
                                  RunOptions{});
  expectValidRun(r, "motion_time");
  const RunReport j = runScenario(referenceScenario(), RunOptions{});
  ASSERT_EQ(j.status, Status::kOk);
  EXPECT_LE(r.path.cost, motionTime(j.path, j.grid, r.limits.max_velocity) + 1e-12);
  const nlohmann::json js = toJson(r);
  EXPECT_EQ(js["cost_model"], "motion_time");
  EXPECT_TRUE(js["cost_s"].is_number());
}

TEST(ScenarioRunTest, PublicScenariosEndToEnd) {
  const char* names[] = {"000_random.yaml",       "001_empty.yaml",          "002_link_radii.yaml",
                         "003_overlap.yaml",      "004_base_upper_arm.yaml", "005_reach_sliver.yaml",
                         "006_limit_sliver.yaml", "007_elbow_flip.yaml",     "008_no_path_wall.yaml",
                         "009_no_path_ring.yaml", "010_no_path_random.yaml", "011_center_only.yaml",
                         "012_start_eq_goal.yaml", "013_start_blocked.yaml", "014_big_grid.yaml",
                         "reference_mr401.yaml"};
  int ok = 0;
  for (const char* name : names) {
    Scenario sc;
    std::string error;
    ASSERT_TRUE(readScenarioFile(std::string(SCARA_PLANNER_SCENARIO_DIR) + "/" + name, &sc, &error)) << error;
    const RunReport r = runScenario(sc, RunOptions{});
    if (r.status != Status::kOk) {
      EXPECT_TRUE(r.samples.empty());
      continue;
    }
    ++ok;
    expectValidRun(r, name);
    // Variants the public files do not cover: a clearance, tighter limits, motion-time cost.
    Scenario v = sc;
    v.clearance = 0.004;
    v.cost = CostModel::kMotionTime;
    MotionLimits ml;
    ml.max_velocity = {degToRad(250.0), degToRad(420.0)};
    ml.max_acceleration = {degToRad(900.0), degToRad(3000.0)};
    v.limits = ml;
    v.sample_period_s = 0.001;
    const RunReport rv = runScenario(v, RunOptions{});
    if (rv.status == Status::kOk) expectValidRun(rv, std::string(name) + " (variant)");
  }
  EXPECT_GE(ok, 10);
}

TEST(ScenarioRunTest, RandomCartesianScenes) {
  const unsigned seed = testSeed();
  std::printf("seed %u (set SCARA_TEST_SEED to replay)\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-0.6, 0.6), rad(0.02, 0.08), ang(-2.0, 2.0), clr(0.0, 0.01);
  int ok = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Scenario sc = referenceScenario();
    sc.name = "random " + std::to_string(trial);
    sc.obstacles.clear();
    for (int i = 0; i < 1 + trial % 4; ++i) sc.obstacles.push_back(Shape::makeCircle(pos(rng), pos(rng), rad(rng)));
    sc.clearance = clr(rng);
    sc.start = JointVector(ang(rng), ang(rng));
    const Point2 tip = forwardKinematics(sc.robot, JointVector(ang(rng), ang(rng))).tip;
    sc.goal.reset();
    sc.goal_xy = tip;
    sc.elbow = static_cast<Elbow>(trial % 3);
    const RunReport r = runScenario(sc, RunOptions{});
    if (r.status != Status::kOk) continue;
    ++ok;
    expectValidRun(r, sc.name);
    EXPECT_LE((forwardKinematics(sc.robot, r.samples.back().q).tip - tip).norm(), 1e-9) << sc.name;
  }
  std::printf("%d of 30 random Cartesian scenes planned\n", ok);
  EXPECT_GE(ok, 8);
}

TEST(ScenarioRunTest, JsonCarriesTheTrajectoryFields) {
  const RunReport r = runScenario(referenceScenario(), RunOptions{});
  ASSERT_EQ(r.status, Status::kOk);
  const nlohmann::json j = toJson(r);
  for (const char* key : {"smoothed_path_deg", "smoothed_length_deg", "duration_s", "min_clearance_m", "elbow_flips",
                          "trajectory", "trajectory_knots", "min_clearance_at", "limits"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["smoothed_path_deg"].size(), r.smoothed_path.size());
  for (const char* key : {"t_s", "q_deg", "qd_deg_s", "qdd_deg_s2"})
    EXPECT_EQ(j["trajectory"][key].size(), r.samples.size()) << key;
  EXPECT_EQ(j["trajectory_knots"]["t_s"].size(), r.trajectory.knots().size());
  EXPECT_NEAR(j["duration_s"].get<double>(), r.trajectory.duration(), 1e-15);
  EXPECT_EQ(j["elbow_flips"].size(), r.elbow_flips.size());
  EXPECT_EQ(j["limits"]["source"], "default");
  const nlohmann::json& last = j["trajectory"]["q_deg"].back();
  EXPECT_NEAR(last[0].get<double>(), 117.0, 1e-9);
  EXPECT_NEAR(last[1].get<double>(), 117.0, 1e-9);
}

}  // namespace
}  // namespace scara_planner
