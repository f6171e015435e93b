// The ROS node around the core Planner: reads its parameters (private handle) into a core
// PlannerConfig, takes obstacle circles and joint states, answers `plan`, publishes the
// trajectory, markers and the C-space, optionally simulates execution, and replans when new
// obstacles block the trajectory being executed. Trajectories come from the core's trajectory
// layer exactly as scara_plan makes them (grid path -> shortenPath -> blendPath ->
// timeParameterize, via smoothPath in scara_planner/pipeline.hpp), sampled every sample_period.
// Topics and the service live on the public
// handle so that they can be remapped. One mutex guards every piece of planning state; the
// callbacks may run on several spinner threads.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "conversions.hpp"
#include "markers.hpp"
#include "messages.hpp"
#include "plan_reply.hpp"
#include "scara_planner/names.hpp"
#include "scara_planner/pipeline.hpp"  // smoothPath, chooseCartesianGoals: the pipeline scara_plan runs
#include "scara_planner/third_axis.hpp"

namespace scara_planner_ros {

/// Everything the node reads from its private parameters (see config/mr_401_600.yaml).
struct NodeParameters {
  sp::PlannerConfig planner;
  JointNames joint_names{"joint1", "joint2"};
  sp::JointLimits limits;                  ///< from max_velocity_deg_s, max_acceleration_deg_s2
  std::string base_frame = "base_link";
  bool execute = false;                    ///< simulate the arm (execution simulated)
  std::string execution = "none";          ///< simulated | controller | none (execution.hpp); from execute when unset
  /// Without joint_states (and execute false), the last published trajectory stands in for the
  /// arm's configuration, and new obstacles that block it stop it and trigger a replan.
  bool assume_trajectory_followed = false;
  bool replan = true;
  double execution_rate = 50.0;            ///< Hz
  double sample_period = 0.004;            ///< s, spacing of the published trajectory points
  double planning_timeout = 1.0;           ///< s, bounds the whole plan (search to publishing)
  std::size_t max_obstacles = 10000;
  double transform_timeout = 0.05;         ///< s
  double visualization_rate = 10.0;        ///< Hz
  sp::JointVector initial_configuration{0.0, 0.0};  ///< rad
  MarkerStyle style;
  /// The Z axis (doc/ros.md, "The third axis"): set by z_stroke. Then every plan is
  /// sp::planThirdAxis's (the planner's link_underside_z = axis.arm_bottom_z), jerk-limited, and
  /// trajectories carry a third joint, z_joint_name.
  bool third_axis = false;
  sp::ThirdAxis axis;                       ///< arm_bottom_z, z_stroke, tool_radius (m)
  sp::JerkLimits jerk_limits;               ///< limits plus max_jerk_deg_s3
  sp::AxisLimits z_limits = sp::defaultZLimits();  ///< m/s, m/s^2, m/s^3
  std::string z_joint_name = "quill_joint";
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

  // For the move_to action server (move_to_server.hpp) and its execution back ends; each call
  // takes the node's mutex.
  /// The motion the node executes, at one instant.
  struct Motion {
    bool running = false;          ///< false: at rest (trajectory: the last motion, if any)
    sp::Trajectory<> trajectory;
    ros::SteadyTime start;         ///< the instant of the trajectory's t = 0
    std::uint64_t generation = 0;  ///< changes whenever another motion starts
    bool have_configuration = false;
    sp::JointVector configuration{0.0, 0.0};  ///< the current configuration, when known
  };
  /// Why the motion changed: started through the node's interface, replanned by the node
  /// because obstacles blocked it, or stopped along its path because replanning failed.
  enum class MotionChange { kStarted, kReplanned, kBlocked };
  /// Called with the node's mutex held whenever a motion starts (it must not call the node):
  /// the change, the new generation, the trajectory's samples (header.stamp 0) and its start.
  using MotionListener = std::function<void(MotionChange, std::uint64_t, const trajectory_msgs::JointTrajectory&,
                                            const ros::SteadyTime&)>;
  void setMotionListener(MotionListener listener);
  const NodeParameters& parameters() const { return params_; }
  /// What the plan service does with `req` (validation and planning; nothing starts when
  /// req.dry_run is set). reply.trajectory holds the core trajectory on success.
  bool planRequest(scara_planner::Plan::Request& req, PlanReply& reply) { return planCallback(req, reply); }
  Motion motion() const;
  /// Brings a running motion to rest along its path at the joint limits (sp::stopAlongPath);
  /// the stop becomes the motion. Nothing changes at rest. Returns the motion after that.
  Motion stopMotion();
  /// Starts `next`, which begins at rest where the motion `generation` ends: joined to it
  /// (sp::joinAtRest, same start instant) while that motion still runs, else from now.
  /// False, and nothing changes, when the motion is no longer `generation` or does not end
  /// where `next` begins.
  bool continueMotion(std::uint64_t generation, const sp::Trajectory<>& next, Motion* out);

