#include "move_to_server.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace scara_planner_ros {

namespace {

using Feedback = scara_planner::MoveToFeedback;
using Result = scara_planner::MoveToResult;
using PlanRes = scara_planner::PlanResponse;

// The action forwards the plan service's codes unchanged.
constexpr bool same(int a, int b) { return a == b; }
static_assert(same(Result::OK, PlanRes::OK) &&
                  same(Result::INVALID_ARGUMENT, PlanRes::INVALID_ARGUMENT) &&
                  same(Result::START_OUT_OF_LIMITS, PlanRes::START_OUT_OF_LIMITS) &&
                  same(Result::GOAL_OUT_OF_LIMITS, PlanRes::GOAL_OUT_OF_LIMITS) &&
                  same(Result::START_IN_COLLISION, PlanRes::START_IN_COLLISION) &&
                  same(Result::GOAL_IN_COLLISION, PlanRes::GOAL_IN_COLLISION) &&
                  same(Result::NO_PATH, PlanRes::NO_PATH) &&
                  same(Result::STOPPED, PlanRes::STOPPED) &&
                  same(Result::GOAL_UNREACHABLE, PlanRes::GOAL_UNREACHABLE) &&
                  same(Result::GOAL_NO_VALID_SOLUTION, PlanRes::GOAL_NO_VALID_SOLUTION) &&
                  same(Result::TRAJECTORY_FAILED, PlanRes::TRAJECTORY_FAILED) &&
                  same(Result::NO_CURRENT_STATE, PlanRes::NO_CURRENT_STATE),
              "MoveTo.action's planning codes must equal Plan.srv's");

std::vector<double> values(const sp::JointVector& q) { return {q.x(), q.y()}; }

std::string pair(const sp::JointVector& q) {
  std::ostringstream s;
  s << "(" << q.x() << ", " << q.y() << ")";
  return s.str();
}

}  // namespace

MoveToServer::MoveToServer(ros::NodeHandle nh, ros::NodeHandle pnh, PlannerRos* node) : node_(node) {
  std::string error;
  if (!readExecutionParameters(pnh, node_->parameters(), &params_, &error)) {
    ROS_FATAL_STREAM("scara_planner: " << error);
    return;
  }
  backend_ = makeExecutionBackend(nh, node_->parameters(), params_);
  node_->setMotionListener([this](PlannerRos::MotionChange c, std::uint64_t g, const trajectory_msgs::JointTrajectory& m,
                                  const ros::SteadyTime& s) { onMotion(c, g, m, s); });
  server_ = std::make_unique<Server>(
      nh, "move_to", [this](const scara_planner::MoveToGoalConstPtr& goal) { execute(goal); }, false);
  server_->start();
  ok_ = true;
}

MoveToServer::~MoveToServer() {
  if (server_) server_->shutdown();
  node_->setMotionListener(nullptr);
}

void MoveToServer::onMotion(PlannerRos::MotionChange change, std::uint64_t generation,
                            const trajectory_msgs::JointTrajectory& msg, const ros::SteadyTime& start) {
  {
    std::lock_guard<std::mutex> lock(events_mutex_);
    event_generation_ = generation;
    event_change_ = change;
  }
  if (backend_) backend_->motionStarted(msg, start);
}

PlannerRos::MotionChange MoveToServer::changeOf(std::uint64_t generation) {
  std::lock_guard<std::mutex> lock(events_mutex_);
  return event_generation_ == generation ? event_change_ : PlannerRos::MotionChange::kStarted;
}

Feedback MoveToServer::feedback(std::uint8_t phase, const PlannerRos::Motion& motion, const ros::SteadyTime& now) {
  Feedback fb;
  fb.phase = phase;
  fb.replans = replans_;
  const double duration = motion.trajectory.duration();
  const double t = (now - motion.start).toSec();
  if (phase == Feedback::PLANNING) {  // nothing of this goal runs yet
    fb.progress = 0.0;
    fb.time_remaining = 0.0;
    if (motion.running) fb.desired_positions = values(commandedState(motion, now).q);
    else if (motion.have_configuration) fb.desired_positions = values(motion.configuration);
  } else if (motion.running && duration > 0.0) {
    fb.progress = std::max(0.0, std::min(1.0, t / duration));
    fb.time_remaining = std::max(0.0, duration - t);
    fb.desired_positions = values(commandedState(motion, now).q);
  } else {
    fb.progress = 1.0;
    if (motion.have_configuration) fb.desired_positions = values(motion.configuration);
    if (duration > 0.0) fb.desired_positions = values(motion.trajectory.path().goal());
  }
  sp::JointVector q;
  if (backend_ && backend_->actual(motion, now, &q)) fb.actual_positions = values(q);
  return fb;
}

