// An independent reading of workcell scenario files and an independent collision test, for
// the CLI and figure tests: the YAML is read here with yaml-cpp directly (not through
// src/scenario.cpp), boxes are turned into corners here, and the distances are plain
// segment geometry written for the tests (not the core's polygon.hpp). It samples, so it is a
// smoke check of returned paths, not a proof; test/reference holds the rigorous reference.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace workcell_geometry {

struct P {
  double x = 0.0, y = 0.0;
};

inline P operator-(P a, P b) { return P{a.x - b.x, a.y - b.y}; }
inline P operator+(P a, P b) { return P{a.x + b.x, a.y + b.y}; }
inline P operator*(double s, P a) { return P{s * a.x, s * a.y}; }
inline double dot(P a, P b) { return a.x * b.x + a.y * b.y; }
inline double crossZ(P a, P b) { return a.x * b.y - a.y * b.x; }
inline double norm(P a) { return std::sqrt(dot(a, a)); }

/// One obstacle as the file writes it: a circle (centre, radius) or the corners of a polygon,
/// a box or the fence.
struct Obstacle {
  std::string kind;  ///< "circle", "polygon", "box" or "keep_in"
  P centre;
  double radius = 0.0;
  std::vector<P> corners;
};

struct Cell {
  double l1 = 0.0, l2 = 0.0, r1 = 0.0, r2 = 0.0, clearance = 0.0;
  double lo1 = 0.0, hi1 = 0.0, lo2 = 0.0, hi2 = 0.0, step1 = 0.0, step2 = 0.0;  ///< degrees
  P start_deg, goal_deg;
  std::vector<Obstacle> obstacles;  ///< the list in file order, then the fence
};

inline P pointOf(const YAML::Node& n) { return P{n[0].as<double>(), n[1].as<double>()}; }

/// Reads the geometry of a scenario file (goal_deg scenarios only); throws on a malformed file,
/// which the tests report as a failure.
inline Cell load(const std::string& path) {
  const YAML::Node root = YAML::LoadFile(path);
  Cell c;
  c.l1 = root["robot"]["link_lengths"][0].as<double>();
  c.l2 = root["robot"]["link_lengths"][1].as<double>();
  if (root["robot"]["link_radii"]) {
    c.r1 = root["robot"]["link_radii"][0].as<double>();
    c.r2 = root["robot"]["link_radii"][1].as<double>();
  }
  const YAML::Node lim = root["robot"]["joint_limits_deg"];
  c.lo1 = lim[0][0].as<double>();
  c.hi1 = lim[0][1].as<double>();
  c.lo2 = lim[1][0].as<double>();
  c.hi2 = lim[1][1].as<double>();
  const YAML::Node step = root["grid"]["step_deg"];
  c.step1 = step.IsSequence() ? step[0].as<double>() : step.as<double>();
  c.step2 = step.IsSequence() ? step[1].as<double>() : step.as<double>();
  if (root["clearance"]) c.clearance = root["clearance"].as<double>();
  c.start_deg = pointOf(root["start_deg"]);
  c.goal_deg = pointOf(root["goal_deg"]);
  for (const YAML::Node& o : root["obstacles"]) {
    Obstacle ob;
    if (o["polygon"]) {
      ob.kind = "polygon";
      for (const YAML::Node& v : o["polygon"]) ob.corners.push_back(pointOf(v));
    } else if (o["box"]) {
      ob.kind = "box";
      const P m = pointOf(o["box"]["center"]);
      const double w = o["box"]["size"][0].as<double>(), h = o["box"]["size"][1].as<double>();
      const double a = o["box"]["yaw_deg"] ? o["box"]["yaw_deg"].as<double>() * M_PI / 180.0 : 0.0;
      const P ex{std::cos(a) * 0.5 * w, std::sin(a) * 0.5 * w}, ey{-std::sin(a) * 0.5 * h, std::cos(a) * 0.5 * h};
      ob.corners = {m - ex - ey, m + ex - ey, m + ex + ey, m - ex + ey};
    } else {
      ob.kind = "circle";
      ob.centre = P{o["x"].as<double>(), o["y"].as<double>()};
      ob.radius = o["radius"].as<double>();
    }
    c.obstacles.push_back(ob);
  }
  if (root["keep_in"]) {
    Obstacle f;
    f.kind = "keep_in";
    for (const YAML::Node& v : root["keep_in"]) f.corners.push_back(pointOf(v));
    c.obstacles.push_back(f);
  }
  return c;
}

