// rostest client of the move_to action with the controller back end (execution: controller)
// against test/ros/fake_controller.cpp: a controller that follows the command succeeds; one
// that lags it beyond path_tolerance, one that ends off the goal beyond goal_tolerance, and one
// that stops publishing joint_states each abort with their code.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <trajectory_msgs/JointTrajectory.h>

#include "move_to_common.hpp"

using namespace move_to_test;
using test_helpers::kDeg;

namespace {

class MoveToController : public ::testing::Test {
 protected:
  void SetUp() override {
    client_ = std::make_unique<Client>(nh_, "move_to", true);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(30.0)));
    state_sub_ = nh_.subscribe("joint_states", 1000, &JointStates::onState, &js_);
    command_sub_ = nh_.subscribe("/fake_controller/command", 10, &MoveToController::onCommand, this);
    for (int i = 0; i < 500 && command_sub_.getNumPublishers() == 0; ++i) ros::WallDuration(0.01).sleep();
    ASSERT_GT(command_sub_.getNumPublishers(), 0u) << "the node does not publish command";
    configure(0.0, 0.0, false);
    // Back to the start (the fake controller follows exactly).
    GoalRun r;
    r.send(*client_, jointGoal({0.0, 0.0}));
    ASSERT_TRUE(r.wait(20.0));
    ASSERT_EQ(r.result.error_code, MoveToResult::OK) << r.result.message;
  }
  void configure(double lag, double final_offset, bool silent) {
    ros::param::set("/fake_controller/lag", lag);
    ros::param::set("/fake_controller/final_offset", final_offset);
    ros::param::set("/fake_controller/silent", silent);
  }
  void onCommand(const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
    std::lock_guard<std::mutex> l(m_);
    commands_.push_back(*msg);
  }
  std::size_t commandCount() {
    std::lock_guard<std::mutex> l(m_);
    return commands_.size();
  }

  ros::NodeHandle nh_;
  std::unique_ptr<Client> client_;
  ros::Subscriber state_sub_, command_sub_;
  JointStates js_;
  std::mutex m_;
  std::vector<trajectory_msgs::JointTrajectory> commands_;
};

TEST_F(MoveToController, AFollowingControllerReachesTheGoal) {
  const std::vector<double> goal{50 * kDeg, -40 * kDeg};
  const std::size_t before = commandCount();
  GoalRun r;
  r.send(*client_, jointGoal(goal));
  ASSERT_TRUE(r.wait(20.0));
  EXPECT_EQ(r.state, State::SUCCEEDED) << r.result.message;
  EXPECT_EQ(r.result.error_code, MoveToResult::OK) << r.result.message;
  EXPECT_LE(maxAbsDiff(r.result.final_positions, goal), 0.01);  // goal_tolerance
  EXPECT_LE(maxAbsDiff(r.result.final_desired_positions, goal), 1e-9);
  // The command went to the controller: one trajectory, ending at the goal, stamped.
  std::lock_guard<std::mutex> l(m_);
  ASSERT_EQ(commands_.size(), before + 1);
  const auto& cmd = commands_.back();
  ASSERT_FALSE(cmd.points.empty());
  EXPECT_LE(maxAbsDiff(cmd.points.back().positions, goal), 1e-9);
  EXPECT_FALSE(cmd.header.stamp.isZero());
  EXPECT_EQ(cmd.joint_names, (std::vector<std::string>{"joint1", "joint2"}));
  // The feedback's actual positions are the controller's joint_states, not the command.
  std::lock_guard<std::mutex> lr(r.m);
  bool differs = false;
  for (const auto& f : r.feedback)
    if (f.phase == MoveToFeedback::EXECUTING && maxAbsDiff(f.desired_positions, f.actual_positions) > 1e-6) differs = true;
  EXPECT_TRUE(differs) << "actual positions equal the commanded ones at every feedback (not measured?)";
}

TEST_F(MoveToController, ALaggingControllerViolatesThePathTolerance) {
  configure(0.4, 0.0, false);  // 0.4 s behind: well beyond path_tolerance at full speed
  GoalRun r;
  r.send(*client_, jointGoal({100 * kDeg, 100 * kDeg}));
  ASSERT_TRUE(r.wait(20.0));
  EXPECT_EQ(r.state, State::ABORTED);
  EXPECT_EQ(r.result.error_code, MoveToResult::PATH_TOLERANCE_VIOLATED) << r.result.message;
  EXPECT_EQ(r.result.message.rfind("path_tolerance_violated", 0), 0u) << r.result.message;
  EXPECT_GT(maxAbsDiff(r.result.final_desired_positions, {100 * kDeg, 100 * kDeg}), 0.1) << "not stopped";
  // The node sent the stop along the path after the motion.
  std::lock_guard<std::mutex> l(m_);
  ASSERT_GE(commands_.size(), 2u);
  EXPECT_LE(maxAbsDiff(commands_.back().points.back().positions, r.result.final_desired_positions), 1e-9);
}

TEST_F(MoveToController, AControllerThatEndsOffTheGoalViolatesTheGoalTolerance) {
  configure(0.0, 0.05, false);  // ends 0.05 rad off on joint 1 (goal_tolerance 0.01, path_tolerance 0.1)
  const ros::WallTime sent = ros::WallTime::now();
  GoalRun r;
  r.send(*client_, jointGoal({-40 * kDeg, 30 * kDeg}));
  ASSERT_TRUE(r.wait(20.0));
  EXPECT_EQ(r.state, State::ABORTED);
  EXPECT_EQ(r.result.error_code, MoveToResult::GOAL_TOLERANCE_VIOLATED) << r.result.message;
  EXPECT_NEAR(r.result.final_positions[0], -40 * kDeg + 0.05, 1e-6);
  // Not before goal_time_tolerance (0.5 s) after the end of the trajectory.
  std::lock_guard<std::mutex> l(r.m);
  ASSERT_FALSE(r.feedback.empty());
  EXPECT_GT((ros::WallTime::now() - sent).toSec(), 0.5);
}

TEST_F(MoveToController, SilentJointStatesAbortTheGoal) {
  configure(0.0, 0.0, true);
  GoalRun r;
  r.send(*client_, jointGoal({30 * kDeg, 30 * kDeg}));
  ASSERT_TRUE(r.wait(20.0));
  EXPECT_EQ(r.state, State::ABORTED);
  EXPECT_EQ(r.result.error_code, MoveToResult::NO_JOINT_STATES) << r.result.message;
  configure(0.0, 0.0, false);
  // The fake reads its parameters on each command: one more command wakes it up again.
  GoalRun back;
  back.send(*client_, jointGoal({0.0, 0.0}));
  ASSERT_TRUE(back.wait(20.0));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "move_to_controller_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
