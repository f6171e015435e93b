// Time parameterisation and blending (trajectory.hpp): limits at every instant, exact rest
// to rest endpoints, closed-form durations on simple paths, a brute-force phase-plane
// reference on blended paths, certified blends, sampling, elbow flips, clearance, storage.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <vector>

#include "core/trajectory_oracle.hpp"
#include "scara_planner/scara_planner.hpp"
#include "scara_planner/shortcut.hpp"
#include "scara_planner/trajectory.hpp"

#include "core/counting_new.hpp"

using scara_test::g_allocations;

namespace scara_planner {
namespace {

namespace ora = traj_oracle;

constexpr CircleObstacle kReferenceCircles[2] = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};

unsigned testSeed() {
  const char* env = std::getenv("SCARA_TEST_SEED");
  return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 20240611u;
}

ora::Arm armOf(const Robot& r) { return ora::Arm{r.link_length[0], r.link_length[1], r.link_radius[0], r.link_radius[1]}; }
std::vector<ora::Disk> disksOf(const CircleObstacle* c, std::size_t n) {
  std::vector<ora::Disk> d;
  for (std::size_t i = 0; i < n; ++i) d.push_back(ora::Disk{c[i].x, c[i].y, c[i].radius});
  return d;
}

struct Scene {
  Robot robot;
  std::vector<CircleObstacle> circles;
  double clearance = 0.0;
  JointVector start{degToRad(-117.0), degToRad(-117.0)};
  JointVector goal{degToRad(117.0), degToRad(117.0)};
};

Scene referenceScene() {
  Scene s;
  s.circles.assign(kReferenceCircles, kReferenceCircles + 2);
  return s;
}

/// Plans and shortens a scene; the planner outlives the returned points.
struct Planned {
  Planner<> planner;
  PathResult<> grid;
  Buffer<JointVector, 0> shortened;
  Status status = Status::kNotConfigured;
};

void plan(const Scene& sc, Planned* p) {
  PlannerConfig cfg;
  cfg.robot = sc.robot;
  cfg.cspace.clearance = sc.clearance;
  ASSERT_EQ(p->planner.configure(cfg), Status::kOk);
  ASSERT_EQ(p->planner.setObstacles(sc.circles.data(), sc.circles.size()), Status::kOk);
  p->status = p->planner.plan(sc.start, sc.goal, &p->grid);
  if (p->status != Status::kOk) return;
  const auto checker = makeCollisionChecker(p->planner.cspace());
  ASSERT_EQ(shortenPath(checker, p->grid.waypoints, ShortcutOptions{}, &p->shortened), Status::kOk);
}

/// Time-optimal reference of a BlendedPath: derivatives by central differences of the pieces'
/// positions (not their tangent/curvature code), stops at the sharp corners.
template <std::size_t P>
double referenceDuration(const BlendedPath<P>& path, const JointLimits& l, int n) {
  auto derivs = [&](double s, ora::Q* d1, ora::Q* d2) {
    const PathPiece& p = path[path.pieceAt(s)];
    const double h = std::min(1e-4, 0.25 * p.length);
    double sigma = std::max(h, std::min(p.length - h, s - p.s0));
    const JointVector a = p.position(sigma - h), b = p.position(sigma), c = p.position(sigma + h);
    const JointVector v = (c - a) / (2.0 * h), w = (c - 2.0 * b + a) / (h * h);
    *d1 = {v.x(), v.y()};
    *d2 = {w.x(), w.y()};
  };
  std::vector<double> stops;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (path.cornerAfter(i)) stops.push_back(path[i + 1].s0);
  return ora::toppReference(path.length(), derivs, {l.max_velocity[0], l.max_velocity[1]},
                            {l.max_acceleration[0], l.max_acceleration[1]}, stops, n);
}

/// Limits at many instants (a fine uniform grid plus both sides of every knot).
template <std::size_t P, std::size_t K>
void expectWithinLimits(const Trajectory<P, K>& tr, const JointLimits& l) {
  std::vector<double> times;
  const double T = tr.duration();
  for (int k = 0; k <= 20000; ++k) times.push_back(T * k / 20000.0);
  for (const TrajectoryKnot& kn : tr.knots()) {
    times.push_back(kn.t);
    times.push_back(std::max(0.0, kn.t - 1e-7));
    times.push_back(std::min(T, kn.t + 1e-7));
  }
  double worst_v = 0.0, worst_a = 0.0;
  for (double t : times) {
    const TrajectoryState x = tr.evaluate(t);
    for (int i = 0; i < 2; ++i) {
      worst_v = std::max(worst_v, std::fabs(x.qd[i]) / l.max_velocity[static_cast<std::size_t>(i)]);
      worst_a = std::max(worst_a, std::fabs(x.qdd[i]) / l.max_acceleration[static_cast<std::size_t>(i)]);
    }
  }
  EXPECT_LE(worst_v, 1.0 + 1e-9);
  EXPECT_LE(worst_a, 1.0 + 1e-9);
}

/// The reported velocity is the derivative of the reported position (central differences).
template <std::size_t P, std::size_t K>
void expectConsistentDerivatives(const Trajectory<P, K>& tr) {
  const double T = tr.duration();
  const double h = 1e-6;
  for (int k = 1; k < 500; ++k) {
    const double t = T * k / 500.0;
    const TrajectoryState a = tr.evaluate(t - h), b = tr.evaluate(t), c = tr.evaluate(t + h);
    const JointVector fd = (c.q - a.q) / (2.0 * h);
    EXPECT_LT((fd - b.qd).norm(), 1e-4 * (1.0 + b.qd.norm())) << "t = " << t;
  }
}

/// Continuous-time collision check of a trajectory (oracle, velocity-limit Lipschitz bound).
template <std::size_t P, std::size_t K>
double trajectoryMarginLowerBound(const Trajectory<P, K>& tr, const Robot& robot, const std::vector<CircleObstacle>& circles,
                                  double clearance) {
  const JointLimits& l = tr.limits();
  return ora::motionMarginLowerBound(armOf(robot), disksOf(circles.data(), circles.size()), clearance, tr.duration(),
                                     {l.max_velocity[0], l.max_velocity[1]}, [&](double t) {
                                       const JointVector q = tr.evaluate(t).q;
                                       return ora::Q{q.x(), q.y()};
                                     });
}

TEST(TrajectoryTest, StraightLineMatchesClosedForm) {
  const JointLimits l;
  const JointVector pairs[][2] = {{{0.0, 0.0}, {1.0, 0.5}},   {{-1.0, 0.2}, {-1.0, 1.9}},
                                  {{0.3, 0.3}, {0.31, 0.29}}, {{-2.0, -2.0}, {2.0, 2.0}},
                                  {{1.0, -1.0}, {-1.2, 0.4}}};
  for (const auto& pr : pairs) {
    Buffer<JointVector, 0> pts;
    ASSERT_TRUE(pts.pushBack(pr[0]) && pts.pushBack(pr[1]));
    BlendedPath<> path;
    ASSERT_EQ(linearPath(pts, &path), Status::kOk);
    Trajectory<> tr;
    ASSERT_EQ(timeParameterize(path, l, TimingOptions{}, &tr), Status::kOk);
    const JointVector d = pr[1] - pr[0];
    const double len = d.norm();
    double vmax = 1e300, amax = 1e300;
    for (int i = 0; i < 2; ++i) {
      const double u = std::fabs(d[i]) / len;
      if (u > 0.0) {
        vmax = std::min(vmax, l.max_velocity[static_cast<std::size_t>(i)] / u);
        amax = std::min(amax, l.max_acceleration[static_cast<std::size_t>(i)] / u);
      }
    }
    EXPECT_NEAR(tr.duration(), ora::straightLineTime(len, vmax, amax), 1e-12 * (1.0 + tr.duration()));
    expectWithinLimits(tr, l);
  }
}

TEST(TrajectoryTest, SharpCornersStopAndAddUp) {
  const JointLimits l;
  Buffer<JointVector, 0> pts;
  const JointVector a(0.0, 0.0), b(1.5, 0.2), c(1.0, 1.4);
  ASSERT_TRUE(pts.pushBack(a) && pts.pushBack(b) && pts.pushBack(c));
  BlendedPath<> path;
  ASSERT_EQ(linearPath(pts, &path), Status::kOk);
  EXPECT_EQ(path.sharpCorners(), 1u);
  Trajectory<> tr;
  ASSERT_EQ(timeParameterize(path, l, TimingOptions{}, &tr), Status::kOk);
  auto legTime = [&](const JointVector& p, const JointVector& q) {
    const JointVector d = q - p;
    const double len = d.norm();
    double vmax = 1e300, amax = 1e300;
    for (int i = 0; i < 2; ++i) {
      const double u = std::fabs(d[i]) / len;
      vmax = std::min(vmax, l.max_velocity[static_cast<std::size_t>(i)] / u);
      amax = std::min(amax, l.max_acceleration[static_cast<std::size_t>(i)] / u);
    }
    return ora::straightLineTime(len, vmax, amax);
  };
  EXPECT_NEAR(tr.duration(), legTime(a, b) + legTime(b, c), 1e-12);
  const double t_corner = tr.timeAt(path[1].s0);
  EXPECT_NEAR(tr.evaluate(t_corner).qd.norm(), 0.0, 1e-9);
  EXPECT_EQ(tr.evaluate(t_corner).q, b);
}

TEST(TrajectoryTest, ReferenceCaseNearTimeOptimalAndWithinLimits) {
  Planned p;
  plan(referenceScene(), &p);
  ASSERT_EQ(p.status, Status::kOk);
  const auto checker = makeCollisionChecker(p.planner.cspace());
  BlendedPath<> path;
  BlendStats bs;
  ASSERT_EQ(blendPath(checker, p.shortened, BlendOptions{}, &path, &bs), Status::kOk);
  const JointLimits l;
  Trajectory<> tr;
  ASSERT_EQ(timeParameterize(path, l, TimingOptions{}, &tr), Status::kOk);
  const double ref = referenceDuration(path, l, 400000);
  std::printf("reference case: duration %.6f s, phase-plane reference %.6f s, ratio %.5f, %zu/%zu corners blended\n",
              tr.duration(), ref, tr.duration() / ref, bs.blended, bs.corners);
  EXPECT_LE(tr.duration(), 1.05 * ref);
  EXPECT_GE(tr.duration(), 0.999 * ref);  // never faster than the optimum (up to the reference's error)
  expectWithinLimits(tr, l);
  expectConsistentDerivatives(tr);
  // Rest to rest, exact endpoints.
  const TrajectoryState s0 = tr.evaluate(0.0), s1 = tr.evaluate(tr.duration());
  EXPECT_EQ(s0.q, p.shortened[0]);
  EXPECT_EQ(s1.q, p.shortened.back());
  EXPECT_EQ(s0.qd.norm(), 0.0);
  EXPECT_EQ(s1.qd.norm(), 0.0);
  // Collision-free at every instant (continuous-time oracle).
  EXPECT_GE(trajectoryMarginLowerBound(tr, p.planner.config().robot, referenceScene().circles, 0.0), -1e-9);
  // Stopping at every corner instead of blending is much slower; the blended path is shorter.
  BlendedPath<> sharp;
  ASSERT_EQ(linearPath(p.shortened, &sharp), Status::kOk);
  Trajectory<> tr_sharp;
  ASSERT_EQ(timeParameterize(sharp, l, TimingOptions{}, &tr_sharp), Status::kOk);
  EXPECT_LT(tr.duration(), tr_sharp.duration());
  EXPECT_LE(path.length(), polylineLength(p.shortened) + 1e-12);
}

TEST(TrajectoryTest, RandomScenesAreCollisionFreeWithinLimitsAndNearOptimal) {
  const unsigned seed = testSeed();
  std::printf("seed %u (set SCARA_TEST_SEED to replay)\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-0.6, 0.6), rad(0.02, 0.1), ang(-2.0, 2.0), clr(0.0, 0.01);
  std::uniform_real_distribution<double> vel(2.0, 12.0), acc(10.0, 80.0);
  int planned = 0;
  double worst_ratio = 0.0;
  for (int trial = 0; trial < 40 && planned < 12; ++trial) {
    Scene sc;
    sc.clearance = clr(rng);
    const int n = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < n; ++i) {
      CircleObstacle c{pos(rng), pos(rng), rad(rng)};
      if (std::hypot(c.x, c.y) < c.radius + 0.05) continue;  // keep the base free
      sc.circles.push_back(c);
    }
    sc.start = JointVector(ang(rng), ang(rng));
    sc.goal = JointVector(ang(rng), ang(rng));
    Planned p;
    plan(sc, &p);
    if (p.status != Status::kOk) continue;
    ++planned;
    JointLimits l;
    l.max_velocity = {vel(rng), vel(rng)};
    l.max_acceleration = {acc(rng), acc(rng)};
    const auto checker = makeCollisionChecker(p.planner.cspace());
    BlendedPath<> path;
    ASSERT_EQ(blendPath(checker, p.shortened, BlendOptions{}, &path), Status::kOk);
    Trajectory<> tr;
    ASSERT_EQ(timeParameterize(path, l, TimingOptions{}, &tr), Status::kOk);
    expectWithinLimits(tr, l);
    EXPECT_EQ(tr.evaluate(0.0).q, sc.start);
    EXPECT_EQ(tr.evaluate(tr.duration()).q, sc.goal);
    EXPECT_GE(trajectoryMarginLowerBound(tr, sc.robot, sc.circles, sc.clearance), -1e-9) << "trial " << trial;
    if (path.length() > 0.0) {
      const double ref = referenceDuration(path, l, 200000);
      worst_ratio = std::max(worst_ratio, tr.duration() / ref);
      EXPECT_LE(tr.duration(), 1.05 * ref) << "trial " << trial;
    }
  }
  std::printf("%d random scenes planned; worst duration / reference %.5f\n", planned, worst_ratio);
  EXPECT_GE(planned, 5);
}

/// A checker whose forbidden set is the inside of one corner (at least `inset` from both
/// segments, within `reach` of the vertex): every blend arc of that corner enters it, the
/// segments themselves never do. Sampled: a stand-in for geometry, not a certified check.
struct CornerChecker {
  Robot robot_;
  JointVector corner, u_in, u_out;
  double inset = 1e-4, reach = 1.0;
  bool blocked(const JointVector& p) const {
    const JointVector d = p - corner;
    if (d.norm() > reach) return false;
    // Inside the turn with respect to both segment lines, by at least the inset.
    const JointVector n_in(-u_in.y(), u_in.x()), n_out(-u_out.y(), u_out.x());
    const double turn = u_in.x() * u_out.y() - u_in.y() * u_out.x() > 0.0 ? 1.0 : -1.0;
    const double a = turn * d.dot(n_in);   // distance into the turn from the incoming line
    const double b = turn * d.dot(n_out);  // same for the outgoing line
    return a >= inset && b >= inset;
  }
  const Robot& robot() const { return robot_; }
  bool segmentFree(const JointVector& a, const JointVector& b, double, double) const {
    for (int k = 0; k <= 2000; ++k)
      if (blocked(a + (b - a) * (k / 2000.0))) return false;
    return true;
  }
};

TEST(TrajectoryTest, BlendThatCannotBeVerifiedIsRefusedAndTheCornerStops) {
  Buffer<JointVector, 0> pts;
  ASSERT_TRUE(pts.pushBack(JointVector(0.0, 0.0)) && pts.pushBack(JointVector(0.5, 0.5)) &&
              pts.pushBack(JointVector(1.0, 0.0)));
  CornerChecker checker;
  checker.corner = pts[1];
  checker.u_in = (pts[1] - pts[0]).normalized();
  checker.u_out = (pts[2] - pts[1]).normalized();
  ASSERT_TRUE(checker.segmentFree(pts[0], pts[1], 0.0, 0.0) && checker.segmentFree(pts[1], pts[2], 0.0, 0.0));
  BlendOptions bo;
  bo.max_shrinks = 3;  // the smallest arc tried still reaches deeper than the inset
  BlendedPath<> path;
  BlendStats bs;
  ASSERT_EQ(blendPath(checker, pts, bo, &path, &bs), Status::kOk);
  EXPECT_EQ(bs.corners, 1u);
  EXPECT_EQ(bs.sharp, 1u);
  EXPECT_EQ(path.sharpCorners(), 1u);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[0].b, pts[1]);  // the path goes through the vertex itself
  Trajectory<> tr;
  ASSERT_EQ(timeParameterize(path, JointLimits{}, TimingOptions{}, &tr), Status::kOk);
  const TrajectoryState at_corner = tr.evaluate(tr.timeAt(path[1].s0));
  EXPECT_NEAR(at_corner.qd.norm(), 0.0, 1e-9);
  EXPECT_NEAR((at_corner.q - pts[1]).norm(), 0.0, 1e-12);
  // Room for the arc: the same corner is blended, and the arc stays out of the forbidden set.
  checker.inset = 0.05;
  ASSERT_EQ(blendPath(checker, pts, bo, &path, &bs), Status::kOk);
  EXPECT_EQ(bs.blended, 1u);
  EXPECT_EQ(path.sharpCorners(), 0u);
  for (std::size_t i = 0; i < path.size(); ++i)
    for (int k = 0; k <= 1000; ++k) EXPECT_FALSE(checker.blocked(path[i].position(path[i].length * k / 1000.0)));
}