inline double pointSegment(P p, P a, P b) {
  const P d = b - a;
  const double len2 = dot(d, d);
  const double u = len2 > 0.0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + u * d));
}

/// Distance between the closed segments [a, b] and [c, d] (0 when they cross).
inline double segmentSegment(P a, P b, P c, P d) {
  const double d1 = crossZ(b - a, c - a), d2 = crossZ(b - a, d - a);
  const double d3 = crossZ(d - c, a - c), d4 = crossZ(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0.0;
  return std::min({pointSegment(a, c, d), pointSegment(b, c, d), pointSegment(c, a, b), pointSegment(d, a, b)});
}

/// Even-odd crossing test (points on the boundary may go either way; callers keep away from it).
inline bool inside(const std::vector<P>& poly, P p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const P a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

inline double boundaryDistance(const std::vector<P>& poly, P a, P b) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) d = std::min(d, segmentSegment(a, b, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}

/// Signed clearance of the axis [a, b] from the obstacle's forbidden region (the disc or the
/// polygon for obstacles, the outside for the fence): the distance when the axis stays out of
/// it, else minus how deep a sampled point of the axis goes (0 up to rounding when only touching).
inline double axisClearance(const Obstacle& o, P a, P b) {
  if (o.kind == "circle") return pointSegment(o.centre, a, b) - o.radius;
  const bool fence = o.kind == "keep_in";
  double depth = 0.0;
  const int n = 200;  // fine enough for a smoke check of links a few decimetres long
  for (int i = 0; i <= n; ++i) {
    const P p = a + (static_cast<double>(i) / n) * (b - a);
    if (inside(o.corners, p) != fence) depth = std::max(depth, boundaryDistance(o.corners, p, p));
  }
  if (depth > 0.0) return -depth;
  return boundaryDistance(o.corners, a, b);
}

struct Pose {
  P elbow, tip;
};

inline Pose pose(const Cell& c, double q1_deg, double q2_deg) {
  const double a = q1_deg * M_PI / 180.0, b = (q1_deg + q2_deg) * M_PI / 180.0;
  const P e{c.l1 * std::cos(a), c.l1 * std::sin(a)};
  return Pose{e, P{e.x + c.l2 * std::cos(b), e.y + c.l2 * std::sin(b)}};
}

/// Margin (metres) of configuration (q1, q2) against obstacle k alone (both links).
inline double obstacleMargin(const Cell& c, std::size_t k, double q1_deg, double q2_deg) {
  const Pose p = pose(c, q1_deg, q2_deg);
  return std::min(axisClearance(c.obstacles[k], P{0, 0}, p.elbow) - c.r1 - c.clearance,
                  axisClearance(c.obstacles[k], p.elbow, p.tip) - c.r2 - c.clearance);
}

/// Smallest margin (metres) of configuration (q1, q2) over links and obstacles: axis clearance
/// minus link radius minus clearance. Negative: collision. *obstacle and *link (optional)
/// name where it occurs (link 0 upper arm, 1 forearm).
inline double margin(const Cell& c, double q1_deg, double q2_deg, int* obstacle = nullptr, int* link = nullptr) {
  const Pose p = pose(c, q1_deg, q2_deg);
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < c.obstacles.size(); ++k) {
    const double m0 = axisClearance(c.obstacles[k], P{0, 0}, p.elbow) - c.r1 - c.clearance;
    const double m1 = axisClearance(c.obstacles[k], p.elbow, p.tip) - c.r2 - c.clearance;
    if (m0 < m) {
      m = m0;
      if (obstacle) *obstacle = static_cast<int>(k);
      if (link) *link = 0;
    }
    if (m1 < m) {
      m = m1;
      if (obstacle) *obstacle = static_cast<int>(k);
      if (link) *link = 1;
    }
  }
  return m;
}

}  // namespace workcell_geometry
