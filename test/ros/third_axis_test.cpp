// rostest client of the node with a Z axis (z_stroke): three-joint trajectories whose tool is
// never lower than a low obstacle it is over (checked on every point with the core's
// toolMargin, from the test's own shapes and kinematics), the links checked by the independent
// checker, the Z ends validated with the request's field named, obstacle heights validated,
// the planar node unchanged, and set-ups the node must refuse.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <scara_planner/Plan.h>
#include <scara_planner/Workcell.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "scara_planner/third_axis.hpp"  // toolMargin, the core's tool rule
#include "test_helpers.hpp"

using scara_planner::Plan;
using scara_planner::PlanResponse;
using test_helpers::jointRequest;
using test_helpers::kDeg;
namespace sp = scara_planner;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A low wall on the positive x axis from radius 0.1 to 0.7 m, 5 cm high: the tip cannot reach
/// around it (radius >= 0.31 m with the joint limits, angle within +-164 deg), so every route
/// from y < 0 to y > 0 passes over it. A low post, 10 cm high, and a full-height circle.
struct Cell {
  std::vector<sp::Shape> shapes;
  scara_planner::Workcell msg;
};

Cell lowCell() {
  Cell c;
  const std::vector<std::array<double, 2>> wall{{0.1, -0.02}, {0.7, -0.02}, {0.7, 0.02}, {0.1, 0.02}};
  scara_planner::PolygonObstacle p;
  std::vector<sp::Point2> v;
  for (const auto& q : wall) {
    geometry_msgs::Point g;
    g.x = q[0];
    g.y = q[1];
    p.vertices.push_back(g);
    v.emplace_back(q[0], q[1]);
  }
  p.height = 0.05;
  c.msg.polygons.push_back(p);
  scara_planner::Circle post;
  post.x = 0.564;
  post.y = 0.205;
  post.radius = 0.03;
  post.height = 0.1;
  scara_planner::Circle tall;
  tall.x = 0.20;
  tall.y = -0.42;
  tall.radius = 0.06;
  tall.height = 0.0;  // the message default: full height
  c.msg.circles = {post, tall};
  // The same cell as core shapes, built here (not by the node's converter), in message order.
  sp::Shape s = sp::Shape::makeCircle(post.x, post.y, post.radius);
  s.height = post.height;
  c.shapes.push_back(s);
  c.shapes.push_back(sp::Shape::makeCircle(tall.x, tall.y, tall.radius));  // height +inf
  s = sp::Shape::makePolygon(v.data(), v.size(), sp::ShapeKind::kPolygon);
  s.height = p.height;
  c.shapes.push_back(s);
  return c;
}

class ThirdAxis : public ::testing::Test {
 protected:
  void SetUp() override {
    workcell_pub_ = nh_.advertise<scara_planner::Workcell>("workcell", 10);
    plan_ = nh_.serviceClient<Plan>("plan");
    ASSERT_TRUE(plan_.waitForExistence(ros::Duration(30.0)));
    ASSERT_TRUE(test_helpers::waitForSubscribers(workcell_pub_));
    arm_ = test_helpers::armFromParameters("/scara_planner");
    ros::NodeHandle pnh("/scara_planner");
    std::vector<double> stroke;
    ASSERT_TRUE(pnh.getParam("z_stroke", stroke));
    ASSERT_EQ(stroke.size(), 2u);
    z_min_ = stroke[0];
    z_max_ = stroke[1];
    ASSERT_TRUE(pnh.getParam("tool_radius", tool_radius_));
    ASSERT_TRUE(pnh.getParam("z_max_velocity_m_s", z_velocity_));
    ASSERT_TRUE(pnh.getParam("z_joint_name", z_name_));
  }
  /// Publishes the workcell (stamped uniquely) until a plan reports it; false if never.
  bool setWorkcell(scara_planner::Workcell msg, double timeout = 3.0) {
    msg.header.stamp = test_helpers::uniqueStamp();
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout);
    for (int i = 0; ros::WallTime::now() < until; ++i) {
      if (i % 10 == 0) workcell_pub_.publish(msg);
      if (test_helpers::currentObstaclesStamp(plan_) == msg.header.stamp) return true;
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }
  static Plan zRequest(std::vector<double> start, std::vector<double> goal, double start_z, double goal_z) {
    Plan srv = jointRequest(std::move(start), std::move(goal));
    srv.request.start_z = start_z;
    srv.request.goal_z = goal_z;
    return srv;
  }
  Plan call(Plan srv) {
    EXPECT_TRUE(plan_.call(srv));
    return srv;
  }

