// stopAlongPath (stopping.hpp): the stop of a running trajectory stays on the original path
// (distance to its lines and arcs computed geometrically here), continues the original motion
// without a jump, keeps the velocity and acceleration limits (finite differences of positions,
// across the switch from the original motion to the stop too), ends at rest no later than the
// original's next stop, and on a straight line stops in the closed-form braking distance.
// Random cases print their seed; SCARA_TEST_SEED replays one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "scara_planner/scara_planner.hpp"
#include "scara_planner/shortcut.hpp"
#include "scara_planner/stopping.hpp"
#include "scara_planner/trajectory.hpp"

namespace scara_planner {
namespace {

unsigned testSeed() {
  const char* env = std::getenv("SCARA_TEST_SEED");
  return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 20261220u;
}

/// Distance from q to one piece of a path, from the piece's geometry (segment a-b, or the arc
/// of the circle centre/radius between its end angles), not from its position() code.
double distanceToPiece(const PathPiece& p, const JointVector& q) {
  if (p.kind == PieceKind::kLine) {
    const JointVector d = p.b - p.a;
    const double lambda = std::max(0.0, std::min(1.0, (q - p.a).dot(d) / d.squaredNorm()));
    return (q - (p.a + lambda * d)).norm();
  }
  const JointVector r = q - p.centre;
  const double th = std::atan2(r.y(), r.x());
  // Is th within the swept angles [angle0, angle0 + sweep] (mod 2 pi)?
  const double lo = std::min(p.angle0, p.angle0 + p.sweep), hi = std::max(p.angle0, p.angle0 + p.sweep);
  const double k = std::ceil((lo - th) / (2.0 * kPi));
  if (th + k * 2.0 * kPi <= hi + 1e-12) return std::fabs(r.norm() - p.radius);
  return std::min((q - p.a).norm(), (q - p.b).norm());
}

template <std::size_t P>
double distanceToPath(const BlendedPath<P>& path, const JointVector& q) {
  double d = (q - path.start()).norm();
  for (std::size_t i = 0; i < path.size(); ++i) d = std::min(d, distanceToPiece(path[i], q));
  return d;
}

/// Path parameter of the original's next stop after s (a sharp corner or the end).
template <std::size_t P>
double nextStopAfter(const BlendedPath<P>& path, double s) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (path.cornerAfter(i) && path[i + 1].s0 >= s) return path[i + 1].s0;
  return path.length();
}

struct Worst {
  double off_path = 0.0, v = 0.0, a = 0.0;
};

/// Checks one stop of `tr` from time t against the properties above; returns the worst
/// figures for the caller's report.
Worst checkStop(const Trajectory<>& tr, double t, const char* what) {
  Worst w;
  Trajectory<> stop;
  EXPECT_EQ(stopAlongPath(tr, t, &stop), Status::kOk) << what << " t = " << t;
  const JointLimits& l = tr.limits();
  const TrajectoryState now = tr.evaluate(t);
  const TrajectoryState s0 = stop.evaluate(0.0);
  EXPECT_LE((s0.q - now.q).norm(), 1e-12) << what << " t = " << t;
  EXPECT_LE((s0.qd - now.qd).norm(), 1e-9 * (1.0 + now.qd.norm())) << what << " t = " << t;
  const TrajectoryState end = stop.evaluate(stop.duration());
  EXPECT_EQ(end.qd.norm(), 0.0);
  EXPECT_EQ(end.q, stop.path().goal());
  // Never past the original's next stop, never later than the original arrives there.
  const double s_now = pathParameterAt(tr, t);
  const double s_end = s_now + stop.path().length();
  const double s_next = nextStopAfter(tr.path(), s_now);
  EXPECT_LE(s_end, s_next + 1e-9) << what << " t = " << t;
  EXPECT_LE(t + stop.duration(), tr.timeAt(s_next) + 1e-9) << what << " t = " << t;
  // The stop point is the original path's point at s_end.
  EXPECT_LE((end.q - tr.path().position(s_end)).norm(), 1e-9) << what << " t = " << t;

  // The motion "original until t, then the stop", sampled densely: on the path, limits kept
  // (central differences of positions only).
  auto q = [&](double tau) { return tau < t ? tr.evaluate(tau).q : stop.evaluate(tau - t).q; };
  const double h = 1e-4;
  const double from = std::max(h, t - 0.05), to = t + stop.duration() + 0.02;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double tau = from + (to - from) * i / n;
    const JointVector a = q(tau - h), b = q(tau), c = q(tau + h);
    if (tau >= t) w.off_path = std::max(w.off_path, distanceToPath(tr.path(), b));
    const JointVector v = (c - a) / (2.0 * h), acc = (c - 2.0 * b + a) / (h * h);
    for (int j = 0; j < 2; ++j) {
      const std::size_t u = static_cast<std::size_t>(j);
      w.v = std::max(w.v, std::fabs(v[j]) / l.max_velocity[u]);
      w.a = std::max(w.a, std::fabs(acc[j]) / l.max_acceleration[u]);
    }
  }
  EXPECT_LE(w.off_path, 1e-9) << what << " t = " << t;
  EXPECT_LE(w.v, 1.0 + 1e-6) << what << " t = " << t;
  EXPECT_LE(w.a, 1.0 + 1e-5) << what << " t = " << t;
  // The analytic derivatives the stop reports agree with its positions.
  for (int i = 1; i < 50; ++i) {
    const double tau = stop.duration() * i / 50.0;
    const double hh = 1e-6;
    if (tau < 2.0 * hh || tau > stop.duration() - 2.0 * hh) continue;  // both sides inside the stop
    const JointVector fd = (stop.evaluate(tau + hh).q - stop.evaluate(tau - hh).q) / (2.0 * hh);
    EXPECT_LT((fd - stop.evaluate(tau).qd).norm(), 1e-4 * (1.0 + fd.norm())) << what << " t = " << t;
  }
  return w;
}

