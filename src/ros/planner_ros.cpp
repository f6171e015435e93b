#include "planner_ros.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace scara_planner_ros {

namespace {

using Clock = std::chrono::steady_clock;

template <typename T>
std::string str(const T& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// A pair of numbers; a single number is accepted for both joints when `allow_scalar`.
bool getPair(const ros::NodeHandle& nh, const std::string& name, bool allow_scalar, std::array<double, 2>* out,
             std::string* error) {
  if (!nh.hasParam(name)) return true;  // keep the default
  std::vector<double> v;
  double s = 0.0;
  if (allow_scalar && nh.getParam(name, s)) {
    v = {s, s};
  } else if (!nh.getParam(name, v)) {
    *error = "parameter " + name + " must be a list of 2 numbers";
    return false;
  }
  if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1])) {
    *error = "parameter " + name + " must be a list of 2 finite numbers";
    return false;
  }
  *out = {v[0], v[1]};
  return true;
}

bool getPositive(const ros::NodeHandle& nh, const std::string& name, double lo, double hi, double* out,
                 std::string* error) {
  double v = *out;
  nh.param(name, v, v);
  if (!std::isfinite(v) || !(v > lo) || v > hi) {
    *error = "parameter " + name + " = " + str(v) + " must be in (" + str(lo) + ", " + str(hi) + "]";
    return false;
  }
  *out = v;
  return true;
}

struct Deadline {
  Clock::time_point until;
  static bool expired(void* ctx) {
    return Clock::now() >= static_cast<Deadline*>(ctx)->until || !ros::ok();
  }
};

}  // namespace