/// The reference scene with 1 cm clearance, planned, shortened and blended.
void blendedReference(Scene* sc, Planned* p, BlendedPath<>* path) {
  *sc = referenceScene();
  sc->clearance = 0.01;
  plan(*sc, p);
  ASSERT_EQ(p->status, Status::kOk);
  ASSERT_EQ(blendPath(makeCollisionChecker(p->planner.cspace()), p->shortened, BlendOptions{}, path), Status::kOk);
}

TEST(TrajectoryTest, EveryBlendArcIsCollisionFree) {
  Scene sc;
  Planned p;
  BlendedPath<> path;
  ASSERT_NO_FATAL_FAILURE(blendedReference(&sc, &p, &path));
  const ora::Arm arm = armOf(sc.robot);
  const auto disks = disksOf(sc.circles.data(), sc.circles.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathPiece& pc = path[i];
    // |dq/dsigma| = 1: a link point moves at most sqrt((L1 + L2)^2 + L2^2) per radian.
    const double lip = std::sqrt((arm.l1 + arm.l2) * (arm.l1 + arm.l2) + arm.l2 * arm.l2) * pc.length;
    auto f = [&](double u) {
      const JointVector q = pc.position(u * pc.length);
      return ora::margin(arm, disks, sc.clearance, {q.x(), q.y()});
    };
    EXPECT_GE(ora::minLowerBound(f, lip, 1e-10, 1e-3), -1e-9) << "piece " << i;
    const JointVector q0 = pc.position(0.0), q1 = pc.position(pc.length);
    for (const JointVector& q : {q0, q1}) EXPECT_TRUE(sc.robot.withinLimits(q));
  }
}

