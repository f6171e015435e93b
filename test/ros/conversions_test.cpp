// Tier 1: the ROS layer's converters, markers and its use of the core trajectory pipeline, without a master.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "conversions.hpp"
#include "independent_check.hpp"
#include "markers.hpp"
#include "plan_reply.hpp"
#include "scara_planner/pipeline.hpp"

namespace spr = scara_planner_ros;
namespace sp = scara_planner;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

scara_planner::CircleObstacles obstaclesMsg(std::initializer_list<std::array<double, 3>> circles) {
  scara_planner::CircleObstacles msg;
  for (const auto& c : circles) {
    scara_planner::Circle m;
    m.x = c[0];
    m.y = c[1];
    m.radius = c[2];
    msg.circles.push_back(m);
  }
  return msg;
}

geometry_msgs::Transform transform(double x, double y, double z, double roll, double pitch, double yaw) {
  // ZYX Euler angles to a quaternion, written out so that the test does not use tf2's maths.
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2), spi = std::sin(pitch / 2),
               cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  geometry_msgs::Transform t;
  t.translation.x = x;
  t.translation.y = y;
  t.translation.z = z;
  t.rotation.w = cr * cp * cy + sr * spi * sy;
  t.rotation.x = sr * cp * cy - cr * spi * sy;
  t.rotation.y = cr * spi * cy + sr * cp * sy;
  t.rotation.z = cr * cp * sy - sr * spi * cy;
  return t;
}
}  // namespace

TEST(PlanarTransform, AcceptsYawAndTranslationAndDropsZ) {
  spr::PlanarTransform tf;
  std::string error;
  ASSERT_TRUE(spr::planarTransformFromMessage(transform(0.1, -0.2, 0.7, 0, 0, 0.5), &tf, &error)) << error;
  EXPECT_NEAR(tf.yaw, 0.5, 1e-12);
  const sp::Point2 p = tf.apply(sp::Point2(1.0, 0.0));
  EXPECT_NEAR(p.x(), 0.1 + std::cos(0.5), 1e-12);
  EXPECT_NEAR(p.y(), -0.2 + std::sin(0.5), 1e-12);
}

TEST(PlanarTransform, RejectsTiltedNonFiniteAndZeroRotation) {
  spr::PlanarTransform tf;
  std::string error;
  EXPECT_FALSE(spr::planarTransformFromMessage(transform(0, 0, 0, 0.1, 0, 0), &tf, &error));
  EXPECT_NE(error.find("not planar"), std::string::npos) << error;
  EXPECT_FALSE(spr::planarTransformFromMessage(transform(0, 0, 0, 0, 1e-3, 0), &tf, &error));
  EXPECT_FALSE(spr::planarTransformFromMessage(transform(kNaN, 0, 0, 0, 0, 0), &tf, &error));
  geometry_msgs::Transform zero;
  zero.rotation.w = 0.0;
  EXPECT_FALSE(spr::planarTransformFromMessage(zero, &tf, &error));
  // A yaw of pi (a flipped Z would be a tilt of pi) is planar.
  EXPECT_TRUE(spr::planarTransformFromMessage(transform(0, 0, 0, 0, 0, 3.14159), &tf, &error)) << error;
  EXPECT_FALSE(spr::planarTransformFromMessage(transform(0, 0, 0, 3.14159, 0, 0), &tf, &error));
}

TEST(CirclesFromMessage, ConvertsAndTransforms) {
  std::vector<sp::CircleObstacle> out;
  std::string error;
  spr::PlanarTransform tf{1.0, 2.0, 0.5 * sp::kPi};
  ASSERT_EQ(spr::circlesFromMessage(obstaclesMsg({{0.5, 0.0, 0.1}, {0.0, 0.0, 0.0}}), tf, 10, &out, &error),
            sp::Status::kOk);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].x, 1.0, 1e-12);
  EXPECT_NEAR(out[0].y, 2.5, 1e-12);
  EXPECT_EQ(out[0].radius, 0.1);
  EXPECT_EQ(out[1].radius, 0.0);
}

TEST(CirclesFromMessage, RejectsBadValuesAndKeepsOutput) {
  const std::vector<sp::CircleObstacle> before{{1.0, 1.0, 1.0}};
  const spr::PlanarTransform id;
  std::string error;
  for (const auto& bad : {std::array<double, 3>{kNaN, 0, 0.1}, {0, kInf, 0.1}, {0, 0, -0.1}, {0, 0, kNaN},
                          {0, 0, kInf}, {2e6, 0, 0.1}, {0, 0, 2e6}}) {
    std::vector<sp::CircleObstacle> out = before;
    EXPECT_EQ(spr::circlesFromMessage(obstaclesMsg({{0.1, 0.1, 0.1}, bad}), id, 10, &out, &error),
              sp::Status::kInvalidObstacle)
        << bad[0] << " " << bad[1] << " " << bad[2];
    EXPECT_NE(error.find("circle 1"), std::string::npos) << error;
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].x, 1.0);
  }
  std::vector<sp::CircleObstacle> out = before;
  scara_planner::CircleObstacles many;
  many.circles.resize(11);
  EXPECT_EQ(spr::circlesFromMessage(many, id, 10, &out, &error), sp::Status::kCapacityExceeded);
  EXPECT_NE(error.find("11 circles"), std::string::npos) << error;
  EXPECT_EQ(out.size(), 1u);
  // A translation that carries a circle beyond the coordinate limit is an invalid obstacle.
  const spr::PlanarTransform far{9.9e5, 0.0, 0.0};
  EXPECT_EQ(spr::circlesFromMessage(obstaclesMsg({{2e4, 0.0, 0.1}}), far, 10, &out, &error),
            sp::Status::kInvalidObstacle);
}

