// Execution back ends of the move_to action: how a motion reaches the arm and how the server
// learns where the arm is. `simulated`: the node's own simulated arm follows the motion and
// publishes joint_states (actual = commanded). `controller`: every motion the node starts is
// published to a joint_trajectory_controller's `command` topic (trajectory_msgs/JointTrajectory,
// remappable) and joint_states are checked against path_tolerance during the motion and
// goal_tolerance within goal_time_tolerance after its end. `none`: the node plans only.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "planner_ros.hpp"

namespace scara_planner_ros {

enum class ExecutionMode { kSimulated, kController, kNone };

/// The action server's parameters (private handle; see config/mr_401_600.yaml).
struct ExecutionParameters {
  ExecutionMode mode = ExecutionMode::kNone;
  double feedback_rate = 50.0;                    ///< Hz, (0, 1000]
  double start_tolerance = 0.01;                  ///< rad, [0, pi]: a goal's start vs the current configuration
  std::array<double, 2> path_tolerance{0.1, 0.1};  ///< rad per joint, [0, pi]; 0 = not checked
  std::array<double, 2> goal_tolerance{0.01, 0.01};  ///< rad per joint, [0, pi]; 0 = not checked
  double goal_time_tolerance = 0.5;               ///< s, [0, 60]
  double joint_states_timeout = 0.5;              ///< s, (0, 60]
};

/// Reads and validates them; `node` gives the execution mode. False with a message naming
/// the parameter.
bool readExecutionParameters(const ros::NodeHandle& pnh, const NodeParameters& node, ExecutionParameters* out,
                             std::string* error);

/// The outcome of a look at the arm: fine (or arrived), not yet, or a violation with its
/// MoveTo result code and message.
struct Verdict {
  enum Kind { kOk, kWait, kViolated } kind = kOk;
  std::uint8_t code = 0;
  std::string message;
};

class ExecutionBackend {
 public:
  virtual ~ExecutionBackend() = default;
  /// A motion started (called with the node's mutex held; must not call the node).
  virtual void motionStarted(const trajectory_msgs::JointTrajectory& msg, const ros::SteadyTime& start) = 0;
  /// The arm's positions at `now`; false when unknown.
  virtual bool actual(const PlannerRos::Motion& motion, const ros::SteadyTime& now, sp::JointVector* q) = 0;
  /// During the motion: kOk or a violation.
  virtual Verdict track(const PlannerRos::Motion& motion, const ros::SteadyTime& now) = 0;
  /// After the motion's end: kOk (arrived), kWait or a violation.
  virtual Verdict settle(const PlannerRos::Motion& motion, const ros::SteadyTime& now) = 0;
};

/// The back end of `params.mode` (nullptr for kNone).
std::unique_ptr<ExecutionBackend> makeExecutionBackend(ros::NodeHandle nh, const NodeParameters& node,
                                                       const ExecutionParameters& params);

/// The commanded state of a motion at `now` (the trajectory evaluated at now - start).
sp::TrajectoryState commandedState(const PlannerRos::Motion& motion, const ros::SteadyTime& now);

}  // namespace scara_planner_ros