TEST(TrajectoryTest, PieceFreeCertifiesLinesAndArcs) {
  // Every piece of a blended path passes the check blendPath certified it with; a circle put
  // on the forearm's midpoint at the middle of a piece makes that piece fail it.
  Scene sc;
  Planned p;
  BlendedPath<> path;
  ASSERT_NO_FATAL_FAILURE(blendedReference(&sc, &p, &path));
  const auto checker = makeCollisionChecker(p.planner.cspace());
  int arcs = 0, lines = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathPiece& pc = path[i];
    std::size_t checks = 0;
    EXPECT_TRUE(pieceFree(checker, pc, BlendOptions{}, &checks)) << "piece " << i;
    EXPECT_GE(checks, 1u);
    if (!(pc.length > 1e-6)) continue;
    (pc.kind == PieceKind::kArc ? arcs : lines)++;
    const ArmPose pose = forwardKinematics(sc.robot, pc.position(0.5 * pc.length));
    const Point2 mid = 0.5 * (pose.elbow + pose.tip);
    std::vector<CircleObstacle> more = sc.circles;
    more.push_back(CircleObstacle{mid.x(), mid.y(), 0.005});
    Planner<> blocked;
    PlannerConfig cfg;
    cfg.robot = sc.robot;
    cfg.cspace.clearance = sc.clearance;
    ASSERT_EQ(blocked.configure(cfg), Status::kOk);
    ASSERT_EQ(blocked.setObstacles(more.data(), more.size()), Status::kOk);
    EXPECT_FALSE(pieceFree(makeCollisionChecker(blocked.cspace()), pc)) << "piece " << i;
  }
  EXPECT_GE(arcs, 1);
  EXPECT_GE(lines, 1);
}

