#include "scenario.hpp"

#include "scara_planner/names.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace scara_planner {
namespace {

/// Carries the first error out of the nested readers without exceptions crossing the library's API.
struct ParseError {
  int line;
  std::string message;
};

int lineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

[[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& what) {
  throw ParseError{lineOf(n), "'" + key + "': " + what};
}

void checkKeys(const YAML::Node& map, const std::string& where, const std::set<std::string>& allowed) {
  if (!map.IsMap()) fail(map, where.empty() ? "(top level)" : where, "expected a mapping");
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, where.empty() ? k : where + "." + k, "unknown key (allowed: " + list + ")");
    }
  }
}

YAML::Node require(const YAML::Node& map, const std::string& where, const std::string& key) {
  const YAML::Node n = map[key];
  if (!n) fail(map, where.empty() ? key : where + "." + key, "missing");
  return n;
}

double number(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(n, key, "expected a number");
  double v = 0.0;
  // yaml-cpp's conversion accepts .nan/.inf; reject them as non-finite below.
  if (!YAML::convert<double>::decode(n, v)) fail(n, key, "expected a number, got '" + n.Scalar() + "'");
  if (!std::isfinite(v)) fail(n, key, "must be finite");
  return v;
}

std::array<double, 2> pair(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 2) fail(n, key, "expected a list of 2 numbers");
  return {number(n[0], key + "[0]"), number(n[1], key + "[1]")};
}

std::array<double, 2> positivePair(const YAML::Node& n, const std::string& key) {
  const auto p = pair(n, key);
  for (int i = 0; i < 2; ++i)
    if (!(p[i] > 0.0)) fail(n, key + "[" + std::to_string(i) + "]", "must be > 0");
  return p;
}

std::string text(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(n, key, "expected a string");
  return n.Scalar();
}

/// An obstacle's `height` (metres): a number >= 0, or .inf for a full-height obstacle.
double height(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(n, key, "expected a number");
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v)) fail(n, key, "expected a number, got '" + n.Scalar() + "'");
  if (std::isnan(v) || v < 0.0) fail(n, key, "must be a height >= 0 m (.inf for full height)");
  return v;
}

/// The key names a third-axis quantity but the file has no robot.z_stroke.
[[noreturn]] void needsStroke(const YAML::Node& n, const std::string& key) {
  fail(n, key, "needs robot.z_stroke (without the third axis the scenario is planar and every obstacle is full height)");
}

/// A point [x, y] in metres, each coordinate within kMaxCoordinate.
Point2 point(const YAML::Node& n, const std::string& key) {
  const auto p = pair(n, key);
  for (int k = 0; k < 2; ++k)
    if (std::fabs(p[k]) > kMaxCoordinate) fail(n, key + "[" + std::to_string(k) + "]", "beyond 1e6 m");
  return Point2(p[0], p[1]);
}

/// A simple polygon (an obstacle, or the fence for kind kKeepIn) from a list of [x, y]. Every
/// check of polygon::validate is reported at the vertex (or list) it concerns.
Shape readPolygon(const YAML::Node& list, const std::string& key, ShapeKind kind) {
  if (!list.IsSequence()) fail(list, key, "expected a list of [x, y] vertices");
  if (list.size() < 3)
    fail(list, key, "a polygon needs at least 3 vertices, got " + std::to_string(list.size()));
  if (list.size() > kMaxPolygonVertices)
    fail(list[kMaxPolygonVertices], key + "[" + std::to_string(kMaxPolygonVertices) + "]",
         "more than " + std::to_string(kMaxPolygonVertices) + " vertices (" + std::to_string(list.size()) + " given)");
  std::vector<Point2> v;
  for (std::size_t i = 0; i < list.size(); ++i) v.push_back(point(list[i], key + "[" + std::to_string(i) + "]"));
  const Shape shape = Shape::makePolygon(v.data(), v.size(), kind);
  std::size_t bad = 0;
  ShapeError e = shapeError(shape, &bad);
  if (e == ShapeError::kNone) return shape;
  // Vertices on one line also fold edges back onto each other (which validate() finds first);
  // "zero area" says better what is wrong with them.
  if (e == ShapeError::kSelfIntersecting) {
    std::size_t far = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      if ((v[i] - v[0]).norm() > (v[far] - v[0]).norm()) far = i;
    const Point2 axis = v[far] - v[0];
    bool on_line = true;
    for (const Point2& p : v) on_line = on_line && std::fabs(polygon::cross(p - v[0], axis)) <= 1e-12 * axis.squaredNorm();
    if (on_line) e = ShapeError::kZeroArea;
  }
  const std::string at = key + "[" + std::to_string(bad) + "]";
  switch (e) {
    case ShapeError::kRepeatedVertex:
      fail(list[bad], at, bad == 0 ? "equals the last vertex (do not repeat the first vertex at the end)"
                                   : "equals the previous vertex");
    case ShapeError::kSelfIntersecting:
      fail(list[bad], at, "the edge from this vertex to the next crosses or touches another edge (the polygon is not simple)");
    case ShapeError::kZeroArea: fail(list, key, "the polygon has zero area (its vertices lie on one line)");
    default: fail(bad < list.size() ? list[bad] : list, at, toString(e));
  }
}

