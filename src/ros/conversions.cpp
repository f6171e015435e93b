#include "conversions.hpp"

#include "scara_planner/names.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace scara_planner_ros {

namespace {
using Srv = scara_planner::PlanResponse;

// The .srv constants are the core's enum values, so errorCodeOf is a cast; these checks keep
// the two lists from drifting apart.
static_assert(Srv::OK == static_cast<std::uint8_t>(sp::Status::kOk), "srv/Plan.srv out of date");
static_assert(Srv::INVALID_ROBOT == static_cast<std::uint8_t>(sp::Status::kInvalidRobot), "srv/Plan.srv out of date");
static_assert(Srv::INVALID_GRID == static_cast<std::uint8_t>(sp::Status::kInvalidGrid), "srv/Plan.srv out of date");
static_assert(Srv::INVALID_OBSTACLE == static_cast<std::uint8_t>(sp::Status::kInvalidObstacle), "srv/Plan.srv out of date");
static_assert(Srv::INVALID_ARGUMENT == static_cast<std::uint8_t>(sp::Status::kInvalidArgument), "srv/Plan.srv out of date");
static_assert(Srv::NOT_CONFIGURED == static_cast<std::uint8_t>(sp::Status::kNotConfigured), "srv/Plan.srv out of date");
static_assert(Srv::START_OUT_OF_LIMITS == static_cast<std::uint8_t>(sp::Status::kStartOutOfLimits), "srv/Plan.srv out of date");
static_assert(Srv::GOAL_OUT_OF_LIMITS == static_cast<std::uint8_t>(sp::Status::kGoalOutOfLimits), "srv/Plan.srv out of date");
static_assert(Srv::START_IN_COLLISION == static_cast<std::uint8_t>(sp::Status::kStartInCollision), "srv/Plan.srv out of date");
static_assert(Srv::GOAL_IN_COLLISION == static_cast<std::uint8_t>(sp::Status::kGoalInCollision), "srv/Plan.srv out of date");
static_assert(Srv::START_CELL_BLOCKED == static_cast<std::uint8_t>(sp::Status::kStartCellBlocked), "srv/Plan.srv out of date");
static_assert(Srv::GOAL_CELL_BLOCKED == static_cast<std::uint8_t>(sp::Status::kGoalCellBlocked), "srv/Plan.srv out of date");
static_assert(Srv::NO_PATH == static_cast<std::uint8_t>(sp::Status::kNoPath), "srv/Plan.srv out of date");
static_assert(Srv::BUDGET_EXHAUSTED == static_cast<std::uint8_t>(sp::Status::kBudgetExhausted), "srv/Plan.srv out of date");
static_assert(Srv::STOPPED == static_cast<std::uint8_t>(sp::Status::kStopped), "srv/Plan.srv out of date");
static_assert(Srv::CAPACITY_EXCEEDED == static_cast<std::uint8_t>(sp::Status::kCapacityExceeded), "srv/Plan.srv out of date");
static_assert(Srv::GOAL_UNREACHABLE == static_cast<std::uint8_t>(sp::Status::kGoalUnreachable), "srv/Plan.srv out of date");
static_assert(Srv::GOAL_NO_VALID_SOLUTION == static_cast<std::uint8_t>(sp::Status::kGoalNoValidSolution), "srv/Plan.srv out of date");
static_assert(Srv::TRAJECTORY_FAILED == static_cast<std::uint8_t>(sp::Status::kTrajectoryFailed), "srv/Plan.srv out of date");

std::string describe(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

sp::Point2 PlanarTransform::apply(const sp::Point2& p) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return sp::Point2(c * p.x() - s * p.y() + x, s * p.x() + c * p.y() + y);
}

bool planarTransformFromMessage(const geometry_msgs::Transform& msg, PlanarTransform* out, std::string* error,
                                double tilt_tolerance) {
  const auto& t = msg.translation;
  const auto& r = msg.rotation;
  if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z) || !std::isfinite(r.x) ||
      !std::isfinite(r.y) || !std::isfinite(r.z) || !std::isfinite(r.w)) {
    *error = "transform is not finite";
    return false;
  }
  const double n = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
  if (!(n > 1e-9)) {
    *error = "transform rotation is not a unit quaternion";
    return false;
  }
  const double x = r.x / n, y = r.y / n, z = r.z / n, w = r.w / n;
  // Z axis of the rotated frame: (2(xz + wy), 2(yz - wx), 1 - 2(x^2 + y^2)); its tilt from
  // vertical is acos of the last component, computed stably from the first two.
  const double zx = 2.0 * (x * z + w * y), zy = 2.0 * (y * z - w * x), zz = 1.0 - 2.0 * (x * x + y * y);
  const double tilt = std::atan2(std::hypot(zx, zy), zz);
  if (!(tilt <= tilt_tolerance)) {
    *error = "transform is not planar (Z axes differ by " + describe(tilt) + " rad)";
    return false;
  }
  out->x = t.x;
  out->y = t.y;
  out->yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return true;
}