TEST(TrajectoryTest, SamplingEndsExactlyAtTheGoal) {
  Buffer<JointVector, 0> pts;
  ASSERT_TRUE(pts.pushBack(JointVector(0.1, -0.2)) && pts.pushBack(JointVector(1.1, 0.7)));
  BlendedPath<> path;
  ASSERT_EQ(linearPath(pts, &path), Status::kOk);
  Trajectory<> tr;
  ASSERT_EQ(timeParameterize(path, JointLimits{}, TimingOptions{}, &tr), Status::kOk);
  for (double period : {0.004, 0.001, tr.duration() / 7.0, 10.0}) {
    Buffer<TrajectoryState, 0> s;
    ASSERT_EQ(sampleTrajectory(tr, period, &s), Status::kOk);
    ASSERT_GE(s.size(), 2u);
    EXPECT_EQ(s[0].t, 0.0);
    EXPECT_EQ(s[0].q, pts[0]);
    EXPECT_EQ(s.back().t, tr.duration());
    EXPECT_EQ(s.back().q, pts[1]);
    EXPECT_EQ(s.back().qd.norm(), 0.0);
    for (std::size_t i = 1; i + 1 < s.size(); ++i) EXPECT_NEAR(s[i].t - s[i - 1].t, period, 1e-12);
  }
  Buffer<TrajectoryState, 0> s;
  EXPECT_EQ(sampleTrajectory(tr, 0.0, &s), Status::kInvalidArgument);
  EXPECT_EQ(sampleTrajectory(tr, -1.0, &s), Status::kInvalidArgument);
  Buffer<TrajectoryState, 4> small;
  EXPECT_EQ(sampleTrajectory(tr, 0.001, &small), Status::kCapacityExceeded);
}