Trajectory<> lineTrajectory(const JointVector& a, const JointVector& b, const JointLimits& l) {
  Buffer<JointVector, 0> pts;
  EXPECT_TRUE(pts.pushBack(a) && pts.pushBack(b));
  BlendedPath<> path;
  EXPECT_EQ(linearPath(pts, &path), Status::kOk);
  Trajectory<> tr;
  EXPECT_EQ(timeParameterize(path, l, TimingOptions{}, &tr), Status::kOk);
  return tr;
}

TEST(StoppingTest, StraightLineStopsInTheClosedFormBrakingDistance) {
  const JointLimits l;
  const JointVector a(-2.0, -1.5), b(2.0, 1.0);
  const Trajectory<> tr = lineTrajectory(a, b, l);
  const JointVector u = (b - a).normalized();
  // Largest path deceleration on this line: min_i a_i / |u_i|.
  const double decel = std::min(l.max_acceleration[0] / std::fabs(u.x()), l.max_acceleration[1] / std::fabs(u.y()));
  for (double f : {0.1, 0.3, 0.5, 0.7}) {
    const double t = f * tr.duration();
    const double v = tr.evaluate(t).qd.norm();  // path speed
    Trajectory<> stop;
    ASSERT_EQ(stopAlongPath(tr, t, &stop), Status::kOk);
    // Unless the original law is already braking harder towards the goal (not at these t).
    EXPECT_NEAR(stop.path().length(), v * v / (2.0 * decel), 1e-9) << "t = " << t;
    EXPECT_NEAR(stop.duration(), v / decel, 1e-9) << "t = " << t;
    checkStop(tr, t, "line");
  }
}

TEST(StoppingTest, StopsAtASharpCornerAheadAndNotAfterIt) {
  const JointLimits l;
  Buffer<JointVector, 0> pts;
  ASSERT_TRUE(pts.pushBack(JointVector(0.0, 0.0)) && pts.pushBack(JointVector(1.5, 0.2)) &&
              pts.pushBack(JointVector(1.0, 1.4)));
  BlendedPath<> path;
  ASSERT_EQ(linearPath(pts, &path), Status::kOk);
  Trajectory<> tr;
  ASSERT_EQ(timeParameterize(path, l, TimingOptions{}, &tr), Status::kOk);
  const double t_corner = tr.timeAt(path[1].s0);
  int at_corner = 0;
  for (int i = 1; i < 40; ++i) {
    const double t = t_corner * i / 40.0;
    checkStop(tr, t, "corner");
    Trajectory<> stop;
    ASSERT_EQ(stopAlongPath(tr, t, &stop), Status::kOk);
    if ((stop.path().goal() - path[1].a).norm() < 1e-9) ++at_corner;
  }
  // Close to the corner the original law is braking for it and the stop is that braking.
  EXPECT_GT(at_corner, 0);
}

