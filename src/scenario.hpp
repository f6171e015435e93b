// Scenario files (YAML, see doc/scenario_format.md): a robot, a grid step, obstacles (circles,
// polygons, boxes, each optionally with a height), an optional keep-in fence, a start and a goal,
// and optionally the third axis (a Z stroke, the tool, start and goal heights). Reading is strict: unknown
// keys, missing keys, invalid shapes and non-finite, negative or inconsistent values are errors
// that name the key and the line; nothing is repaired.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scara_planner/scara_planner.hpp"
#include "scara_planner/third_axis.hpp"

namespace scara_planner {

/// How an `obstacles` entry is written in the file (a box is stored as its polygon of 4
/// vertices, counter-clockwise from the corner at (-w/2, -h/2) of its own frame).
enum class ObstacleForm : std::uint8_t { kCircle, kPolygon, kBox };

/// Optional per-joint limits for time parameterisation (radians based units).
struct MotionLimits {
  std::array<double, 2> max_velocity{0.0, 0.0};      ///< rad/s
  std::array<double, 2> max_acceleration{0.0, 0.0};  ///< rad/s^2
  std::optional<std::array<double, 2>> max_jerk;     ///< rad/s^3
  /// Z-axis limits (m/s, m/s^2, m/s^3) when any of limits.z_max_* is given; the keys not given
  /// hold defaultZLimits()'s values.
  std::optional<AxisLimits> z;
};

/// The third axis of a scenario: robot.arm_bottom_z, robot.z_stroke, robot.tool_radius (in
/// `axis`) and the tool's lowest point at the start and the goal (metres). Present iff the file
/// gives robot.z_stroke; validate(axis, start_z, goal_z, z limits) holds for it.
struct ZAxisSpec {
  ThirdAxis axis;
  double start_z = 0.0;
  double goal_z = 0.0;
};

struct Scenario {
  std::string name;                 ///< file name or "reference"
  Robot robot;                      ///< radians, metres
  std::array<double, 2> step{0.0, 0.0};  ///< radians
  /// The `obstacles` list in file order: circles and polygons (boxes as 4-vertex polygons);
  /// Shape::height is the entry's `height` (+inf, full height, when not given).
  std::vector<Shape> obstacles;
  /// How each entry of `obstacles` was written; an index without an entry here (a scenario
  /// built in code) counts as a circle or a polygon by its shape's kind.
  std::vector<ObstacleForm> obstacle_forms;
  std::optional<Shape> keep_in;     ///< the fence (ShapeKind::kKeepIn), when given
  JointVector start{0.0, 0.0};      ///< radians
  std::optional<JointVector> goal;  ///< radians; absent when goal_xy is given
  std::optional<Point2> goal_xy;    ///< metres
  Elbow elbow = Elbow::kAuto;       ///< the wanted elbow of a Cartesian goal (kAuto: the faster)
  double clearance = 0.0;           ///< metres
  std::optional<MotionLimits> limits;
  std::optional<ZAxisSpec> z_axis;  ///< robot.z_stroke and the keys that go with it
  CostModel cost = CostModel::kJointDistance;
  double sample_period_s = 0.004;
};

/// The built-in reference case: MR-401-600 (links 0.35 m and 0.25 m), joints [-120, 120] deg,
/// 6 deg grid, circles (0.35, 0.40, r 0.08) and (0.20, -0.42, r 0.06), start cell 1
/// (-117, -117) deg, goal cell 1600 (117, 117) deg.
Scenario referenceScenario();

/// What the planner is given, in this order: the obstacles, then the fence. Indices into it are
/// the obstacle indices of clearance reports (ClearanceWitness::obstacle).
std::vector<Shape> plannerShapes(const Scenario& s);

/// "circle", "polygon", "box" or "keep_in" for index i of plannerShapes(s).
const char* obstacleKind(const Scenario& s, std::size_t i);

/// The key that names index i of plannerShapes(s) in the file: "obstacles[i]" or "keep_in".
std::string obstacleKey(const Scenario& s, std::size_t i);

/// The obstacles as circles, for tools that know only circles (benchmarks against circle
/// planners, circle references in tests). False, with *out empty, when the scenario has a
/// polygon, a box or a fence: nothing is dropped silently.
bool circleObstacles(const Scenario& s, std::vector<CircleObstacle>* out);

/// Parses YAML text. On failure returns false and sets *error to "<source>:<line>: <message>".
bool parseScenario(const std::string& yaml_text, const std::string& source_name, Scenario* out,
                   std::string* error);

/// Reads and parses a file (errors as parseScenario, or "cannot open").
bool readScenarioFile(const std::string& path, Scenario* out, std::string* error);

}  // namespace scara_planner
