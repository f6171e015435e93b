// The move_to action (scara_planner/MoveTo): validates and plans a goal with the node's plan
// service logic, executes it through an execution back end (execution.hpp), publishes
// feedback at feedback_rate, and ends every goal with a precise code. One goal at a time
// (actionlib's SimpleActionServer): a new goal preempts the running one, whose motion comes to
// rest along its path (sp::stopAlongPath) and the new motion continues from there without a
// pause; cancel stops the arm the same way. Obstacles that block the motion make the node
// replan (REPLANNING feedback) or, when no plan exists, stop along the path (BLOCKED_NO_PLAN).
// See doc/ros.md for the sequence of feedback a client sees.
#pragma once

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <mutex>

#include "execution.hpp"
#include "planner_ros.hpp"
#include "scara_planner/MoveToAction.h"

namespace scara_planner_ros {

class MoveToServer {
 public:
  /// Advertises `move_to` on nh; reads its parameters from pnh. `node` must outlive the server.
  MoveToServer(ros::NodeHandle nh, ros::NodeHandle pnh, PlannerRos* node);
  ~MoveToServer();
  /// False when the parameters were invalid (the reason has been logged).
  bool ok() const { return ok_; }

 private:
  using Server = actionlib::SimpleActionServer<scara_planner::MoveToAction>;
  void execute(const scara_planner::MoveToGoalConstPtr& goal);
  void onMotion(PlannerRos::MotionChange change, std::uint64_t generation, const trajectory_msgs::JointTrajectory& msg,
                const ros::SteadyTime& start);
  /// What changed the motion to `generation` (kStarted when not known).
  PlannerRos::MotionChange changeOf(std::uint64_t generation);
  /// Feedback of `motion` at `now` in `phase`.
  scara_planner::MoveToFeedback feedback(std::uint8_t phase, const PlannerRos::Motion& motion,
                                         const ros::SteadyTime& now);

  bool ok_ = false;
  PlannerRos* node_;
  ExecutionParameters params_;
  std::unique_ptr<ExecutionBackend> backend_;
  std::unique_ptr<Server> server_;
  std::mutex events_mutex_;
  std::uint64_t event_generation_ = 0;
  PlannerRos::MotionChange event_change_ = PlannerRos::MotionChange::kStarted;
  std::uint32_t replans_ = 0;  ///< of the goal being executed
};

}  // namespace scara_planner_ros