namespace {
geometry_msgs::Point msgPoint(double x, double y) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = 0.7;  // ignored
  return p;
}
scara_planner::PolygonObstacle polygonMsg(const std::vector<std::array<double, 2>>& pts) {
  scara_planner::PolygonObstacle m;
  for (const auto& p : pts) m.vertices.push_back(msgPoint(p[0], p[1]));
  return m;
}
}  // namespace

TEST(WorkcellFromMessage, CirclesThenPolygonsThenTheFenceTransformed) {
  scara_planner::Workcell msg;
  scara_planner::Circle c;
  c.x = 0.5;
  c.radius = 0.1;
  msg.circles.push_back(c);
  msg.polygons.push_back(polygonMsg({{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.2}}));
  msg.keep_in = {msgPoint(-1, -1), msgPoint(1, -1), msgPoint(1, 1), msgPoint(-1, 1)};
  const spr::PlanarTransform tf{1.0, 2.0, 0.5 * sp::kPi};
  std::vector<sp::Shape> out;
  std::string error;
  ASSERT_EQ(spr::workcellFromMessage(msg, tf, 10, &out, &error), sp::Status::kOk) << error;
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].kind, sp::ShapeKind::kCircle);
  EXPECT_NEAR(out[0].circle.x, 1.0, 1e-12);
  EXPECT_NEAR(out[0].circle.y, 2.5, 1e-12);
  EXPECT_EQ(out[1].kind, sp::ShapeKind::kPolygon);
  ASSERT_EQ(out[1].vertex_count, 3u);
  // (0.1, 0.2) turned by 90 deg is (-0.2, 0.1), then moved by (1, 2).
  EXPECT_NEAR(out[1].vertices[2].x(), 0.8, 1e-12);
  EXPECT_NEAR(out[1].vertices[2].y(), 2.1, 1e-12);
  EXPECT_EQ(out[2].kind, sp::ShapeKind::kKeepIn);
  EXPECT_EQ(out[2].vertex_count, 4u);
}

TEST(WorkcellFromMessage, BadShapesAreNamedByArrayIndexAndVertexAndKeepTheOutput) {
  const spr::PlanarTransform id;
  struct Case {
    std::vector<std::array<double, 2>> pts;
    const char* expect;
  };
  const Case cases[] = {
      {{{0, 0}, {1, 0}}, "polygons[1] (2 vertices): a polygon needs at least 3 vertices"},
      {{{0, 0}, {1, 0}, {2, 0}}, "polygons[1] (3 vertices): the polygon has zero area"},
      {{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, "polygons[1] (4 vertices) vertex"},  // a bow tie
      {{{0, 0}, {1, 0}, {1, 0}, {0, 1}}, "vertex 2: two consecutive vertices are equal"},
      {{{0, 0}, {1, 0}, {kNaN, 1}}, "vertex 2: a value is not finite"},
      {{{0, 0}, {2e6, 0}, {0, 1}}, "vertex 1: a coordinate or size exceeds 1e6 m"},
  };
  for (const Case& c : cases) {
    scara_planner::Workcell msg;
    msg.polygons.push_back(polygonMsg({{0, 0}, {1, 0}, {0, 1}}));
    msg.polygons.push_back(polygonMsg(c.pts));
    std::vector<sp::Shape> out(1, sp::Shape::makeCircle(9, 9, 1));
    std::string error;
    EXPECT_EQ(spr::workcellFromMessage(msg, id, 10, &out, &error), sp::Status::kInvalidObstacle) << c.expect;
    EXPECT_NE(error.find(c.expect), std::string::npos) << error;
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].circle.x, 9.0);
  }
  scara_planner::Workcell fence;
  fence.keep_in = {msgPoint(0, 0), msgPoint(1, 0)};
  std::vector<sp::Shape> out;
  std::string error;
  EXPECT_EQ(spr::workcellFromMessage(fence, id, 10, &out, &error), sp::Status::kInvalidObstacle);
  EXPECT_NE(error.find("keep_in (2 vertices)"), std::string::npos) << error;
  scara_planner::Workcell many;
  many.circles.resize(8);
  many.polygons.resize(2, polygonMsg({{0, 0}, {1, 0}, {0, 1}}));
  many.keep_in = {msgPoint(-1, -1), msgPoint(1, -1), msgPoint(1, 1)};
  EXPECT_EQ(spr::workcellFromMessage(many, id, 10, &out, &error), sp::Status::kCapacityExceeded);
  EXPECT_NE(error.find("11 obstacles"), std::string::npos) << error;
}

TEST(Markers, PolygonsArePrismsAndTheFenceAClosedLineStrip) {
  const sp::Point2 tri[3] = {{0.3, 0.0}, {0.5, 0.0}, {0.4, 0.2}};
  const sp::Point2 ell[6] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};  // non-convex
  const sp::Point2 fence[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::vector<sp::Shape> shapes{sp::Shape::makePolygon(tri, 3), sp::Shape::makePolygon(ell, 6),
                                sp::Shape::makeKeepIn(fence, 4)};
  shapes[0].height = 0.12;
  sp::Robot robot;
  spr::SceneView scene;
  scene.robot = &robot;
  scene.obstacles = &shapes;
  spr::MarkerStyle style;
  const auto markers = spr::makeMarkers(scene, style, "base", ros::Time(1.0));
  int prisms = 0, fences = 0;
  for (const auto& m : markers.markers) {
    if (m.ns == "obstacles") {
      ++prisms;
      EXPECT_EQ(m.type, visualization_msgs::Marker::TRIANGLE_LIST);
      const std::size_t nv = m.id == 0 ? 3 : 6;
      // 2 wall triangles per edge, n - 2 triangles on top.
      EXPECT_EQ(m.points.size(), 3 * (2 * nv + nv - 2));
      double top = 0.0, area = 0.0;
      for (const auto& p : m.points) top = std::max(top, p.z);
      EXPECT_DOUBLE_EQ(top, m.id == 0 ? 0.12 : style.obstacle_height);
      // The top triangles cover the polygon's area exactly (ear clipping of the L shape).
      for (std::size_t k = 6 * nv; k + 2 < m.points.size(); k += 3) {
        const auto& a = m.points[k];
        const auto& b = m.points[k + 1];
        const auto& c = m.points[k + 2];
        area += 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
      }
      EXPECT_NEAR(area, m.id == 0 ? 0.02 : 3.0, 1e-12);
    }
    if (m.ns == "keep_in") {
      ++fences;
      EXPECT_EQ(m.type, visualization_msgs::Marker::LINE_STRIP);
      ASSERT_EQ(m.points.size(), 5u);
      EXPECT_EQ(m.points.front().x, m.points.back().x);
      EXPECT_EQ(m.points.front().y, m.points.back().y);
    }
  }
  EXPECT_EQ(prisms, 2);
  EXPECT_EQ(fences, 1);
}

