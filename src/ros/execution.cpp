#include "execution.hpp"

#include <cmath>
#include <sstream>

#include "scara_planner/MoveToAction.h"

namespace scara_planner_ros {

namespace {

using Result = scara_planner::MoveToResult;

bool getRange(const ros::NodeHandle& nh, const std::string& name, double lo, double hi, bool lo_open, double* out,
              std::string* error) {
  double v = *out;
  nh.param(name, v, v);
  if (!std::isfinite(v) || (lo_open ? !(v > lo) : !(v >= lo)) || v > hi) {
    std::ostringstream s;
    s << "parameter " << name << " = " << v << " must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
    *error = s.str();
    return false;
  }
  *out = v;
  return true;
}

/// A per-joint tolerance: one number for both joints or a list of two, each in [0, pi].
bool getTolerance(const ros::NodeHandle& nh, const std::string& name, std::array<double, 2>* out, std::string* error) {
  if (!nh.hasParam(name)) return true;
  std::vector<double> v;
  double scalar = 0.0;
  if (nh.getParam(name, scalar)) v = {scalar, scalar};
  else if (!nh.getParam(name, v)) v.clear();
  if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || v[0] < 0.0 || v[1] < 0.0 || v[0] > sp::kPi ||
      v[1] > sp::kPi) {
    *error = "parameter " + name + " must be a number or a list of 2 numbers in [0, pi] rad (0 = not checked)";
    return false;
  }
  *out = {v[0], v[1]};
  return true;
}

std::string pair(const sp::JointVector& q) {
  std::ostringstream s;
  s << "(" << q.x() << ", " << q.y() << ")";
  return s.str();
}

class SimulatedBackend : public ExecutionBackend {
 public:
  void motionStarted(const trajectory_msgs::JointTrajectory&, const ros::SteadyTime&) override {}
  bool actual(const PlannerRos::Motion& motion, const ros::SteadyTime& now, sp::JointVector* q) override {
    if (motion.running) {
      *q = commandedState(motion, now).q;
      return true;
    }
    *q = motion.configuration;
    return motion.have_configuration;
  }
  Verdict track(const PlannerRos::Motion&, const ros::SteadyTime&) override { return Verdict{}; }
  Verdict settle(const PlannerRos::Motion&, const ros::SteadyTime&) override { return Verdict{}; }
};

class ControllerBackend : public ExecutionBackend {
 public:
  ControllerBackend(ros::NodeHandle nh, const NodeParameters& node, const ExecutionParameters& params)
      : names_(node.joint_names), params_(params) {
    command_pub_ = nh.advertise<trajectory_msgs::JointTrajectory>("command", 1);
    joint_states_sub_ = nh.subscribe("joint_states", 20, &ControllerBackend::jointStates, this,
                                     ros::TransportHints().tcpNoDelay());
  }

  void motionStarted(const trajectory_msgs::JointTrajectory& msg, const ros::SteadyTime& start) override {
    // The controller's clock is ROS time: the trajectory's t = 0 on it (in the past for a
    // motion joined to a running stop; the controller drops points already passed).
    trajectory_msgs::JointTrajectory cmd = msg;
    cmd.header.stamp = ros::Time::now() - ros::Duration((ros::SteadyTime::now() - start).toSec());
    command_pub_.publish(cmd);
  }