void MoveToServer::execute(const scara_planner::MoveToGoalConstPtr& goal) {
  const ros::SteadyTime accepted = ros::SteadyTime::now();
  replans_ = 0;
  PlannerRos::Motion motion = node_->motion();
  server_->publishFeedback(feedback(Feedback::PLANNING, motion, accepted));

  Result result;
  ros::SteadyTime started = accepted;
  // Every ending goes through here: the result's positions and figures, then the state.
  enum class End { kSucceeded, kAborted, kPreempted };
  auto finish = [&](End end, std::uint8_t code, const std::string& message) {
    const ros::SteadyTime now = ros::SteadyTime::now();
    motion = node_->motion();
    result.error_code = code;
    result.message = message;
    result.replans = replans_;
    result.executed_duration = std::max(0.0, (now - started).toSec());
    sp::JointVector q;
    if (backend_ && backend_->actual(motion, now, &q)) result.final_positions = values(q);
    else if (motion.have_configuration) result.final_positions = values(motion.configuration);
    result.final_desired_positions =
        motion.trajectory.duration() > 0.0 || motion.running ? values(motion.trajectory.path().goal())
        : motion.have_configuration                           ? values(motion.configuration)
                                                              : std::vector<double>{};
    ROS_DEBUG_STREAM("scara_planner: move_to: " << message);
    if (end == End::kSucceeded) server_->setSucceeded(result, message);
    else if (end == End::kPreempted) server_->setPreempted(result, message);
    else server_->setAborted(result, message);
  };
  auto reject = [&](std::uint8_t code, const std::string& message) {
    result.planning_time = (ros::SteadyTime::now() - accepted).toSec();
    started = ros::SteadyTime::now();
    finish(End::kAborted, code, message);
  };

  if (!backend_) {
    reject(Result::EXECUTION_DISABLED,
           "execution_disabled: parameter execution is none; the node plans (service plan) but moves nothing");
    return;
  }
  // What runs comes to rest along its path; the new motion starts where it does.
  motion = node_->stopMotion();
  sp::JointVector from = motion.configuration;
  if (motion.running) {
    from = motion.trajectory.path().goal();
  } else if (!motion.have_configuration) {
    const auto& names = node_->parameters().joint_names;
    reject(Result::NO_CURRENT_STATE, "no_current_state: no joint_states with joints " + names[0] + ", " + names[1] +
                                         " has been received");
    return;
  }
  if (!goal->start.empty()) {
    sp::JointVector start;
    std::string why;
    const sp::Status s = jointVectorFromArray(goal->start, "start", &start, &why);
    if (s != sp::Status::kOk) {
      reject(errorCodeOf(s), errorMessage(s, why));
      return;
    }
    const double off = (start - from).cwiseAbs().maxCoeff();
    if (!(off <= params_.start_tolerance)) {
      std::ostringstream m;
      m << "start_not_current: start " << pair(start) << " rad is " << off << " rad from the current configuration "
        << pair(from) << " rad (start_tolerance " << params_.start_tolerance << " rad)";
      reject(Result::START_NOT_CURRENT, m.str());
      return;
    }
  }
  scara_planner::Plan::Request req;
  req.start = values(from);
  req.goal = goal->goal;
  req.goal_position = goal->goal_position;
  req.elbow = goal->elbow;
  req.dry_run = true;
  PlanReply reply;
  node_->planRequest(req, reply);
  if (!reply.fields.success) {
    reject(reply.fields.error_code, reply.fields.message);
    return;
  }
  PlannerRos::Motion next;
  if (!node_->continueMotion(motion.generation, reply.trajectory, &next)) {
    reject(Result::MOTION_CHANGED,
           "motion_changed: obstacles (or a plan service call) changed the motion while this goal was planned; "
           "send the goal again");
    return;
  }
  motion = next;
  started = ros::SteadyTime::now();
  result.planning_time = (started - accepted).toSec();
  std::uint64_t mine = motion.generation;
  std::ostringstream ok_text;
  ok_text << "ok: at " << pair(reply.trajectory.path().goal()) << " rad after a " << reply.trajectory.duration()
          << " s trajectory";

  // Execution: one look at the motion per feedback period.
  bool stopping = false;
  End stop_end = End::kAborted;
  std::uint8_t stop_code = 0;
  std::string stop_message;
  auto stopWith = [&](End end, std::uint8_t code, const std::string& message) {
    motion = node_->stopMotion();
    mine = motion.generation;
    stopping = true;
    stop_end = end;
    stop_code = code;
    stop_message = message;
  };
  std::uint8_t phase = Feedback::EXECUTING;
  const ros::WallDuration period(1.0 / params_.feedback_rate);
  while (true) {
    ros::SteadyTime now = ros::SteadyTime::now();
    motion = node_->motion();
    if (motion.generation != mine) {
      const PlannerRos::MotionChange change = changeOf(motion.generation);
      mine = motion.generation;
      if (change == PlannerRos::MotionChange::kReplanned && !stopping) {
        ++replans_;
        phase = Feedback::REPLANNING;
      } else if (change == PlannerRos::MotionChange::kBlocked) {
        if (!stopping) {
          stopping = true;
          stop_end = End::kAborted;
          stop_code = Result::BLOCKED_NO_PLAN;
          stop_message = "blocked_no_plan: obstacles block the motion and no new plan exists; stopped along the path at " +
                         pair(motion.trajectory.path().goal()) + " rad";
        }
      } else {
        finish(End::kAborted, Result::PREEMPTED,
               "preempted: another motion was started (a plan service call with dry_run false)");
        return;
      }
    }
    if (!ros::ok()) {
      node_->stopMotion();
      finish(End::kAborted, Result::SHUTDOWN, "shutdown: the node is shutting down; the arm was stopped along its path");
      return;
    }
    if (server_->isPreemptRequested()) {
      if (server_->isNewGoalAvailable()) {
        // The next goal starts from where this motion comes to rest.
        node_->stopMotion();
        if (stopping) finish(End::kPreempted, stop_code, stop_message);
        else finish(End::kPreempted, Result::PREEMPTED, "preempted: a new goal took over; the arm comes to rest along "
                                                        "its path and continues to the new goal from there");
        return;
      }
      if (!stopping) stopWith(End::kPreempted, Result::CANCELED, "canceled: the arm stopped along its path");
    }
    if (!stopping && motion.running) {
      const Verdict v = backend_->track(motion, now);
      if (v.kind == Verdict::kViolated) stopWith(End::kAborted, v.code, v.message);
    }
    if (!motion.running) {
      if (stopping) {
        if (stop_code == Result::CANCELED) stop_message += " at " + pair(motion.trajectory.path().goal()) + " rad";
        finish(stop_end, stop_code, stop_message);
        return;
      }
      const Verdict v = backend_->settle(motion, now);
      if (v.kind == Verdict::kOk) {
        finish(End::kSucceeded, Result::OK, ok_text.str());
        return;
      }
      if (v.kind == Verdict::kViolated) {
        finish(End::kAborted, v.code, v.message);
        return;
      }
    }
    server_->publishFeedback(feedback(stopping ? static_cast<std::uint8_t>(Feedback::STOPPING) : phase, motion, now));
    phase = Feedback::EXECUTING;
    // Sleep until the next period, or the motion's end if sooner (so that a result is not late).
    double wait = period.toSec();
    if (motion.running) wait = std::min(wait, std::max(0.0, motion.trajectory.duration() - (now - motion.start).toSec()) + 1e-4);
    ros::WallDuration(wait).sleep();
  }
}

}  // namespace scara_planner_ros