sp::Status circlesFromMessage(const scara_planner::CircleObstacles& msg, const PlanarTransform& to_base,
                              std::size_t max_count, std::vector<sp::CircleObstacle>* out, std::string* error) {
  if (msg.circles.size() > max_count) {
    *error = std::to_string(msg.circles.size()) + " circles, more than the limit of " + std::to_string(max_count) +
             " (parameter max_obstacles)";
    return sp::Status::kCapacityExceeded;
  }
  std::vector<sp::CircleObstacle> circles;
  circles.reserve(msg.circles.size());
  for (std::size_t i = 0; i < msg.circles.size(); ++i) {
    const auto& c = msg.circles[i];
    const sp::Point2 p = to_base.apply(sp::Point2(c.x, c.y));
    const sp::CircleObstacle circle{p.x(), p.y(), c.radius};
    // Check the message's own values first so that the error names what the sender sent.
    const sp::CircleObstacle raw{c.x, c.y, c.radius};
    if (sp::validate(raw) != sp::Status::kOk || sp::validate(circle) != sp::Status::kOk) {
      *error = "circle " + std::to_string(i) + " (x " + describe(c.x) + ", y " + describe(c.y) + ", radius " +
               describe(c.radius) + ") must have a finite centre within " + describe(sp::kMaxCoordinate) +
               " m and a finite radius >= 0";
      return sp::Status::kInvalidObstacle;
    }
    double h = 0.0;
    if (!heightFromMessage(c.height, "circle " + std::to_string(i), &h, error)) return sp::Status::kInvalidObstacle;
    circles.push_back(circle);
  }
  out->swap(circles);
  return sp::Status::kOk;
}

bool heightFromMessage(double height, const std::string& what, double* out, std::string* error) {
  if (std::isnan(height) || height < 0.0) {
    *error = what + " height " + describe(height) +
             " must be > 0 m (its top), or 0 or +inf for full height";
    return false;
  }
  *out = height == 0.0 ? std::numeric_limits<double>::infinity() : height;
  return true;
}

sp::Status shapesFromMessage(const scara_planner::CircleObstacles& msg, const PlanarTransform& to_base,
                             std::size_t max_count, std::vector<sp::Shape>* out, std::string* error) {
  std::vector<sp::CircleObstacle> circles;
  const sp::Status s = circlesFromMessage(msg, to_base, max_count, &circles, error);
  if (s != sp::Status::kOk) return s;
  // Into *out's own storage: a caller that keeps the vector between messages allocates (and
  // faults in) its megabytes once, not per message.
  out->clear();
  out->reserve(circles.size());
  for (std::size_t i = 0; i < circles.size(); ++i) {
    out->push_back(sp::Shape::makeCircle(circles[i]));
    // circlesFromMessage validated every height.
    (void)heightFromMessage(msg.circles[i].height, "", &out->back().height, error);
  }
  return sp::Status::kOk;
}

nav_msgs::OccupancyGrid cspaceGridFrame(const sp::GridGeometry& g, const CSpaceLayout& layout,
                                        const std::string& frame_id, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(layout.cellSize(g));
  msg.info.width = static_cast<std::uint32_t>(g.cols());
  msg.info.height = static_cast<std::uint32_t>(g.rows());
  msg.info.origin.position.x = layout.origin[0];
  msg.info.origin.position.y = layout.origin[1];
  msg.info.origin.orientation.w = 1.0;
  msg.data.assign(g.cellCount(), 0);
  return msg;
}