bool readParameters(const ros::NodeHandle& pnh, NodeParameters* p, std::string* error) {
  sp::PlannerConfig& cfg = p->planner;
  std::array<double, 2> a{};
  if (!getPair(pnh, "link_lengths", false, &cfg.robot.link_length, error)) return false;
  if (!getPair(pnh, "link_radii", false, &cfg.robot.link_radius, error)) return false;
  a = {sp::radToDeg(cfg.robot.limits[0].lower), sp::radToDeg(cfg.robot.limits[1].lower)};
  if (!getPair(pnh, "joint_lower_limits_deg", false, &a, error)) return false;
  cfg.robot.limits[0].lower = sp::degToRad(a[0]);
  cfg.robot.limits[1].lower = sp::degToRad(a[1]);
  a = {sp::radToDeg(cfg.robot.limits[0].upper), sp::radToDeg(cfg.robot.limits[1].upper)};
  if (!getPair(pnh, "joint_upper_limits_deg", false, &a, error)) return false;
  cfg.robot.limits[0].upper = sp::degToRad(a[0]);
  cfg.robot.limits[1].upper = sp::degToRad(a[1]);
  if (sp::validate(cfg.robot) != sp::Status::kOk) {
    *error = "link_lengths, link_radii or joint limits invalid: lengths must be in (0, 1e6] m, radii in [0, 1e6] m, "
             "and each joint's upper limit above its lower limit by at most 360 deg";
    return false;
  }
  a = {sp::radToDeg(cfg.step[0]), sp::radToDeg(cfg.step[1])};
  if (!getPair(pnh, "grid_step_deg", true, &a, error)) return false;
  cfg.step = {sp::degToRad(a[0]), sp::degToRad(a[1])};

  std::string mode = "conservative";
  pnh.param<std::string>("cell_mode", mode, mode);
  if (mode == "conservative") {
    cfg.cspace.mode = sp::CellMode::kConservative;
  } else if (mode == "center") {
    cfg.cspace.mode = sp::CellMode::kCenter;
  } else {
    *error = "parameter cell_mode = '" + mode + "' must be conservative or center";
    return false;
  }
  pnh.param("clearance", cfg.cspace.clearance, cfg.cspace.clearance);
  std::string cost = "joint_distance";
  pnh.param<std::string>("cost", cost, cost);
  if (cost == "joint_distance") {
    cfg.cost = sp::CostModel::kJointDistance;
  } else if (cost == "motion_time") {
    cfg.cost = sp::CostModel::kMotionTime;
  } else {
    *error = "parameter cost = '" + cost + "' must be joint_distance or motion_time";
    return false;
  }
  pnh.param("corner_cutting", cfg.search.corner_cutting, cfg.search.corner_cutting);
  std::string search = sp::toString(cfg.search.algorithm);
  pnh.param<std::string>("search", search, search);
  if (!sp::parseSearchAlgorithm(search, &cfg.search.algorithm)) {
    *error = "parameter search = '" + search + "' must be auto, astar or jump_point";
    return false;
  }
  const std::string conflict = sp::searchConflict(cfg.search.algorithm, cfg.cspace.mode, cfg.search.corner_cutting);
  if (!conflict.empty()) {
    *error = "parameter search = " + conflict + " (cell_mode, corner_cutting)";
    return false;
  }
  int expansions = 0;
  pnh.param("max_expansions", expansions, expansions);
  if (expansions < 0) {
    *error = "parameter max_expansions must be >= 0 (0 = unlimited)";
    return false;
  }
  cfg.search.max_expansions = static_cast<std::size_t>(expansions);
  // A smaller poll interval keeps planning_timeout sharp; a poll is one clock read.
  cfg.search.stop_check_interval = 256;

  a = {sp::radToDeg(p->limits.max_velocity[0]), sp::radToDeg(p->limits.max_velocity[1])};
  if (!getPair(pnh, "max_velocity_deg_s", false, &a, error)) return false;
  p->limits.max_velocity = {sp::degToRad(a[0]), sp::degToRad(a[1])};
  a = {sp::radToDeg(p->limits.max_acceleration[0]), sp::radToDeg(p->limits.max_acceleration[1])};
  if (!getPair(pnh, "max_acceleration_deg_s2", false, &a, error)) return false;
  p->limits.max_acceleration = {sp::degToRad(a[0]), sp::degToRad(a[1])};
  if (sp::validate(p->limits) != sp::Status::kOk) {
    *error = "parameters max_velocity_deg_s and max_acceleration_deg_s2 must be finite and > 0";
    return false;
  }
  cfg.max_velocity = p->limits.max_velocity;

  std::vector<std::string> names;
  if (pnh.getParam("joint_names", names)) {
    if (names.size() != 2 || names[0].empty() || names[1].empty() || names[0] == names[1]) {
      *error = "parameter joint_names must hold 2 distinct, non-empty names";
      return false;
    }
    p->joint_names = {names[0], names[1]};
  }
  pnh.param<std::string>("base_frame", p->base_frame, p->base_frame);
  if (p->base_frame.empty()) {
    *error = "parameter base_frame must not be empty";
    return false;
  }
  pnh.param("execute", p->execute, p->execute);
  pnh.param("replan", p->replan, p->replan);
  if (!getPositive(pnh, "execution_rate", 0.0, 1000.0, &p->execution_rate, error)) return false;
  if (pnh.hasParam("trajectory_sample_period")) {
    *error = "parameter trajectory_sample_period was renamed sample_period (s, (0, 1], default 0.004)";
    return false;
  }
  if (!getPositive(pnh, "sample_period", 0.0, 1.0, &p->sample_period, error)) return false;
  if (!getPositive(pnh, "planning_timeout", 0.0, 60.0, &p->planning_timeout, error)) return false;
  if (!getPositive(pnh, "transform_timeout", 0.0, 10.0, &p->transform_timeout, error)) return false;
  if (!getPositive(pnh, "visualization_rate", 0.0, 100.0, &p->visualization_rate, error)) return false;
  int max_obstacles = static_cast<int>(p->max_obstacles);
  pnh.param("max_obstacles", max_obstacles, max_obstacles);
  if (max_obstacles < 0 || static_cast<std::size_t>(max_obstacles) > sp::kMaxObstacles) {
    *error = "parameter max_obstacles must be in [0, " + std::to_string(sp::kMaxObstacles) + "]";
    return false;
  }
  p->max_obstacles = static_cast<std::size_t>(max_obstacles);
  a = {sp::radToDeg(p->initial_configuration.x()), sp::radToDeg(p->initial_configuration.y())};
  if (!getPair(pnh, "initial_configuration_deg", false, &a, error)) return false;
  p->initial_configuration = sp::JointVector(sp::degToRad(a[0]), sp::degToRad(a[1]));

  MarkerStyle& st = p->style;
  if (!getPositive(pnh, "obstacle_height", 0.0, 100.0, &st.obstacle_height, error)) return false;
  pnh.param("arm_height", st.arm_z, st.arm_z);
  pnh.param("arm_marker_poses", st.arm_poses, st.arm_poses);
  if (st.arm_poses < 2 || st.arm_poses > 1000) {
    *error = "parameter arm_marker_poses must be in [2, 1000]";
    return false;
  }
  if (!getPair(pnh, "cspace_display_origin", false, &st.cspace.origin, error)) return false;
  if (!getPositive(pnh, "cspace_display_size", 0.0, 1000.0, &st.cspace.size, error)) return false;
  return true;
}