  ros::NodeHandle nh_;
  ros::Publisher workcell_pub_;
  ros::ServiceClient plan_;
  independent_check::Arm arm_;
  double z_min_ = 0.0, z_max_ = 0.0, tool_radius_ = 0.0, z_velocity_ = 0.0;
  std::string z_name_;
};

TEST_F(ThirdAxis, PlanOverLowObstaclesKeepsTheToolAboveThem) {
  const Cell cell = lowCell();
  ASSERT_TRUE(setWorkcell(cell.msg));
  const std::vector<double> start{-40.0 * kDeg, 0.0}, goal{40.0 * kDeg, 0.0};
  const double start_z = 0.0, goal_z = 0.01;
  const Plan srv = call(zRequest(start, goal, start_z, goal_z));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  std::printf("third axis: %s\n", srv.response.message.c_str());
  const auto& traj = srv.response.trajectory;
  ASSERT_EQ(traj.joint_names, (std::vector<std::string>{"joint1", "joint2", z_name_}));
  ASSERT_GE(traj.points.size(), 2u);
  std::size_t over_wall = 0, over_post = 0;
  double prev_t = -1.0;
  for (std::size_t i = 0; i < traj.points.size(); ++i) {
    const auto& p = traj.points[i];
    ASSERT_EQ(p.positions.size(), 3u);
    ASSERT_EQ(p.velocities.size(), 3u);
    ASSERT_EQ(p.accelerations.size(), 3u);
    const double t = p.time_from_start.toSec();
    EXPECT_GT(t, prev_t) << "point " << i;
    prev_t = t;
    const double z = p.positions[2];
    EXPECT_GE(z, z_min_ - 1e-12) << "point " << i;
    EXPECT_LE(z, z_max_ + 1e-12) << "point " << i;
    EXPECT_LE(std::fabs(p.velocities[2]), z_velocity_ * (1.0 + 1e-9)) << "point " << i;
    double x = 0.0, y = 0.0;
    independent_check::tip(arm_, p.positions[0], p.positions[1], &x, &y);
    for (std::size_t k = 0; k < cell.shapes.size(); ++k) {
      const sp::Shape& s = cell.shapes[k];
      const double m = sp::toolMargin(s, sp::Point2(x, y), tool_radius_, 0.0);
      if (!std::isfinite(s.height)) {
        EXPECT_GE(m, -1e-9) << "point " << i << ": the tool meets full-height shape " << k;
      } else if (m < 0.0) {
        EXPECT_GE(z, s.height - 1e-12) << "point " << i << " (t " << t << " s): the tool at z " << z
                                       << " m over shape " << k << " of height " << s.height;
        (k == 2 ? over_wall : over_post) += 1;
      }
    }
  }
  EXPECT_GT(over_wall, 0u) << "the route must pass over the wall (the check above would be empty)";
  std::printf("third axis: %zu points, %zu over the wall, %zu over the post\n", traj.points.size(), over_wall,
              over_post);
  // Exact ends, at rest.
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(traj.points.front().positions[k], start[k], 1e-9);
    EXPECT_NEAR(traj.points.back().positions[k], goal[k], 1e-9);
  }
  EXPECT_NEAR(traj.points.front().positions[2], start_z, 1e-12);
  EXPECT_NEAR(traj.points.back().positions[2], goal_z, 1e-12);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(traj.points.front().velocities[k], 0.0, 1e-9);
    EXPECT_NEAR(traj.points.back().velocities[k], 0.0, 1e-9);
  }
  // The links against the full-height circle, by the independent checker (the low shapes are
  // below the arm: arm_bottom_z 0.23 m).
  trajectory_msgs::JointTrajectory xy = traj;
  xy.joint_names.resize(2);
  for (auto& p : xy.points) {
    p.positions.resize(2);
    p.velocities.resize(2);
    p.accelerations.resize(2);
  }
  EXPECT_EQ(independent_check::checkTrajectory(xy, arm_, {{0.20, -0.42, 0.06}}), "");
  EXPECT_FALSE(srv.response.cell_ids.empty());
}