std::vector<sp::Shape> shapesFromCircles(const std::vector<sp::CircleObstacle>& circles) {
  std::vector<sp::Shape> out;
  out.reserve(circles.size());
  for (const sp::CircleObstacle& c : circles) out.push_back(sp::Shape::makeCircle(c));
  return out;
}

namespace {

/// A polygon from message points: checked as sent (so that the error names what the sender
/// sent), then transformed and checked again.
sp::Status polygonFromPoints(const std::vector<geometry_msgs::Point>& pts, const std::string& name, sp::ShapeKind kind,
                             const PlanarTransform& to_base, sp::Shape* out, std::string* error) {
  std::vector<sp::Point2> raw, moved;
  for (const geometry_msgs::Point& p : pts) {
    raw.emplace_back(p.x, p.y);
    moved.push_back(to_base.apply(raw.back()));
  }
  for (const std::vector<sp::Point2>* v : {&raw, &moved}) {
    const sp::Shape shape = sp::Shape::makePolygon(v->data(), v->size(), kind);
    std::size_t bad = 0;
    const sp::ShapeError e = sp::shapeError(shape, &bad);
    if (e != sp::ShapeError::kNone) {
      *error = name + " (" + std::to_string(pts.size()) + " vertices)";
      if (e != sp::ShapeError::kTooFewVertices && e != sp::ShapeError::kZeroArea)
        *error += " vertex " + std::to_string(bad);
      *error += ": " + std::string(sp::toString(e));
      return sp::Status::kInvalidObstacle;
    }
    *out = shape;
  }
  return sp::Status::kOk;
}

}  // namespace

sp::Status workcellFromMessage(const scara_planner::Workcell& msg, const PlanarTransform& to_base,
                               std::size_t max_count, std::vector<sp::Shape>* out, std::string* error) {
  const std::size_t total = msg.circles.size() + msg.polygons.size() + (msg.keep_in.empty() ? 0 : 1);
  if (total > max_count) {
    *error = std::to_string(total) + " obstacles (circles, polygons and the fence), more than the limit of " +
             std::to_string(max_count) + " (parameter max_obstacles)";
    return sp::Status::kCapacityExceeded;
  }
  scara_planner::CircleObstacles circles_msg;
  circles_msg.circles = msg.circles;
  std::vector<sp::Shape> shapes;
  const sp::Status s = shapesFromMessage(circles_msg, to_base, max_count, &shapes, error);
  if (s != sp::Status::kOk) return s;
  for (std::size_t i = 0; i < msg.polygons.size(); ++i) {
    sp::Shape shape;
    const std::string name = "polygons[" + std::to_string(i) + "]";
    const sp::Status p = polygonFromPoints(msg.polygons[i].vertices, name, sp::ShapeKind::kPolygon, to_base, &shape,
                                           error);
    if (p != sp::Status::kOk) return p;
    if (!heightFromMessage(msg.polygons[i].height, name, &shape.height, error)) return sp::Status::kInvalidObstacle;
    shapes.push_back(shape);
  }
  if (!msg.keep_in.empty()) {
    sp::Shape fence;
    const sp::Status p = polygonFromPoints(msg.keep_in, "keep_in", sp::ShapeKind::kKeepIn, to_base, &fence, error);
    if (p != sp::Status::kOk) return p;
    shapes.push_back(fence);
  }
  out->swap(shapes);
  return sp::Status::kOk;
}

sp::Status jointVectorFromArray(const std::vector<double>& values, const std::string& what, sp::JointVector* out,
                                std::string* error) {
  if (values.size() != 2) {
    *error = what + " has " + std::to_string(values.size()) + " values, expected 2 (q1, q2 in rad)";
    return sp::Status::kInvalidArgument;
  }
  if (!std::isfinite(values[0]) || !std::isfinite(values[1])) {
    *error = what + " is not finite (" + describe(values[0]) + ", " + describe(values[1]) + ")";
    return sp::Status::kInvalidArgument;
  }
  *out = sp::JointVector(values[0], values[1]);
  return sp::Status::kOk;
}