TEST(StoppingTest, AtRestOrAtTheEndTheStopIsWhereTheArmIs) {
  const JointLimits l;
  const Trajectory<> tr = lineTrajectory(JointVector(0.0, 0.0), JointVector(1.0, -0.5), l);
  for (double t : {-1.0, 0.0, tr.duration(), tr.duration() + 3.0}) {
    Trajectory<> stop;
    ASSERT_EQ(stopAlongPath(tr, t, &stop), Status::kOk);
    EXPECT_EQ(stop.duration(), 0.0);
    EXPECT_EQ(stop.evaluate(0.0).q, tr.evaluate(t).q);
    EXPECT_EQ(stop.path().size(), 0u);
  }
  Trajectory<> stop;
  EXPECT_EQ(stopAlongPath(tr, std::nan(""), &stop), Status::kInvalidArgument);
  Trajectory<> same = tr;
  EXPECT_EQ(stopAlongPath(same, 0.1, &same), Status::kInvalidArgument);
}

/// Blended trajectories (lines and arcs) through random points, blended against an empty map.
TEST(StoppingTest, RandomBlendedTrajectoriesStopOnThePathWithinLimits) {
  const unsigned seed = testSeed();
  std::printf("seed %u (SCARA_TEST_SEED to replay)\n", seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-2.5, 2.5), frac(0.0, 1.0);
  PlannerConfig cfg;
  Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), Status::kOk);
  ASSERT_EQ(planner.setObstacles(nullptr, 0), Status::kOk);
  const auto checker = makeCollisionChecker(planner.cspace());
  Worst worst;
  std::size_t arcs = 0, stops = 0;
  for (int c = 0; c < 12; ++c) {
    Buffer<JointVector, 0> pts;
    const int n = 2 + c % 4;
    for (int i = 0; i < n; ++i) ASSERT_TRUE(pts.pushBack(JointVector(coord(rng), coord(rng))));
    BlendedPath<> path;
    ASSERT_EQ(blendPath(checker, pts, BlendOptions{}, &path), Status::kOk);
    for (std::size_t i = 0; i < path.size(); ++i) arcs += path[i].kind == PieceKind::kArc ? 1u : 0u;
    JointLimits l;
    l.max_velocity = {0.5 + 6.0 * frac(rng), 0.5 + 9.0 * frac(rng)};
    l.max_acceleration = {2.0 + 30.0 * frac(rng), 2.0 + 40.0 * frac(rng)};
    Trajectory<> tr;
    ASSERT_EQ(timeParameterize(path, l, TimingOptions{}, &tr), Status::kOk);
    for (int k = 0; k < 15; ++k) {
      const double t = frac(rng) * tr.duration();
      const Worst w = checkStop(tr, t, "random");
      worst.off_path = std::max(worst.off_path, w.off_path);
      worst.v = std::max(worst.v, w.v);
      worst.a = std::max(worst.a, w.a);
      ++stops;
      if (::testing::Test::HasFailure()) {
        std::printf("failed: case %d, t = %.9f (seed %u)\n", c, t, seed);
        return;
      }
    }
  }
  std::printf("%zu stops, %zu arcs: worst off-path %.3g rad, |qd|/vmax %.6f, |qdd|/amax %.6f\n", stops, arcs,
              worst.off_path, worst.v, worst.a);
  EXPECT_GT(arcs, 0u);  // the cases exercise arcs, not only lines
}