PlannerRos::PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  std::string error;
  if (!readParameters(pnh_, &params_, &error)) {
    ROS_FATAL_STREAM("scara_planner: " << error);
    return;
  }
  const sp::Status s = planner_.configure(params_.planner);
  if (s != sp::Status::kOk) {
    ROS_FATAL_STREAM("scara_planner: " << errorMessage(s, "check link_lengths, link_radii, joint limits, grid_step_deg "
                                                          "(must divide each joint range) and clearance"));
    return;
  }
  if (!params_.planner.robot.withinLimits(params_.initial_configuration)) {
    ROS_FATAL("scara_planner: initial_configuration_deg is outside the joint limits");
    return;
  }
  rest_ = params_.initial_configuration;
  obstacles_header_.frame_id = params_.base_frame;
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);

  trajectory_pub_ = nh_.advertise<trajectory_msgs::JointTrajectory>("planned_trajectory", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  cspace_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("cspace", 1, true);
  if (params_.execute) {
    joint_states_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
    execution_timer_ = nh_.createSteadyTimer(ros::WallDuration(1.0 / params_.execution_rate),
                                             &PlannerRos::executionTimerCallback, this);
  } else {
    joint_states_sub_ = nh_.subscribe("joint_states", 10, &PlannerRos::jointStatesCallback, this);
  }
  visualization_timer_ = nh_.createSteadyTimer(ros::WallDuration(1.0 / params_.visualization_rate),
                                               &PlannerRos::visualizationTimerCallback, this);
  obstacles_sub_ = nh_.subscribe("obstacles", 10, &PlannerRos::obstaclesCallback, this);
  workcell_sub_ = nh_.subscribe("workcell", 10, &PlannerRos::workcellCallback, this);
  plan_srv_ = nh_.advertiseService("plan", &PlannerRos::planCallback, this);
  ok_ = true;
  const sp::GridGeometry& g = planner_.grid();
  ROS_INFO_STREAM("scara_planner: links " << params_.planner.robot.link_length[0] << " m, "
                                          << params_.planner.robot.link_length[1] << " m; grid " << g.cols() << " x "
                                          << g.rows() << " cells (" << sp::toString(params_.planner.cspace.mode)
                                          << "); base frame " << params_.base_frame
                                          << (params_.execute ? "; simulating execution" : ""));
}

void PlannerRos::logRejected(const std::string& what) {
  // A flood of bad messages must not become a flood of log lines: at most 10 a second.
  std::lock_guard<std::mutex> lock(log_mutex_);
  const ros::SteadyTime now = ros::SteadyTime::now();
  if ((now - last_log_).toSec() < 0.1) {
    ++suppressed_logs_;
    return;
  }
  last_log_ = now;
  if (suppressed_logs_ > 0) {
    ROS_ERROR_STREAM("scara_planner: " << what << " (" << suppressed_logs_ << " similar messages not logged)");
  } else {
    ROS_ERROR_STREAM("scara_planner: " << what);
  }
  suppressed_logs_ = 0;
}

bool PlannerRos::transformToBase(const std_msgs::Header& header, const char* what, PlanarTransform* to_base) {
  // Without the lock: tf2's buffer is thread-safe, planning goes on.
  *to_base = PlanarTransform{};
  const std::string& frame = header.frame_id;
  if (frame.empty() || frame == params_.base_frame) return true;
  geometry_msgs::TransformStamped tf;
  try {
    tf = tf_buffer_.lookupTransform(params_.base_frame, frame, header.stamp, ros::Duration(params_.transform_timeout));
  } catch (const tf2::TransformException& e) {
    logRejected(std::string(what) + " rejected, previous obstacles kept: no transform from '" + frame + "' to '" +
                params_.base_frame + "': " + e.what());
    return false;
  }
  std::string why;
  if (!planarTransformFromMessage(tf.transform, to_base, &why)) {
    logRejected(std::string(what) + " rejected, previous obstacles kept: frame '" + frame + "' -> '" +
                params_.base_frame + "': " + why);
    return false;
  }
  return true;
}

