// rostest client: nothing falls back silently. Request shapes (no goal, two goals, an unknown
// elbow with a joint goal, an explicit Cartesian goal at the origin), an empty start without
// joint_states with assume_trajectory_followed false (NO_CURRENT_STATE even after a published
// plan) and true (the published trajectory stands in for the arm), and obstacles that block a
// published trajectory: logged, stopped and replanned only where it is assumed to be followed.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <mutex>

#include "test_helpers.hpp"

using independent_check::Disc;
using scara_planner::Plan;
using scara_planner::PlanResponse;
using test_helpers::jointRequest;
using test_helpers::kDeg;

namespace {

/// One node under test: its topics and service in namespace `ns`, its log lines and the
/// trajectories it publishes.
struct NodeUnderTest {
  std::string ns, name;
  ros::Publisher obstacles;
  ros::ServiceClient plan;
  ros::Subscriber trajectories_sub, log_sub;
  std::mutex m;
  std::vector<trajectory_msgs::JointTrajectory> trajectories;
  std::vector<std::string> logs;

  explicit NodeUnderTest(const std::string& namespace_) : ns(namespace_), name(namespace_ + "/scara_planner") {
    ros::NodeHandle nh(ns.empty() ? "/" : ns);
    obstacles = nh.advertise<scara_planner::CircleObstacles>("obstacles", 10);
    plan = nh.serviceClient<Plan>("plan");
    trajectories_sub = nh.subscribe<trajectory_msgs::JointTrajectory>(
        "planned_trajectory", 10, [this](const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
          std::lock_guard<std::mutex> l(m);
          trajectories.push_back(*msg);
        });
    log_sub = nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::Log::ConstPtr& msg) {
      std::lock_guard<std::mutex> l(m);
      if (msg->name == name) logs.push_back(msg->msg);
    });
  }
  bool ready() {
    if (!plan.waitForExistence(ros::Duration(30.0)) || !test_helpers::waitForSubscribers(obstacles)) return false;
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
    while (trajectories_sub.getNumPublishers() == 0 && ros::WallTime::now() < until) ros::WallDuration(0.01).sleep();
    return trajectories_sub.getNumPublishers() > 0;
  }
  Plan call(Plan srv) {
    EXPECT_TRUE(plan.call(srv));
    return srv;
  }
  std::size_t trajectoryCount() {
    std::lock_guard<std::mutex> l(m);
    return trajectories.size();
  }
  int logsWith(const std::string& text) {
    std::lock_guard<std::mutex> l(m);
    int n = 0;
    for (const auto& s : logs) n += s.find(text) != std::string::npos;
    return n;
  }
};

class Fallbacks : public ::testing::Test {
 protected:
  static void SetUpTestCase() {
    plain_ = new NodeUnderTest("");
    assumed_ = new NodeUnderTest("/assumed");
  }
  static void TearDownTestCase() {
    delete plain_;
    delete assumed_;
  }
  void SetUp() override {
    ASSERT_TRUE(plain_->ready());
    ASSERT_TRUE(assumed_->ready());
    arm_ = test_helpers::armFromParameters("/scara_planner");
    ros::WallDuration(0.3).sleep();  // subscriptions to /rosout and planned_trajectory
  }
  static NodeUnderTest* plain_;
  static NodeUnderTest* assumed_;
  independent_check::Arm arm_;
};
NodeUnderTest* Fallbacks::plain_ = nullptr;
NodeUnderTest* Fallbacks::assumed_ = nullptr;

void expectInvalid(const Plan& srv, const std::string& text) {
  EXPECT_FALSE(srv.response.success);
  EXPECT_EQ(static_cast<int>(srv.response.error_code), static_cast<int>(PlanResponse::INVALID_ARGUMENT))
      << srv.response.message;
  EXPECT_NE(srv.response.message.find(text), std::string::npos) << srv.response.message;
  EXPECT_TRUE(srv.response.trajectory.points.empty());
}

// Runs first (gtest keeps the file order): nothing has been published by either node.
TEST_F(Fallbacks, EmptyStartWithoutJointStatesIsNoCurrentStateBeforeAnyTrajectory) {
  for (NodeUnderTest* node : {plain_, assumed_}) {
    const Plan srv = node->call(jointRequest({}, {0.1, 0.1}));
    EXPECT_FALSE(srv.response.success);
    EXPECT_EQ(static_cast<int>(srv.response.error_code), static_cast<int>(PlanResponse::NO_CURRENT_STATE))
        << node->ns << ": " << srv.response.message;
    EXPECT_GE(srv.response.total_planning_time, 0.0);
  }
}