/// One entry of `obstacles`: a circle {x, y, radius}, {polygon: [[x, y], ...]} or
/// {box: {center: [x, y], size: [w, h], yaw_deg: a}}; any of them with a `height` (read by the
/// caller).
Shape readObstacle(const YAML::Node& o, const std::string& key, ObstacleForm* form) {
  const char* kForms = "expected a circle {x, y, radius}, {polygon: [[x, y], ...]} or {box: {center, size, yaw_deg}}";
  if (!o.IsMap()) fail(o, key, kForms);
  checkKeys(o, key, {"x", "y", "radius", "polygon", "box", "height"});
  const bool circle = o["x"] || o["y"] || o["radius"];
  const int forms = (circle ? 1 : 0) + (o["polygon"] ? 1 : 0) + (o["box"] ? 1 : 0);
  if (forms == 0) fail(o, key, kForms);
  if (forms > 1) fail(o, key, "an obstacle is one circle, polygon or box; this entry mixes their keys");
  if (o["polygon"]) {
    *form = ObstacleForm::kPolygon;
    return readPolygon(o["polygon"], key + ".polygon", ShapeKind::kPolygon);
  }
  if (o["box"]) {
    *form = ObstacleForm::kBox;
    const YAML::Node b = o["box"];
    const std::string bk = key + ".box";
    checkKeys(b, bk, {"center", "size", "yaw_deg"});
    const Point2 c = point(require(b, bk, "center"), bk + ".center");
    const auto size = pair(require(b, bk, "size"), bk + ".size");
    for (int k = 0; k < 2; ++k) {
      const std::string sk = bk + ".size[" + std::to_string(k) + "]";
      if (!(size[k] > 0.0)) fail(b["size"], sk, "must be > 0");
      if (size[k] > kMaxCoordinate) fail(b["size"], sk, "beyond 1e6 m");
    }
    double yaw_deg = 0.0;
    if (b["yaw_deg"]) {
      yaw_deg = number(b["yaw_deg"], bk + ".yaw_deg");
      if (std::fabs(yaw_deg) > 360.0) fail(b["yaw_deg"], bk + ".yaw_deg", "must be in [-360, 360] deg");
    }
    const Shape shape = Shape::makeBox(c.x(), c.y(), size[0], size[1], degToRad(yaw_deg));
    const ShapeError e = shapeError(shape);
    if (e != ShapeError::kNone)
      fail(b["size"], bk + ".size", std::string(toString(e)) + " (the box is too thin for its position)");
    return shape;
  }
  *form = ObstacleForm::kCircle;
  CircleObstacle c;
  c.x = number(require(o, key, "x"), key + ".x");
  c.y = number(require(o, key, "y"), key + ".y");
  c.radius = number(require(o, key, "radius"), key + ".radius");
  if (c.radius < 0.0) fail(o["radius"], key + ".radius", "must be >= 0");
  if (validate(c) != Status::kOk) fail(o, key, "coordinates beyond 1e6 m");
  return Shape::makeCircle(c);
}