bool configurationFromJointState(const sensor_msgs::JointState& msg, const JointNames& names, sp::JointVector* out,
                                 std::string* error) {
  if (msg.name.size() != msg.position.size()) {
    *error = "joint_states has " + std::to_string(msg.name.size()) + " names but " +
             std::to_string(msg.position.size()) + " positions";
    return false;
  }
  sp::JointVector q;
  for (int k = 0; k < 2; ++k) {
    bool found = false;
    for (std::size_t i = 0; i < msg.name.size(); ++i) {
      if (msg.name[i] != names[k]) continue;
      if (!std::isfinite(msg.position[i])) {
        *error = "joint_states position of " + names[k] + " is not finite";
        return false;
      }
      q[k] = msg.position[i];
      found = true;
      break;
    }
    if (!found) {
      *error = "joint_states has no joint named " + names[k];
      return false;
    }
  }
  *out = q;
  return true;
}

sensor_msgs::JointState toJointStateMessage(const JointNames& names, const sp::TrajectoryState& state,
                                            const ros::Time& stamp) {
  sensor_msgs::JointState msg;
  msg.header.stamp = stamp;
  msg.name.assign(names.begin(), names.end());
  msg.position = {state.q.x(), state.q.y()};
  msg.velocity = {state.qd.x(), state.qd.y()};
  return msg;
}

bool parseElbow(const std::string& text, sp::Elbow* out) {
  if (text.empty()) {
    *out = sp::Elbow::kAuto;
    return true;
  }
  return sp::parseName(text.c_str(), out);
}

std::uint8_t errorCodeOf(sp::Status status) { return static_cast<std::uint8_t>(status); }

std::string errorMessage(sp::Status status, const std::string& detail) {
  std::string m = std::string(sp::toKey(status)) + ": " + sp::toString(status);
  if (!detail.empty()) m += "; " + detail;
  return m;
}

trajectory_msgs::JointTrajectory toMessage(const sp::TrajectoryState* states, std::size_t count,
                                           const JointNames& names, const std::string& frame_id) {
  trajectory_msgs::JointTrajectory msg;
  msg.header.frame_id = frame_id;
  msg.joint_names.assign(names.begin(), names.end());
  msg.points.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const sp::TrajectoryState& s = states[i];
    auto& p = msg.points[i];
    p.positions = {s.q.x(), s.q.y()};
    p.velocities = {s.qd.x(), s.qd.y()};
    p.accelerations = {s.qdd.x(), s.qdd.y()};
    p.time_from_start = ros::Duration(s.t);
  }
  return msg;
}

trajectory_msgs::JointTrajectory toMessage(const sp::AxisMotion<>& motion, double period, const JointNames& names,
                                           const std::string& z_name, const std::string& frame_id) {
  trajectory_msgs::JointTrajectory msg;
  msg.header.frame_id = frame_id;
  msg.joint_names = {names[0], names[1], z_name};
  const double T = motion.duration();
  auto add = [&msg, &motion](double t) {
    const sp::AxisState s = sp::evaluate(motion, t);
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions = {s.joints.q.x(), s.joints.q.y(), s.z.x};
    p.velocities = {s.joints.qd.x(), s.joints.qd.y(), s.z.v};
    p.accelerations = {s.joints.qdd.x(), s.joints.qdd.y(), s.z.a};
    p.time_from_start = ros::Duration(t);
    msg.points.push_back(std::move(p));
  };
  const std::size_t below = T > 0.0 ? static_cast<std::size_t>(std::ceil(T / period)) : 0;
  msg.points.reserve(below + 1);
  for (std::size_t k = 0; k < below; ++k) {
    const double t = static_cast<double>(k) * period;
    if (t < T) add(t);
  }
  add(T);
  return msg;
}

sp::Point2 CSpaceLayout::toDisplay(const sp::GridGeometry& g, const sp::JointVector& q) const {
  const double cell = cellSize(g);
  return sp::Point2(origin[0] + (q.x() - g.lower(0)) / g.step(0) * cell,
                    origin[1] + (q.y() - g.lower(1)) / g.step(1) * cell);
}

}  // namespace scara_planner_ros
