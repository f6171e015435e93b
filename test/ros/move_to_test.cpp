// rostest client of the move_to action with the simulated arm (execution: simulated): success
// with monotone progress, preemption by a second goal, cancel mid-motion (the arm brakes
// within its stopping distance and joint_states stop changing), every kind of invalid goal
// (nothing moves), and obstacles that block the motion (replanned, or stopped when no plan
// exists). The arm's limits come from the parameter server, the checks from joint_states.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "move_to_common.hpp"

using namespace move_to_test;
using independent_check::Disc;
using test_helpers::kDeg;

namespace {

class MoveTo : public ::testing::Test {
 protected:
  void SetUp() override {
    client_ = std::make_unique<Client>(nh_, "move_to", true);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(30.0)));
    plan_ = nh_.serviceClient<scara_planner::Plan>("plan");
    ASSERT_TRUE(plan_.waitForExistence(ros::Duration(30.0)));
    obstacles_pub_ = nh_.advertise<scara_planner::CircleObstacles>("obstacles", 10);
    ASSERT_TRUE(test_helpers::waitForSubscribers(obstacles_pub_));
    arm_ = test_helpers::armFromParameters("/scara_planner");
    state_sub_ = nh_.subscribe("joint_states", 1000, &JointStates::onState, &js_);
    ASSERT_TRUE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage({})));
    ros::WallDuration(0.3).sleep();
  }
  /// Moves the arm to q (rad) with the action and waits until it is there.
  void moveTo(const std::vector<double>& q) {
    GoalRun r;
    r.send(*client_, jointGoal(q));
    ASSERT_TRUE(r.wait(20.0));
    ASSERT_EQ(r.result.error_code, MoveToResult::OK) << r.result.message;
    ASSERT_TRUE(waitAt(js_, q, 1e-9, 2.0));
  }
  /// No joint moves faster than its limit nor changes its velocity faster than its
  /// acceleration limit between consecutive joint_states (by their stamps).
  void expectNoJumps(const std::vector<JointStates::Sample>& s) {
    for (std::size_t i = 1; i < s.size(); ++i) {
      const double dt = (s[i].stamp - s[i - 1].stamp).toSec();
      for (int k = 0; k < 2; ++k) {
        EXPECT_LE(std::fabs(s[i].q[k] - s[i - 1].q[k]), arm_.max_velocity[k] * (dt + 2e-3)) << "jump at " << i;
        if (s[i].v.size() == 2 && s[i - 1].v.size() == 2)
          EXPECT_LE(std::fabs(s[i].v[k] - s[i - 1].v[k]), arm_.max_acceleration[k] * (dt + 2e-3) + 1e-9)
              << "velocity jump at " << i << " joint " << k;
      }
    }
  }

  ros::NodeHandle nh_;
  std::unique_ptr<Client> client_;
  ros::ServiceClient plan_;
  ros::Publisher obstacles_pub_;
  ros::Subscriber state_sub_;
  JointStates js_;
  independent_check::Arm arm_;
};

TEST_F(MoveTo, SucceedsWithMonotoneProgress) {
  moveTo({-60 * kDeg, -60 * kDeg});
  const std::vector<double> goal{60 * kDeg, 60 * kDeg};
  const ros::WallTime sent = ros::WallTime::now();
  GoalRun r;
  r.send(*client_, jointGoal(goal));
  ASSERT_TRUE(r.wait(20.0));
  EXPECT_EQ(r.state, State::SUCCEEDED);
  EXPECT_EQ(r.result.error_code, MoveToResult::OK) << r.result.message;
  EXPECT_EQ(r.result.message.rfind("ok:", 0), 0u) << r.result.message;
  EXPECT_LE(maxAbsDiff(r.result.final_positions, goal), 1e-9);
  EXPECT_LE(maxAbsDiff(r.result.final_desired_positions, goal), 1e-9);
  EXPECT_GT(r.result.planning_time, 0.0);
  EXPECT_LT(r.result.planning_time, 1.0);
  // The straight motion takes at least the rest-to-rest time of the slower joint.
  const double lower = std::max(independent_check::restToRestTime(120 * kDeg, arm_.max_velocity[0], arm_.max_acceleration[0]),
                                independent_check::restToRestTime(120 * kDeg, arm_.max_velocity[1], arm_.max_acceleration[1]));
  EXPECT_GE(r.result.executed_duration, lower - 0.02);
  EXPECT_EQ(r.result.replans, 0u);

  std::lock_guard<std::mutex> l(r.m);
  ASSERT_GE(r.feedback.size(), 10u);
  EXPECT_EQ(r.feedback.front().phase, MoveToFeedback::PLANNING);
  double progress = 0.0, remaining = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < r.feedback.size(); ++i) {
    const MoveToFeedback& f = r.feedback[i];
    EXPECT_EQ(f.phase, MoveToFeedback::EXECUTING) << "feedback " << i;
    EXPECT_GE(f.progress, progress) << "progress went back at feedback " << i;
    EXPECT_LE(f.progress, 1.0);
    EXPECT_LE(f.time_remaining, remaining + 1e-12);
    progress = f.progress;
    remaining = f.time_remaining;
    ASSERT_EQ(f.desired_positions.size(), 2u);
    EXPECT_LE(maxAbsDiff(f.desired_positions, f.actual_positions), 1e-12);  // the simulated arm follows exactly
  }
  EXPECT_GT(progress, 0.9);
  // The simulated arm's next joint_states are at the goal, and stay there.
  EXPECT_TRUE(waitAt(js_, goal, 1e-9, 1.0));
  expectNoJumps(js_.since(sent));
}