void PlannerRos::obstaclesCallback(const scara_planner::CircleObstacles::ConstPtr& msg) {
  PlanarTransform to_base;
  if (!transformToBase(msg->header, "obstacles", &to_base)) return;
  std::vector<sp::CircleObstacle> circles;
  std::string why;
  const sp::Status s = circlesFromMessage(*msg, to_base, params_.max_obstacles, &circles, &why);
  if (s != sp::Status::kOk) {
    logRejected("obstacles rejected, previous obstacles kept: " + errorMessage(s, why));
    return;
  }
  acceptObstacles(shapesFromCircles(circles), msg->header, "obstacles");
}

void PlannerRos::workcellCallback(const scara_planner::Workcell::ConstPtr& msg) {
  PlanarTransform to_base;
  if (!transformToBase(msg->header, "workcell", &to_base)) return;
  std::vector<sp::Shape> shapes;
  std::string why;
  const sp::Status s = workcellFromMessage(*msg, to_base, params_.max_obstacles, &shapes, &why);
  if (s != sp::Status::kOk) {
    logRejected("workcell rejected, previous obstacles kept: " + errorMessage(s, why));
    return;
  }
  acceptObstacles(shapes, msg->header, "workcell");
}

void PlannerRos::acceptObstacles(const std::vector<sp::Shape>& shapes, const std_msgs::Header& header,
                                 const char* what) {
  std::lock_guard<std::mutex> lock(mutex_);
  const sp::Status applied = applyObstacles(shapes);
  if (applied != sp::Status::kOk) {
    logRejected(std::string(what) + " rejected, previous obstacles kept: " + errorMessage(applied));
    return;
  }
  obstacles_header_ = header;
  if (obstacles_header_.frame_id.empty()) obstacles_header_.frame_id = params_.base_frame;
  visualization_dirty_ = true;
  checkActiveTrajectoryLocked();
}

sp::Status PlannerRos::applyObstacles(const std::vector<sp::Shape>& circles) {
  auto& map = planner_.obstacleMapAsIs();  // changes only: nothing to rasterise first
  auto same = [](const sp::Shape& a, const sp::Shape& b) {
    if (a.kind != b.kind || a.height != b.height) return false;
    if (a.kind == sp::ShapeKind::kCircle)
      return a.circle.x == b.circle.x && a.circle.y == b.circle.y && a.circle.radius == b.circle.radius;
    if (a.vertex_count != b.vertex_count) return false;
    for (std::size_t i = 0; i < a.vertex_count; ++i)
      if (a.vertices[i] != b.vertices[i]) return false;
    return true;
  };
  // A few circles moved (the usual sensor update): move only those, which re-rasterises (with
  // the default deferral: marks for the next plan) only their columns. Otherwise rebuild.
  if (circles.size() == obstacles_.size()) {
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < circles.size() && changed.size() <= 8; ++i)
      if (!same(circles[i], obstacles_[i])) changed.push_back(i);
    if (changed.size() <= 8) {
      for (std::size_t i : changed) {
        const sp::Status s = map.move(obstacle_ids_[i], circles[i]);
        if (s != sp::Status::kOk) return s;  // not reached: circles are validated
        obstacles_[i] = circles[i];
      }
      return sp::Status::kOk;
    }
  }
  std::vector<sp::ObstacleId> ids(circles.size());
  map.clear();
  for (std::size_t i = 0; i < circles.size(); ++i) {
    const sp::Status s = map.add(circles[i], &ids[i]);
    if (s != sp::Status::kOk) {
      // Restore the previous set so that a failure leaves the state as it was.
      map.clear();
      for (std::size_t j = 0; j < obstacles_.size(); ++j)
        if (map.add(obstacles_[j], &obstacle_ids_[j]) != sp::Status::kOk) break;
      return s;
    }
  }
  obstacles_ = circles;
  obstacle_ids_.swap(ids);
  return sp::Status::kOk;
}

