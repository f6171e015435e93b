// rostest client: 10 000 circles of radius 5 mm filling the reference obstacles K1 and K2
// (bench/many_circles.hpp). The plan is checked against all 10 000 circles by the independent
// checker; the node keeps answering concurrent calls, and a new set of 10 000 is taken whole
// while plans go on; at most max_obstacle_markers cylinders
// are drawn and the rest are counted in a text marker; a planning_timeout far below what the
// pipeline needs ends every plan with STOPPED and names the stage. Times are printed, never
// asserted (bench/README.md has the figures).
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <thread>

#include "many_circles.hpp"
#include "test_helpers.hpp"

using independent_check::Disc;
using scara_planner::Plan;
using scara_planner::PlanResponse;
using test_helpers::jointRequest;
using test_helpers::kDeg;

namespace {

class ManyObstacles : public ::testing::Test {
 protected:
  void SetUp() override {
    const unsigned long long seed =
        std::getenv("SCARA_TEST_SEED") ? std::strtoull(std::getenv("SCARA_TEST_SEED"), nullptr, 10) : 22;
    std::printf("many obstacles: seed %llu (set SCARA_TEST_SEED to replay)\n", seed);
    for (const auto& c : many_circles::fillDiscs(many_circles::referenceDiscs(), 10000, 0.005, seed))
      discs_.push_back({c.x, c.y, c.radius});
    obstacles_pub_ = nh_.advertise<scara_planner::CircleObstacles>("obstacles", 2);
    plan_ = nh_.serviceClient<Plan>("plan");
    ASSERT_TRUE(plan_.waitForExistence(ros::Duration(30.0)));
    ASSERT_TRUE(test_helpers::waitForSubscribers(obstacles_pub_));
    arm_ = test_helpers::armFromParameters("/scara_planner");
    ASSERT_TRUE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage(discs_), 60.0));
  }

  ros::NodeHandle nh_;
  ros::Publisher obstacles_pub_;
  ros::ServiceClient plan_;
  independent_check::Arm arm_;
  std::vector<Disc> discs_;
  const std::vector<double> start_{-117 * kDeg, -117 * kDeg}, goal_{117 * kDeg, 117 * kDeg};
};

