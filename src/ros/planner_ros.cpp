#include "planner_ros.hpp"

#include <algorithm>
#include "scara_planner/stopping.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <tuple>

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
  static Deadline after(Clock::time_point from, double seconds) {
    return Deadline{from + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))};
  }
  sp::StopPredicate predicate() { return sp::StopPredicate{&Deadline::expired, this}; }
};

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// The detail of a kStopped answer: why, and the stage the stop was noticed in.
std::string stopDetail(double timeout, const std::string& stage) {
  if (!ros::ok()) return "the node is shutting down (in " + stage + ")";
  return "planning_timeout of " + str(timeout) + " s elapsed in " + stage;
}

/// The circles of a set, for a collision check against only some of the map's circles (the
/// checker concept of shortenPath, blendPath, pieceFree and minimumClearance).
class ShapeListChecker {
 public:
  ShapeListChecker(const sp::Robot& robot, double clearance, const std::vector<sp::Shape>& shapes)
      : robot_(&robot), clearance_(clearance), shapes_(&shapes) {}
  const sp::Robot& robot() const { return *robot_; }
  double clearance() const { return clearance_; }
  bool segmentFree(const sp::JointVector& a, const sp::JointVector& b, double extra = 0.0, double tol = 1e-10) const {
    const double c = clearance_ + (extra > 0.0 ? extra : 0.0);
    for (const sp::Shape& shape : *shapes_)
      if (!sp::motionFree(*robot_, shape, c, a, b, tol)) return false;
    return true;
  }
  /// The actual clearance of a pose and where it is attained (as ObstacleMap::clearanceAt).
  double clearanceAt(const sp::ArmPose& pose, sp::ObstacleId* id, int* link) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < shapes_->size(); ++i) {
      for (int k = 0; k < 2; ++k) {
        const double m = sp::linkMargin((*shapes_)[i], pose, k, robot_->link_radius[k]);
        if (m < best) {
          best = m;
          *id = static_cast<sp::ObstacleId>(i);
          *link = k;
        }
      }
    }
    return best;
  }

 private:
  const sp::Robot* robot_;
  double clearance_;
  const std::vector<sp::Shape>* shapes_;
};

/// Equal shapes, value for value.
bool sameShape(const sp::Shape& a, const sp::Shape& b) {
  if (a.kind != b.kind || a.height != b.height) return false;
  if (a.kind == sp::ShapeKind::kCircle)
    return a.circle.x == b.circle.x && a.circle.y == b.circle.y && a.circle.radius == b.circle.radius;
  if (a.vertex_count != b.vertex_count) return false;
  for (std::size_t i = 0; i < a.vertex_count; ++i)
    if (a.vertices[i] != b.vertices[i]) return false;
  return true;
}

/// An update that changes at most this many shapes of an equally long list moves them in the
/// live map; a larger one builds a new map apart.
constexpr std::size_t kIncrementalChanges = 8;

/// A strict order of shapes by value, so that sets of them can be compared by sorting.
bool shapeLess(const sp::Shape& a, const sp::Shape& b) {
  if (a.kind != b.kind) return a.kind < b.kind;
  if (a.kind == sp::ShapeKind::kCircle)
    return std::make_tuple(a.circle.x, a.circle.y, a.circle.radius, a.height) <
           std::make_tuple(b.circle.x, b.circle.y, b.circle.radius, b.height);
  if (a.vertex_count != b.vertex_count) return a.vertex_count < b.vertex_count;
  if (a.height != b.height) return a.height < b.height;
  for (std::size_t i = 0; i < a.vertex_count; ++i) {
    if (a.vertices[i].x() != b.vertices[i].x()) return a.vertices[i].x() < b.vertices[i].x();
    if (a.vertices[i].y() != b.vertices[i].y()) return a.vertices[i].y() < b.vertices[i].y();
  }
  return false;
}