void expectSameState(const TrajectoryState& a, const TrajectoryState& b, const char* what, double t) {
  EXPECT_EQ(a.t, b.t) << what << " at t = " << t;
  EXPECT_EQ(a.q, b.q) << what << " at t = " << t;
  EXPECT_EQ(a.qd, b.qd) << what << " at t = " << t;
  EXPECT_EQ(a.qdd, b.qdd) << what << " at t = " << t;
}

TEST(TrajectoryTest, FrameIsPositionTangentAndCurvatureBitForBit) {
  Scene sc;
  Planned p;
  BlendedPath<> path;
  blendedReference(&sc, &p, &path);
  int arcs = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathPiece& pc = path[i];
    arcs += pc.kind == PieceKind::kArc ? 1 : 0;
    for (int k = 0; k <= 64; ++k) {
      const double sigma = k == 64 ? pc.length : pc.length * k / 64.0;
      JointVector q, dq, ddq;
      pc.frame(sigma, &q, &dq, &ddq);
      EXPECT_EQ(q, pc.position(sigma)) << "piece " << i << " sigma " << sigma;
      EXPECT_EQ(dq, pc.tangent(sigma)) << "piece " << i << " sigma " << sigma;
      EXPECT_EQ(ddq, pc.curvature(sigma)) << "piece " << i << " sigma " << sigma;
    }
  }
  EXPECT_GE(arcs, 1);
}