 private:
  /// The trajectory last sent out, and when it started.
  struct ActiveTrajectory {
    bool running = false;
    bool published = false;  ///< a trajectory (or a stop) has been published since start-up
    sp::Trajectory<> trajectory;
    ros::SteadyTime start;
    sp::JointVector goal{0.0, 0.0};
    std::uint64_t generation = 0;
    bool replannable = true;  ///< false for a stop: nothing to replan towards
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

  /// A three-axis plan (params_.third_axis).
  struct ThirdAxisOutcome {
    sp::Status status = sp::Status::kNotConfigured;
    std::string detail;
    sp::ThirdAxisResult result;
    double planning_time = 0.0;
    std::string note;
  };

  void obstaclesCallback(const scara_planner::CircleObstacles::ConstPtr& msg);
  void workcellCallback(const scara_planner::Workcell::ConstPtr& msg);
  /// The planar transform from a message's frame into the base frame; false (logged) if none.
  bool transformToBase(const std_msgs::Header& header, const char* what, PlanarTransform* to_base);
  /// Makes the validated obstacle set in incoming_, received with header, the current one
  /// (update_mutex_ held): a few moved shapes are moved in the planner's map, any other set is
  /// built and rasterised in spare_map_ while plans go on, then swapped in. Either way no later
  /// plan rasterises anything.
  void acceptObstacles(const std_msgs::Header& header, const char* what);
  void jointStatesCallback(const sensor_msgs::JointState::ConstPtr& msg);
  /// The `plan` service. The answer is a PlanReply: a scara_planner/PlanResponse on the wire
  /// whose points are sampled while it is serialised (plan_reply.hpp).
  bool planCallback(scara_planner::Plan::Request& req, PlanReply& reply);
  void executionTimerCallback(const ros::SteadyTimerEvent& event);
  void visualizationTimerCallback(const ros::SteadyTimerEvent& event);