TEST_F(MoveTo, ASecondGoalPreemptsTheFirstWithoutAJump) {
  moveTo({-60 * kDeg, -60 * kDeg});
  const std::vector<double> a{60 * kDeg, 60 * kDeg}, b{-30 * kDeg, 70 * kDeg};
  Client other(nh_, "move_to", true);
  ASSERT_TRUE(other.waitForServer(ros::Duration(10.0)));
  const ros::WallTime sent = ros::WallTime::now();
  GoalRun ra, rb;
  ra.send(*client_, jointGoal(a));
  ASSERT_TRUE(ra.waitPhase(MoveToFeedback::EXECUTING, 5.0));
  ros::WallDuration(0.6).sleep();
  rb.send(other, jointGoal(b));
  ASSERT_TRUE(ra.wait(5.0));
  EXPECT_EQ(ra.state, State::PREEMPTED);
  EXPECT_EQ(ra.result.error_code, MoveToResult::PREEMPTED) << ra.result.message;
  ASSERT_TRUE(rb.wait(20.0));
  EXPECT_EQ(rb.state, State::SUCCEEDED) << rb.result.message;
  EXPECT_EQ(rb.result.error_code, MoveToResult::OK) << rb.result.message;
  EXPECT_LE(maxAbsDiff(rb.result.final_positions, b), 1e-9);
  ASSERT_TRUE(waitAt(js_, b, 1e-9, 2.0));
  // The first motion never reached its goal; the handover has no jump in position or velocity.
  const auto states = js_.since(sent);
  for (const auto& s : states) EXPECT_GT(maxAbsDiff(s.q, a), 1e-3);
  expectNoJumps(states);
}

TEST_F(MoveTo, CancelStopsTheArmWithinItsStoppingDistance) {
  moveTo({-60 * kDeg, -60 * kDeg});
  const std::vector<double> goal{60 * kDeg, 60 * kDeg};
  const ros::WallTime sent = ros::WallTime::now();
  GoalRun r;
  r.send(*client_, jointGoal(goal));
  ASSERT_TRUE(r.waitPhase(MoveToFeedback::EXECUTING, 5.0));
  ros::WallDuration(0.7).sleep();
  const auto before = js_.since(sent);
  ASSERT_FALSE(before.empty());
  const JointStates::Sample at_cancel = before.back();
  const ros::WallTime canceled = ros::WallTime::now();
  client_->cancelGoal();
  ASSERT_TRUE(r.wait(5.0));
  EXPECT_EQ(r.state, State::PREEMPTED);
  EXPECT_EQ(r.result.error_code, MoveToResult::CANCELED) << r.result.message;
  {
    std::lock_guard<std::mutex> l(r.m);
    bool stopping = false;
    for (const auto& f : r.feedback) stopping = stopping || f.phase == MoveToFeedback::STOPPING;
    EXPECT_TRUE(stopping) << "no STOPPING feedback";
  }
  // At rest: joint_states stop changing, at the position the result names.
  ros::WallDuration(0.1).sleep();
  const ros::WallTime rested = ros::WallTime::now();
  ros::WallDuration(0.5).sleep();
  const auto after = js_.since(rested);
  ASSERT_GT(after.size(), 10u);
  for (const auto& s : after) EXPECT_EQ(s.q, after.front().q) << "the arm kept moving";
  EXPECT_LE(maxAbsDiff(after.front().q, r.result.final_desired_positions), 1e-9);
  EXPECT_LE(maxAbsDiff(after.front().q, r.result.final_positions), 1e-9);
  EXPECT_GT(maxAbsDiff(after.front().q, goal), 0.1) << "the arm reached the goal: nothing was canceled";

  // Stopping distance. The speed along the path at the cancel is |qd| (q' is a unit vector);
  // braking at no less than the smaller joint acceleration limit it stops within
  // v^2 / (2 a_min), plus what it covers before the server sees the cancel (0.1 s allowed).
  ASSERT_EQ(at_cancel.v.size(), 2u);
  const double v = std::hypot(at_cancel.v[0], at_cancel.v[1]);
  ASSERT_GT(v, 0.2) << "the arm was not moving at the cancel";
  const double a_min = std::min(arm_.max_acceleration[0], arm_.max_acceleration[1]);
  double travelled = 0.0;
  std::vector<double> prev = at_cancel.q;
  for (const auto& s : js_.since(canceled)) {
    travelled += std::hypot(s.q[0] - prev[0], s.q[1] - prev[1]);
    prev = s.q;
  }
  EXPECT_LE(travelled, v * v / (2.0 * a_min) + v * 0.1);
  // It brakes (no joint stops faster than its acceleration limit allows): each joint covers at
  // least v_i^2 / (2 a_i) after the cancel.
  for (int k = 0; k < 2; ++k)
    EXPECT_GE(std::fabs(after.front().q[k] - at_cancel.q[k]),
              at_cancel.v[k] * at_cancel.v[k] / (2.0 * arm_.max_acceleration[k]) - 1e-6);
  expectNoJumps(js_.since(sent));
}