TEST(TrajectoryTest, ForwardEvaluationAndSampleCallbacksAreEvaluateBitForBit) {
  Scene sc;
  Planned p;
  BlendedPath<> path;
  blendedReference(&sc, &p, &path);
  Trajectory<> tr;
  ASSERT_EQ(timeParameterize(path, JointLimits{}, TimingOptions{}, &tr), Status::kOk);
  const double T = tr.duration();
  ASSERT_GT(tr.knots().size(), 4u);

  // Forward sweeps: knot times exactly, just before and after them, repeats, jumps back, the
  // end and beyond, a negative time.
  std::vector<double> times;
  for (const TrajectoryKnot& k : tr.knots())
    for (double t : {std::nextafter(k.t, -1.0), k.t, k.t, std::nextafter(k.t, 1e9)}) times.push_back(t);
  times.push_back(T / 3.0);  // back to the start of the path, and forward again
  times.push_back(T / 2.0);
  times.push_back(-1.0);
  times.push_back(0.25 * T);
  times.push_back(T);
  times.push_back(2.0 * T);
  std::size_t knot = 0;
  for (double t : times) expectSameState(tr.evaluateForward(t, &knot), tr.evaluate(t), "evaluateForward", t);
  knot = 12345;  // a stale cursor beyond the knots
  expectSameState(tr.evaluateForward(0.5 * T, &knot), tr.evaluate(0.5 * T), "stale cursor", 0.5 * T);

  for (double period : {0.004, 0.001, T / 7.0, T, T / 3.0, 10.0}) {
    std::vector<TrajectoryState> seen;
    ASSERT_EQ(forEachSample(tr, period, [&seen](const TrajectoryState& x) { seen.push_back(x); }), Status::kOk);
    Buffer<TrajectoryState, 0> stored;
    ASSERT_EQ(sampleTrajectory(tr, period, &stored), Status::kOk);
    ASSERT_EQ(seen.size(), stored.size()) << "period " << period;
    EXPECT_EQ(sampleCount(tr, period), seen.size()) << "period " << period;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      const double t = i + 1 == seen.size() ? T : std::min(T, static_cast<double>(i) * period);
      expectSameState(seen[i], tr.evaluate(t), "forEachSample", t);
      expectSameState(stored[i], seen[i], "sampleTrajectory", t);
    }
    // One sample per period from 0, the last one at T and at most a period after the one before.
    const std::size_t whole = static_cast<std::size_t>(std::floor(T / period));
    EXPECT_TRUE(seen.size() == whole + 1 || seen.size() == whole + 2) << "period " << period;
    EXPECT_LE(T - seen[seen.size() - 2].t, period * (1.0 + 1e-9)) << "period " << period;
  }

  int calls = 0;
  auto count_calls = [&calls](const TrajectoryState&) { ++calls; };
  EXPECT_EQ(forEachSample(tr, 0.0, count_calls), Status::kInvalidArgument);
  EXPECT_EQ(forEachSample(tr, std::numeric_limits<double>::quiet_NaN(), count_calls), Status::kInvalidArgument);
  EXPECT_EQ(forEachSample(tr, T / 2e8, count_calls), Status::kCapacityExceeded);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(sampleCount(tr, -0.1), 0u);
  EXPECT_EQ(sampleCount(tr, T / 2e8), 0u);
  Buffer<TrajectoryState, 0> none;
  EXPECT_EQ(sampleTrajectory(tr, T / 2e8, &none), Status::kCapacityExceeded);
  EXPECT_EQ(none.size(), 0u);
}

