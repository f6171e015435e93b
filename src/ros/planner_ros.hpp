// The ROS node around the core Planner: reads its parameters (private handle) into a core
// PlannerConfig, takes obstacle circles and joint states, answers `plan`, publishes the
// trajectory, markers and the C-space, optionally simulates execution, and replans when new
// obstacles block the trajectory being executed. Trajectories come from the core's trajectory
// layer exactly as scara_plan makes them (grid path -> shortenPath -> blendPath ->
// timeParameterize, via smoothPath in src/scenario_runner.hpp), sampled every sample_period.
// Topics and the service live on the public
// handle so that they can be remapped. One mutex guards every piece of planning state; the
// callbacks may run on several spinner threads.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "conversions.hpp"
#include "markers.hpp"
#include "messages.hpp"
#include "plan_reply.hpp"
#include "scenario_runner.hpp"  // smoothPath, chooseCartesianGoals: the pipeline scara_plan runs

namespace scara_planner_ros {

/// Everything the node reads from its private parameters (see config/mr_401_600.yaml).
struct NodeParameters {
  sp::PlannerConfig planner;
  JointNames joint_names{"joint1", "joint2"};
  sp::JointLimits limits;                  ///< from max_velocity_deg_s, max_acceleration_deg_s2
  std::string base_frame = "base_link";
  bool execute = false;
  bool replan = true;
  double execution_rate = 50.0;            ///< Hz
  double sample_period = 0.004;            ///< s, spacing of the published trajectory points
  double planning_timeout = 1.0;           ///< s
  std::size_t max_obstacles = 10000;
  double transform_timeout = 0.05;         ///< s
  double visualization_rate = 10.0;        ///< Hz
  sp::JointVector initial_configuration{0.0, 0.0};  ///< rad
  MarkerStyle style;
};

/// Most points a published trajectory may have (duration / sample_period + 2).
constexpr std::size_t kMaxTrajectoryPoints = 1000000;

/// Reads and validates the parameters; false with a message naming the parameter.
bool readParameters(const ros::NodeHandle& pnh, NodeParameters* out, std::string* error);

class PlannerRos {
 public:
  PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// False when the parameters were invalid (the reason has been logged); the node then
  /// advertises nothing.
  bool ok() const { return ok_; }

 private:
  /// The trajectory last sent out, and when it started.
  struct ActiveTrajectory {
    bool running = false;
    sp::Trajectory<> trajectory;
    ros::SteadyTime start;
    sp::JointVector goal{0.0, 0.0};
  };
  struct PlanOutcome {
    sp::Status status = sp::Status::kNotConfigured;
    std::string detail;
    sp::Trajectory<> trajectory;
    sp::BlendStats blend_stats;
    std::vector<std::uint32_t> cell_ids;
    double planning_time = 0.0;
    std::string note;  ///< for the response message (e.g. which elbow solution was taken)
  };

  void obstaclesCallback(const scara_planner::CircleObstacles::ConstPtr& msg);
  void workcellCallback(const scara_planner::Workcell::ConstPtr& msg);
  /// The planar transform from a message's frame into the base frame; false (logged) if none.
  bool transformToBase(const std_msgs::Header& header, const char* what, PlanarTransform* to_base);
  /// Applies a validated obstacle set received with header (under the lock).
  void acceptObstacles(const std::vector<sp::Shape>& shapes, const std_msgs::Header& header, const char* what);
  void jointStatesCallback(const sensor_msgs::JointState::ConstPtr& msg);
  /// The `plan` service. The answer is a PlanReply: a scara_planner/PlanResponse on the wire
  /// whose points are sampled while it is serialised (plan_reply.hpp).
  bool planCallback(scara_planner::Plan::Request& req, PlanReply& reply);
  void executionTimerCallback(const ros::SteadyTimerEvent& event);
  void visualizationTimerCallback(const ros::SteadyTimerEvent& event);

  // The functions below expect mutex_ to be held.
  sp::Status applyObstacles(const std::vector<sp::Shape>& shapes);
  /// Plans start -> goal on the grid and runs the core trajectory layer on the path.
  PlanOutcome planLocked(const sp::JointVector& start, const sp::JointVector& goal);
  /// Plans to the best IK solution of a Cartesian goal.
  /// (chooseCartesianGoals, then every valid solution of the wanted elbow is planned and the
  /// fastest trajectory kept, as scara_plan does).
  PlanOutcome planToPositionLocked(const sp::JointVector& start, const geometry_msgs::Point& goal, ElbowChoice elbow,
                                   sp::JointVector* goal_q);
  /// The samples of a trajectory (every sample_period, the last one at the goal) as a message.
  trajectory_msgs::JointTrajectory trajectoryMessage(const sp::Trajectory<>& trajectory) const;
  bool currentConfigurationLocked(const ros::SteadyTime& now, sp::JointVector* q) const;
  void startTrajectoryLocked(const PlanOutcome& plan, const sp::JointVector& goal, const ros::SteadyTime& now,
                             const trajectory_msgs::JointTrajectory& msg);
  /// After an obstacle update: stop and replan when the rest of the active trajectory collides.
  void checkActiveTrajectoryLocked();
  bool remainingMotionFree(const ActiveTrajectory& active, double t) const;
  void logRejected(const std::string& what);

  bool ok_ = false;
  ros::NodeHandle nh_, pnh_;
  NodeParameters params_;
  ros::Subscriber obstacles_sub_, workcell_sub_, joint_states_sub_;
  ros::Publisher trajectory_pub_, markers_pub_, cspace_pub_, joint_states_pub_;
  ros::ServiceServer plan_srv_;
  ros::SteadyTimer execution_timer_, visualization_timer_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  mutable std::mutex mutex_;
  sp::Planner<> planner_;
  sp::PathResult<> path_;
  std::vector<sp::Shape> obstacles_;                     ///< in the base frame, same order as obstacle_ids_
  std::vector<sp::ObstacleId> obstacle_ids_;
  std_msgs::Header obstacles_header_;
  ActiveTrajectory active_;
  sp::JointVector rest_{0.0, 0.0};               ///< simulated configuration when not moving
  bool have_joint_state_ = false;
  sp::JointVector joint_state_{0.0, 0.0};
  sp::Trajectory<> shown_trajectory_;            ///< the last plan, for the markers
  std::vector<std::uint32_t> shown_cells_;
  bool visualization_dirty_ = true;

  std::mutex log_mutex_;
  ros::SteadyTime last_log_;
  unsigned suppressed_logs_ = 0;
};

}  // namespace scara_planner_ros