TEST_F(MoveTo, EveryInvalidGoalGetsItsCodeAndNothingMoves) {
  const std::vector<double> here{-30 * kDeg, 40 * kDeg};
  moveTo(here);
  struct Case {
    const char* what;
    MoveToGoal goal;
    std::uint8_t code;
    const char* key;
  };
  std::vector<Case> cases;
  MoveToGoal g = jointGoal({0.1, 0.2, 0.3});
  cases.push_back({"three joints", g, MoveToResult::INVALID_ARGUMENT, "invalid_argument"});
  g = jointGoal({std::nan(""), 0.0});
  cases.push_back({"NaN", g, MoveToResult::INVALID_ARGUMENT, "invalid_argument"});
  g = jointGoal({150 * kDeg, 0.0});
  cases.push_back({"out of limits", g, MoveToResult::GOAL_OUT_OF_LIMITS, "goal_out_of_limits"});
  g = MoveToGoal();
  g.goal_position.x = 2.0;
  cases.push_back({"unreachable position", g, MoveToResult::GOAL_UNREACHABLE, "goal_unreachable"});
  g = MoveToGoal();
  g.goal_position.x = 0.4;
  g.goal_position.y = 0.2;
  g.elbow = "up";
  cases.push_back({"unknown elbow", g, MoveToResult::INVALID_ARGUMENT, "invalid_argument"});
  g = jointGoal({0.0, 0.0});
  g.start = {here[0] + 0.1, here[1]};
  cases.push_back({"start elsewhere", g, MoveToResult::START_NOT_CURRENT, "start_not_current"});
  g.start = {here[0] + 1e-4, here[1]};  // within start_tolerance: accepted (checked below)
  g.start = {std::nan(""), here[1]};
  cases.push_back({"NaN start", g, MoveToResult::INVALID_ARGUMENT, "invalid_argument"});

  auto check = [&](const Case& c) {
    const ros::WallTime sent = ros::WallTime::now();
    GoalRun r;
    r.send(*client_, c.goal);
    ASSERT_TRUE(r.wait(5.0)) << c.what;
    EXPECT_EQ(r.state, State::ABORTED) << c.what;
    EXPECT_EQ(r.result.error_code, c.code) << c.what << ": " << r.result.message;
    EXPECT_EQ(r.result.message.rfind(c.key, 0), 0u) << c.what << ": " << r.result.message;
    EXPECT_LE(maxAbsDiff(r.result.final_positions, here), 1e-12) << c.what;
    ros::WallDuration(0.1).sleep();
    for (const auto& s : js_.since(sent)) EXPECT_LE(maxAbsDiff(s.q, here), 1e-12) << c.what << ": the arm moved";
  };
  for (const Case& c : cases) check(c);

  // Against obstacles: a circle on the goal's forearm tip, then one on the arm itself.
  const std::vector<double> target{40 * kDeg, -50 * kDeg};
  double x, y;
  independent_check::tip(arm_, target[0], target[1], &x, &y);
  ASSERT_TRUE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage({{x, y, 0.03}})));
  check({"goal in collision", jointGoal(target), MoveToResult::GOAL_IN_COLLISION, "goal_in_collision"});
  independent_check::tip(arm_, here[0], here[1], &x, &y);
  ASSERT_TRUE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage({{x, y, 0.03}})));
  check({"start in collision", jointGoal(target), MoveToResult::START_IN_COLLISION, "start_in_collision"});
  ASSERT_TRUE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage({})));
  // A start within start_tolerance is the current configuration.
  g = jointGoal(target);
  g.start = {here[0] + 1e-4, here[1]};
  GoalRun r;
  r.send(*client_, g);
  ASSERT_TRUE(r.wait(20.0));
  EXPECT_EQ(r.result.error_code, MoveToResult::OK) << r.result.message;
}