TEST(TrajectoryTest, SinglePointIsAZeroDurationTrajectory) {
  Buffer<JointVector, 0> pts;
  ASSERT_TRUE(pts.pushBack(JointVector(0.3, 0.4)));
  BlendedPath<> path;
  ASSERT_EQ(linearPath(pts, &path), Status::kOk);
  Trajectory<> tr;
  ASSERT_EQ(timeParameterize(path, JointLimits{}, TimingOptions{}, &tr), Status::kOk);
  EXPECT_EQ(tr.duration(), 0.0);
  EXPECT_EQ(tr.evaluate(0.0).q, pts[0]);
  Buffer<TrajectoryState, 0> s;
  ASSERT_EQ(sampleTrajectory(tr, 0.004, &s), Status::kOk);
  EXPECT_EQ(s.size(), 1u);
}

TEST(TrajectoryTest, InvalidInputsAreStatuses) {
  Buffer<JointVector, 0> pts;
  BlendedPath<> path;
  EXPECT_EQ(linearPath(pts, &path), Status::kInvalidArgument);
  ASSERT_TRUE(pts.pushBack(JointVector(0.0, 0.0)) && pts.pushBack(JointVector(1.0, 1.0)));
  ASSERT_EQ(linearPath(pts, &path), Status::kOk);
  Trajectory<> tr;
  JointLimits bad;
  bad.max_velocity[1] = 0.0;
  EXPECT_EQ(timeParameterize(path, bad, TimingOptions{}, &tr), Status::kInvalidArgument);
  bad = JointLimits{};
  bad.max_acceleration[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(timeParameterize(path, bad, TimingOptions{}, &tr), Status::kInvalidArgument);
  TimingOptions to;
  to.arc_step = 0.0;
  EXPECT_EQ(timeParameterize(path, JointLimits{}, to, &tr), Status::kInvalidArgument);
  Buffer<JointVector, 0> nan_pts;
  ASSERT_TRUE(nan_pts.pushBack(JointVector(std::nan(""), 0.0)));
  EXPECT_EQ(linearPath(nan_pts, &path), Status::kInvalidArgument);
  BlendedPath<1> tiny;
  Buffer<JointVector, 0> three;
  ASSERT_TRUE(three.pushBack(JointVector(0, 0)) && three.pushBack(JointVector(1, 0)) &&
              three.pushBack(JointVector(1, 1)));
  EXPECT_EQ(linearPath(three, &tiny), Status::kCapacityExceeded);
}

TEST(TrajectoryTest, ElbowFlipsAreFoundWhereQ2ChangesSign) {
  auto flipsOf = [](std::initializer_list<JointVector> q, bool blend, double max_deviation = degToRad(10.0)) {
    Buffer<JointVector, 0> pts;
    for (const JointVector& x : q) EXPECT_TRUE(pts.pushBack(x));
    Planner<> planner;
    PlannerConfig cfg;
    EXPECT_EQ(planner.configure(cfg), Status::kOk);
    const auto checker = makeCollisionChecker(planner.cspace());
    BlendedPath<> path;
    BlendOptions bo;
    bo.max_deviation = max_deviation;
    EXPECT_EQ(blend ? blendPath(checker, pts, bo, &path) : linearPath(pts, &path), Status::kOk);
    Trajectory<> tr;
    EXPECT_EQ(timeParameterize(path, JointLimits{}, TimingOptions{}, &tr), Status::kOk);
    std::vector<ElbowFlip> flips;
    forEachElbowFlip(tr, [&](const ElbowFlip& f) { flips.push_back(f); });
    for (const ElbowFlip& f : flips) {
      EXPECT_NEAR(f.q.y(), 0.0, 1e-12);
      EXPECT_NEAR((tr.evaluate(f.t).q - f.q).norm(), 0.0, 1e-6);
    }
    return flips;
  };
  auto one = flipsOf({JointVector(0.0, -0.5), JointVector(1.0, 0.5)}, false);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(one[0].to_right);
  EXPECT_NEAR(one[0].q.x(), 0.5, 1e-12);
  EXPECT_TRUE(flipsOf({JointVector(0.0, 0.5), JointVector(1.0, 0.2)}, false).empty());
  // Touching q2 = 0 without crossing is no flip.
  EXPECT_TRUE(flipsOf({JointVector(0.0, 0.5), JointVector(0.5, 0.0), JointVector(1.0, 0.5)}, false).empty());
  // Across and back, through a blended corner below the axis.
  auto two = flipsOf({JointVector(0.0, 0.5), JointVector(0.5, -0.5), JointVector(1.0, 0.5)}, true);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_FALSE(two[0].to_right);
  EXPECT_TRUE(two[1].to_right);
  EXPECT_LT(two[0].t, two[1].t);
  // A blended arc that dips below q2 = 0 and comes back, both crossings inside the arc (the
  // corner is 1e-3 below the axis, the arc at most 5e-4 from the corner).
  auto arc = flipsOf({JointVector(0.0, 0.3), JointVector(0.5, -0.001), JointVector(1.0, 0.3)}, true, 5e-4);
  ASSERT_EQ(arc.size(), 2u);
  EXPECT_FALSE(arc[0].to_right);
  EXPECT_TRUE(arc[1].to_right);
  // A large blend of the same corner stays above the axis: no flip at all.
  EXPECT_TRUE(flipsOf({JointVector(0.0, 0.3), JointVector(0.5, -0.001), JointVector(1.0, 0.3)}, true).empty());
}

TEST(TrajectoryTest, MinimumClearanceMatchesDenseSampling) {
  Planned p;
  plan(referenceScene(), &p);
  ASSERT_EQ(p.status, Status::kOk);
  const auto checker = makeCollisionChecker(p.planner.cspace());
  BlendedPath<> path;
  ASSERT_EQ(blendPath(checker, p.shortened, BlendOptions{}, &path), Status::kOk);
  const ClearanceResult c = minimumClearance(checker, path);
  EXPECT_TRUE(c.exact);
  const ora::Arm arm = armOf(p.planner.config().robot);
  const auto disks = disksOf(kReferenceCircles, 2);
  double dense = 1e300;
  for (int k = 0; k <= 200000; ++k) {
    const JointVector q = path.position(path.length() * k / 200000.0);
    dense = std::min(dense, ora::margin(arm, disks, 0.0, {q.x(), q.y()}));
  }
  EXPECT_LE(c.min.value, dense + 1e-12);             // the reported minimum is attained
  EXPECT_GE(c.min.value, dense - 1e-5);              // and not far below what sampling sees
  EXPECT_LE(c.lower_bound, c.min.value);
  EXPECT_GE(c.lower_bound, c.min.value - 1e-7 - 1e-15);
  EXPECT_NEAR(ora::margin(arm, disks, 0.0, {c.min.q.x(), c.min.q.y()}), c.min.value, 1e-12);
}

TEST(TrajectoryTest, FixedStorageDoesNotAllocate) {
  Planner<1600, 4> planner;
  PlannerConfig cfg;
  ASSERT_EQ(planner.configure(cfg), Status::kOk);
  ASSERT_EQ(planner.setObstacles(kReferenceCircles, 2), Status::kOk);
  static PathResult<1600> grid;
  ASSERT_EQ(planner.plan(JointVector(degToRad(-117.0), degToRad(-117.0)), JointVector(degToRad(117.0), degToRad(117.0)),
                         &grid),
            Status::kOk);
  const auto checker = makeCollisionChecker(planner.cspace());
  static Buffer<JointVector, 256> shortened;
  static BlendedPath<512> path;
  static Trajectory<512, 4096> tr;
  static Buffer<TrajectoryState, 2048> samples;
  const long before = g_allocations.load();
  ASSERT_EQ(shortenPath(checker, grid.waypoints, ShortcutOptions{}, &shortened), Status::kOk);
  ASSERT_EQ(blendPath(checker, shortened, BlendOptions{}, &path), Status::kOk);
  ASSERT_EQ(timeParameterize(path, JointLimits{}, TimingOptions{}, &tr), Status::kOk);
  ASSERT_EQ(sampleTrajectory(tr, 0.004, &samples), Status::kOk);
  int flips = 0;
  forEachElbowFlip(tr, [&](const ElbowFlip&) { ++flips; });
  const ClearanceResult c = minimumClearance(checker, tr.path());
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_GT(tr.duration(), 0.0);
  EXPECT_EQ(flips, 1);
  EXPECT_TRUE(std::isfinite(c.min.value));
  // Too little fixed storage is a status, not a crash.
  static Trajectory<512, 8> cramped;
  EXPECT_EQ(timeParameterize(path, JointLimits{}, TimingOptions{}, &cramped), Status::kCapacityExceeded);
}

}  // namespace
}  // namespace scara_planner
