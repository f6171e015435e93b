// The third axis and jerk-limited timing (jerk.hpp, third_axis.hpp), checked against
// independent computations: closed-form S-curve times, finite differences on dense samples,
// dense sampling of the tool-height rule and of the links' margins.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "scara_planner/scara_planner.hpp"
#include "scara_planner/third_axis.hpp"

namespace scara_planner {
namespace {

// ---- 1-D building blocks -----------------------------------------------------------------

TEST(SCurve, LongMoveTakesTheClosedFormTime) {
  // Full speed, full acceleration reached: T = D / v + v / a + a / j.
  const AxisLimits l{1.0, 10.0, 200.0};
  SCurve s;
  ASSERT_EQ(SCurve::make(2.0, l, &s), Status::kOk);
  EXPECT_NEAR(s.duration(), 2.0 / 1.0 + 1.0 / 10.0 + 10.0 / 200.0, 1e-12);
  EXPECT_EQ(s.evaluate(0.0).x, 0.0);
  EXPECT_EQ(s.evaluate(s.duration()).x, 2.0);
}

TEST(SCurve, ShortMoveIsJerkOnlyAndMatchesTheClosedForm) {
  // Neither velocity nor acceleration reached: D = 2 j tj^3, T = 4 tj.
  const AxisLimits l{1.0, 10.0, 200.0};
  const double D = 0.025;
  SCurve s;
  ASSERT_EQ(SCurve::make(D, l, &s), Status::kOk);
  EXPECT_NEAR(s.duration(), 4.0 * std::cbrt(D / (2.0 * 200.0)), 1e-12);
}

TEST(SCurve, LimitsHoldByFiniteDifferences) {
  for (double D : {1e-4, 0.01, 0.025, 0.06, 0.3, 5.0}) {
    const AxisLimits l{1.0, 10.0, 200.0};
    SCurve s;
    ASSERT_EQ(SCurve::make(D, l, &s), Status::kOk);
    const double T = s.duration(), dt = T / 20000.0;
    double prev_x = 0.0, prev_v = 0.0, prev_a = 0.0;
    for (int k = 1; k <= 20000; ++k) {
      const Derivatives d = s.evaluate(k * dt);
      const double v = (d.x - prev_x) / dt, a = (d.v - prev_v) / dt, j = (d.a - prev_a) / dt;
      EXPECT_LE(std::fabs(v), l.velocity * (1 + 1e-6) + 1e-9) << "D " << D;
      EXPECT_LE(std::fabs(a), l.acceleration * (1 + 1e-6) + 1e-6) << "D " << D;
      EXPECT_LE(std::fabs(j), l.jerk * (1 + 1e-6) + 1e-3) << "D " << D;
      EXPECT_LE(std::fabs(d.v), l.velocity * (1 + 1e-12));
      EXPECT_LE(std::fabs(d.a), l.acceleration * (1 + 1e-12));
      prev_x = d.x, prev_v = d.v, prev_a = d.a;
    }
    EXPECT_EQ(s.evaluate(T).x, D);
  }
}

TEST(SCurve, RejectsBadInput) {
  SCurve s;
  EXPECT_EQ(SCurve::make(-1.0, AxisLimits{1, 1, 1}, &s), Status::kInvalidArgument);
  EXPECT_EQ(SCurve::make(1.0, AxisLimits{0, 1, 1}, &s), Status::kInvalidArgument);
  EXPECT_EQ(SCurve::make(1.0, AxisLimits{1, 1, std::nan("")}, &s), Status::kInvalidArgument);
}

TEST(UnitRamp, IsSymmetric) {
  const UnitRamp r(3.0, 40.0);
  const double b = r.duration();
  EXPECT_NEAR(r.evaluate(b).x, 0.5 * b, 1e-15);
  for (double f : {0.1, 0.3, 0.45}) EXPECT_NEAR(r.evaluate(f * b).v + r.evaluate((1 - f) * b).v, 1.0, 1e-12);
}

// ---- Helpers ------------------------------------------------------------------------------

ThirdAxis mr401Axis(double tool_radius = 0.0) {
  ThirdAxis a;
  a.arm_bottom_z = 0.25;
  a.z_min = 0.0;
  a.z_max = 0.2;
  a.tool_radius = tool_radius;
  return a;
}

struct Workcell {
  Planner<> planner;
  std::vector<Shape> shapes;
  Status configure(const ThirdAxis& axis, double step_deg) {
    PlannerConfig cfg;
    cfg.step = {degToRad(step_deg), degToRad(step_deg)};
    cfg.cspace.link_underside_z = axis.arm_bottom_z;
    Status s = planner.configure(cfg);
    if (s == Status::kOk) s = planner.setObstacles(shapes.data(), shapes.size());
    return s;
  }
};

// Every joint's |qd|, |qdd| (evaluated) and jerk (finite differences of qdd) within the limits,
// and z's likewise, on samples every dt.
void expectWithinLimits(const AxisMotion<>& m, const JerkLimits& l, const AxisLimits& zl, double dt) {
  const double T = m.duration();
  AxisState prev = evaluate(m, 0.0);
  for (double t = dt; t <= T + 0.5 * dt; t += dt) {
    const AxisState s = evaluate(m, std::min(t, T));
    const double h = std::min(t, T) - prev.joints.t;
    for (int i = 0; i < 2; ++i) {
      ASSERT_LE(std::fabs(s.joints.qd[i]), l.max_velocity[i] * (1 + 1e-9)) << "t " << t;
      ASSERT_LE(std::fabs(s.joints.qdd[i]), l.max_acceleration[i] * (1 + 1e-9)) << "t " << t;
      ASSERT_LE(std::fabs(s.joints.qddd[i]), l.max_jerk[i] * (1 + 1e-9)) << "t " << t;
      if (h > 0.0) {  // finite differences
        ASSERT_LE(std::fabs(s.joints.q[i] - prev.joints.q[i]) / h, l.max_velocity[i] * (1 + 1e-6)) << "t " << t;
        ASSERT_LE(std::fabs(s.joints.qd[i] - prev.joints.qd[i]) / h, l.max_acceleration[i] * (1 + 1e-6)) << "t " << t;
        ASSERT_LE(std::fabs(s.joints.qdd[i] - prev.joints.qdd[i]) / h, l.max_jerk[i] * (1 + 1e-6)) << "t " << t;
      }
    }
    ASSERT_LE(std::fabs(s.z.v), zl.velocity * (1 + 1e-9));
    ASSERT_LE(std::fabs(s.z.a), zl.acceleration * (1 + 1e-9));
    if (h > 0.0) {
      ASSERT_LE(std::fabs(s.z.a - prev.z.a) / h, zl.jerk * (1 + 1e-6)) << "t " << t;
    }
    prev = s;
  }
}

// Dense check of the rule "never lower than an obstacle it is over" and of the links, with the
// margins computed here from the shapes (not through ToolModel).
void expectToolAndLinksClear(const AxisMotion<>& m, const Robot& robot, const std::vector<Shape>& shapes,
                             const ThirdAxis& axis, double dt) {
  const double T = m.duration();
  for (double t = 0.0; t <= T; t += dt) {
    const AxisState s = evaluate(m, t);
    ASSERT_GE(s.z.x, axis.z_min - 1e-12);
    ASSERT_LE(s.z.x, axis.z_max + 1e-12);
    const ArmPose pose = forwardKinematics(robot, s.joints.q);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const Shape& sh = shapes[i];
      double d;
      if (sh.kind == ShapeKind::kCircle) d = (pose.tip - Point2(sh.circle.x, sh.circle.y)).norm() - sh.circle.radius;
      else d = polygon::segmentSignedDistance(sh.data(), sh.size(), sh.keepIn(), pose.tip, pose.tip);
      if (d < axis.tool_radius) {
        ASSERT_GE(s.z.x, sh.height - 1e-12) << "t " << t << " obstacle " << i;
      }
      if (sh.height > axis.arm_bottom_z) {
        ASSERT_GE(configurationMargin(robot, pose, sh, 0.0), -1e-9) << "t " << t;
      }
    }
  }
}

// ---- The reference case, planar --------------------------------------------------------------

TEST(JerkTrajectory, ReferenceCaseIsWithinLimitsCollisionFreeAndNearItsBounds) {
  Workcell su;
  su.shapes = {Shape::makeCircle(0.35, 0.40, 0.08), Shape::makeCircle(0.20, -0.42, 0.06)};
  const ThirdAxis axis = mr401Axis();
  ASSERT_EQ(su.configure(axis, 6.0), Status::kOk);
  ThirdAxisResult r;
  const JointVector s(degToRad(-117.0), degToRad(-117.0)), g(degToRad(117.0), degToRad(117.0));
  ASSERT_EQ(planThirdAxis(su.planner, su.shapes.data(), su.shapes.size(), axis, s, 0.0, g, 0.0, JerkLimits{},
                          defaultZLimits(), ThirdAxisOptions{}, &r),
            Status::kOk);
  const AxisMotion<>& m = r.motion;
  EXPECT_EQ(evaluate(m, 0.0).joints.q, s);
  EXPECT_EQ(evaluate(m, m.duration()).joints.q, g);
  EXPECT_EQ(m.z.peak, 0.0);  // nothing low: Z stays down
  expectWithinLimits(m, JerkLimits{}, defaultZLimits(), 1e-4);
  expectToolAndLinksClear(m, su.planner.obstacleMap().robot(), su.shapes, axis, 1e-4);
  // Lower bounds: the acceleration-limited layer on the same polyline and each joint alone.
  EXPECT_GT(r.bounds.accel_limited, 1.0);
  EXPECT_GE(m.duration(), r.bounds.joint_rest_to_rest[0]);
  EXPECT_GE(m.duration(), r.bounds.joint_rest_to_rest[1]);
  EXPECT_LE(m.duration(), 1.15 * r.bounds.largest());
  EXPECT_EQ(r.via_stats.stops, 0u);
}

TEST(JerkTrajectory, BlendsStayInTheirCornerTriangles) {
  // Polyline without obstacles: every sample lies in the convex hull of its corner's triangle,
  // so within the joint box of the vertices.
  Workcell su;
  const ThirdAxis axis = mr401Axis();
  ASSERT_EQ(su.configure(axis, 6.0), Status::kOk);
  MapCollisionChecker<Planner<>::Map> checker(su.planner.obstacleMap());
  Buffer<JointVector, 0> pts;
  for (auto p : {JointVector(-1.5, -1.5), JointVector(0.2, -1.2), JointVector(0.3, 1.4), JointVector(1.5, 1.5)})
    ASSERT_TRUE(pts.pushBack(p));
  ViaTrajectory<> t;
  ViaStats st;
  ASSERT_EQ(timeViaPath(checker, pts, JerkLimits{}, ViaOptions{}, &t, &st), Status::kOk);
  EXPECT_EQ(st.stops, 0u);
  for (double x = 0.0; x <= t.duration(); x += 1e-3) {
    const JointVector q = t.evaluate(x).q;
    EXPECT_GE(q.x(), -1.5 - 1e-12);
    EXPECT_LE(q.x(), 1.5 + 1e-12);
    EXPECT_GE(q.y(), -1.5 - 1e-12);
    EXPECT_LE(q.y(), 1.5 + 1e-12);
  }
  // A straight line is one rest-to-rest move along it: the slowest joint's S-curve.
  Buffer<JointVector, 0> line;
  ASSERT_TRUE(line.pushBack(JointVector(0.0, 0.0)) && line.pushBack(JointVector(1.0, 0.5)));
  ASSERT_EQ(timeViaPath(checker, line, JerkLimits{}, ViaOptions{}, &t), Status::kOk);
  const JerkLimits l;
  const double ideal = std::max(restToRestTime(1.0, l.axis(0)), restToRestTime(0.5, l.axis(1)));
  EXPECT_GE(t.duration(), ideal - 1e-9);
  EXPECT_LE(t.duration(), 1.2 * ideal);
}

TEST(JerkTrajectory, RejectsBadInput) {
  Workcell su;
  ASSERT_EQ(su.configure(mr401Axis(), 6.0), Status::kOk);
  MapCollisionChecker<Planner<>::Map> checker(su.planner.obstacleMap());
  Buffer<JointVector, 0> pts;
  ViaTrajectory<> t;
  EXPECT_EQ(timeViaPath(checker, pts, JerkLimits{}, ViaOptions{}, &t), Status::kInvalidArgument);
  ASSERT_TRUE(pts.pushBack(JointVector(0, 0)) && pts.pushBack(JointVector(1, 1)));
  JerkLimits bad;
  bad.max_jerk[1] = 0.0;
  EXPECT_EQ(timeViaPath(checker, pts, bad, ViaOptions{}, &t), Status::kInvalidArgument);
  ViaOptions o;
  o.slow_factor = 1.0;
  EXPECT_EQ(timeViaPath(checker, pts, JerkLimits{}, o, &t), Status::kInvalidArgument);
}

// ---- The third axis ------------------------------------------------------------------------

TEST(ThirdAxis, ValidationNamesTheKey) {
  const AxisLimits z = defaultZLimits();
  ThirdAxis a = mr401Axis();
  EXPECT_EQ(validate(a, 0.0, 0.1, z), ThirdAxisError::kNone);
  a.z_max = 0.3;  // above the links' underside
  EXPECT_EQ(validate(a, 0.0, 0.1, z), ThirdAxisError::kStrokeAboveArm);
  EXPECT_STREQ(keyOf(ThirdAxisError::kStrokeAboveArm), "robot.z_stroke");
  a = mr401Axis();
  a.z_min = 0.15, a.z_max = 0.1;
  EXPECT_EQ(validate(a, 0.12, 0.12, z), ThirdAxisError::kStroke);
  a = mr401Axis(-0.01);
  EXPECT_EQ(validate(a, 0.0, 0.0, z), ThirdAxisError::kToolRadius);
  EXPECT_STREQ(keyOf(ThirdAxisError::kToolRadius), "robot.tool_radius");
  a = mr401Axis();
  EXPECT_EQ(validate(a, 0.25, 0.0, z), ThirdAxisError::kStartZ);
  EXPECT_STREQ(keyOf(ThirdAxisError::kStartZ), "start_z");
  EXPECT_EQ(validate(a, 0.0, -0.01, z), ThirdAxisError::kGoalZ);
  EXPECT_EQ(validate(a, 0.0, std::nan(""), z), ThirdAxisError::kGoalZ);
  a.arm_bottom_z = -1.0;
  EXPECT_EQ(validate(a, 0.0, 0.0, z), ThirdAxisError::kArmBottom);
  EXPECT_EQ(validate(mr401Axis(), 0.0, 0.0, AxisLimits{1.0, -1.0, 1.0}), ThirdAxisError::kZLimits);
}

TEST(ThirdAxis, LowObstaclesBlockOnlyTheTool) {
  // A 4 cm feeder under the straight way: the links pass over it, the tool rises over it.
  Workcell su;
  Shape feeder = Shape::makeBox(0.38, 0.10, 0.10, 0.16, 0.0);
  feeder.height = 0.04;
  su.shapes = {feeder, Shape::makeCircle(0.10, 0.40, 0.04), Shape::makeCircle(0.20, -0.42, 0.06)};
  su.shapes[1].height = 0.5;
  const ThirdAxis axis = mr401Axis(0.015);
  ASSERT_EQ(su.configure(axis, 2.0), Status::kOk);
  ThirdAxisResult r;
  const JointVector s(degToRad(-20.0), degToRad(60.0)), g(degToRad(40.0), degToRad(20.0));
  ASSERT_EQ(planThirdAxis(su.planner, su.shapes.data(), su.shapes.size(), axis, s, 0.01, g, 0.01, JerkLimits{},
                          defaultZLimits(), ThirdAxisOptions{}, &r),
            Status::kOk);
  EXPECT_GE(r.levels.size(), 2u);
  expectWithinLimits(r.motion, JerkLimits{}, defaultZLimits(), 1e-4);
  expectToolAndLinksClear(r.motion, su.planner.obstacleMap().robot(), su.shapes, axis, 1e-4);
  EXPECT_DOUBLE_EQ(evaluate(r.motion, r.motion.duration()).z.x, 0.01);
  // Where it rises, it rises to the feeder's height exactly (never higher than it must).
  if (r.motion.z.peak > 0.01) {
    EXPECT_DOUBLE_EQ(r.motion.z.peak, 0.04);
    EXPECT_FALSE(r.intervals.empty());
  }
}

TEST(ThirdAxis, ToolStartOverATallerObstacleIsInCollision) {
  Workcell su;
  const JointVector s(degToRad(-20.0), degToRad(60.0)), g(degToRad(40.0), degToRad(20.0));
  const Point2 tip = forwardKinematics(Robot{}, s).tip;
  Shape tray = Shape::makeCircle(tip.x(), tip.y(), 0.02);
  tray.height = 0.05;
  su.shapes = {tray};
  const ThirdAxis axis = mr401Axis(0.01);
  ASSERT_EQ(su.configure(axis, 2.0), Status::kOk);
  ThirdAxisResult r;
  EXPECT_EQ(planThirdAxis(su.planner, su.shapes.data(), su.shapes.size(), axis, s, 0.01, g, 0.01, JerkLimits{},
                          defaultZLimits(), ThirdAxisOptions{}, &r),
            Status::kStartInCollision);
  // At 6 cm the tool is above the tray: planned, and the tool leaves it before descending.
  ASSERT_EQ(planThirdAxis(su.planner, su.shapes.data(), su.shapes.size(), axis, s, 0.06, g, 0.01, JerkLimits{},
                          defaultZLimits(), ThirdAxisOptions{}, &r),
            Status::kOk);
  expectToolAndLinksClear(r.motion, su.planner.obstacleMap().robot(), su.shapes, axis, 1e-4);
}

TEST(ThirdAxis, StandardCycleBeatsRestToRestJumpByFifteenPercent) {
  // 305 mm across with a 25 mm block on the way (20 mm short of either end).
  Workcell su;
  Shape block = Shape::makeBox(0.40, 0.0, 0.06, 0.265, 0.0);
  block.height = 0.025;
  su.shapes = {block};
  const ThirdAxis axis = mr401Axis();
  ASSERT_EQ(su.configure(axis, 2.0), Status::kOk);
  auto right = [](const Point2& p) {
    const IkResult ik = inverseKinematics(Robot{}, p);
    for (int i = 0; i < ik.count; ++i)
      if (ik.solutions[i].elbow == Elbow::kRight) return ik.solutions[i].q;
    return JointVector(0.0, 0.0);
  };
  const JointVector a = right(Point2(0.40, -0.1525)), b = right(Point2(0.40, 0.1525));
  ThirdAxisResult r;
  ASSERT_EQ(planThirdAxis(su.planner, su.shapes.data(), su.shapes.size(), axis, a, 0.0, b, 0.0, JerkLimits{},
                          defaultZLimits(), ThirdAxisOptions{}, &r),
            Status::kOk);
  expectToolAndLinksClear(r.motion, su.planner.obstacleMap().robot(), su.shapes, axis, 1e-4);
  EXPECT_DOUBLE_EQ(r.motion.z.peak, 0.025);
  // Jump with no arch: rest-to-rest 25 mm up, the straight joint move, 25 mm down.
  // Jump's straight move takes at least as long as its slowest joint alone (a lower bound from
  // the joints' own limits, so the comparison only gets harder for the planner).
  const JerkLimits l;
  const JointVector d = b - a;
  double move = 0.0;
  for (int i = 0; i < 2; ++i) move = std::max(move, restToRestTime(d[i], l.axis(i)));
  const double jump = 2.0 * restToRestTime(0.025, defaultZLimits()) + move;
  EXPECT_LE(r.motion.duration(), 0.85 * jump);
}

TEST(ThirdAxis, RandomLowObstaclesKeepTheToolAboveThem) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int planned = 0, rose = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Workcell su;
    for (int k = 0; k < 6; ++k) {
      const double rr = 0.25 + 0.3 * u(rng), th = -2.0 + 4.0 * u(rng);
      Shape c = Shape::makeCircle(rr * std::cos(th), rr * std::sin(th), 0.03 + 0.07 * u(rng));
      c.height = u(rng) < 0.25 ? std::numeric_limits<double>::infinity() : 0.01 + 0.15 * u(rng);
      su.shapes.push_back(c);
    }
    const ThirdAxis axis = mr401Axis(0.01 * u(rng));
    ASSERT_EQ(su.configure(axis, 3.0), Status::kOk);
    const JointVector s(-1.8 + 0.4 * u(rng), -1.5 + 3.0 * u(rng)), g(1.4 + 0.4 * u(rng), -1.5 + 3.0 * u(rng));
    ThirdAxisResult r;
    const Status st = planThirdAxis(su.planner, su.shapes.data(), su.shapes.size(), axis, s, 0.02 * u(rng), g,
                                    0.02 * u(rng), JerkLimits{}, defaultZLimits(), ThirdAxisOptions{}, &r);
    if (st != Status::kOk) continue;
    ++planned;
    rose += r.motion.z.peak > std::max(r.motion.z.start_z, r.motion.z.goal_z) ? 1 : 0;
    expectWithinLimits(r.motion, JerkLimits{}, defaultZLimits(), 2e-4);
    expectToolAndLinksClear(r.motion, su.planner.obstacleMap().robot(), su.shapes, axis, 2e-4);
  }
  EXPECT_GE(planned, 8);
  EXPECT_GE(rose, 3);  // some routes pass over low obstacles
}

}  // namespace
}  // namespace scara_planner