/// Plans each IK solution of choice.to_plan with plan(q) and keeps the fastest (duration(o));
/// without any success the first failure. planning_time is summed over all; note names the
/// solution taken and, with several, each one's duration or failure.
template <typename Outcome, typename PlanOne, typename Duration>
Outcome fastestSolution(const sp::CartesianGoalChoice& choice, PlanOne plan, Duration duration,
                        sp::JointVector* goal_q) {
  Outcome out;
  bool have = false;
  double total_time = 0.0;
  std::string durations;
  for (std::size_t i : choice.to_plan) {
    const sp::GoalCandidate& c = choice.candidates[i];
    Outcome o = plan(c.q);
    total_time += o.planning_time;
    durations += std::string(", ") + sp::toString(c.elbow) + " " +
                 (o.status == sp::Status::kOk ? str(duration(o)) + " s" : sp::toKey(o.status));
    if (o.status == sp::Status::kOk && (!have || duration(o) < duration(out))) {
      out = std::move(o);
      if (goal_q) *goal_q = c.q;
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

/// The third axis (arm_bottom_z, z_stroke, tool_radius, max_jerk_deg_s3, z_max_*, z_joint_name):
/// all optional; without z_stroke the node stays planar, the others are still checked.
bool readThirdAxisParameters(const ros::NodeHandle& pnh, NodeParameters* p, std::string* error) {
  sp::ThirdAxis& axis = p->axis;
  axis.arm_bottom_z = 0.23;  // the URDF's forearm underside
  axis.tool_radius = 0.01;
  pnh.param("arm_bottom_z", axis.arm_bottom_z, axis.arm_bottom_z);
  pnh.param("tool_radius", axis.tool_radius, axis.tool_radius);
  p->third_axis = pnh.hasParam("z_stroke");
  std::array<double, 2> stroke{0.0, 0.0};
  if (!getPair(pnh, "z_stroke", false, &stroke, error)) return false;
  axis.z_min = stroke[0];
  axis.z_max = stroke[1];
  sp::AxisLimits& z = p->z_limits;
  pnh.param("z_max_velocity_m_s", z.velocity, z.velocity);
  pnh.param("z_max_acceleration_m_s2", z.acceleration, z.acceleration);
  pnh.param("z_max_jerk_m_s3", z.jerk, z.jerk);
  // The core's checks, with the parameters' names (without z_stroke: an empty stroke at 0).
  const sp::ThirdAxisError e = sp::validate(axis, axis.z_min, axis.z_min, z);
  if (e != sp::ThirdAxisError::kNone) {
    const char* name = e == sp::ThirdAxisError::kArmBottom    ? "arm_bottom_z"
                       : e == sp::ThirdAxisError::kToolRadius ? "tool_radius"
                       : e == sp::ThirdAxisError::kZLimits    ? "z_max_velocity_m_s, z_max_acceleration_m_s2, z_max_jerk_m_s3"
                                                              : "z_stroke";
    *error = std::string("parameter ") + name + " (m): " + sp::toString(e) + " (arm_bottom_z " +
             str(axis.arm_bottom_z) + ", z_stroke [" + str(axis.z_min) + ", " + str(axis.z_max) + "], tool_radius " +
             str(axis.tool_radius) + ")";
    return false;
  }
  // Jerk: by default full acceleration in 0.05 s, the ratio of the core's JerkLimits defaults.
  sp::JerkLimits& j = p->jerk_limits;
  j.max_velocity = p->limits.max_velocity;
  j.max_acceleration = p->limits.max_acceleration;
  j.max_jerk = {j.max_acceleration[0] / 0.05, j.max_acceleration[1] / 0.05};
  std::array<double, 2> a{sp::radToDeg(j.max_jerk[0]), sp::radToDeg(j.max_jerk[1])};
  if (!getPair(pnh, "max_jerk_deg_s3", false, &a, error)) return false;
  j.max_jerk = {sp::degToRad(a[0]), sp::degToRad(a[1])};
  if (sp::validate(j) != sp::Status::kOk) {
    *error = "parameter max_jerk_deg_s3 must be finite and > 0 per joint";
    return false;
  }
  pnh.param<std::string>("z_joint_name", p->z_joint_name, p->z_joint_name);
  if (p->z_joint_name.empty() || p->z_joint_name == p->joint_names[0] || p->z_joint_name == p->joint_names[1]) {
    *error = "parameter z_joint_name must be a non-empty name distinct from joint_names";
    return false;
  }
  if (p->third_axis) p->planner.cspace.link_underside_z = axis.arm_bottom_z;
  return true;
}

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
  if (!sp::parseName(search.c_str(), &cfg.search.algorithm)) {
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
  if (!readThirdAxisParameters(pnh, p, error)) return false;
  pnh.param<std::string>("base_frame", p->base_frame, p->base_frame);
  if (p->base_frame.empty()) {
    *error = "parameter base_frame must not be empty";
    return false;
  }
  pnh.param("execute", p->execute, p->execute);
  pnh.param("assume_trajectory_followed", p->assume_trajectory_followed, p->assume_trajectory_followed);
  // execution, when set, overrides execute (true = simulated, false = none).
  std::string execution;
  pnh.param<std::string>("execution", execution, execution);
  if (execution.empty()) execution = p->execute ? "simulated" : "none";
  if (execution != "simulated" && execution != "controller" && execution != "none") {
    *error = "parameter execution = '" + execution + "' must be simulated, controller, none or empty (from execute)";
    return false;
  }
  p->execution = execution;
  p->execute = execution == "simulated";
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
  int max_markers = static_cast<int>(st.max_obstacle_markers);
  pnh.param("max_obstacle_markers", max_markers, max_markers);
  if (max_markers < 0 || static_cast<std::size_t>(max_markers) > sp::kMaxObstacles) {
    *error = "parameter max_obstacle_markers must be in [0, " + std::to_string(sp::kMaxObstacles) + "]";
    return false;
  }
  st.max_obstacle_markers = static_cast<std::size_t>(max_markers);
  pnh.param("arm_height", st.arm_z, st.arm_z);
  pnh.param("arm_marker_poses", st.arm_poses, st.arm_poses);
  if (st.arm_poses < 2 || st.arm_poses > 1000) {
    *error = "parameter arm_marker_poses must be in [2, 1000]";
    return false;
  }
  if (!getPair(pnh, "cspace_display_origin", false, &st.cspace.origin, error)) return false;
  if (!getPositive(pnh, "cspace_display_size", 0.0, 1000.0, &st.cspace.size, error)) return false;
  if (p->third_axis && (p->execution != "none" || p->assume_trajectory_followed)) {
    *error = "parameter z_stroke: three-axis trajectories are planned and published, not executed by the node: "
             "execution must be none (execute false) and assume_trajectory_followed false";
    return false;
  }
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
  cspace_obstacles_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("cspace_obstacles", 1, true);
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
  std::lock_guard<std::mutex> updating(update_mutex_);
  std::string why;
  const sp::Status s = shapesFromMessage(*msg, to_base, params_.max_obstacles, &incoming_, &why);
  if (s != sp::Status::kOk) {
    logRejected("obstacles rejected, previous obstacles kept: " + errorMessage(s, why));
    return;
  }
  acceptObstacles(msg->header, "obstacles");
}

void PlannerRos::workcellCallback(const scara_planner::Workcell::ConstPtr& msg) {
  PlanarTransform to_base;
  if (!transformToBase(msg->header, "workcell", &to_base)) return;
  std::lock_guard<std::mutex> updating(update_mutex_);
  std::string why;
  const sp::Status s = workcellFromMessage(*msg, to_base, params_.max_obstacles, &incoming_, &why);
  if (s != sp::Status::kOk) {
    logRejected("workcell rejected, previous obstacles kept: " + errorMessage(s, why));
    return;
  }
  acceptObstacles(msg->header, "workcell");
}

void PlannerRos::acceptObstacles(const std_msgs::Header& header, const char* what) {
  // obstacles_ and obstacle_ids_ change only here, with both locks held, so this thread may
  // read them holding update_mutex_ alone.
  const std::vector<sp::Shape>& shapes = incoming_;
  std::vector<std::size_t> changed;
  if (shapes.size() == obstacles_.size()) {
    for (std::size_t i = 0; i < shapes.size() && changed.size() <= kIncrementalChanges; ++i)
      if (!sameShape(shapes[i], obstacles_[i])) changed.push_back(i);
  }
  if (shapes.size() == obstacles_.size() && changed.size() <= kIncrementalChanges) {
    // A few shapes moved (the usual sensor update): move only those, which re-rasterises only
    // their columns, at once, so that no plan has to.
    std::lock_guard<std::mutex> lock(mutex_);
    auto& map = planner_.obstacleMap();
    std::vector<sp::Shape> moved;
    for (std::size_t i : changed) {
      const sp::Status s = map.move(obstacle_ids_[i], shapes[i]);
      if (s != sp::Status::kOk) {  // not reached: shapes are validated
        logRejected(std::string(what) + " rejected: " + errorMessage(s));
        map.prepare();
        return;
      }
      obstacles_[i] = shapes[i];
      moved.push_back(shapes[i]);
    }
    map.prepare();
    finishObstacleUpdateLocked(header, moved);
    return;
  }
  // A new set: built and rasterised apart, while plans go on against the current set, then
  // swapped in at once. The map and the shape list swapped out are kept for the next update,
  // whose contents replace theirs in storage already allocated.
  sp::Planner<>::Map& staged = spare_map_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& live = planner_.obstacleMap();
    const sp::Status s = staged.configure(live.robot(), live.grid(), live.options());
    if (s != sp::Status::kOk) {  // not reached: the planner is configured alike
      logRejected(std::string(what) + " rejected, previous obstacles kept: " + errorMessage(s));
      return;
    }
  }
  staged.setDeferred(true);  // one rasterisation of every column by prepare()
  const sp::Status applied = staged.assign(shapes.data(), shapes.size());
  if (applied != sp::Status::kOk) {
    logRejected(std::string(what) + " rejected, previous obstacles kept: " + errorMessage(applied));
    return;
  }
  staged.prepare();
  std::vector<sp::ObstacleId> ids(shapes.size());
  std::size_t next = 0;
  staged.forEachObstacle([&](sp::ObstacleId id, const sp::Planner<>::Map::ShapeType&) { ids[next++] = id; });
  std::lock_guard<std::mutex> lock(mutex_);
  const sp::Status s = planner_.swapObstacleMap(staged);
  if (s != sp::Status::kOk) {  // not reached: configured from the planner's own map
    logRejected(std::string(what) + " rejected, previous obstacles kept: " + errorMessage(s));
    return;
  }
  obstacles_.swap(incoming_);  // incoming_: the previous set now
  obstacle_ids_.swap(ids);
  finishObstacleUpdateLocked(header, newShapesLocked(incoming_));
}

void PlannerRos::finishObstacleUpdateLocked(const std_msgs::Header& header, const std::vector<sp::Shape>& fresh) {
  obstacles_header_ = header;
  if (obstacles_header_.frame_id.empty()) obstacles_header_.frame_id = params_.base_frame;
  visualization_dirty_ = true;
  obstacle_markers_.reset();
  obstacle_cspace_stale_ = true;
  checkActiveTrajectoryLocked(fresh);
}

std::vector<sp::Shape> PlannerRos::newShapesLocked(const std::vector<sp::Shape>& previous) const {
  // Only a trajectory that executes (simulated) or is assumed to be followed is checked.
  const bool follows = params_.execute || params_.assume_trajectory_followed;
  std::vector<sp::Shape> fresh;
  if (!params_.replan || !active_.running || !follows) return fresh;
  std::vector<sp::Shape> known = previous;
  std::sort(known.begin(), known.end(), shapeLess);
  for (const sp::Shape& shape : obstacles_)
    if (!std::binary_search(known.begin(), known.end(), shape, shapeLess)) fresh.push_back(shape);
  return fresh;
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
  if (params_.assume_trajectory_followed && active_.published) {
    // Past its end, evaluate() gives the goal at rest; after a stop, rest_ is where it stopped.
    *q = active_.running ? active_.trajectory.evaluate((now - active_.start).toSec()).q : rest_;
    return true;
  }
  return false;
}

PlannerRos::PlanOutcome PlannerRos::planLocked(const sp::JointVector& start, const sp::JointVector& goal,
                                               const sp::StopPredicate& stop) {
  PlanOutcome out;
  sp::PlanHooks hooks;
  hooks.stop = stop;
  const auto t0 = Clock::now();
  out.status = planner_.plan(start, goal, &path_, hooks);
  out.planning_time = std::chrono::duration<double>(Clock::now() - t0).count();
  if (out.status != sp::Status::kOk) {
    if (out.status == sp::Status::kNoPath)
      out.detail = std::to_string(path_.reachable_cells) + " cells reachable from start cell " +
                   std::to_string(path_.start_cell) + ", goal cell " + std::to_string(path_.goal_cell);
    else if (out.status == sp::Status::kStopped)
      out.detail = stopDetail(params_.planning_timeout, "the grid search");
    else if (out.status == sp::Status::kBudgetExhausted)
      out.detail = "max_expansions = " + std::to_string(params_.planner.search.max_expansions);
    else if (out.status == sp::Status::kStartCellBlocked)
      out.detail = "start cell " + std::to_string(path_.start_cell);
    else if (out.status == sp::Status::kGoalCellBlocked)
      out.detail = "goal cell " + std::to_string(path_.goal_cell);
    return out;
  }
  // The core trajectory layer, as scara_plan runs it (scara_planner/pipeline.hpp).
  sp::SmoothedPath smoothed;
  sp::smoothPath(planner_.obstacleMap(), path_.waypoints, params_.limits, &smoothed, stop);
  if (smoothed.status == sp::Status::kStopped) {
    out.status = smoothed.status;
    out.detail = stopDetail(params_.planning_timeout, smoothed.failed_stage);
    return out;
  }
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

sp::CartesianGoalChoice PlannerRos::cartesianGoalsLocked(const geometry_msgs::Point& goal, sp::Elbow elbow,
                                                         std::string* detail) const {
  // The same choice as scara_plan's goal_xy (scara_planner/pipeline.hpp).
  sp::CartesianGoalChoice choice = sp::chooseCartesianGoals(
      params_.planner.robot, planner_.obstacleMap(), sp::Point2(goal.x, goal.y), elbow, "goal_position");
  if (choice.status != sp::Status::kOk)
    *detail = (choice.qualifier.empty() ? "" : choice.qualifier.substr(1) + ": ") + choice.detail;
  return choice;
}

PlannerRos::PlanOutcome PlannerRos::planToPositionLocked(const sp::JointVector& start, const geometry_msgs::Point& goal,
                                                         sp::Elbow elbow, const sp::StopPredicate& stop,
                                                         sp::JointVector* goal_q) {
  PlanOutcome out;
  const sp::CartesianGoalChoice choice = cartesianGoalsLocked(goal, elbow, &out.detail);
  if (choice.status != sp::Status::kOk) {
    out.status = choice.status;
    return out;
  }
  // Every valid solution of the wanted elbow is planned; the fastest trajectory wins.
  return fastestSolution<PlanOutcome>(
      choice, [&](const sp::JointVector& q) { return planLocked(start, q, stop); },
      [](const PlanOutcome& o) { return o.trajectory.duration(); }, goal_q);
}

PlannerRos::ThirdAxisOutcome PlannerRos::planThirdAxisLocked(const sp::JointVector& start, double start_z,
                                                             const sp::JointVector& goal, double goal_z,
                                                             const sp::StopPredicate& stop) {
  ThirdAxisOutcome out;
  sp::PlanHooks hooks;
  hooks.stop = stop;
  const auto t0 = Clock::now();
  // The planner holds obstacles_ in this order (ids are indices), as planThirdAxis requires.
  out.status = sp::planThirdAxis(planner_, obstacles_.data(), obstacles_.size(), params_.axis, start, start_z, goal,
                                 goal_z, params_.jerk_limits, params_.z_limits, sp::ThirdAxisOptions{}, &out.result,
                                 hooks);
  out.planning_time = secondsSince(t0);
  std::string levels;
  for (const sp::LevelResult& l : out.result.levels)
    levels += std::string(levels.empty() ? "" : ", ") + str(l.level) + " m " +
              (l.status == sp::Status::kOk ? str(l.duration) + " s" : sp::toKey(l.status));
  if (out.status == sp::Status::kStopped) {
    out.detail = stopDetail(params_.planning_timeout, "the third-axis planning (levels " + levels + ")");
    return out;
  }
  if (out.status == sp::Status::kStartInCollision || out.status == sp::Status::kGoalInCollision) {
    const bool at_start = out.status == sp::Status::kStartInCollision;
    out.detail = std::string("the links or the tool (radius ") + str(params_.axis.tool_radius) + " m) at " +
                 (at_start ? "start_z = " + str(start_z) : "goal_z = " + str(goal_z)) + " m";
    return out;
  }
  if (out.status != sp::Status::kOk) {
    out.detail = levels.empty() ? "" : "route levels tried: " + levels;
    return out;
  }
  const double points = std::floor(out.result.motion.duration() / params_.sample_period) + 2.0;
  if (points > static_cast<double>(kMaxTrajectoryPoints)) {
    out.status = sp::Status::kCapacityExceeded;
    out.detail = "sampling a " + str(out.result.motion.duration()) + " s trajectory every " +
                 str(params_.sample_period) + " s needs more than " + std::to_string(kMaxTrajectoryPoints) +
                 " points (raise sample_period)";
  }
  return out;
}

PlannerRos::ThirdAxisOutcome PlannerRos::planThirdAxisToPositionLocked(const sp::JointVector& start, double start_z,
                                                                       const geometry_msgs::Point& goal, double goal_z,
                                                                       sp::Elbow elbow,
                                                                       const sp::StopPredicate& stop) {
  ThirdAxisOutcome out;
  const sp::CartesianGoalChoice choice = cartesianGoalsLocked(goal, elbow, &out.detail);
  if (choice.status != sp::Status::kOk) {
    out.status = choice.status;
    return out;
  }
  return fastestSolution<ThirdAxisOutcome>(
      choice, [&](const sp::JointVector& q) { return planThirdAxisLocked(start, start_z, q, goal_z, stop); },
      [](const ThirdAxisOutcome& o) { return o.result.motion.duration(); }, nullptr);
}

trajectory_msgs::JointTrajectory PlannerRos::trajectoryMessage(const sp::Trajectory<>& trajectory) const {
  sp::Buffer<sp::TrajectoryState, 0> samples;
  // Cannot fail: the period is validated and planLocked bounded the count.
  if (sp::sampleTrajectory(trajectory, params_.sample_period, &samples) != sp::Status::kOk) samples.clear();
  return toMessage(samples.data(), samples.size(), params_.joint_names, params_.base_frame);
}

void PlannerRos::startTrajectoryLocked(const PlanOutcome& plan, const sp::JointVector& goal,
                                       const ros::SteadyTime& now, const trajectory_msgs::JointTrajectory& msg,
                                       MotionChange change) {
  shown_cells_ = plan.cell_ids;
  publishMotionLocked(plan.trajectory, now, goal, true, change, msg);
}

void PlannerRos::publishMotionLocked(const sp::Trajectory<>& trajectory, const ros::SteadyTime& start,
                                     const sp::JointVector& goal, bool replannable, MotionChange change,
                                     const trajectory_msgs::JointTrajectory& msg) {
  active_.running = true;
  active_.published = true;
  active_.trajectory = trajectory;
  active_.start = start;
  active_.goal = goal;
  active_.replannable = replannable;
  ++active_.generation;
  shown_trajectory_ = trajectory;
  show_motion_ = false;
  visualization_dirty_ = true;
  trajectory_pub_.publish(msg);
  if (motion_listener_) motion_listener_(change, active_.generation, msg, start);
}

void PlannerRos::setMotionListener(MotionListener listener) {
  std::lock_guard<std::mutex> lock(mutex_);
  motion_listener_ = std::move(listener);
}

PlannerRos::Motion PlannerRos::motionLocked(const ros::SteadyTime& now) const {
  Motion m;
  m.running = active_.running && (now - active_.start).toSec() < active_.trajectory.duration();
  m.trajectory = active_.trajectory;
  m.start = active_.start;
  m.generation = active_.generation;
  m.have_configuration = currentConfigurationLocked(now, &m.configuration);
  return m;
}

PlannerRos::Motion PlannerRos::motion() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return motionLocked(ros::SteadyTime::now());
}

bool PlannerRos::stopLocked(const ros::SteadyTime& now, MotionChange change) {
  const double t = (now - active_.start).toSec();
  if (!active_.running || !(t < active_.trajectory.duration())) return false;
  sp::Trajectory<> stop;
  if (sp::stopAlongPath(active_.trajectory, t, &stop) != sp::Status::kOk) return false;  // not reached: dynamic storage
  publishMotionLocked(stop, now, stop.path().goal(), false, change, trajectoryMessage(stop));
  return true;
}

PlannerRos::Motion PlannerRos::stopMotion() {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::SteadyTime now = ros::SteadyTime::now();
  stopLocked(now, MotionChange::kStarted);
  return motionLocked(now);
}

bool PlannerRos::continueMotion(std::uint64_t generation, const sp::Trajectory<>& next, Motion* out) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::SteadyTime now = ros::SteadyTime::now();
  if (active_.generation != generation) return false;
  if (active_.running && (now - active_.start).toSec() < active_.trajectory.duration()) {
    sp::Trajectory<> joined;
    if (sp::joinAtRest(active_.trajectory, next, &joined) != sp::Status::kOk) return false;
    publishMotionLocked(joined, active_.start, next.path().goal(), true, MotionChange::kStarted,
                        trajectoryMessage(joined));
  } else {
    publishMotionLocked(next, now, next.path().goal(), true, MotionChange::kStarted, trajectoryMessage(next));
  }
  *out = motionLocked(now);
  return true;
}

bool PlannerRos::planCallback(scara_planner::Plan::Request& req, PlanReply& reply) {
  // planning_timeout and total_planning_time count from the request's arrival, waiting for the
  // planner (another plan, an obstacle update) included: what the client waits for.
  const auto arrival = Clock::now();
  Deadline deadline = Deadline::after(arrival, params_.planning_timeout);
  const sp::StopPredicate stop = deadline.predicate();
  std::lock_guard<std::mutex> lock(mutex_);
  scara_planner::PlanResponse& res = reply.fields;
  const ros::SteadyTime now = ros::SteadyTime::now();
  res.obstacles_header = obstacles_header_;
  auto answer = [&res, &arrival](bool success, std::uint8_t code, const std::string& message) {
    res.success = success;
    res.error_code = code;
    res.message = message;
    res.total_planning_time = secondsSince(arrival);
    if (!success) ROS_DEBUG_STREAM("scara_planner: plan failed: " << res.message);  // the caller has the message
    return true;  // the service call itself succeeded; the answer says why planning did not
  };
  auto fail = [&answer](sp::Status s, const std::string& detail) {
    // The core's sentence for kStopped speaks of the search; the detail names the real stage.
    if (s == sp::Status::kStopped && !detail.empty())
      return answer(false, errorCodeOf(s), std::string(sp::toKey(s)) + ": " + detail);
    return answer(false, errorCodeOf(s), errorMessage(s, detail));
  };

  // The request's shape first: one goal, a known elbow (doc/ros.md, "Goals").
  sp::Elbow elbow;
  if (!parseElbow(req.elbow, &elbow))
    return fail(sp::Status::kInvalidArgument, "elbow '" + req.elbow + "' must be left, right, auto or empty (= auto)");
  const auto& p = req.goal_position;
  const bool position_given = p.x != 0.0 || p.y != 0.0 || p.z != 0.0;  // NaN counts as given
  if (!req.goal.empty() && position_given)
    return fail(sp::Status::kInvalidArgument,
                "both goal and goal_position are given; give one (goal_position only with goal empty)");
  if (req.goal.empty() && !position_given && req.elbow.empty())
    return fail(sp::Status::kInvalidArgument,
                "no goal: give goal (joint angles, rad) or goal_position (tool tip, m; with elbow set for (0, 0, 0))");

  // The Z ends: checked by the core's rule, the error naming the request's field.
  if (!params_.third_axis && (req.start_z != 0.0 || req.goal_z != 0.0))  // NaN counts as given
    return fail(sp::Status::kInvalidArgument,
                std::string(req.start_z != 0.0 ? "start_z" : "goal_z") +
                    " is given but the node has no z_stroke (a planar arm): leave start_z and goal_z 0");
  if (params_.third_axis) {
    const sp::ThirdAxisError e = sp::validate(params_.axis, req.start_z, req.goal_z, params_.z_limits);
    if (e != sp::ThirdAxisError::kNone)
      return fail(sp::Status::kInvalidArgument,
                  std::string(sp::keyOf(e)) + " = " + str(e == sp::ThirdAxisError::kGoalZ ? req.goal_z : req.start_z) +
                      " m " + sp::toString(e) + " (parameter z_stroke [" + str(params_.axis.z_min) + ", " +
                      str(params_.axis.z_max) + "] m)");
  }

  sp::JointVector start, goal;
  std::string why;
  if (req.start.empty()) {
    if (!currentConfigurationLocked(now, &start)) {
      std::string message = "no_current_state: start is empty and the arm's configuration is unknown: no joint_states "
                            "with joints " + params_.joint_names[0] + ", " + params_.joint_names[1] +
                            " has been received";
      message += params_.assume_trajectory_followed
                     ? " and no trajectory has been published yet"
                     : " (execute and assume_trajectory_followed are false, so a published trajectory is not taken "
                       "as the arm's state)";
      return answer(false, scara_planner::PlanResponse::NO_CURRENT_STATE, message);
    }
  } else {
    const sp::Status s = jointVectorFromArray(req.start, "start", &start, &why);
    if (s != sp::Status::kOk) return fail(s, why);
  }

  if (params_.third_axis) {
    ThirdAxisOutcome plan;
    if (!req.goal.empty()) {
      const sp::Status s = jointVectorFromArray(req.goal, "goal", &goal, &why);
      if (s != sp::Status::kOk) return fail(s, why);
      plan = planThirdAxisLocked(start, req.start_z, goal, req.goal_z, stop);
    } else {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return fail(sp::Status::kInvalidArgument, "goal_position is not finite");
      if (!params_.planner.robot.withinLimits(start)) return fail(sp::Status::kStartOutOfLimits, "");
      if (!planner_.obstacleMap().configurationFree(start)) return fail(sp::Status::kStartInCollision, "");
      plan = planThirdAxisToPositionLocked(start, req.start_z, p, req.goal_z, elbow, stop);
    }
    res.planning_time = plan.planning_time;
    if (plan.status != sp::Status::kOk) return fail(plan.status, plan.detail);
    const sp::AxisMotion<>& m = plan.result.motion;
    // The points are built as a message here (not sampled while sending, as PlanReply does for
    // two joints): a three-axis answer is the same message as the one published.
    reply.sampled = false;
    res.trajectory = toMessage(m, params_.sample_period, params_.joint_names, params_.z_joint_name, params_.base_frame);
    if (stop()) {
      res.trajectory = trajectory_msgs::JointTrajectory();
      return fail(sp::Status::kStopped, stopDetail(params_.planning_timeout, "sampling the trajectory"));
    }
    res.cell_ids.assign(plan.result.path.cell_ids.begin(), plan.result.path.cell_ids.end());
    const sp::LevelResult& level = plan.result.levels[plan.result.chosen];
    const sp::ZMotion& z = m.z;
    std::string message = "ok: " + str(m.duration()) + " s, " + std::to_string(res.trajectory.points.size()) +
                          " points, 3 joints; z " + str(z.start_z) + " -> " + str(z.goal_z) + " m, peak " +
                          str(z.peak) + " m";
    if (z.peak > z.start_z) message += ", rising at t = " + str(z.rise_start) + " s";
    if (z.peak > z.goal_z) message += ", descending at t = " + str(z.descend_start) + " s";
    message += "; XY " + str(m.xy.duration()) + " s from t = " + str(m.xy_start) + " s, " +
               std::to_string(m.xy.points().size()) + " vertices, " + std::to_string(plan.result.via_stats.stops) +
               " stops; route kept the tool off obstacles above " + str(level.level) + " m (" +
               std::to_string(plan.result.levels.size()) + " levels tried)" + (plan.note.empty() ? "" : "; " + plan.note);
    if (!req.dry_run) {
      trajectory_pub_.publish(res.trajectory);
      shown_motion_ = m;
      show_motion_ = true;
      shown_cells_ = res.cell_ids;
      visualization_dirty_ = true;
    }
    return answer(true, errorCodeOf(sp::Status::kOk), message);
  }

  PlanOutcome plan;
  if (!req.goal.empty()) {
    const sp::Status s = jointVectorFromArray(req.goal, "goal", &goal, &why);
    if (s != sp::Status::kOk) return fail(s, why);
    plan = planLocked(start, goal, stop);
  } else {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return fail(sp::Status::kInvalidArgument, "goal_position is not finite");
    // A start problem is reported as such even when the Cartesian goal is also bad.
    const sp::Robot& robot = params_.planner.robot;
    if (!robot.withinLimits(start)) return fail(sp::Status::kStartOutOfLimits, "");
    if (!planner_.obstacleMap().configurationFree(start)) return fail(sp::Status::kStartInCollision, "");
    plan = planToPositionLocked(start, p, elbow, stop, &goal);
  }
  res.planning_time = plan.planning_time;
  if (plan.status != sp::Status::kOk) return fail(plan.status, plan.detail);

  std::string flips;
  sp::forEachElbowFlip(plan.trajectory, [&flips](const sp::ElbowFlip& f) {
    flips += std::string(flips.empty() ? "" : ", ") + "t = " + str(f.t) + " s at (" + str(f.q.x()) + ", " +
             str(f.q.y()) + ") rad to " + (f.to_right ? "right" : "left");
  });
  // Cannot fail: the period is validated and planLocked bounded the count.
  if (reply.setTrajectory(plan.trajectory, params_.sample_period, params_.joint_names, params_.base_frame) !=
      sp::Status::kOk)
    return fail(sp::Status::kInvalidArgument, "sample_period " + str(params_.sample_period));
  const std::string message =
      "ok: " + str(plan.trajectory.duration()) + " s, " + std::to_string(reply.pointCount()) + " points; " +
      std::to_string(plan.trajectory.path().size()) + " path pieces, " + std::to_string(plan.blend_stats.blended) +
      " corners blended, " + std::to_string(plan.blend_stats.sharp) + " sharp; elbow flips: " +
      (flips.empty() ? "none" : flips) + (plan.note.empty() ? "" : "; " + plan.note);
  res.cell_ids = plan.cell_ids;
  if (!req.dry_run) {
    // Sampled for the topic before the last deadline check: nothing is published late.
    const trajectory_msgs::JointTrajectory msg = trajectoryMessage(plan.trajectory);
    if (stop()) {
      reply.sampled = false;
      res.cell_ids.clear();
      return fail(sp::Status::kStopped,
                  stopDetail(params_.planning_timeout, "sampling the trajectory for planned_trajectory"));
    }
    startTrajectoryLocked(plan, goal, now, msg);
  }
  return answer(true, errorCodeOf(sp::Status::kOk), message);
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

bool PlannerRos::remainingMotionFree(const ActiveTrajectory& active, double t,
                                     const std::vector<sp::Shape>& shapes) const {
  // The rest of the motion is exactly the rest of the blended path (lines and certified arcs):
  // the arm follows trajectory.path() at every instant, not the chords between samples.
  const ShapeListChecker checker(params_.planner.robot, planner_.obstacleMap().options().clearance, shapes);
  const sp::Trajectory<>& traj = active.trajectory;
  const sp::BlendedPath<>& path = traj.path();
  const auto& knots = traj.knots();
  if (path.size() == 0 || knots.size() < 2) return checker.segmentFree(path.goal(), path.goal());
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

void PlannerRos::checkActiveTrajectoryLocked(const std::vector<sp::Shape>& candidates) {
  // Only a trajectory that executes (simulated) or is assumed to be followed can be blocked.
  const bool follows = params_.execute || params_.assume_trajectory_followed;
  if (!params_.replan || !active_.running || !follows) return;
  const ros::SteadyTime now = ros::SteadyTime::now();
  const double t = (now - active_.start).toSec();
  if (t >= active_.trajectory.duration()) {
    rest_ = active_.trajectory.path().goal();
    active_.running = false;
    return;
  }
  if (!active_.replannable) return;
  // The trajectory is free of every obstacle it was planned against and of every obstacle an
  // earlier update checked, so only the obstacles new in this update (candidates) can block
  // it; of those, only the ones the arm can reach (every arm point is within
  // max(L1 + r1, L1 + L2 + r2) of the base; a fence always can).
  const sp::Robot& robot = params_.planner.robot;
  const double reach = std::max(robot.link_length[0] + robot.link_radius[0],
                                robot.link_length[0] + robot.link_length[1] + robot.link_radius[1]) +
                       planner_.obstacleMap().options().clearance + 1e-3;  // 1 mm beyond any extra margin used
  std::vector<sp::Shape> fresh;
  for (const sp::Shape& shape : candidates) {
    bool bounded = true;
    const sp::CircleObstacle c = sp::boundingCircle(shape, &bounded);
    if (!bounded || std::hypot(c.x, c.y) - c.radius <= reach) fresh.push_back(shape);
  }
  if (fresh.empty() || remainingMotionFree(active_, t, fresh)) return;

  // Stop where the arm is, then plan from there to the same goal.
  const sp::JointVector here = active_.trajectory.evaluate(t).q;
  sp::Trajectory<> braking;  // when no plan exists: brake along the path (the arm cannot stop at once)
  const bool have_braking = sp::stopAlongPath(active_.trajectory, t, &braking) == sp::Status::kOk;
  active_.running = false;
  rest_ = here;
  sp::JointVector start = here;
  if (!params_.execute && have_joint_state_) start = joint_state_;
  Deadline deadline = Deadline::after(Clock::now(), params_.planning_timeout);
  const PlanOutcome plan = planLocked(start, active_.goal, deadline.predicate());
  if (plan.status != sp::Status::kOk) {
    ROS_ERROR_STREAM("scara_planner: new obstacles block the trajectory being executed; replanning from ("
                     << here.x() << ", " << here.y() << ") rad failed: " << errorMessage(plan.status, plan.detail)
                     << "; stopping along the path");
    if (have_braking) {
      shown_cells_.clear();
      publishMotionLocked(braking, now, braking.path().goal(), false, MotionChange::kBlocked,
                          trajectoryMessage(braking));
      return;
    }
    // An empty trajectory makes a joint_trajectory_controller stop and hold.
    trajectory_msgs::JointTrajectory stop;
    stop.joint_names.assign(params_.joint_names.begin(), params_.joint_names.end());
    trajectory_pub_.publish(stop);
    ++active_.generation;
    if (motion_listener_) motion_listener_(MotionChange::kBlocked, active_.generation, stop, now);
    shown_trajectory_ = sp::Trajectory<>();
    shown_cells_.clear();
    visualization_dirty_ = true;
    return;
  }
  ROS_INFO_STREAM("scara_planner: new obstacles block the trajectory being executed; replanned from ("
                  << start.x() << ", " << start.y() << ") rad, " << plan.trajectory.duration() << " s");
  startTrajectoryLocked(plan, active_.goal, now, trajectoryMessage(plan.trajectory), MotionChange::kReplanned);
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
  sensor_msgs::JointState msg = toJointStateMessage(params_.joint_names, state, stamp);
  // The URDF's quill is a joint too: parked at the bottom of its stroke (0), so that
  // robot_state_publisher has every link's transform (the simulated execution moves q1, q2).
  msg.name.push_back(params_.z_joint_name);
  msg.position.push_back(0.0);
  msg.velocity.push_back(0.0);
  joint_states_pub_.publish(msg);
}

void PlannerRos::visualizationTimerCallback(const ros::SteadyTimerEvent&) {
  nav_msgs::OccupancyGrid grid;
  std::shared_ptr<const std::vector<visualization_msgs::Marker>> obstacle_markers;
  sp::Trajectory<> trajectory;
  bool show_motion = false;
  sp::AxisMotion<> motion;
  std::vector<std::uint32_t> cells;
  std::unique_ptr<nav_msgs::OccupancyGrid> by_obstacle;
  const ros::Time stamp = ros::Time::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!visualization_dirty_) return;
    visualization_dirty_ = false;
    // Built once per obstacle set, not on every plan.
    if (!obstacle_markers_)
      obstacle_markers_ = std::make_shared<const std::vector<visualization_msgs::Marker>>(
          obstacleMarkers(obstacles_, params_.style, params_.base_frame, stamp));
    obstacle_markers = obstacle_markers_;
    trajectory = shown_trajectory_;
    show_motion = show_motion_;
    if (show_motion) motion = shown_motion_;
    cells = shown_cells_;
    grid = cspaceToOccupancyGrid(planner_.cspace(), shown_cells_, params_.style.cspace, params_.base_frame, stamp);
    if (obstacle_cspace_stale_) {  // once per obstacle set
      obstacle_cspace_stale_ = false;
      by_obstacle = std::make_unique<nav_msgs::OccupancyGrid>(
          cspaceByObstacle(planner_.cspace(), params_.style.cspace, params_.base_frame, stamp));
    }
  }
  // The message itself is put together without the planner's lock.
  SceneView scene;
  scene.robot = &params_.planner.robot;
  scene.obstacle_markers = obstacle_markers.get();
  scene.trajectory = &trajectory;
  if (show_motion) {
    scene.motion = &motion;
    scene.axis = &params_.axis;
  }
  scene.cell_ids = &cells;
  scene.grid = &planner_.grid();  // fixed after configure
  markers_pub_.publish(makeMarkers(scene, params_.style, params_.base_frame, stamp));
  cspace_pub_.publish(grid);
  if (by_obstacle) cspace_obstacles_pub_.publish(*by_obstacle);
}

}  // namespace scara_planner_ros