  // The functions below expect mutex_ to be held.
  /// After obstacles_ changed: the header, the markers, and the active trajectory checked
  /// against `fresh` (the shapes new in this update).
  void finishObstacleUpdateLocked(const std_msgs::Header& header, const std::vector<sp::Shape>& fresh);
  /// The shapes of obstacles_ not in `previous`, when an active trajectory may need the check
  /// (checkActiveTrajectoryLocked); otherwise none.
  std::vector<sp::Shape> newShapesLocked(const std::vector<sp::Shape>& previous) const;
  /// Plans start -> goal on the grid and runs the core trajectory layer on the path; `stop`
  /// (the planning_timeout) ends any stage with kStopped and a detail naming the stage.
  PlanOutcome planLocked(const sp::JointVector& start, const sp::JointVector& goal, const sp::StopPredicate& stop);
  /// The IK solutions of a Cartesian goal to plan (sp::chooseCartesianGoals, as scara_plan's
  /// goal_xy); on failure *detail says why.
  sp::CartesianGoalChoice cartesianGoalsLocked(const geometry_msgs::Point& goal, sp::Elbow elbow,
                                               std::string* detail) const;
  /// Plans to the best IK solution of a Cartesian goal.
  /// (chooseCartesianGoals, then every valid solution of the wanted elbow is planned and the
  /// fastest trajectory kept, as scara_plan does).
  PlanOutcome planToPositionLocked(const sp::JointVector& start, const geometry_msgs::Point& goal, sp::Elbow elbow,
                                   const sp::StopPredicate& stop, sp::JointVector* goal_q);
  /// sp::planThirdAxis from (start, start_z) to (goal, goal_z) against the current obstacles.
  ThirdAxisOutcome planThirdAxisLocked(const sp::JointVector& start, double start_z, const sp::JointVector& goal,
                                       double goal_z, const sp::StopPredicate& stop);
  /// The same to the fastest valid IK solution of a Cartesian goal (as planToPositionLocked).
  ThirdAxisOutcome planThirdAxisToPositionLocked(const sp::JointVector& start, double start_z,
                                                 const geometry_msgs::Point& goal, double goal_z, sp::Elbow elbow,
                                                 const sp::StopPredicate& stop);
  /// The samples of a trajectory (every sample_period, the last one at the goal) as a message.
  trajectory_msgs::JointTrajectory trajectoryMessage(const sp::Trajectory<>& trajectory) const;
  bool currentConfigurationLocked(const ros::SteadyTime& now, sp::JointVector* q) const;
  void startTrajectoryLocked(const PlanOutcome& plan, const sp::JointVector& goal, const ros::SteadyTime& now,
                             const trajectory_msgs::JointTrajectory& msg, MotionChange change = MotionChange::kStarted);
  /// Makes `trajectory` (samples `msg`) the motion from `start`, publishes it, tells the listener.
  void publishMotionLocked(const sp::Trajectory<>& trajectory, const ros::SteadyTime& start, const sp::JointVector& goal,
                           bool replannable, MotionChange change, const trajectory_msgs::JointTrajectory& msg);
  /// The stop of the running motion from `now` as the motion; false when nothing runs.
  bool stopLocked(const ros::SteadyTime& now, MotionChange change);
  Motion motionLocked(const ros::SteadyTime& now) const;
  /// After an obstacle update: stop and replan when the rest of the active trajectory collides
  /// (only while it executes, or is assumed to). Only the shapes new in the update
  /// (`candidates`; the trajectory is known to be free of the others) within the arm's reach
  /// are checked.
  void checkActiveTrajectoryLocked(const std::vector<sp::Shape>& candidates);
  bool remainingMotionFree(const ActiveTrajectory& active, double t, const std::vector<sp::Shape>& shapes) const;
  void logRejected(const std::string& what);

  bool ok_ = false;
  ros::NodeHandle nh_, pnh_;
  NodeParameters params_;
  ros::Subscriber obstacles_sub_, workcell_sub_, joint_states_sub_;
  ros::Publisher trajectory_pub_, markers_pub_, cspace_pub_, cspace_obstacles_pub_, joint_states_pub_;
  ros::ServiceServer plan_srv_;
  ros::SteadyTimer execution_timer_, visualization_timer_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  std::mutex update_mutex_;  ///< one obstacle update at a time (taken before mutex_); guards:
  std::vector<sp::Shape> incoming_;  ///< the set being taken; after a swap, the previous one
  sp::Planner<>::Map spare_map_;     ///< where a new set is built; after a swap, the previous map
  mutable std::mutex mutex_;
  sp::Planner<> planner_;
  sp::PathResult<> path_;
  std::vector<sp::Shape> obstacles_;                     ///< in the base frame, same order as obstacle_ids_
  std::vector<sp::ObstacleId> obstacle_ids_;
  std_msgs::Header obstacles_header_;
  ActiveTrajectory active_;
  sp::JointVector rest_{0.0, 0.0};  ///< configuration when not moving: simulated (execute) or assumed
  bool have_joint_state_ = false;
  sp::JointVector joint_state_{0.0, 0.0};
  sp::Trajectory<> shown_trajectory_;            ///< the last plan, for the markers
  bool show_motion_ = false;                     ///< the last plan was three-axis: shown_motion_
  sp::AxisMotion<> shown_motion_;
  std::vector<std::uint32_t> shown_cells_;
  bool visualization_dirty_ = true;
  std::shared_ptr<const std::vector<visualization_msgs::Marker>> obstacle_markers_;  ///< null: rebuild
  bool obstacle_cspace_stale_ = true;  ///< cspace_obstacles to rebuild and publish
  MotionListener motion_listener_;

  std::mutex log_mutex_;
  ros::SteadyTime last_log_;
  unsigned suppressed_logs_ = 0;
};

}  // namespace scara_planner_ros