TEST_F(ThirdAxis, BadZIsInvalidArgumentNamingTheField) {
  ASSERT_TRUE(setWorkcell(lowCell().msg));
  const std::vector<double> start{-40.0 * kDeg, 0.0}, goal{40.0 * kDeg, 0.0};
  struct Case {
    double start_z, goal_z;
    const char* key;
  };
  for (const Case& c : {Case{0.5, 0.0, "start_z"}, Case{-0.01, 0.0, "start_z"}, Case{kNaN, 0.0, "start_z"},
                        Case{0.0, 0.25, "goal_z"}, Case{0.0, kInf, "goal_z"}}) {
    const Plan srv = call(zRequest(start, goal, c.start_z, c.goal_z));
    EXPECT_FALSE(srv.response.success);
    EXPECT_EQ(srv.response.error_code, PlanResponse::INVALID_ARGUMENT) << srv.response.message;
    EXPECT_NE(srv.response.message.find(c.key), std::string::npos) << srv.response.message;
    EXPECT_TRUE(srv.response.trajectory.points.empty());
  }
  // The tool at the start, over the wall at z 0: in collision, the message naming start_z.
  const Plan srv = call(zRequest({0.0, 0.0}, goal, 0.0, 0.0));
  EXPECT_EQ(srv.response.error_code, PlanResponse::START_IN_COLLISION) << srv.response.message;
  EXPECT_NE(srv.response.message.find("start_z"), std::string::npos) << srv.response.message;
  // Above the wall it is free.
  const Plan above = call(zRequest({0.0, 0.0}, goal, 0.06, 0.0));
  EXPECT_TRUE(above.response.success) << above.response.message;
}

TEST_F(ThirdAxis, BadHeightsAreRejected) {
  ASSERT_TRUE(setWorkcell(lowCell().msg));
  const ros::Time good = test_helpers::currentObstaclesStamp(plan_);
  for (double h : {-1.0, kNaN, -kInf}) {
    scara_planner::Workcell bad = lowCell().msg;
    bad.polygons[0].height = h;
    EXPECT_FALSE(setWorkcell(bad, 0.5)) << "polygon height " << h;
    bad = lowCell().msg;
    bad.circles[0].height = h;
    EXPECT_FALSE(setWorkcell(bad, 0.5)) << "circle height " << h;
  }
  EXPECT_EQ(test_helpers::currentObstaclesStamp(plan_), good);
}

TEST_F(ThirdAxis, PlanarNodeIsUnchangedAndRefusesZ) {
  ros::ServiceClient planar = nh_.serviceClient<Plan>("/planar/plan");
  ASSERT_TRUE(planar.waitForExistence(ros::Duration(30.0)));
  Plan srv = jointRequest({-40.0 * kDeg, 0.0}, {40.0 * kDeg, 0.0});
  ASSERT_TRUE(planar.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.trajectory.joint_names, (std::vector<std::string>{"joint1", "joint2"}));
  EXPECT_EQ(srv.response.trajectory.points.front().positions.size(), 2u);
  srv = jointRequest({-40.0 * kDeg, 0.0}, {40.0 * kDeg, 0.0});
  srv.request.start_z = 0.1;
  ASSERT_TRUE(planar.call(srv));
  EXPECT_EQ(srv.response.error_code, PlanResponse::INVALID_ARGUMENT) << srv.response.message;
  EXPECT_NE(srv.response.message.find("start_z"), std::string::npos) << srv.response.message;
}

TEST_F(ThirdAxis, MarkersDrawTheToolAndHeights) {
  const Cell cell = lowCell();
  ASSERT_TRUE(setWorkcell(cell.msg));
  std::mutex m;
  visualization_msgs::MarkerArray last;
  auto sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      "markers", 10, [&](const visualization_msgs::MarkerArray::ConstPtr& msg) {
        std::lock_guard<std::mutex> l(m);
        last = *msg;
      });
  Plan srv = zRequest({-40.0 * kDeg, 0.0}, {40.0 * kDeg, 0.0}, 0.0, 0.0);
  srv.request.dry_run = false;
  ASSERT_TRUE(plan_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
  std::size_t tools = 0;
  double wall_top = -1.0, post_top = -1.0, peak = 0.0;
  while (ros::WallTime::now() < until) {
    {
      std::lock_guard<std::mutex> l(m);
      tools = 0;
      for (const auto& mk : last.markers) {
        if (mk.ns == "tool") ++tools;
        if (mk.ns == "obstacles" && mk.id == 0) post_top = mk.pose.position.z + 0.5 * mk.scale.z;
        if (mk.ns == "obstacles" && mk.id == 2)
          for (const auto& p : mk.points) wall_top = std::max(wall_top, p.z);
        if (mk.ns == "tool_trace")
          for (const auto& p : mk.points) peak = std::max(peak, p.z);
      }
    }
    if (tools > 0) break;
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_GT(tools, 0u);
  EXPECT_NEAR(post_top, 0.1, 1e-9);
  EXPECT_NEAR(wall_top, 0.05, 1e-9);
  EXPECT_GE(peak, 0.05);  // the trace of the tool's lowest point rises over the wall
}

TEST_F(ThirdAxis, RefusedSetUps) {
  // z_stroke with execution (not supported), and a stroke above arm_bottom_z.
  EXPECT_FALSE(ros::service::waitForService("/z_execute/plan", ros::Duration(3.0)));
  EXPECT_FALSE(ros::service::waitForService("/z_above_arm/plan", ros::Duration(1.0)));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "third_axis_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