TEST(StoppingTest, ReferenceCaseStopsFromEveryInstant) {
  PlannerConfig cfg;
  Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), Status::kOk);
  const CircleObstacle circles[2] = {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(planner.setObstacles(circles, 2), Status::kOk);
  PathResult<> grid;
  ASSERT_EQ(planner.plan(JointVector(degToRad(-117.0), degToRad(-117.0)), JointVector(degToRad(117.0), degToRad(117.0)),
                         &grid),
            Status::kOk);
  const auto checker = makeCollisionChecker(planner.cspace());
  Buffer<JointVector, 0> shortened;
  ASSERT_EQ(shortenPath(checker, grid.waypoints, ShortcutOptions{}, &shortened), Status::kOk);
  BlendedPath<> path;
  ASSERT_EQ(blendPath(checker, shortened, BlendOptions{}, &path), Status::kOk);
  Trajectory<> tr;
  ASSERT_EQ(timeParameterize(path, JointLimits{}, TimingOptions{}, &tr), Status::kOk);
  Worst worst;
  for (int i = 0; i <= 50; ++i) {
    const Worst w = checkStop(tr, tr.duration() * i / 50.0, "reference");
    worst.a = std::max(worst.a, w.a);
    worst.off_path = std::max(worst.off_path, w.off_path);
  }
  std::printf("reference case: worst off-path %.3g rad, |qdd|/amax %.6f\n", worst.off_path, worst.a);
}

TEST(StoppingTest, FixedStorageStops) {
  const JointLimits l;
  Buffer<JointVector, 4> pts;
  ASSERT_TRUE(pts.pushBack(JointVector(0.0, 0.0)) && pts.pushBack(JointVector(1.0, 0.5)));
  BlendedPath<4> path;
  ASSERT_EQ(linearPath(pts, &path), Status::kOk);
  Trajectory<4, 64> tr, stop;
  ASSERT_EQ(timeParameterize(path, l, TimingOptions{}, &tr), Status::kOk);
  ASSERT_EQ(stopAlongPath(tr, 0.5 * tr.duration(), &stop), Status::kOk);
  EXPECT_GT(stop.duration(), 0.0);
  EXPECT_EQ(stop.evaluate(stop.duration()).qd.norm(), 0.0);
}

TEST(StoppingTest, JoinAtRestIsTheStopThenTheNextMotion) {
  const JointLimits l;
  const Trajectory<> tr = lineTrajectory(JointVector(0.0, 0.0), JointVector(1.5, 1.0), l);
  Trajectory<> stop;
  ASSERT_EQ(stopAlongPath(tr, 0.4 * tr.duration(), &stop), Status::kOk);
  const Trajectory<> next = lineTrajectory(stop.path().goal(), JointVector(-1.0, 0.5), l);
  Trajectory<> joined;
  ASSERT_EQ(joinAtRest(stop, next, &joined), Status::kOk);
  EXPECT_NEAR(joined.duration(), stop.duration() + next.duration(), 1e-12);
  EXPECT_EQ(joined.path().size(), stop.path().size() + next.path().size());
  EXPECT_EQ(joined.path().goal(), next.path().goal());
  for (int i = 0; i <= 400; ++i) {
    const double t = joined.duration() * i / 400.0;
    const TrajectoryState j = joined.evaluate(t);
    const TrajectoryState ref = t < stop.duration() ? stop.evaluate(t) : next.evaluate(t - stop.duration());
    EXPECT_LE((j.q - ref.q).norm(), 1e-9) << "t = " << t;
    EXPECT_LE((j.qd - ref.qd).norm(), 1e-6) << "t = " << t;
  }
  // A join needs the second motion to start where the first ends.
  const Trajectory<> elsewhere = lineTrajectory(JointVector(0.2, 0.0), JointVector(1.0, 1.0), l);
  EXPECT_EQ(joinAtRest(stop, elsewhere, &joined), Status::kInvalidArgument);
  // A stop that is a point (at rest) joins as the next motion itself.
  Trajectory<> point;
  ASSERT_EQ(stopAlongPath(next, 0.0, &point), Status::kOk);
  ASSERT_EQ(joinAtRest(point, next, &joined), Status::kOk);
  EXPECT_EQ(joined.duration(), next.duration());
}

}  // namespace
}  // namespace scara_planner