void PlannerRos::jointStatesCallback(const sensor_msgs::JointState::ConstPtr& msg) {
  sp::JointVector q;
  std::string why;
  if (!configurationFromJointState(*msg, params_.joint_names, &q, &why)) {
    // Other publishers may share the topic with other joints: not an error worth a log flood.
    ROS_DEBUG_STREAM_THROTTLE(5.0, "scara_planner: joint_states ignored: " << why);
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  joint_state_ = q;
  have_joint_state_ = true;
}

bool PlannerRos::currentConfigurationLocked(const ros::SteadyTime& now, sp::JointVector* q) const {
  if (params_.execute) {
    *q = active_.running ? active_.trajectory.evaluate((now - active_.start).toSec()).q : rest_;
    return true;
  }
  if (have_joint_state_) {
    *q = joint_state_;
    return true;
  }
  if (active_.running) {
    *q = active_.trajectory.evaluate((now - active_.start).toSec()).q;
    return true;
  }
  return false;
}

PlannerRos::PlanOutcome PlannerRos::planLocked(const sp::JointVector& start, const sp::JointVector& goal) {
  PlanOutcome out;
  Deadline deadline{Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(params_.planning_timeout))};
  sp::PlanHooks hooks;
  hooks.stop.fn = &Deadline::expired;
  hooks.stop.ctx = &deadline;
  const auto t0 = Clock::now();
  out.status = planner_.plan(start, goal, &path_, hooks);
  out.planning_time = std::chrono::duration<double>(Clock::now() - t0).count();
  if (out.status != sp::Status::kOk) {
    if (out.status == sp::Status::kNoPath)
      out.detail = std::to_string(path_.reachable_cells) + " cells reachable from start cell " +
                   std::to_string(path_.start_cell) + ", goal cell " + std::to_string(path_.goal_cell);
    else if (out.status == sp::Status::kStopped)
      out.detail = "planning_timeout of " + str(params_.planning_timeout) + " s elapsed";
    else if (out.status == sp::Status::kBudgetExhausted)
      out.detail = "max_expansions = " + std::to_string(params_.planner.search.max_expansions);
    else if (out.status == sp::Status::kStartCellBlocked)
      out.detail = "start cell " + std::to_string(path_.start_cell);
    else if (out.status == sp::Status::kGoalCellBlocked)
      out.detail = "goal cell " + std::to_string(path_.goal_cell);
    return out;
  }
  // The core trajectory layer, as scara_plan runs it (src/scenario_runner.hpp).
  sp::SmoothedPath smoothed;
  sp::smoothPath(planner_.obstacleMapAsIs(), path_.waypoints, params_.limits, &smoothed);
  if (smoothed.status != sp::Status::kOk) {
    out.status = smoothed.status;
    out.detail = "in " + smoothed.failed_stage;
    return out;
  }
  const double points = std::floor(smoothed.trajectory.duration() / params_.sample_period) + 2.0;
  if (points > static_cast<double>(kMaxTrajectoryPoints)) {
    out.status = sp::Status::kCapacityExceeded;
    out.detail = "sampling a " + str(smoothed.trajectory.duration()) + " s trajectory every " +
                 str(params_.sample_period) + " s needs more than " + std::to_string(kMaxTrajectoryPoints) +
                 " points (raise sample_period)";
    return out;
  }
  out.trajectory = std::move(smoothed.trajectory);
  out.blend_stats = smoothed.blend_stats;
  out.cell_ids.assign(path_.cell_ids.begin(), path_.cell_ids.end());
  return out;
}