Scenario parseRoot(const YAML::Node& root) {
  Scenario s;
  if (!root || root.IsNull()) throw ParseError{1, "empty document"};
  checkKeys(root, "", {"robot", "grid", "obstacles", "keep_in", "start_deg", "goal_deg", "goal_xy", "elbow", "clearance",
                       "limits", "cost", "sample_period_s", "start_z", "goal_z"});

  const YAML::Node robot = require(root, "", "robot");
  checkKeys(robot, "robot", {"link_lengths", "link_radii", "joint_limits_deg", "arm_bottom_z", "z_stroke", "tool_radius"});
  const bool has_stroke = static_cast<bool>(robot["z_stroke"]);
  const auto lengths = pair(require(robot, "robot", "link_lengths"), "robot.link_lengths");
  for (int i = 0; i < 2; ++i) {
    if (!(lengths[i] > 0.0)) fail(robot["link_lengths"], "robot.link_lengths", "lengths must be > 0");
    if (lengths[i] > kMaxCoordinate) fail(robot["link_lengths"], "robot.link_lengths", "length too large");
  }
  s.robot.link_length = lengths;
  if (robot["link_radii"]) {
    const auto radii = pair(robot["link_radii"], "robot.link_radii");
    for (int i = 0; i < 2; ++i)
      if (radii[i] < 0.0 || radii[i] > kMaxCoordinate) fail(robot["link_radii"], "robot.link_radii", "radii must be in [0, 1e6]");
    s.robot.link_radius = radii;
  } else {
    s.robot.link_radius = {0.0, 0.0};
  }
  const YAML::Node limits = require(robot, "robot", "joint_limits_deg");
  if (!limits.IsSequence() || limits.size() != 2)
    fail(limits, "robot.joint_limits_deg", "expected [[q1_min, q1_max], [q2_min, q2_max]]");
  for (int k = 0; k < 2; ++k) {
    const std::string key = "robot.joint_limits_deg[" + std::to_string(k) + "]";
    const auto lim = pair(limits[k], key);
    if (!(lim[1] > lim[0])) fail(limits[k], key, "lower limit must be below upper limit");
    s.robot.limits[k] = JointRange{degToRad(lim[0]), degToRad(lim[1])};
    if (s.robot.limits[k].width() > kMaxJointRange) fail(limits[k], key, "range wider than 360 deg");
  }

  const YAML::Node grid = require(root, "", "grid");
  checkKeys(grid, "grid", {"step_deg"});
  const YAML::Node step = require(grid, "grid", "step_deg");
  std::array<double, 2> step_deg{};
  if (step.IsSequence()) {
    step_deg = positivePair(step, "grid.step_deg");
  } else {
    const double v = number(step, "grid.step_deg");
    if (!(v > 0.0)) fail(step, "grid.step_deg", "must be > 0");
    step_deg = {v, v};
  }
  for (int k = 0; k < 2; ++k) {
    s.step[k] = degToRad(step_deg[k]);
    const double range_deg = radToDeg(s.robot.limits[k].width());
    const double cells = range_deg / step_deg[k];
    if (std::fabs(cells - std::round(cells)) > 1e-9 * std::max(1.0, cells))
      fail(step, "grid.step_deg", "step " + std::to_string(step_deg[k]) + " does not divide the joint " +
                                      std::to_string(k + 1) + " range of " + std::to_string(range_deg) + " deg");
  }
  {
    GridSpec spec = GridSpec::fromRobot(s.robot, 0.0);
    spec.step = s.step;
    GridGeometry g;
    if (GridGeometry::make(spec, &g) != Status::kOk)
      fail(step, "grid.step_deg", "grid too large (at most " + std::to_string(kMaxGridCells) + " cells)");
  }

  const YAML::Node obstacles = require(root, "", "obstacles");
  if (!obstacles.IsSequence())
    fail(obstacles, "obstacles", "expected a list of circles {x, y, radius}, polygons {polygon: ...} and boxes {box: ...}");
  const std::size_t fences = root["keep_in"] ? 1 : 0;
  if (obstacles.size() + fences > kMaxObstacles)
    fail(obstacles, "obstacles", "more than " + std::to_string(kMaxObstacles) + " obstacles (the fence counts as one)");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    ObstacleForm form = ObstacleForm::kCircle;
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    s.obstacles.push_back(readObstacle(obstacles[i], key, &form));
    s.obstacle_forms.push_back(form);
    if (const YAML::Node h = obstacles[i]["height"]) {
      if (!has_stroke) needsStroke(h, key + ".height");
      s.obstacles.back().height = height(h, key + ".height");
    }
  }
  if (root["keep_in"]) s.keep_in = readPolygon(root["keep_in"], "keep_in", ShapeKind::kKeepIn);

  const auto start = pair(require(root, "", "start_deg"), "start_deg");
  s.start = JointVector(degToRad(start[0]), degToRad(start[1]));
  const bool has_goal = static_cast<bool>(root["goal_deg"]);
  const bool has_xy = static_cast<bool>(root["goal_xy"]);
  if (has_goal == has_xy) fail(root, has_goal ? "goal_xy" : "goal_deg", "give exactly one of goal_deg and goal_xy");
  if (has_goal) {
    const auto goal = pair(root["goal_deg"], "goal_deg");
    s.goal = JointVector(degToRad(goal[0]), degToRad(goal[1]));
  } else {
    const auto xy = pair(root["goal_xy"], "goal_xy");
    s.goal_xy = Point2(xy[0], xy[1]);
  }
  if (root["elbow"]) {
    if (!has_xy) fail(root["elbow"], "elbow", "only meaningful with goal_xy");
    const std::string e = text(root["elbow"], "elbow");
    if (!parseName(e.c_str(), &s.elbow))
      fail(root["elbow"], "elbow", std::string("expected ") + namesOf(Elbow{}) + ", got '" + e + "'");
  }
  if (root["clearance"]) {
    s.clearance = number(root["clearance"], "clearance");
    if (s.clearance < 0.0 || s.clearance > kMaxCoordinate) fail(root["clearance"], "clearance", "must be in [0, 1e6] m");
  }
  if (root["limits"]) {
    const YAML::Node l = root["limits"];
    checkKeys(l, "limits", {"max_velocity_deg_s", "max_acceleration_deg_s2", "max_jerk_deg_s3", "z_max_velocity_m_s",
                            "z_max_acceleration_m_s2", "z_max_jerk_m_s3"});
    MotionLimits m;
    const auto v = positivePair(require(l, "limits", "max_velocity_deg_s"), "limits.max_velocity_deg_s");
    const auto a = positivePair(require(l, "limits", "max_acceleration_deg_s2"), "limits.max_acceleration_deg_s2");
    for (int i = 0; i < 2; ++i) {
      m.max_velocity[i] = degToRad(v[i]);
      m.max_acceleration[i] = degToRad(a[i]);
    }
    if (l["max_jerk_deg_s3"]) {
      const auto j = positivePair(l["max_jerk_deg_s3"], "limits.max_jerk_deg_s3");
      m.max_jerk = std::array<double, 2>{degToRad(j[0]), degToRad(j[1])};
    }
    AxisLimits z = defaultZLimits();
    bool any_z = false;
    for (auto [name, value] : {std::pair<const char*, double*>{"z_max_velocity_m_s", &z.velocity},
                               {"z_max_acceleration_m_s2", &z.acceleration},
                               {"z_max_jerk_m_s3", &z.jerk}}) {
      const YAML::Node n = l[name];
      if (!n) continue;
      const std::string key = std::string("limits.") + name;
      if (!has_stroke) needsStroke(n, key);
      *value = number(n, key);
      if (!(*value > 0.0)) fail(n, key, "must be > 0");
      any_z = true;
    }
    if (any_z) m.z = z;
    s.limits = m;
  }
  if (!has_stroke) {
    for (const char* k : {"arm_bottom_z", "tool_radius"})
      if (robot[k]) needsStroke(robot[k], std::string("robot.") + k);
    for (const char* k : {"start_z", "goal_z"})
      if (root[k]) needsStroke(root[k], k);
  } else {
    ZAxisSpec z;
    const auto stroke = pair(robot["z_stroke"], "robot.z_stroke");
    z.axis.z_min = stroke[0];
    z.axis.z_max = stroke[1];
    if (!robot["arm_bottom_z"]) fail(robot, "robot.arm_bottom_z", "missing (required with robot.z_stroke)");
    z.axis.arm_bottom_z = number(robot["arm_bottom_z"], "robot.arm_bottom_z");
    z.axis.tool_radius = robot["tool_radius"] ? number(robot["tool_radius"], "robot.tool_radius") : 0.0;
    for (const char* k : {"start_z", "goal_z"})
      if (!root[k]) fail(root, k, "missing (required with robot.z_stroke)");
    z.start_z = number(root["start_z"], "start_z");
    z.goal_z = number(root["goal_z"], "goal_z");
    const AxisLimits z_limits = s.limits && s.limits->z ? *s.limits->z : defaultZLimits();
    // The core's check, so that the CLI and the node reject the same set-ups with the same words.
    const ThirdAxisError e = validate(z.axis, z.start_z, z.goal_z, z_limits);
    if (e != ThirdAxisError::kNone) {
      // (YAML::Node assignment rebinds the tree, so the node is picked by a function.)
      auto at = [&]() -> YAML::Node {
        switch (e) {
          case ThirdAxisError::kArmBottom: return robot["arm_bottom_z"];
          case ThirdAxisError::kStroke:
          case ThirdAxisError::kStrokeAboveArm: return robot["z_stroke"];
          case ThirdAxisError::kToolRadius: return robot["tool_radius"];
          case ThirdAxisError::kStartZ: return root["start_z"];
          case ThirdAxisError::kGoalZ: return root["goal_z"];
          default: return root["limits"] ? root["limits"] : root;
        }
      };
      fail(at(), keyOf(e), toString(e));
    }
    s.z_axis = z;
  }
  if (root["cost"]) {
    const std::string c = text(root["cost"], "cost");
    if (c == "joint_distance") s.cost = CostModel::kJointDistance;
    else if (c == "motion_time") s.cost = CostModel::kMotionTime;
    else fail(root["cost"], "cost", "expected joint_distance or motion_time, got '" + c + "'");
  }
  if (root["sample_period_s"]) {
    s.sample_period_s = number(root["sample_period_s"], "sample_period_s");
    if (!(s.sample_period_s >= 1e-5 && s.sample_period_s <= 10.0))
      fail(root["sample_period_s"], "sample_period_s", "must be in [1e-5, 10] s");
  }
  return s;
}

}  // namespace

