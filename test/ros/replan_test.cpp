// rostest client: simulated execution (joint_states along the trajectory) and replanning when
// new obstacles block the rest of the trajectory being executed. Everything the node sends
// after the obstacles change is checked against them with the independent checker.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <mutex>

#include "test_helpers.hpp"

using independent_check::Disc;
using scara_planner::Plan;
using test_helpers::jointRequest;
using test_helpers::kDeg;

namespace {

struct Recorder {
  std::mutex m;
  std::vector<trajectory_msgs::JointTrajectory> trajectories;
  std::vector<std::pair<ros::WallTime, std::vector<double>>> states;
  std::vector<ros::Time> stamps;
  void onTrajectory(const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
    std::lock_guard<std::mutex> l(m);
    trajectories.push_back(*msg);
  }
  void onState(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard<std::mutex> l(m);
    // joint1 and joint2 by name (the node's joint_states also carry the parked quill).
    std::vector<double> q;
    for (const char* name : {"joint1", "joint2"})
      for (std::size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i)
        if (msg->name[i] == name) q.push_back(msg->position[i]);
    if (q.size() != 2) return;
    states.emplace_back(ros::WallTime::now(), q);
    stamps.push_back(msg->header.stamp);
  }
  std::vector<double> lastState() {
    std::lock_guard<std::mutex> l(m);
    return states.empty() ? std::vector<double>() : states.back().second;
  }
};

class Replan : public ::testing::Test {
 protected:
  void SetUp() override {
    obstacles_pub_ = nh_.advertise<scara_planner::CircleObstacles>("obstacles", 10);
    plan_ = nh_.serviceClient<Plan>("plan");
    ASSERT_TRUE(plan_.waitForExistence(ros::Duration(30.0)));
    ASSERT_TRUE(test_helpers::waitForSubscribers(obstacles_pub_));
    arm_ = test_helpers::armFromParameters("/scara_planner");
    traj_sub_ = nh_.subscribe("planned_trajectory", 10, &Recorder::onTrajectory, &rec_);
    state_sub_ = nh_.subscribe("joint_states", 1000, &Recorder::onState, &rec_);
    ros::WallDuration(0.5).sleep();
  }
  /// Waits until the simulated arm is at rest at q (rad).
  bool waitAt(const std::vector<double>& q, double timeout) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < until) {
      const auto s = rec_.lastState();
      if (s.size() == 2 && std::fabs(s[0] - q[0]) < 1e-9 && std::fabs(s[1] - q[1]) < 1e-9) return true;
      ros::WallDuration(0.02).sleep();
    }
    return false;
  }

  ros::NodeHandle nh_;
  ros::Publisher obstacles_pub_;
  ros::ServiceClient plan_;
  ros::Subscriber traj_sub_, state_sub_;
  Recorder rec_;
  independent_check::Arm arm_;
};