PlannerRos::PlanOutcome PlannerRos::planToPositionLocked(const sp::JointVector& start, const geometry_msgs::Point& goal,
                                                         ElbowChoice elbow, sp::JointVector* goal_q) {
  PlanOutcome out;
  const sp::ElbowPreference preference = elbow == ElbowChoice::kLeft    ? sp::ElbowPreference::kLeft
                                         : elbow == ElbowChoice::kRight ? sp::ElbowPreference::kRight
                                                                        : sp::ElbowPreference::kAuto;
  // The same choice as scara_plan's goal_xy (src/scenario_runner.hpp).
  const sp::CartesianGoalChoice choice = sp::chooseCartesianGoals(
      params_.planner.robot, planner_.obstacleMapAsIs(), sp::Point2(goal.x, goal.y), preference, "goal_position");
  if (choice.status != sp::Status::kOk) {
    out.status = choice.status;
    out.detail = (choice.qualifier.empty() ? "" : choice.qualifier.substr(1) + ": ") + choice.detail;
    return out;
  }
  // Every valid solution of the wanted elbow is planned; the fastest trajectory wins.
  bool have = false;
  double total_time = 0.0;
  std::string durations;
  for (std::size_t i : choice.to_plan) {
    const sp::GoalCandidate& c = choice.candidates[i];
    PlanOutcome o = planLocked(start, c.q);
    total_time += o.planning_time;
    durations += std::string(", ") + sp::toString(c.elbow) + " " +
                 (o.status == sp::Status::kOk ? str(o.trajectory.duration()) + " s" : sp::toKey(o.status));
    if (o.status == sp::Status::kOk && (!have || o.trajectory.duration() < out.trajectory.duration())) {
      out = std::move(o);
      *goal_q = c.q;
      out.note = std::string(sp::toString(c.elbow)) + " elbow solution";
      have = true;
    } else if (!have && out.status == sp::Status::kNotConfigured) {
      out = std::move(o);  // keep the first failure to report
    }
  }
  if (choice.to_plan.size() > 1) out.note += (out.note.empty() ? "" : "; ") + std::string("elbow auto") + durations;
  out.planning_time = total_time;
  return out;
}

trajectory_msgs::JointTrajectory PlannerRos::trajectoryMessage(const sp::Trajectory<>& trajectory) const {
  sp::Buffer<sp::TrajectoryState, 0> samples;
  // Cannot fail: the period is validated and planLocked bounded the count.
  if (sp::sampleTrajectory(trajectory, params_.sample_period, &samples) != sp::Status::kOk) samples.clear();
  return toMessage(samples.data(), samples.size(), params_.joint_names, params_.base_frame);
}

void PlannerRos::startTrajectoryLocked(const PlanOutcome& plan, const sp::JointVector& goal,
                                       const ros::SteadyTime& now, const trajectory_msgs::JointTrajectory& msg) {
  active_.running = true;
  active_.trajectory = plan.trajectory;
  active_.start = now;
  active_.goal = goal;
  shown_trajectory_ = plan.trajectory;
  shown_cells_ = plan.cell_ids;
  visualization_dirty_ = true;
  trajectory_pub_.publish(msg);
}