  bool actual(const PlannerRos::Motion&, const ros::SteadyTime&, sp::JointVector* q) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_) return false;
    *q = q_;
    return true;
  }

  Verdict track(const PlannerRos::Motion& motion, const ros::SteadyTime& now) override {
    Verdict v;
    sp::JointVector q;
    ros::SteadyTime at;
    if (!latest(now, &q, &at, &v)) return v;
    // Compare with what was commanded when the joint state was measured.
    const sp::JointVector desired = commandedState(motion, at).q;
    for (int i = 0; i < 2; ++i) {
      const double tol = params_.path_tolerance[static_cast<std::size_t>(i)];
      const double err = std::fabs(q[i] - desired[i]);
      if (tol > 0.0 && err > tol) {
        std::ostringstream s;
        s << "path_tolerance_violated: " << names_[static_cast<std::size_t>(i)] << " is " << err
          << " rad from the commanded position (path_tolerance " << tol << " rad) at t = "
          << (at - motion.start).toSec() << " s: actual " << pair(q) << ", commanded " << pair(desired)
          << " rad; stopping along the path";
        v.kind = Verdict::kViolated;
        v.code = Result::PATH_TOLERANCE_VIOLATED;
        v.message = s.str();
        return v;
      }
    }
    return v;
  }

  Verdict settle(const PlannerRos::Motion& motion, const ros::SteadyTime& now) override {
    Verdict v;
    sp::JointVector q;
    ros::SteadyTime at;
    if (!latest(now, &q, &at, &v)) return v;
    const sp::JointVector goal = motion.trajectory.path().goal();
    bool within = true;
    for (int i = 0; i < 2; ++i) {
      const double tol = params_.goal_tolerance[static_cast<std::size_t>(i)];
      if (tol > 0.0 && std::fabs(q[i] - goal[i]) > tol) within = false;
    }
    if (within) return v;
    const double late = (now - motion.start).toSec() - motion.trajectory.duration();
    if (late <= params_.goal_time_tolerance) {
      v.kind = Verdict::kWait;
      return v;
    }
    std::ostringstream s;
    s << "goal_tolerance_violated: " << late << " s after the trajectory's end the arm is at " << pair(q)
      << " rad, goal " << pair(goal) << " rad (goal_tolerance " << params_.goal_tolerance[0] << ", "
      << params_.goal_tolerance[1] << " rad, goal_time_tolerance " << params_.goal_time_tolerance << " s)";
    v.kind = Verdict::kViolated;
    v.code = Result::GOAL_TOLERANCE_VIOLATED;
    v.message = s.str();
    return v;
  }

 private:
  void jointStates(const sensor_msgs::JointState::ConstPtr& msg) {
    sp::JointVector q;
    std::string why;
    if (!configurationFromJointState(*msg, names_, &q, &why)) return;  // other joints share the topic
    const ros::SteadyTime received = ros::SteadyTime::now();
    // When the state was measured, on the steady clock (the receive time for a 0 stamp).
    ros::SteadyTime measured = received;
    if (!msg->header.stamp.isZero()) {
      const double age = (ros::Time::now() - msg->header.stamp).toSec();
      if (age > 0.0 && age < 1.0) measured = received - ros::WallDuration(age);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    q_ = q;
    measured_ = measured;
    received_ = received;
    have_ = true;
  }

  bool latest(const ros::SteadyTime& now, sp::JointVector* q, ros::SteadyTime* at, Verdict* v) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double age = have_ ? (now - received_).toSec() : 1e300;
    if (age > params_.joint_states_timeout) {
      std::ostringstream s;
      s << "no_joint_states: no joint_states with joints " << names_[0] << ", " << names_[1] << " for "
        << (have_ ? age : params_.joint_states_timeout) << " s (joint_states_timeout " << params_.joint_states_timeout
        << " s); stopping along the path";
      v->kind = Verdict::kViolated;
      v->code = Result::NO_JOINT_STATES;
      v->message = s.str();
      return false;
    }
    *q = q_;
    *at = measured_;
    return true;
  }

  JointNames names_;
  ExecutionParameters params_;
  ros::Publisher command_pub_;
  ros::Subscriber joint_states_sub_;
  std::mutex mutex_;
  bool have_ = false;
  sp::JointVector q_{0.0, 0.0};
  ros::SteadyTime measured_, received_;
};

}  // namespace

bool readExecutionParameters(const ros::NodeHandle& pnh, const NodeParameters& node, ExecutionParameters* p,
                             std::string* error) {
  p->mode = node.execution == "simulated"    ? ExecutionMode::kSimulated
            : node.execution == "controller" ? ExecutionMode::kController
                                             : ExecutionMode::kNone;
  if (!getRange(pnh, "feedback_rate", 0.0, 1000.0, true, &p->feedback_rate, error)) return false;
  if (!getRange(pnh, "start_tolerance", 0.0, sp::kPi, false, &p->start_tolerance, error)) return false;
  if (!getTolerance(pnh, "path_tolerance", &p->path_tolerance, error)) return false;
  if (!getTolerance(pnh, "goal_tolerance", &p->goal_tolerance, error)) return false;
  if (!getRange(pnh, "goal_time_tolerance", 0.0, 60.0, false, &p->goal_time_tolerance, error)) return false;
  if (!getRange(pnh, "joint_states_timeout", 0.0, 60.0, true, &p->joint_states_timeout, error)) return false;
  return true;
}

std::unique_ptr<ExecutionBackend> makeExecutionBackend(ros::NodeHandle nh, const NodeParameters& node,
                                                       const ExecutionParameters& params) {
  switch (params.mode) {
    case ExecutionMode::kSimulated:
      return std::make_unique<SimulatedBackend>();
    case ExecutionMode::kController:
      return std::make_unique<ControllerBackend>(nh, node, params);
    case ExecutionMode::kNone:
      break;
  }
  return nullptr;
}

sp::TrajectoryState commandedState(const PlannerRos::Motion& motion, const ros::SteadyTime& now) {
  return motion.trajectory.evaluate((now - motion.start).toSec());
}

}  // namespace scara_planner_ros