Scenario referenceScenario() {
  Scenario s;
  s.name = "reference (MR-401-600)";
  s.robot.link_length = {0.35, 0.25};
  s.robot.link_radius = {0.0, 0.0};
  s.robot.limits = {JointRange{degToRad(-120.0), degToRad(120.0)}, JointRange{degToRad(-120.0), degToRad(120.0)}};
  s.step = {degToRad(6.0), degToRad(6.0)};
  s.obstacles = {Shape::makeCircle(0.35, 0.40, 0.08), Shape::makeCircle(0.20, -0.42, 0.06)};
  s.obstacle_forms = {ObstacleForm::kCircle, ObstacleForm::kCircle};
  s.start = JointVector(degToRad(-117.0), degToRad(-117.0));
  s.goal = JointVector(degToRad(117.0), degToRad(117.0));
  return s;
}

std::vector<Shape> plannerShapes(const Scenario& s) {
  std::vector<Shape> out(s.obstacles);
  if (s.keep_in) out.push_back(*s.keep_in);
  return out;
}

const char* obstacleKind(const Scenario& s, std::size_t i) {
  if (i >= s.obstacles.size()) return "keep_in";
  if (i < s.obstacle_forms.size()) {
    switch (s.obstacle_forms[i]) {
      case ObstacleForm::kCircle: return "circle";
      case ObstacleForm::kPolygon: return "polygon";
      case ObstacleForm::kBox: return "box";
    }
  }
  return toString(s.obstacles[i].kind);
}

std::string obstacleKey(const Scenario& s, std::size_t i) {
  return i < s.obstacles.size() ? "obstacles[" + std::to_string(i) + "]" : std::string("keep_in");
}

bool circleObstacles(const Scenario& s, std::vector<CircleObstacle>* out) {
  out->clear();
  if (s.keep_in) return false;
  for (const Shape& o : s.obstacles) {
    if (o.isPolygon()) {
      out->clear();
      return false;
    }
    out->push_back(o.circle);
  }
  return true;
}

bool parseScenario(const std::string& yaml_text, const std::string& source_name, Scenario* out, std::string* error) {
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    *out = parseRoot(root);
    out->name = source_name;
    return true;
  } catch (const ParseError& e) {
    *error = source_name + ":" + std::to_string(e.line) + ": " + e.message;
  } catch (const YAML::Exception& e) {
    *error = source_name + ":" + std::to_string(e.mark.line >= 0 ? e.mark.line + 1 : 0) + ": YAML error: " + e.msg;
  }
  return false;
}

bool readScenarioFile(const std::string& path, Scenario* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open file";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseScenario(ss.str(), path, out, error);
}

}  // namespace scara_planner