bool PlannerRos::planCallback(scara_planner::Plan::Request& req, PlanReply& reply) {
  std::lock_guard<std::mutex> lock(mutex_);
  scara_planner::PlanResponse& res = reply.fields;
  const ros::SteadyTime now = ros::SteadyTime::now();
  res.obstacles_header = obstacles_header_;
  auto fail = [&res](sp::Status s, const std::string& detail) {
    res.success = false;
    res.error_code = errorCodeOf(s);
    res.message = errorMessage(s, detail);
    ROS_DEBUG_STREAM("scara_planner: plan failed: " << res.message);  // the caller has the message
    return true;  // the service call itself succeeded; the answer says why planning did not
  };

  sp::JointVector start, goal;
  std::string why;
  if (req.start.empty()) {
    if (!currentConfigurationLocked(now, &start)) {
      res.success = false;
      res.error_code = scara_planner::PlanResponse::NO_CURRENT_STATE;
      res.message = "no_current_state: start is empty and no joint_states with joints " + params_.joint_names[0] +
                    ", " + params_.joint_names[1] + " has been received";
      ROS_DEBUG_STREAM("scara_planner: plan failed: " << res.message);  // the caller has the message
      return true;
    }
  } else {
    const sp::Status s = jointVectorFromArray(req.start, "start", &start, &why);
    if (s != sp::Status::kOk) return fail(s, why);
  }

  PlanOutcome plan;
  if (!req.goal.empty()) {
    const sp::Status s = jointVectorFromArray(req.goal, "goal", &goal, &why);
    if (s != sp::Status::kOk) return fail(s, why);
    plan = planLocked(start, goal);
  } else {
    ElbowChoice elbow;
    if (!parseElbow(req.elbow, &elbow))
      return fail(sp::Status::kInvalidArgument, "elbow '" + req.elbow + "' must be left, right or auto");
    const auto& p = req.goal_position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return fail(sp::Status::kInvalidArgument, "goal_position is not finite");
    // A start problem is reported as such even when the Cartesian goal is also bad.
    const sp::Robot& robot = params_.planner.robot;
    if (!robot.withinLimits(start)) return fail(sp::Status::kStartOutOfLimits, "");
    if (!planner_.obstacleMapAsIs().configurationFree(start)) return fail(sp::Status::kStartInCollision, "");
    plan = planToPositionLocked(start, p, elbow, &goal);
  }
  res.planning_time = plan.planning_time;
  if (plan.status != sp::Status::kOk) return fail(plan.status, plan.detail);

  res.success = true;
  res.error_code = errorCodeOf(sp::Status::kOk);
  std::string flips;
  sp::forEachElbowFlip(plan.trajectory, [&flips](const sp::ElbowFlip& f) {
    flips += std::string(flips.empty() ? "" : ", ") + "t = " + str(f.t) + " s at (" + str(f.q.x()) + ", " +
             str(f.q.y()) + ") rad to " + (f.to_right ? "right" : "left");
  });
  // Cannot fail: the period is validated and planLocked bounded the count.
  if (reply.setTrajectory(plan.trajectory, params_.sample_period, params_.joint_names, params_.base_frame) !=
      sp::Status::kOk)
    return fail(sp::Status::kInvalidArgument, "sample_period " + str(params_.sample_period));
  res.message = "ok: " + str(plan.trajectory.duration()) + " s, " + std::to_string(reply.pointCount()) +
                " points; " + std::to_string(plan.trajectory.path().size()) + " path pieces, " +
                std::to_string(plan.blend_stats.blended) + " corners blended, " +
                std::to_string(plan.blend_stats.sharp) + " sharp; elbow flips: " + (flips.empty() ? "none" : flips) +
                (plan.note.empty() ? "" : "; " + plan.note);
  res.cell_ids = plan.cell_ids;
  if (!req.dry_run) startTrajectoryLocked(plan, goal, now, trajectoryMessage(plan.trajectory));
  return true;
}

namespace {

/// One piece of a blended path as a curve for sp::minimumClearance (arc length, |dq/ds| = 1).
struct PieceCurve {
  const sp::PathPiece* piece;
  double length() const { return piece->length; }
  sp::JointVector position(double s) const { return piece->position(s); }
};

/// The part of `p` from sigma to its end, as a piece of the same kind.
sp::PathPiece pieceTail(const sp::PathPiece& p, double sigma) {
  sp::PathPiece t = p;
  t.a = p.position(sigma);
  t.length = p.length - sigma;
  if (p.kind == sp::PieceKind::kArc) {
    const double sg = p.sweep < 0.0 ? -1.0 : 1.0;
    t.angle0 = p.angle0 + sg * sigma / p.radius;
    t.sweep = sg * t.length / p.radius;
  }
  return t;
}

/// Certified: is the whole piece free with the map's clearance? First the check the trajectory
/// layer certified it with (sp::pieceFree: segmentFree for lines, blendPath's chord
/// certificate for arcs, with the blend options smoothPath uses); when that cannot prove it,
/// the proven lower bound of the actual minimum clearance along the piece (exact to 1e-7 m).
template <typename Checker>
bool pieceStillFree(const Checker& checker, const sp::PathPiece& p) {
  if (!(p.length > 0.0)) return true;
  if (sp::pieceFree(checker, p, sp::defaultBlendOptions())) return true;
  return sp::minimumClearance(checker, PieceCurve{&p}).lower_bound >= checker.clearance();
}

}  // namespace