TEST_F(Replan, ObstacleMovingIntoThePathTriggersACollisionFreeReplan) {
  const std::vector<Disc> far{{-0.5, 0.5, 0.03}};
  ASSERT_TRUE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage(far)));
  const std::vector<double> start{-117 * kDeg, -117 * kDeg}, goal{117 * kDeg, 117 * kDeg};
  ASSERT_TRUE(waitAt(start, 5.0)) << "the simulated arm does not start at initial_configuration_deg";

  // The free straight motion: one segment, ~3.1 s with the reference limits.
  Plan srv = jointRequest({}, goal, /*dry_run=*/false);
  ASSERT_TRUE(plan_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(independent_check::checkTrajectory(srv.response.trajectory, arm_, far), "");
  ros::WallDuration(0.3).sleep();
  // An obstacle update that does not touch the path changes nothing.
  std::size_t before;
  {
    std::lock_guard<std::mutex> l(rec_.m);
    before = rec_.trajectories.size();
  }
  const std::vector<Disc> still_far{{-0.5, 0.45, 0.03}};
  obstacles_pub_.publish(test_helpers::obstaclesMessage(still_far));
  ros::WallDuration(0.5).sleep();
  {
    std::lock_guard<std::mutex> l(rec_.m);
    EXPECT_EQ(rec_.trajectories.size(), before) << "replanned although the path stayed free";
  }

  // Now K moves onto the path ahead (the arm passes q = (0, 0), stretched along +X, later).
  const std::vector<Disc> blocking{{-0.5, 0.45, 0.03}, {0.45, 0.0, 0.05}};
  const auto here = rec_.lastState();
  ASSERT_EQ(here.size(), 2u);
  ASSERT_LT(here[0], -20 * kDeg) << "the arm is already too far along for this test";
  ASSERT_GT(independent_check::margin(arm_, blocking, here[0], here[1]), 0.0);
  const ros::WallTime changed = ros::WallTime::now();
  obstacles_pub_.publish(test_helpers::obstaclesMessage(blocking));

  // A new trajectory arrives, starts where the arm was stopped, ends at the goal, is free.
  trajectory_msgs::JointTrajectory replanned;
  for (int i = 0; i < 200 && replanned.points.empty(); ++i) {
    ros::WallDuration(0.01).sleep();
    std::lock_guard<std::mutex> l(rec_.m);
    if (rec_.trajectories.size() > before + 0) replanned = rec_.trajectories.back();
  }
  ASSERT_FALSE(replanned.points.empty()) << "no replanned trajectory";
  EXPECT_EQ(independent_check::checkTrajectory(replanned, arm_, blocking), "");
  EXPECT_NEAR(replanned.points.back().positions[0], goal[0], 1e-12);
  EXPECT_NEAR(replanned.points.back().positions[1], goal[1], 1e-12);
  EXPECT_GT(replanned.points.front().positions[0], here[0] - 1e-9);

  // The arm arrives, and every state it reported after the change is free of the new obstacles.
  ASSERT_TRUE(waitAt(goal, 15.0)) << "the arm did not reach the goal";
  std::lock_guard<std::mutex> l(rec_.m);
  int checked = 0;
  for (const auto& s : rec_.states) {
    if (s.first < changed + ros::WallDuration(0.05)) continue;
    ++checked;
    EXPECT_GE(independent_check::margin(arm_, blocking, s.second[0], s.second[1]), -1e-9);
  }
  EXPECT_GT(checked, 100);
  // No jumps: between consecutive states (by their stamps, so that a late timer on a loaded
  // machine is not mistaken for one) no joint moves faster than its limit.
  for (std::size_t i = 1; i < rec_.states.size(); ++i) {
    const auto& a = rec_.states[i - 1].second;
    const auto& b = rec_.states[i].second;
    const double dt = (rec_.stamps[i] - rec_.stamps[i - 1]).toSec();
    for (int k = 0; k < 2; ++k)
      EXPECT_LE(std::fabs(a[k] - b[k]), arm_.max_velocity[k] * (dt + 2e-3)) << "jump at state " << i;
  }
}

TEST_F(Replan, BlockedGoalStopsTheArmAlongItsPath) {
  ASSERT_TRUE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage({})));
  const std::vector<double> goal{-117 * kDeg, -117 * kDeg};
  Plan srv = jointRequest({}, goal, /*dry_run=*/false);
  ASSERT_TRUE(plan_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const trajectory_msgs::JointTrajectory motion = srv.response.trajectory;
  ros::WallDuration(0.8).sleep();
  // An obstacle on the goal configuration's forearm: no replan is possible.
  double x, y;
  independent_check::tip(arm_, goal[0], goal[1], &x, &y);
  const std::vector<Disc> on_goal{{x, y, 0.03}};
  const auto here = rec_.lastState();
  ASSERT_GT(independent_check::margin(arm_, on_goal, here[0], here[1]), 0.0);
  std::size_t before;
  {
    std::lock_guard<std::mutex> l(rec_.m);
    before = rec_.trajectories.size();
  }
  obstacles_pub_.publish(test_helpers::obstaclesMessage(on_goal));
  // The arm brakes along its path (at most max_velocity / max_acceleration = 0.5 s), then rests.
  ros::WallDuration(1.0).sleep();
  const auto stopped = rec_.lastState();
  ros::WallDuration(0.5).sleep();
  const auto later = rec_.lastState();
  EXPECT_EQ(stopped, later) << "the arm kept moving";
  EXPECT_GE(independent_check::margin(arm_, on_goal, later[0], later[1]), 0.0);
  EXPECT_GT(std::fabs(later[0] - goal[0]), 1e-3) << "the arm reached the blocked goal";
  std::lock_guard<std::mutex> l(rec_.m);
  ASSERT_EQ(rec_.trajectories.size(), before + 1);
  // The published stop runs along the original motion's path (the polyline of its samples) to rest.
  const trajectory_msgs::JointTrajectory& stop = rec_.trajectories.back();
  ASSERT_FALSE(stop.points.empty()) << "expected the stop trajectory";
  EXPECT_EQ(stop.points.back().velocities, (std::vector<double>{0.0, 0.0}));
  EXPECT_LE(std::fabs(stop.points.back().positions[0] - later[0]), 1e-9);
  EXPECT_LE(std::fabs(stop.points.back().positions[1] - later[1]), 1e-9);
  for (const auto& p : stop.points) {
    double d = 1e300;
    for (std::size_t i = 1; i < motion.points.size(); ++i) {
      const auto& a = motion.points[i - 1].positions;
      const auto& b = motion.points[i].positions;
      d = std::min(d, independent_check::segmentDistance(p.positions[0], p.positions[1], a[0], a[1], b[0], b[1]));
    }
    EXPECT_LE(d, 1e-6) << "a stop point off the motion's path";
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "replan_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