TEST_F(Fallbacks, RequestShapes) {
  ASSERT_TRUE(test_helpers::publishAndWait(plain_->obstacles, plain_->plan, test_helpers::obstaclesMessage({})));
  // Start only: no goal at all.
  expectInvalid(plain_->call(jointRequest({0.0, 0.0}, {})), "no goal");
  // An unknown elbow is refused with a joint goal too (and with no goal at all).
  Plan srv = jointRequest({0.0, 0.0}, {0.5, 0.5});
  srv.request.elbow = "lefty";
  expectInvalid(plain_->call(srv), "elbow 'lefty'");
  srv = jointRequest({0.0, 0.0}, {});
  srv.request.elbow = "up";
  expectInvalid(plain_->call(srv), "elbow 'up'");
  // Two goals.
  srv = jointRequest({0.0, 0.0}, {0.5, 0.5});
  srv.request.goal_position.x = 0.45;
  expectInvalid(plain_->call(srv), "both goal and goal_position");
  // A known elbow with a joint goal is accepted (it has no effect there).
  srv = jointRequest({0.0, 0.0}, {0.5, 0.5});
  srv.request.elbow = "left";
  srv = plain_->call(srv);
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NEAR(srv.response.trajectory.points.back().positions[1], 0.5, 1e-12);
  // goal_position (0, 0, 0) with an explicit elbow is a Cartesian goal: the base origin, out of
  // this arm's reach (|L1 - L2| = 0.1 m).
  srv = jointRequest({0.0, 0.0}, {});
  srv.request.elbow = "auto";
  srv = plain_->call(srv);
  EXPECT_EQ(static_cast<int>(srv.response.error_code), static_cast<int>(PlanResponse::GOAL_UNREACHABLE))
      << srv.response.message;
  // A Cartesian goal with elbow empty: auto.
  srv = jointRequest({0.0, 0.0}, {});
  srv.request.goal_position.x = 0.45;
  srv.request.goal_position.y = 0.05;
  srv = plain_->call(srv);
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  double x, y;
  const auto& last = srv.response.trajectory.points.back().positions;
  independent_check::tip(arm_, last[0], last[1], &x, &y);
  EXPECT_NEAR(x, 0.45, 1e-9);
  EXPECT_NEAR(y, 0.05, 1e-9);
  // Both times are reported, the whole plan's at least the search's.
  EXPECT_GT(srv.response.planning_time, 0.0);
  EXPECT_GE(srv.response.total_planning_time, srv.response.planning_time);
}

TEST_F(Fallbacks, PublishedTrajectoryIsTheArmsStateOnlyWhenAssumed) {
  for (NodeUnderTest* node : {plain_, assumed_})
    ASSERT_TRUE(test_helpers::publishAndWait(node->obstacles, node->plan, test_helpers::obstaclesMessage({})));
  // A short published motion on each node (about 0.5 s with the reference limits).
  const std::vector<double> start{0.0, 0.0}, goal{0.2, 0.3};
  for (NodeUnderTest* node : {plain_, assumed_}) {
    const Plan srv = node->call(jointRequest(start, goal, /*dry_run=*/false));
    ASSERT_TRUE(srv.response.success) << node->ns << ": " << srv.response.message;
    ASSERT_LT(srv.response.trajectory.points.back().time_from_start.toSec(), 1.5);
  }
  ros::WallDuration(2.0).sleep();  // both trajectories have ended
  // Without the assumption: still no current state, and the message says why.
  Plan srv = plain_->call(jointRequest({}, {-0.2, -0.2}));
  EXPECT_EQ(static_cast<int>(srv.response.error_code), static_cast<int>(PlanResponse::NO_CURRENT_STATE))
      << srv.response.message;
  EXPECT_NE(srv.response.message.find("assume_trajectory_followed"), std::string::npos) << srv.response.message;
  // With it: the arm is taken to be at the published trajectory's end.
  srv = assumed_->call(jointRequest({}, {-0.2, -0.2}));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NEAR(srv.response.trajectory.points.front().positions[0], goal[0], 1e-12);
  EXPECT_NEAR(srv.response.trajectory.points.front().positions[1], goal[1], 1e-12);
}

TEST_F(Fallbacks, BlockedTrajectoryIsLoggedAndStoppedOnlyWhenAssumedToBeFollowed) {
  for (NodeUnderTest* node : {plain_, assumed_})
    ASSERT_TRUE(test_helpers::publishAndWait(node->obstacles, node->plan, test_helpers::obstaclesMessage({})));
  // A long published motion through q = (0, 0) (about 3 s), then a circle on its way.
  const std::vector<double> start{-117 * kDeg, -117 * kDeg}, goal{117 * kDeg, 117 * kDeg};
  std::size_t before[2];
  int i = 0;
  for (NodeUnderTest* node : {plain_, assumed_}) {
    const Plan srv = node->call(jointRequest(start, goal, /*dry_run=*/false));
    ASSERT_TRUE(srv.response.success) << node->ns << ": " << srv.response.message;
    ASSERT_GT(srv.response.trajectory.points.back().time_from_start.toSec(), 2.0);
  }
  ros::WallDuration(0.5).sleep();  // the published trajectories have arrived
  for (NodeUnderTest* node : {plain_, assumed_}) before[i++] = node->trajectoryCount();
  const std::vector<Disc> blocking{{0.45, 0.0, 0.05}};  // on the stretched arm at q = (0, 0)
  ASSERT_LT(independent_check::margin(arm_, blocking, 0.0, 0.0), 0.0);
  for (NodeUnderTest* node : {plain_, assumed_}) {
    scara_planner::CircleObstacles msg = test_helpers::obstaclesMessage(blocking);
    msg.header.stamp = test_helpers::uniqueStamp();
    node->obstacles.publish(msg);
  }
  ros::WallDuration(1.0).sleep();
  // Nothing executes on the plain node: no log line, nothing published.
  EXPECT_EQ(plain_->logsWith("block"), 0);
  EXPECT_EQ(plain_->trajectoryCount(), before[0]);
  // The assumed node stops and replans (a new trajectory, free of the new circle) and says so.
  EXPECT_EQ(assumed_->logsWith("new obstacles block the trajectory being executed"), 1);
  ASSERT_EQ(assumed_->trajectoryCount(), before[1] + 1);
  std::lock_guard<std::mutex> l(assumed_->m);
  const auto& replanned = assumed_->trajectories.back();
  ASSERT_FALSE(replanned.points.empty());
  EXPECT_EQ(independent_check::checkTrajectory(replanned, arm_, blocking), "");
  EXPECT_NEAR(replanned.points.back().positions[0], goal[0], 1e-12);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fallbacks_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