bool PlannerRos::remainingMotionFree(const ActiveTrajectory& active, double t) const {
  // The rest of the motion is exactly the rest of the blended path (lines and certified arcs):
  // the arm follows trajectory.path() at every instant, not the chords between samples.
  const auto checker = sp::makeCollisionChecker(planner_.obstacleMapAsIs());
  const sp::Trajectory<>& traj = active.trajectory;
  const sp::BlendedPath<>& path = traj.path();
  const auto& knots = traj.knots();
  if (path.size() == 0 || knots.size() < 2) return planner_.obstacleMapAsIs().configurationFree(path.goal());
  // Path parameter reached at time t (the time law of Trajectory::evaluate).
  double s = path.length();
  if (t < traj.duration()) {
    std::size_t k = 0;
    while (k + 2 < knots.size() && knots[k + 1].t <= t) ++k;
    const double tau = std::max(0.0, t - knots[k].t);
    s = std::max(knots[k].s, std::min(knots[k + 1].s, knots[k].s + knots[k].sd * tau + 0.5 * knots[k].sdd * tau * tau));
  }
  const std::size_t i = path.pieceAt(s);
  const sp::PathPiece& current = path[i];
  const double sigma = std::max(0.0, std::min(current.length, s - current.s0));
  // The current piece: its remaining part, or (the certificate it was planned with) all of it.
  if (!pieceStillFree(checker, pieceTail(current, sigma)) && !pieceStillFree(checker, current)) return false;
  for (std::size_t j = i + 1; j < path.size(); ++j)
    if (!pieceStillFree(checker, path[j])) return false;
  return true;
}

void PlannerRos::checkActiveTrajectoryLocked() {
  if (!params_.replan || !active_.running) return;
  const ros::SteadyTime now = ros::SteadyTime::now();
  const double t = (now - active_.start).toSec();
  if (t >= active_.trajectory.duration()) {
    if (params_.execute) rest_ = active_.trajectory.path().goal();
    active_.running = false;
    return;
  }
  if (remainingMotionFree(active_, t)) return;

  // Stop where the arm is, then plan from there to the same goal.
  const sp::JointVector here = active_.trajectory.evaluate(t).q;
  active_.running = false;
  if (params_.execute) rest_ = here;
  sp::JointVector start = here;
  if (!params_.execute && have_joint_state_) start = joint_state_;
  const PlanOutcome plan = planLocked(start, active_.goal);
  if (plan.status != sp::Status::kOk) {
    ROS_ERROR_STREAM("scara_planner: new obstacles block the trajectory being executed; stopped at ("
                     << here.x() << ", " << here.y() << ") rad; replanning failed: "
                     << errorMessage(plan.status, plan.detail));
    // An empty trajectory makes a joint_trajectory_controller stop and hold.
    trajectory_msgs::JointTrajectory stop;
    stop.joint_names.assign(params_.joint_names.begin(), params_.joint_names.end());
    trajectory_pub_.publish(stop);
    shown_trajectory_ = sp::Trajectory<>();
    shown_cells_.clear();
    visualization_dirty_ = true;
    return;
  }
  ROS_INFO_STREAM("scara_planner: new obstacles block the trajectory being executed; replanned from ("
                  << start.x() << ", " << start.y() << ") rad, " << plan.trajectory.duration() << " s");
  startTrajectoryLocked(plan, active_.goal, now, trajectoryMessage(plan.trajectory));
}

void PlannerRos::executionTimerCallback(const ros::SteadyTimerEvent&) {
  sp::TrajectoryState state;
  ros::Time stamp;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::SteadyTime now = ros::SteadyTime::now();
    stamp = ros::Time::now();  // the same instant as the state
    if (active_.running) {
      const double t = (now - active_.start).toSec();
      state = active_.trajectory.evaluate(t);
      if (t >= active_.trajectory.duration()) {
        active_.running = false;
        rest_ = active_.trajectory.path().goal();
        state.qd.setZero();
      }
    } else {
      state.q = rest_;
    }
  }
  joint_states_pub_.publish(toJointStateMessage(params_.joint_names, state, stamp));
}

void PlannerRos::visualizationTimerCallback(const ros::SteadyTimerEvent&) {
  visualization_msgs::MarkerArray markers;
  nav_msgs::OccupancyGrid grid;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!visualization_dirty_) return;
    visualization_dirty_ = false;
    const ros::Time stamp = ros::Time::now();
    SceneView scene;
    scene.robot = &params_.planner.robot;
    scene.obstacles = &obstacles_;
    scene.trajectory = &shown_trajectory_;
    scene.cell_ids = &shown_cells_;
    scene.grid = &planner_.grid();
    markers = makeMarkers(scene, params_.style, params_.base_frame, stamp);
    grid = cspaceToOccupancyGrid(planner_.obstacles(), shown_cells_, params_.style.cspace, params_.base_frame, stamp);
  }
  markers_pub_.publish(markers);
  cspace_pub_.publish(grid);
}

}  // namespace scara_planner_ros