TEST_F(MoveTo, AnObstacleOnThePathMakesTheNodeReplan) {
  const std::vector<Disc> far{{-0.5, 0.5, 0.03}};
  ASSERT_TRUE(test_helpers::publishAndWait(obstacles_pub_, plan_, test_helpers::obstaclesMessage(far)));
  moveTo({-117 * kDeg, -117 * kDeg});
  const std::vector<double> goal{117 * kDeg, 117 * kDeg};
  GoalRun r;
  r.send(*client_, jointGoal(goal));
  ASSERT_TRUE(r.waitPhase(MoveToFeedback::EXECUTING, 5.0));
  ros::WallDuration(0.3).sleep();
  // The arm passes q = (0, 0), stretched along +X, later: a circle there blocks the path.
  const std::vector<Disc> blocking{{-0.5, 0.5, 0.03}, {0.45, 0.0, 0.05}};
  const auto here = js_.last();
  ASSERT_LT(here[0], -20 * kDeg) << "the arm is already too far along for this test";
  const ros::WallTime changed = ros::WallTime::now();
  obstacles_pub_.publish(test_helpers::obstaclesMessage(blocking));
  ASSERT_TRUE(r.wait(20.0));
  EXPECT_EQ(r.state, State::SUCCEEDED) << r.result.message;
  EXPECT_EQ(r.result.error_code, MoveToResult::OK) << r.result.message;
  EXPECT_GE(r.result.replans, 1u);
  EXPECT_LE(maxAbsDiff(r.result.final_positions, goal), 1e-9);
  {
    std::lock_guard<std::mutex> l(r.m);
    bool replanning = false;
    for (const auto& f : r.feedback) replanning = replanning || f.phase == MoveToFeedback::REPLANNING;
    EXPECT_TRUE(replanning) << "no REPLANNING feedback";
  }
  for (const auto& s : js_.since(changed + ros::WallDuration(0.05)))
    EXPECT_GE(independent_check::margin(arm_, blocking, s.q[0], s.q[1]), -1e-9);
}

TEST_F(MoveTo, WithoutANewPlanTheArmStopsAndTheGoalAborts) {
  moveTo({-60 * kDeg, -60 * kDeg});
  const std::vector<double> goal{60 * kDeg, 60 * kDeg};
  GoalRun r;
  r.send(*client_, jointGoal(goal));
  ASSERT_TRUE(r.waitPhase(MoveToFeedback::EXECUTING, 5.0));
  ros::WallDuration(0.3).sleep();
  // A circle on the goal configuration's forearm tip: no plan to the goal exists any more.
  double x, y;
  independent_check::tip(arm_, goal[0], goal[1], &x, &y);
  const std::vector<Disc> on_goal{{x, y, 0.03}};
  obstacles_pub_.publish(test_helpers::obstaclesMessage(on_goal));
  ASSERT_TRUE(r.wait(10.0));
  EXPECT_EQ(r.state, State::ABORTED);
  EXPECT_EQ(r.result.error_code, MoveToResult::BLOCKED_NO_PLAN) << r.result.message;
  {
    std::lock_guard<std::mutex> l(r.m);
    bool stopping = false;
    for (const auto& f : r.feedback) stopping = stopping || f.phase == MoveToFeedback::STOPPING;
    EXPECT_TRUE(stopping) << "no STOPPING feedback";
  }
  ros::WallDuration(0.1).sleep();
  const ros::WallTime rested = ros::WallTime::now();
  ros::WallDuration(0.4).sleep();
  const auto after = js_.since(rested);
  ASSERT_GT(after.size(), 5u);
  for (const auto& s : after) EXPECT_EQ(s.q, after.front().q) << "the arm kept moving";
  EXPECT_LE(maxAbsDiff(after.front().q, r.result.final_positions), 1e-9);
  EXPECT_GE(independent_check::margin(arm_, on_goal, after.front().q[0], after.front().q[1]), 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "move_to_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