TEST(JointVectorFromArray, ChecksCountAndFiniteness) {
  sp::JointVector q(9, 9);
  std::string error;
  EXPECT_EQ(spr::jointVectorFromArray({0.1, -0.2}, "goal", &q, &error), sp::Status::kOk);
  EXPECT_EQ(q, sp::JointVector(0.1, -0.2));
  EXPECT_EQ(spr::jointVectorFromArray({0.1}, "goal", &q, &error), sp::Status::kInvalidArgument);
  EXPECT_NE(error.find("goal has 1 values, expected 2"), std::string::npos) << error;
  EXPECT_EQ(spr::jointVectorFromArray({0.1, 0.2, 0.3}, "start", &q, &error), sp::Status::kInvalidArgument);
  EXPECT_EQ(spr::jointVectorFromArray({kNaN, 0.2}, "start", &q, &error), sp::Status::kInvalidArgument);
  EXPECT_EQ(spr::jointVectorFromArray({0.0, -kInf}, "start", &q, &error), sp::Status::kInvalidArgument);
  EXPECT_EQ(q, sp::JointVector(0.1, -0.2));
}

TEST(ConfigurationFromJointState, PicksJointsByName) {
  sensor_msgs::JointState js;
  js.name = {"other", "joint2", "joint1"};
  js.position = {5.0, -0.3, 0.4};
  sp::JointVector q;
  std::string error;
  ASSERT_TRUE(spr::configurationFromJointState(js, {"joint1", "joint2"}, &q, &error)) << error;
  EXPECT_EQ(q, sp::JointVector(0.4, -0.3));
  js.name = {"joint1"};
  js.position = {0.4};
  EXPECT_FALSE(spr::configurationFromJointState(js, {"joint1", "joint2"}, &q, &error));
  js.name = {"joint1", "joint2"};
  js.position = {0.4};
  EXPECT_FALSE(spr::configurationFromJointState(js, {"joint1", "joint2"}, &q, &error));
  js.position = {0.4, kNaN};
  EXPECT_FALSE(spr::configurationFromJointState(js, {"joint1", "joint2"}, &q, &error));
}

TEST(ErrorCodes, OneDistinctCodePerStatusWithItsKey) {
  std::set<int> codes;
  for (int s = 0; s <= static_cast<int>(sp::Status::kTrajectoryFailed); ++s) {
    const auto status = static_cast<sp::Status>(s);
    codes.insert(spr::errorCodeOf(status));
    const std::string m = spr::errorMessage(status, "detail");
    EXPECT_EQ(m.rfind(sp::toKey(status), 0), 0u) << m;
    EXPECT_NE(m.find("; detail"), std::string::npos);
  }
  EXPECT_EQ(codes.size(), static_cast<std::size_t>(sp::Status::kTrajectoryFailed) + 1);
  EXPECT_EQ(codes.count(scara_planner::PlanResponse::NO_CURRENT_STATE), 0u);
  EXPECT_EQ(spr::errorCodeOf(sp::Status::kGoalInCollision), scara_planner::PlanResponse::GOAL_IN_COLLISION);
}

TEST(Elbow, Parses) {
  sp::Elbow e;
  EXPECT_TRUE(spr::parseElbow("", &e));
  EXPECT_EQ(e, sp::Elbow::kAuto);
  EXPECT_TRUE(spr::parseElbow("left", &e));
  EXPECT_EQ(e, sp::Elbow::kLeft);
  EXPECT_TRUE(spr::parseElbow("right", &e));
  EXPECT_EQ(e, sp::Elbow::kRight);
  EXPECT_FALSE(spr::parseElbow("Left", &e));
  EXPECT_FALSE(spr::parseElbow("up", &e));
}

// ---- the core pipeline as the node runs it ------------------------------------------------

namespace {
/// The node's limits for the reference arm (config/mr_401_600.yaml), rad based.
sp::JointLimits nodeLimits() {
  sp::JointLimits l;
  l.max_velocity = {sp::degToRad(90.0), sp::degToRad(120.0)};
  l.max_acceleration = {sp::degToRad(180.0), sp::degToRad(240.0)};
  return l;
}
independent_check::Arm armWith(const sp::JointLimits& l) {
  independent_check::Arm arm;
  for (int k = 0; k < 2; ++k) {
    arm.max_velocity[k] = l.max_velocity[k];
    arm.max_acceleration[k] = l.max_acceleration[k];
  }
  return arm;
}
}  // namespace