TEST_F(ManyObstacles, PlanIsValidAgainstEveryCircleAndTheNodeKeepsAnswering) {
  Plan srv = jointRequest(start_, goal_);
  ASSERT_TRUE(plan_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const auto& traj = srv.response.trajectory;
  ASSERT_FALSE(traj.points.empty());
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(traj.points.front().positions[k], start_[k], 1e-12);
    EXPECT_NEAR(traj.points.back().positions[k], goal_[k], 1e-12);
  }
  EXPECT_EQ(independent_check::checkTrajectory(traj, arm_, discs_), "");
  EXPECT_GE(srv.response.total_planning_time, srv.response.planning_time);
  std::printf("10 000 circles: %.4f s, %zu points; search %.3f ms, whole plan %.3f ms (%s)\n",
              traj.points.back().time_from_start.toSec(), traj.points.size(), srv.response.planning_time * 1e3,
              srv.response.total_planning_time * 1e3, srv.response.message.c_str());

  // Concurrent calls (valid plans and an invalid request) all get their answer.
  std::atomic<int> answered{0}, right{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t) {
    threads.emplace_back([&, t] {
      ros::ServiceClient client = nh_.serviceClient<Plan>("plan");
      Plan s = t == 2 ? jointRequest({std::numeric_limits<double>::quiet_NaN(), 0.0}, goal_)
                      : jointRequest(start_, {goal_[0], goal_[1] - 6 * t * kDeg});
      if (!client.call(s)) return;
      ++answered;
      if (t == 2 ? s.response.error_code == PlanResponse::INVALID_ARGUMENT
                 : s.response.success && independent_check::checkTrajectory(s.response.trajectory, arm_, discs_).empty())
        ++right;
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(answered.load(), 3);
  EXPECT_EQ(right.load(), 3);
}

TEST_F(ManyObstacles, ANewSetIsTakenWholeWhilePlansGoOn) {
  // Another 10 000 circles, K1 and K2 mirrored in y: a trajectory free of one set crosses the
  // other. Plans called while the node builds the new set are answered against one set or the
  // other, never a mix, and each is valid against the set its obstacles_header names.
  std::vector<Disc> mirrored;
  for (const Disc& d : discs_) mirrored.push_back({d.x, -d.y, d.r});
  scara_planner::CircleObstacles msg = test_helpers::obstaclesMessage(mirrored);
  msg.header.stamp = test_helpers::uniqueStamp();
  const ros::Time before = test_helpers::currentObstaclesStamp(plan_);
  ASSERT_NE(before, ros::Time());
  obstacles_pub_.publish(msg);
  int on_before = 0, on_new = 0, checked_before = 0;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(60.0);
  while (on_new == 0 && ros::WallTime::now() < until) {
    Plan srv = jointRequest(start_, goal_);
    ASSERT_TRUE(plan_.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    const ros::Time stamp = srv.response.obstacles_header.stamp;
    ASSERT_TRUE(stamp == before || stamp == msg.header.stamp) << stamp;
    if (stamp == before) {
      ++on_before;
      if (checked_before++ < 3) EXPECT_EQ(independent_check::checkTrajectory(srv.response.trajectory, arm_, discs_), "");
      continue;
    }
    ++on_new;
    EXPECT_EQ(independent_check::checkTrajectory(srv.response.trajectory, arm_, mirrored), "");
    // The sets differ where it matters: this trajectory is not free of the previous set.
    EXPECT_NE(independent_check::checkTrajectory(srv.response.trajectory, arm_, discs_), "");
  }
  ASSERT_EQ(on_new, 1) << "the new set was not taken within 60 s";
  std::printf("new set of 10 000 circles: %d plans answered against the previous set before it was taken\n",
              on_before);
}

TEST_F(ManyObstacles, MarkersStayBoundedAndSayWhatIsNotDrawn) {
  std::mutex m;
  visualization_msgs::MarkerArray markers;
  auto sub = nh_.subscribe<visualization_msgs::MarkerArray>("markers", 2,
                                                            [&](const visualization_msgs::MarkerArray::ConstPtr& msg) {
                                                              std::lock_guard<std::mutex> l(m);
                                                              markers = *msg;
                                                            });
  Plan srv = jointRequest(start_, goal_, /*dry_run=*/false);
  ASSERT_TRUE(plan_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  int cylinders = 0;
  std::string text;
  bool has_trace = false;
  for (int i = 0; i < 500 && !has_trace; ++i) {
    ros::WallDuration(0.02).sleep();
    std::lock_guard<std::mutex> l(m);
    cylinders = 0;
    for (const auto& mk : markers.markers) {
      cylinders += mk.ns == "obstacles";
      has_trace |= mk.ns == "tool_trace";
      if (mk.ns == "obstacles_not_drawn") text = mk.text;
    }
  }
  ASSERT_TRUE(has_trace) << "no markers for the plan";
  int max_markers = 2000;
  ros::NodeHandle("/scara_planner").getParam("max_obstacle_markers", max_markers);
  EXPECT_EQ(cylinders, max_markers);
  EXPECT_NE(text.find(std::to_string(10000 - max_markers) + " of 10000 obstacles not drawn"), std::string::npos) << text;
}

TEST_F(ManyObstacles, PlanningTimeoutBoundsTheWholePlan) {
  ros::NodeHandle hurried_nh("/hurried");
  ros::Publisher pub = hurried_nh.advertise<scara_planner::CircleObstacles>("obstacles", 2);
  ros::ServiceClient hurried = hurried_nh.serviceClient<Plan>("plan");
  ASSERT_TRUE(hurried.waitForExistence(ros::Duration(30.0)));
  ASSERT_TRUE(test_helpers::waitForSubscribers(pub));
  ASSERT_TRUE(test_helpers::publishAndWait(pub, hurried, test_helpers::obstaclesMessage(discs_), 60.0));
  for (int i = 0; i < 5; ++i) {  // the first after new obstacles, and later ones on the same map
    Plan srv = jointRequest(start_, goal_);
    ASSERT_TRUE(hurried.call(srv));
    EXPECT_FALSE(srv.response.success);
    EXPECT_EQ(static_cast<int>(srv.response.error_code), static_cast<int>(PlanResponse::STOPPED))
        << srv.response.message;
    EXPECT_EQ(srv.response.message.rfind("stopped: planning_timeout of 0.0002 s elapsed in ", 0), 0u)
        << srv.response.message;
    EXPECT_TRUE(srv.response.trajectory.points.empty());
    std::printf("planning_timeout 0.2 ms: %s (whole plan %.3f ms)\n", srv.response.message.c_str(),
                srv.response.total_planning_time * 1e3);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "many_obstacles_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