// Grid path -> smoothPath (shortenPath, blendPath, timeParameterize) -> samples -> message, on
// the reference case: checked by the independent checker, exact endpoints at rest, and faster
// than any stop-at-every-waypoint motion along the grid path (the old node law).
TEST(CorePipeline, ReferenceCaseIsValidAndFasterThanStoppingAtEveryWaypoint) {
  sp::PlannerConfig cfg;  // the reference arm, 6 deg grid
  sp::Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
  const std::vector<sp::CircleObstacle> circles{{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(planner.setObstacles(circles.data(), circles.size()), sp::Status::kOk);
  const sp::JointVector start(sp::degToRad(-117.0), sp::degToRad(-117.0)), goal(sp::degToRad(117.0), sp::degToRad(117.0));
  sp::PathResult<> path;
  ASSERT_EQ(planner.plan(start, goal, &path), sp::Status::kOk);
  sp::SmoothedPath sm;
  sp::smoothPath(planner.cspace(), path.waypoints, nodeLimits(), &sm);
  ASSERT_EQ(sm.status, sp::Status::kOk) << sm.failed_stage;
  EXPECT_GT(sm.blend_stats.blended, 0u);
  sp::Buffer<sp::TrajectoryState, 0> samples;
  ASSERT_EQ(sp::sampleTrajectory(sm.trajectory, 0.004, &samples), sp::Status::kOk);
  const auto msg = spr::toMessage(samples.data(), samples.size(), {"a", "b"}, "base");
  ASSERT_EQ(msg.points.size(), samples.size());
  EXPECT_EQ(msg.joint_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(msg.header.frame_id, "base");
  EXPECT_EQ(msg.points.front().positions, (std::vector<double>{start.x(), start.y()}));
  EXPECT_EQ(msg.points.back().positions, (std::vector<double>{goal.x(), goal.y()}));
  EXPECT_NEAR(msg.points.back().time_from_start.toSec(), sm.trajectory.duration(), 1e-9);
  for (std::size_t i = 1; i < msg.points.size(); ++i)
    EXPECT_LE((msg.points[i].time_from_start - msg.points[i - 1].time_from_start).toSec(), 0.004 + 1e-9);
  const independent_check::Arm arm = armWith(nodeLimits());
  std::vector<independent_check::Disc> discs;
  for (const auto& c : circles) discs.push_back({c.x, c.y, c.radius});
  EXPECT_EQ(independent_check::checkTrajectory(msg, arm, discs), "");
  std::vector<std::array<double, 2>> grid_path;
  for (const auto& q : path.waypoints) grid_path.push_back({q.x(), q.y()});
  const double bound = independent_check::stopAtEveryCornerLowerBound(grid_path, arm);
  std::printf("reference case, node limits: %.4f s, %zu points at 0.004 s; stopping at every grid corner >= %.4f s\n",
              sm.trajectory.duration(), msg.points.size(), bound);
  EXPECT_LT(sm.trajectory.duration(), bound);
}

TEST(CorePipeline, OnePointPathIsOneSampleAtRest) {
  sp::PlannerConfig cfg;
  sp::Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
  sp::PathResult<> path;
  const sp::JointVector q(0.3, 0.4);
  ASSERT_EQ(planner.plan(q, q, &path), sp::Status::kOk);
  sp::SmoothedPath sm;
  sp::smoothPath(planner.cspace(), path.waypoints, nodeLimits(), &sm);
  ASSERT_EQ(sm.status, sp::Status::kOk) << sm.failed_stage;
  EXPECT_EQ(sm.trajectory.duration(), 0.0);
  sp::Buffer<sp::TrajectoryState, 0> samples;
  ASSERT_EQ(sp::sampleTrajectory(sm.trajectory, 0.004, &samples), sp::Status::kOk);
  const auto msg = spr::toMessage(samples.data(), samples.size(), {"a", "b"}, "base");
  ASSERT_EQ(msg.points.size(), 1u);
  EXPECT_EQ(msg.points[0].positions, (std::vector<double>{0.3, 0.4}));
  EXPECT_EQ(msg.points[0].velocities, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(independent_check::checkTrajectory(msg, armWith(nodeLimits()), {}), "");
}

TEST(CorePipeline, BadLimitsFailInTimeParameterisation) {
  sp::PlannerConfig cfg;
  sp::Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
  sp::PathResult<> path;
  ASSERT_EQ(planner.plan(sp::JointVector(-1.0, -1.0), sp::JointVector(1.0, 1.0), &path), sp::Status::kOk);
  sp::JointLimits bad = nodeLimits();
  bad.max_acceleration[1] = 0.0;
  sp::SmoothedPath sm;
  sp::smoothPath(planner.cspace(), path.waypoints, bad, &sm);
  EXPECT_EQ(sm.status, sp::Status::kInvalidArgument);
  EXPECT_EQ(sm.failed_stage, "time parameterisation");
  bad = nodeLimits();
  bad.max_velocity[0] = kInf;
  EXPECT_EQ(sp::validate(bad), sp::Status::kInvalidArgument);
}

namespace {
/// The reference case's grid path (K1, K2, cell 1 -> cell 1600 at 6 deg) on `planner`.
void planReference(sp::Planner<>* planner, sp::PathResult<>* path) {
  ASSERT_EQ(planner->configure(sp::PlannerConfig{}), sp::Status::kOk);
  const std::vector<sp::CircleObstacle> circles{{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(planner->setObstacles(circles.data(), circles.size()), sp::Status::kOk);
  ASSERT_EQ(planner->plan(sp::JointVector(sp::degToRad(-117.0), sp::degToRad(-117.0)),
                          sp::JointVector(sp::degToRad(117.0), sp::degToRad(117.0)), path),
            sp::Status::kOk);
}

/// A stop predicate that fires from its `fire_at`-th poll on (0 = the first), counting polls.
struct CountingStop {
  std::size_t fire_at = 0, polls = 0;
  static bool fn(void* ctx) {
    auto* c = static_cast<CountingStop*>(ctx);
    return c->polls++ >= c->fire_at;
  }
};
}  // namespace

// planning_timeout inside the trajectory layer: a stop at any poll ends smoothPath with kStopped
// and the stage it came in; every stage can be the one; a stop that never fires changes nothing.
TEST(CorePipeline, AStopEndsTheStageItComesIn) {
  sp::Planner<> planner;
  sp::PathResult<> path;
  planReference(&planner, &path);
  if (HasFatalFailure()) return;
  sp::SmoothedPath plain;
  sp::smoothPath(planner.cspace(), path.waypoints, nodeLimits(), &plain);
  ASSERT_EQ(plain.status, sp::Status::kOk);

  const std::vector<std::string> order{"shortening", "blending", "time parameterisation"};
  std::set<std::string> seen;
  std::size_t last_stage = 0, fire_at = 0;
  for (;; ++fire_at) {
    ASSERT_LT(fire_at, 100000u) << "the stop was never polled to the end";
    CountingStop counter{fire_at, 0};
    sp::SmoothedPath sm;
    sp::smoothPath(planner.cspace(), path.waypoints, nodeLimits(), &sm, sp::StopPredicate{&CountingStop::fn, &counter});
    if (sm.status == sp::Status::kOk) {
      EXPECT_EQ(sm.trajectory.duration(), plain.trajectory.duration());
      EXPECT_EQ(sm.smoothed.size(), plain.smoothed.size());
      break;
    }
    ASSERT_EQ(sm.status, sp::Status::kStopped) << "fire_at " << fire_at;
    const auto stage = std::find(order.begin(), order.end(), sm.failed_stage);
    ASSERT_NE(stage, order.end()) << sm.failed_stage;
    const std::size_t k = static_cast<std::size_t>(stage - order.begin());
    EXPECT_GE(k, last_stage) << "fire_at " << fire_at;  // later stops come in later stages
    last_stage = k;
    seen.insert(sm.failed_stage);
  }
  EXPECT_EQ(seen.size(), 3u) << "a stage that never polls the stop";
  std::printf("trajectory layer on the reference path: %zu polls of the stop predicate\n", fire_at);
  EXPECT_GT(fire_at, plain.shortcut_stats.checks);  // at least one poll per motion check
}

// ---- the plan service's answer: sampled while serialised, a PlanResponse on the wire -------

namespace {
std::vector<std::uint8_t> bytesOf(const ros::SerializedMessage& m) {
  return std::vector<std::uint8_t>(m.buf.get(), m.buf.get() + m.num_bytes);
}

/// A reply with every field set, and the same answer as the generated message built the
/// straightforward way (sampleTrajectory, then toMessage).
void fullReply(const sp::Trajectory<>& tr, double period, spr::PlanReply* reply, scara_planner::PlanResponse* msg) {
  scara_planner::PlanResponse& f = reply->fields;
  f.success = true;
  f.error_code = scara_planner::PlanResponse::OK;
  f.message = "ok: a message with some text";
  f.cell_ids = {1, 42, 1600};
  f.planning_time = 1.25e-5;
  f.total_planning_time = 3.5e-4;  // a value of its own: a field written out of place fails
  f.obstacles_header.seq = 7;
  f.obstacles_header.stamp = ros::Time(4242, 17);
  f.obstacles_header.frame_id = "world";
  f.trajectory.header.seq = 3;  // kept: setTrajectory sets the frame only
  ASSERT_EQ(reply->setTrajectory(tr, period, {"j1", "j2"}, "base"), sp::Status::kOk);
  *msg = f;
  sp::Buffer<sp::TrajectoryState, 0> samples;
  ASSERT_EQ(sp::sampleTrajectory(tr, period, &samples), sp::Status::kOk);
  msg->trajectory = spr::toMessage(samples.data(), samples.size(), {"j1", "j2"}, "base");
  msg->trajectory.header.seq = 3;
}
}  // namespace

TEST(PlanReply, SerialisesToTheBytesOfThePlanResponseMessage) {
  sp::Planner<> planner;
  sp::PathResult<> path;
  planReference(&planner, &path);
  if (HasFatalFailure()) return;
  sp::SmoothedPath sm;
  sp::smoothPath(planner.cspace(), path.waypoints, nodeLimits(), &sm);
  ASSERT_EQ(sm.status, sp::Status::kOk) << sm.failed_stage;
  const double T = sm.trajectory.duration();
  for (double period : {0.004, 0.001, T / 5.0, 0.1, 10.0}) {
    spr::PlanReply reply;
    scara_planner::PlanResponse msg;
    fullReply(sm.trajectory, period, &reply, &msg);
    EXPECT_EQ(reply.pointCount(), msg.trajectory.points.size()) << "period " << period;
    EXPECT_EQ(ros::serialization::serializationLength(reply), ros::serialization::serializationLength(msg))
        << "period " << period;
    const auto got = bytesOf(ros::serialization::serializeServiceResponse(true, reply));
    const auto want = bytesOf(ros::serialization::serializeServiceResponse(true, msg));
    ASSERT_EQ(got.size(), want.size()) << "period " << period;
    EXPECT_TRUE(got == want) << "period " << period;
    // And what a client reads back is that message, point for point.
    scara_planner::PlanResponse back;
    ros::serialization::IStream in(const_cast<std::uint8_t*>(got.data()) + 5, static_cast<std::uint32_t>(got.size() - 5));
    ros::serialization::deserialize(in, back);
    EXPECT_EQ(back, msg) << "period " << period;
    EXPECT_EQ(spr::toMessage(reply), msg) << "period " << period;
  }
  EXPECT_GT(sp::sampleCount(sm.trajectory, 0.004), 1000u);  // the node's default: over a thousand points
}

TEST(PlanReply, UnsampledAnswersAndRefusedPeriodsAreThePlainMessage) {
  spr::PlanReply reply;
  reply.fields.success = false;
  reply.fields.error_code = scara_planner::PlanResponse::NO_PATH;
  reply.fields.message = "no_path: no collision-free path on the grid";
  const auto got = bytesOf(ros::serialization::serializeServiceResponse(true, reply));
  const auto want = bytesOf(ros::serialization::serializeServiceResponse(true, reply.fields));
  EXPECT_TRUE(got == want);
  EXPECT_EQ(reply.pointCount(), 0u);
  sp::Trajectory<> tr;
  EXPECT_EQ(reply.setTrajectory(tr, 0.0, {"a", "b"}, "base"), sp::Status::kInvalidArgument);
  EXPECT_EQ(reply.setTrajectory(tr, -1.0, {"a", "b"}, "base"), sp::Status::kInvalidArgument);
  EXPECT_FALSE(reply.sampled);
  EXPECT_TRUE(bytesOf(ros::serialization::serializeServiceResponse(true, reply)) == want);
}

TEST(PlanReply, IsThePlanServicesResponseType) {
  namespace mt = ros::message_traits;
  namespace st = ros::service_traits;
  EXPECT_STREQ(mt::md5sum<spr::PlanReply>(), mt::md5sum<scara_planner::PlanResponse>());
  EXPECT_STREQ(mt::datatype<spr::PlanReply>(), "scara_planner/PlanResponse");
  EXPECT_STREQ(mt::definition<spr::PlanReply>(), mt::definition<scara_planner::PlanResponse>());
  EXPECT_STREQ(st::md5sum<spr::PlanReply>(), st::md5sum<scara_planner::Plan>());
  EXPECT_STREQ(st::md5sum<spr::PlanReply>(), st::md5sum<scara_planner::PlanRequest>());
  EXPECT_STREQ(st::datatype<spr::PlanReply>(), "scara_planner/Plan");
}

// ---- C-space grid and markers ---------------------------------------------------------------

TEST(CSpaceGrid, LayoutMatchesCellIdsAndCollidingCentresAreBlocked) {
  sp::PlannerConfig cfg;  // the reference arm, 6 deg grid
  sp::Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
  const std::vector<sp::CircleObstacle> circles{{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  ASSERT_EQ(planner.setObstacles(circles.data(), circles.size()), sp::Status::kOk);
  spr::CSpaceLayout layout;
  const auto grid = spr::cspaceToOccupancyGrid(planner.cspace(), {1, 2, 1600}, layout, "base", ros::Time(1.0));
  ASSERT_EQ(grid.info.width, 40u);
  ASSERT_EQ(grid.info.height, 40u);
  EXPECT_NEAR(grid.info.resolution, 1.0 / 40.0, 1e-7);
  EXPECT_EQ(grid.data[0], spr::kPathCellValue);
  EXPECT_EQ(grid.data[1], spr::kPathCellValue);
  EXPECT_EQ(grid.data[1599], spr::kPathCellValue);
  const std::vector<independent_check::Disc> discs{{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  independent_check::Arm arm;
  int blocked = 0;
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 40; ++col) {
      const double q1 = sp::degToRad(-120.0 + 6.0 * col + 3.0), q2 = sp::degToRad(-120.0 + 6.0 * row + 3.0);
      const std::int8_t v = grid.data[row * 40 + col];
      if (v == 100) ++blocked;
      if (independent_check::margin(arm, discs, q1, q2) < 0.0) EXPECT_EQ(v, 100) << "cell " << row * 40 + col + 1;
    }
  }
  EXPECT_GT(blocked, 0);
  const sp::Point2 corner = layout.toDisplay(planner.grid(), sp::JointVector(sp::degToRad(-120), sp::degToRad(-120)));
  EXPECT_NEAR(corner.x(), grid.info.origin.position.x, 1e-12);
  EXPECT_NEAR(corner.y(), grid.info.origin.position.y, 1e-12);
}

TEST(CSpaceGrid, ByObstacleGivesEachBlockedCellItsFirstObstacle) {
  // K1, a box and the fence: each blocked cell carries the value of the first obstacle (in the
  // set's order) whose own C-space blocks it, as maps holding one obstacle each say.
  sp::PlannerConfig cfg;
  sp::Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
  const sp::Point2 fence[4] = {{-0.5, -0.55}, {0.62, -0.55}, {0.62, 0.6}, {-0.5, 0.6}};
  const std::vector<sp::Shape> shapes{sp::Shape::makeCircle(0.35, 0.40, 0.08),
                                      sp::Shape::makeBox(0.20, -0.42, 0.15, 0.08, 0.3), sp::Shape::makeKeepIn(fence, 4)};
  ASSERT_EQ(planner.setObstacles(shapes.data(), shapes.size()), sp::Status::kOk);
  spr::CSpaceLayout layout;
  const auto grid = spr::cspaceByObstacle(planner.cspace(), layout, "base", ros::Time(1.0));
  ASSERT_EQ(grid.data.size(), 1600u);
  std::vector<std::vector<bool>> alone;
  for (const sp::Shape& shape : shapes) {
    sp::Planner<> one;
    ASSERT_EQ(one.configure(cfg), sp::Status::kOk);
    ASSERT_EQ(one.setObstacles(&shape, 1), sp::Status::kOk);
    std::vector<bool> cells(1600);  // by map index, row * 40 + col
    for (int row = 0; row < 40; ++row)
      for (int col = 0; col < 40; ++col) cells[row * 40 + col] = one.cspace().blocked(sp::Cell{col, row});
    alone.push_back(cells);
  }
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 1600; ++i) {
    std::int8_t want = 0;
    for (std::size_t k = 0; k < shapes.size(); ++k)
      if (alone[k][i]) {
        want = spr::obstacleCellValue(k);
        ++counts[k];
        break;
      }
    EXPECT_EQ(grid.data[i], want) << "cell " << i + 1;
    EXPECT_EQ(grid.data[i] != 0, planner.cspace().blocked(sp::Cell{i % 40, i / 40})) << "cell " << i + 1;
  }
  for (int k = 0; k < 3; ++k) EXPECT_GT(counts[k], 0) << "obstacle " << k;
  EXPECT_NE(spr::obstacleCellValue(0), spr::obstacleCellValue(1));
  EXPECT_NE(spr::obstacleCellValue(1), spr::obstacleCellValue(2));
  // A set too large to colour: blocked cells are 100.
  std::vector<sp::CircleObstacle> many;
  for (std::size_t i = 0; i <= spr::kMaxColouredObstacles; ++i) many.push_back({0.35 + 1e-4 * i, 0.40, 0.05});
  ASSERT_EQ(planner.setObstacles(many.data(), many.size()), sp::Status::kOk);
  const auto plain = spr::cspaceByObstacle(planner.cspace(), layout, "base", ros::Time(1.0));
  for (int i = 0; i < 1600; ++i) EXPECT_EQ(plain.data[i], planner.cspace().blocked(sp::Cell{i % 40, i / 40}) ? 100 : 0);
}

TEST(Markers, ShowObstaclesArmTraceAndPath) {
  sp::PlannerConfig cfg;
  sp::Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
  const std::vector<sp::CircleObstacle> circles{{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}};
  // Free of obstacles: the straight line, timed by the core.
  sp::PathResult<> path;
  ASSERT_EQ(planner.plan(sp::JointVector(-1.0, -1.0), sp::JointVector(1.0, 1.0), &path), sp::Status::kOk);
  sp::SmoothedPath sm;
  sp::smoothPath(planner.cspace(), path.waypoints, nodeLimits(), &sm);
  ASSERT_EQ(sm.status, sp::Status::kOk);
  const sp::Trajectory<>& traj = sm.trajectory;
  const std::vector<std::uint32_t> cells{1, 2};
  spr::SceneView scene;
  scene.robot = &cfg.robot;
  const std::vector<sp::Shape> shapes = spr::shapesFromCircles(circles);
  scene.obstacles = &shapes;
  scene.trajectory = &traj;
  scene.cell_ids = &cells;
  scene.grid = &planner.grid();
  spr::MarkerStyle style;
  const auto markers = spr::makeMarkers(scene, style, "base", ros::Time(2.0));
  std::map<std::string, int> count;
  for (const auto& m : markers.markers) ++count[m.ns];
  EXPECT_EQ(markers.markers.front().action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(count["obstacles"], 2);
  EXPECT_EQ(count["arm_poses"], 1);
  EXPECT_EQ(count["tool_trace"], 1);
  EXPECT_EQ(count["cspace_path"], 1);
  for (const auto& m : markers.markers) {
    if (m.ns == "obstacles" && m.id == 0) {
      EXPECT_EQ(m.type, visualization_msgs::Marker::CYLINDER);
      EXPECT_EQ(m.pose.position.x, 0.35);
      EXPECT_EQ(m.scale.x, 0.16);
    }
    if (m.ns == "arm_poses") EXPECT_EQ(m.points.size(), 4u * style.arm_poses);
    if (m.ns == "tool_trace") {
      double x, y;
      independent_check::Arm arm;
      independent_check::tip(arm, 1.0, 1.0, &x, &y);
      EXPECT_NEAR(m.points.back().x, x, 1e-12);
      EXPECT_NEAR(m.points.back().y, y, 1e-12);
    }
  }
}

// Many obstacles: at most max_obstacle_markers cylinders, the ones nearest to the base, each
// with its circle's 0-based index as id; a text marker says how many are left out; a cached
// copy gives the same markers with the new stamp.
TEST(Markers, ManyObstaclesDrawTheNearestAndSayHowManyAreNot) {
  std::vector<sp::CircleObstacle> circles;
  for (int i = 0; i < 5000; ++i) {
    const double a = 0.37 * i, rho = 0.1 + 0.9 * ((i * 7919) % 5000) / 5000.0;
    circles.push_back({rho * std::cos(a), rho * std::sin(a), 0.005});
  }
  spr::MarkerStyle style;
  style.max_obstacle_markers = 2000;
  const std::vector<sp::Shape> shapes = spr::shapesFromCircles(circles);
  const auto markers = spr::obstacleMarkers(shapes, style, "base", ros::Time(3.0));
  ASSERT_EQ(markers.size(), 2001u);
  std::set<int> drawn;
  double farthest_drawn = 0.0;
  for (const auto& m : markers) {
    if (m.ns != "obstacles") continue;
    ASSERT_EQ(m.type, visualization_msgs::Marker::CYLINDER);
    const sp::CircleObstacle& c = circles.at(static_cast<std::size_t>(m.id));
    EXPECT_EQ(m.pose.position.x, c.x);
    EXPECT_EQ(m.pose.position.y, c.y);
    drawn.insert(m.id);
    farthest_drawn = std::max(farthest_drawn, std::hypot(c.x, c.y));
  }
  ASSERT_EQ(drawn.size(), 2000u);
  for (std::size_t i = 0; i < circles.size(); ++i)
    if (!drawn.count(static_cast<int>(i))) EXPECT_GE(std::hypot(circles[i].x, circles[i].y), farthest_drawn) << i;
  EXPECT_EQ(markers.back().ns, "obstacles_not_drawn");
  EXPECT_NE(markers.back().text.find("3000 of 5000 obstacles not drawn"), std::string::npos) << markers.back().text;

  spr::SceneView scene;
  scene.obstacle_markers = &markers;
  const auto array = spr::makeMarkers(scene, style, "base", ros::Time(4.0));
  ASSERT_EQ(array.markers.size(), markers.size() + 1);
  for (std::size_t i = 0; i < markers.size(); ++i) {
    EXPECT_EQ(array.markers[i + 1].id, markers[i].id);
    EXPECT_EQ(array.markers[i + 1].ns, markers[i].ns);
    EXPECT_EQ(array.markers[i + 1].header.stamp, ros::Time(4.0));
  }
  style.max_obstacle_markers = 10000;  // all drawn: no text
  EXPECT_EQ(spr::obstacleMarkers(shapes, style, "base", ros::Time(3.0)).size(), 5000u);
}

TEST(ObstacleHeights, ZeroAndInfinityMeanFullHeightNegativeAndNaNAreRejected) {
  scara_planner::Workcell msg;
  scara_planner::Circle c;
  c.x = 0.5;
  c.radius = 0.1;
  for (double h : {0.0, kInf, 0.07}) {
    c.height = h;
    msg.circles = {c};
    msg.polygons = {polygonMsg({{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.2}})};
    msg.polygons[0].height = h;
    std::vector<sp::Shape> out;
    std::string error;
    ASSERT_EQ(spr::workcellFromMessage(msg, spr::PlanarTransform{}, 10, &out, &error), sp::Status::kOk) << error;
    ASSERT_EQ(out.size(), 2u);
    const double expected = h == 0.0 ? kInf : h;
    EXPECT_EQ(out[0].height, expected);
    EXPECT_EQ(out[1].height, expected);
    scara_planner::CircleObstacles circles;
    circles.circles = {c};
    ASSERT_EQ(spr::shapesFromMessage(circles, spr::PlanarTransform{}, 10, &out, &error), sp::Status::kOk) << error;
    EXPECT_EQ(out.at(0).height, expected);
  }
  for (double h : {-0.01, kNaN, -kInf}) {
    std::vector<sp::Shape> out(1, sp::Shape::makeCircle(9, 9, 1));
    std::string error;
    c.height = h;
    msg.circles = {c};
    msg.polygons.clear();
    EXPECT_EQ(spr::workcellFromMessage(msg, spr::PlanarTransform{}, 10, &out, &error), sp::Status::kInvalidObstacle);
    EXPECT_NE(error.find("circle 0 height"), std::string::npos) << error;
    EXPECT_EQ(out.size(), 1u);
    c.height = 0.0;
    msg.circles = {c};
    msg.polygons = {polygonMsg({{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.2}})};
    msg.polygons[0].height = h;
    EXPECT_EQ(spr::workcellFromMessage(msg, spr::PlanarTransform{}, 10, &out, &error), sp::Status::kInvalidObstacle);
    EXPECT_NE(error.find("polygons[0] height"), std::string::npos) << error;
  }
}

TEST(ThirdAxisMessage, SamplesEveryPeriodPlusTheEndWithThreeJoints) {
  // A real three-axis plan from the core (the node's call), then its message.
  sp::PlannerConfig cfg;
  sp::ThirdAxis axis;
  axis.arm_bottom_z = 0.23;
  axis.z_min = 0.0;
  axis.z_max = 0.2;
  axis.tool_radius = 0.01;
  cfg.cspace.link_underside_z = axis.arm_bottom_z;
  sp::Planner<> planner;
  ASSERT_EQ(planner.configure(cfg), sp::Status::kOk);
  std::vector<sp::Shape> shapes{sp::Shape::makeCircle(0.6, 0.0, 0.05)};
  shapes[0].height = 0.05;
  ASSERT_EQ(planner.setObstacles(shapes.data(), shapes.size()), sp::Status::kOk);
  sp::ThirdAxisResult r;
  const sp::JointVector start(-0.7, 0.0), goal(0.7, 0.0);
  ASSERT_EQ(sp::planThirdAxis(planner, shapes.data(), shapes.size(), axis, start, 0.0, goal, 0.02, sp::JerkLimits{},
                              sp::defaultZLimits(), sp::ThirdAxisOptions{}, &r),
            sp::Status::kOk);
  const double period = 0.01;
  const auto msg = spr::toMessage(r.motion, period, spr::JointNames{"a", "b"}, "z", "base");
  EXPECT_EQ(msg.joint_names, (std::vector<std::string>{"a", "b", "z"}));
  EXPECT_EQ(msg.header.frame_id, "base");
  const double T = r.motion.duration();
  ASSERT_EQ(msg.points.size(), static_cast<std::size_t>(std::ceil(T / period)) + 1);
  for (std::size_t i = 0; i + 1 < msg.points.size(); ++i)
    EXPECT_NEAR(msg.points[i].time_from_start.toSec(), static_cast<double>(i) * period, 1e-9);
  EXPECT_NEAR(msg.points.back().time_from_start.toSec(), T, 1e-9);
  EXPECT_NEAR(msg.points.front().positions[0], start.x(), 1e-12);
  EXPECT_NEAR(msg.points.back().positions[1], goal.y(), 1e-12);
  EXPECT_NEAR(msg.points.front().positions[2], 0.0, 1e-12);
  EXPECT_NEAR(msg.points.back().positions[2], 0.02, 1e-12);
  double peak = 0.0;
  for (const auto& p : msg.points) {
    ASSERT_EQ(p.positions.size(), 3u);
    ASSERT_EQ(p.velocities.size(), 3u);
    ASSERT_EQ(p.accelerations.size(), 3u);
    peak = std::max(peak, p.positions[2]);
  }
  EXPECT_NEAR(peak, r.motion.z.peak, 1e-9);
}
