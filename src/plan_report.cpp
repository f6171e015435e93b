#include "plan_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace scara_planner {
namespace {

nlohmann::json degPoint(const JointVector& q) { return nlohmann::json::array({radToDeg(q.x()), radToDeg(q.y())}); }

/// Per-field arrays of trajectory states (degrees based, one entry per state).
template <typename States>
nlohmann::json statesJson(const States& states) {
  using nlohmann::json;
  json t = json::array(), q = json::array(), qd = json::array(), qdd = json::array();
  for (const TrajectoryState& x : states) {
    t.push_back(x.t);
    q.push_back(degPoint(x.q));
    qd.push_back(degPoint(x.qd));
    qdd.push_back(degPoint(x.qdd));
  }
  return json{{"t_s", t}, {"q_deg", q}, {"qd_deg_s", qd}, {"qdd_deg_s2", qdd}};
}

/// +inf (no obstacles) has no JSON number: null.
nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// Per-field arrays of third-axis states: the joints with jerk, and Z when `with_z`.
template <typename States>
nlohmann::json axisStatesJson(const States& states, bool with_z) {
  using nlohmann::json;
  json t = json::array(), q = json::array(), qd = json::array(), qdd = json::array(), qddd = json::array();
  json z = json::array(), zd = json::array(), zdd = json::array(), zddd = json::array();
  for (const AxisState& x : states) {
    t.push_back(x.joints.t);
    q.push_back(degPoint(x.joints.q));
    qd.push_back(degPoint(x.joints.qd));
    qdd.push_back(degPoint(x.joints.qdd));
    qddd.push_back(degPoint(x.joints.qddd));
    z.push_back(x.z.x);
    zd.push_back(x.z.v);
    zdd.push_back(x.z.a);
    zddd.push_back(x.z.j);
  }
  json j{{"t_s", t}, {"q_deg", q}, {"qd_deg_s", qd}, {"qdd_deg_s2", qdd}, {"qddd_deg_s3", qddd}};
  if (with_z) {
    j["z_m"] = z;
    j["zd_m_s"] = zd;
    j["zdd_m_s2"] = zdd;
    j["zddd_m_s3"] = zddd;
  }
  return j;
}

/// States where the XY motion changes phase: each blend's begin and end (motion time).
std::vector<AxisState> viaKnots(const AxisMotion<>& m) {
  std::vector<double> times{0.0};
  for (std::size_t k = 0; k < m.xy.points().size(); ++k) {
    const double b = m.xy.blendTime(k), c = m.xy.viaTime(k);
    for (double t : {c - 0.5 * b, c + 0.5 * b}) times.push_back(std::clamp(m.xy_start + t, 0.0, m.duration()));
  }
  times.push_back(m.duration());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<AxisState> out;
  for (double t : times) out.push_back(evaluate(m, t));
  return out;
}

/// The third-axis fields of a successful run (see doc/cli.md).
void thirdAxisJson(const RunReport& r, nlohmann::json* out) {
  using nlohmann::json;
  json& j = *out;
  const ThirdAxisRun& ta = *r.third_axis;
  const AxisMotion<>& m = ta.result.motion;
  j["duration_s"] = m.duration();
  j["trajectory_path_length_deg"] = nullptr;
  j["trajectory"] = axisStatesJson(ta.samples, ta.has_z);
  j["trajectory_knots"] = axisStatesJson(viaKnots(m), ta.has_z);
  const TimeBounds& tb = ta.result.bounds;
  const bool accel_ok = std::isfinite(tb.accel_limited);
  json bounds{{"accel_limited_s", accel_ok ? json(tb.accel_limited) : json(nullptr)},
              {"rest_to_rest_s", {{"joints", json::array({tb.joint_rest_to_rest[0], tb.joint_rest_to_rest[1]})}}}};
  double lower = std::max(tb.joint_rest_to_rest[0], tb.joint_rest_to_rest[1]);
  if (accel_ok) lower = std::max(lower, tb.accel_limited);
  if (ta.has_z) {
    bounds["rest_to_rest_s"]["z"] = tb.z_rest_to_rest;
    lower = std::max(lower, tb.z_rest_to_rest);
  }
  bounds["lower_bound_s"] = lower;
  bounds["ratio"] = lower > 0.0 ? json(m.duration() / lower) : json(nullptr);
  j["bounds"] = bounds;
  j["via_stops"] = ta.result.via_stats.stops;
  if (!ta.has_z) return;
  json intervals = json::array();
  for (const HeightInterval& h : ta.result.intervals)
    intervals.push_back({{"t_begin_s", m.xy_start + h.t_begin},
                         {"t_end_s", m.xy_start + h.t_end},
                         {"height_m", h.height},
                         {"obstacle", h.obstacle},
                         {"obstacle_key", obstacleKey(r.scenario, h.obstacle)},
                         {"obstacle_kind", obstacleKind(r.scenario, h.obstacle)}});
  json levels = json::array();
  for (const LevelResult& l : ta.result.levels)
    levels.push_back({{"level_m", l.level},
                      {"status", toKey(l.status)},
                      {"duration_s", l.status == Status::kOk ? json(l.duration) : json(nullptr)},
                      {"xy_duration_s", l.status == Status::kOk ? json(l.xy_duration) : json(nullptr)},
                      {"room_m", l.room}});
  const ZMotion& z = m.z;
  j["z_profile"] = {{"start_z_m", z.start_z},
                    {"goal_z_m", z.goal_z},
                    {"peak_m", z.peak},
                    {"rise_start_s", z.rise_start},
                    {"rise_end_s", z.rise_start + z.rise.duration()},
                    {"descend_start_s", z.descend_start},
                    {"descend_end_s", z.descend_start + z.descend.duration()},
                    {"xy_start_s", m.xy_start},
                    {"xy_end_s", m.xy_start + m.xy.duration()},
                    {"intervals", intervals},
                    {"levels", levels},
                    {"chosen_level_m", ta.result.levels.empty() ? json(nullptr) : json(ta.result.levels[ta.result.chosen].level)}};
  j["third_axis"] = {{"arm_bottom_z_m", ta.axis.arm_bottom_z},
                     {"z_stroke_m", json::array({ta.axis.z_min, ta.axis.z_max})},
                     {"tool_radius_m", ta.axis.tool_radius},
                     {"start_z_m", ta.start_z},
                     {"goal_z_m", ta.goal_z},
                     {"obstacle_heights_m", json::array()}};
  for (const Shape& o : plannerShapes(r.scenario)) j["third_axis"]["obstacle_heights_m"].push_back(finiteOrNull(o.height));
}


std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// "2 circles, 1 polygon, 3 boxes and a keep_in fence" (kinds that do not occur left out).
std::string obstacleSummary(const Scenario& sc) {
  std::size_t n[3] = {0, 0, 0};
  const char* names[3][2] = {{"circle", "circles"}, {"polygon", "polygons"}, {"box", "boxes"}};
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
    const std::string k = obstacleKind(sc, i);
    ++n[k == "circle" ? 0 : (k == "polygon" ? 1 : 2)];
  }
  std::string out;
  for (int k = 0; k < 3; ++k)
    if (n[k] > 0) out += (out.empty() ? "" : ", ") + std::to_string(n[k]) + " " + names[k][n[k] == 1 ? 0 : 1];
  if (out.empty()) out = "none";
  if (sc.keep_in) out += std::string(" and a keep_in fence (") + std::to_string(sc.keep_in->size()) + " vertices)";
  return out;
}

}  // namespace

nlohmann::json toJson(const RunReport& r) {
  using nlohmann::json;
  json j;
  j["status"] = toKey(r.status);
  j["message"] = r.message;
  j["scenario"] = r.scenario.name;
  j["cell_mode"] = toString(r.options.cell_mode);
  j["corner_cutting"] = r.options.corner_cutting;
  j["search"] = toString(r.path.algorithm);
  j["cost_model"] = toString(r.scenario.cost);
  if (r.grid.cellCount() > 0) {
    j["grid"] = {{"cols", r.grid.cols()},
                 {"rows", r.grid.rows()},
                 {"cells", r.grid.cellCount()},
                 {"step_deg", json::array({radToDeg(r.grid.step(0)), radToDeg(r.grid.step(1))})}};
  }
  j["path_deg"] = json::array();
  for (const JointVector& q : r.path.waypoints) j["path_deg"].push_back(degPoint(q));
  j["cell_ids"] = json::array();
  for (CellId id : r.path.cell_ids) j["cell_ids"].push_back(id);
  const bool ok = r.status == Status::kOk;
  if (r.scenario.cost == CostModel::kJointDistance) {
    j["cost_deg"] = ok ? json(radToDeg(r.path.cost)) : json(nullptr);
  } else {
    j["cost_s"] = ok ? json(r.path.cost) : json(nullptr);
    j["cost_deg"] = nullptr;
  }
  j["path_length_deg"] = ok ? json(radToDeg(r.path.length)) : json(nullptr);
  j["start_cell"] = r.path.start_cell;
  j["goal_cell"] = r.path.goal_cell;
  j["blocked_cells"] = r.blocked_cells;
  j["blocked_cell_ids"] = r.blocked_cell_ids;
  j["expanded"] = r.path.expanded;
  j["scanned"] = r.path.scanned;
  if (r.status == Status::kNoPath) j["reachable_cells"] = r.path.reachable_cells;
  j["timing_us"] = {{"cspace", r.times.cspace_us},
                    {"search", r.times.search_us},
                    {"path", r.times.path_us},
                    {"shorten", r.times.shorten_us},
                    {"blend", r.times.blend_us},
                    {"parameterize", r.times.parameterize_us},
                    {"total", r.times.total_us}};

  // Cartesian goal.
  if (r.scenario.goal_xy) {
    j["goal_xy"] = json::array({r.scenario.goal_xy->x(), r.scenario.goal_xy->y()});
    j["elbow"] = toString(r.scenario.elbow);
    j["goal_elbow"] = r.goal_elbow ? json(toString(*r.goal_elbow)) : json(nullptr);
    json cands = json::array();
    for (const GoalCandidate& c : r.goal_candidates) {
      json e{{"elbow", toString(c.elbow)}, {"q_deg", degPoint(c.q)}, {"status", toKey(c.status)}};
      e["duration_s"] = c.status == Status::kOk ? json(c.duration_s) : json(nullptr);
      cands.push_back(e);
    }
    j["goal_candidates"] = cands;
    j["tip_error_m"] = r.goal_elbow ? json(r.tip_error_m) : json(nullptr);
  }
  j["goal_deg"] = r.scenario.goal ? degPoint(*r.scenario.goal) : (r.goal_elbow ? degPoint(r.goal) : json(nullptr));

  // Trajectory layer.
  const double v0 = radToDeg(r.limits.max_velocity[0]), v1 = radToDeg(r.limits.max_velocity[1]);
  const double a0 = radToDeg(r.limits.max_acceleration[0]), a1 = radToDeg(r.limits.max_acceleration[1]);
  j["limits"] = {{"max_velocity_deg_s", json::array({v0, v1})},
                 {"max_acceleration_deg_s2", json::array({a0, a1})},
                 {"source", r.default_limits ? "default" : "scenario"}};
  if (r.third_axis) {
    const ThirdAxisRun& ta = *r.third_axis;
    j["limits"]["max_jerk_deg_s3"] = degPoint(JointVector(ta.jerk_limits.max_jerk[0], ta.jerk_limits.max_jerk[1]));
    j["limits"]["jerk_source"] = ta.default_jerk ? "default" : "scenario";
    if (ta.has_z) {
      j["limits"]["z_max_velocity_m_s"] = ta.z_limits.velocity;
      j["limits"]["z_max_acceleration_m_s2"] = ta.z_limits.acceleration;
      j["limits"]["z_max_jerk_m_s3"] = ta.z_limits.jerk;
      j["limits"]["z_source"] = ta.default_z_limits ? "default" : "scenario";
    }
    j["timing_law"] = "jerk_limited";
  }
  j["clearance_m"] = r.scenario.clearance;
  j["sample_period_s"] = r.scenario.sample_period_s;
  j["smoothed_path_deg"] = json::array();
  for (const JointVector& q : r.smoothed_path) j["smoothed_path_deg"].push_back(degPoint(q));
  j["smoothed_length_deg"] = ok ? json(radToDeg(polylineLength(r.smoothed_path))) : json(nullptr);
  j["trajectory_path_length_deg"] = ok ? json(radToDeg(r.trajectory.path().length())) : json(nullptr);
  j["blended_corners"] = r.blend_stats.blended;
  j["sharp_corners"] = r.blend_stats.sharp;
  j["duration_s"] = ok ? json(r.trajectory.duration()) : json(nullptr);
  j["min_clearance_m"] = ok ? finiteOrNull(r.clearance.min.value) : json(nullptr);
  if (ok && std::isfinite(r.clearance.min.value)) {
    j["min_clearance_at"] = {{"t_s", r.clearance_time_s},
                             {"q_deg", degPoint(r.clearance.min.q)},
                             {"obstacle", r.clearance.min.obstacle},
                             {"obstacle_kind", obstacleKind(r.scenario, r.clearance.min.obstacle)},
                             {"obstacle_key", obstacleKey(r.scenario, r.clearance.min.obstacle)},
                             {"link", r.clearance.min.link == 0 ? "upper_arm" : "forearm"},
                             {"lower_bound_m", r.clearance.lower_bound}};
  } else {
    j["min_clearance_at"] = nullptr;
  }
  json flips = json::array();
  for (const ElbowFlip& f : r.elbow_flips)
    flips.push_back({{"t_s", f.t}, {"q_deg", degPoint(f.q)}, {"to", f.to_right ? "right" : "left"}});
  j["elbow_flips"] = flips;
  if (ok && r.third_axis) {
    thirdAxisJson(r, &j);
  } else if (ok) {
    j["trajectory"] = statesJson(r.samples);
    Buffer<TrajectoryState, 0> knots;
    for (const TrajectoryKnot& k : r.trajectory.knots()) (void)knots.pushBack(r.trajectory.evaluate(k.t));
    j["trajectory_knots"] = statesJson(knots);
  } else {
    j["trajectory"] = nullptr;
    j["trajectory_knots"] = nullptr;
  }
  return j;
}

std::string toText(const RunReport& r) {
  std::ostringstream s;
  s << "scenario      " << r.scenario.name << "\n";
  s << "robot         L1 = " << r.scenario.robot.link_length[0] << " m, L2 = " << r.scenario.robot.link_length[1]
    << " m, link radii " << r.scenario.robot.link_radius[0] << " / " << r.scenario.robot.link_radius[1] << " m\n";
  if (r.grid.cellCount() > 0) {
    s << "grid          " << r.grid.cols() << " x " << r.grid.rows() << " = " << r.grid.cellCount() << " cells, step "
      << radToDeg(r.grid.step(0)) << " / " << radToDeg(r.grid.step(1)) << " deg, " << toString(r.options.cell_mode)
      << " cells\n";
    s << "obstacles     " << obstacleSummary(r.scenario) << " -> " << r.blocked_cells << " blocked cells\n";
  }
  s << "status        " << toKey(r.status) << ": " << r.message << "\n";
  if (r.status == Status::kOk) {
    s << "cells         " << r.path.cell_ids.size() << ":";
    for (std::size_t i = 0; i < r.path.cell_ids.size(); ++i) s << (i % 16 == 0 ? "\n                " : " ") << r.path.cell_ids[i];
    s << "\n";
    s << "joint angles  (q1, q2) deg:";
    for (std::size_t i = 0; i < r.path.waypoints.size(); ++i) {
      const JointVector& q = r.path.waypoints[i];
      s << (i % 6 == 0 ? "\n                " : " ") << "(" << fixed(radToDeg(q.x()), 1) << ", " << fixed(radToDeg(q.y()), 1)
        << ")";
    }
    s << "\n";
    if (r.scenario.cost == CostModel::kJointDistance)
      s << "cost          " << fixed(radToDeg(r.path.cost), 3) << " deg (grid, centre to centre)\n";
    else
      s << "cost          " << fixed(r.path.cost, 4) << " s (motion time on the grid)\n";
    s << "length        " << fixed(radToDeg(r.path.length), 3) << " deg (start to goal)\n";
    if (r.third_axis)
      s << "smoothed      " << r.smoothed_path.size() << " points, " << fixed(radToDeg(polylineLength(r.smoothed_path)), 3)
        << " deg; jerk-limited blends at " << r.blend_stats.blended << " corners, " << r.blend_stats.sharp
        << " stops\n";
    else
      s << "smoothed      " << r.smoothed_path.size() << " points, " << fixed(radToDeg(polylineLength(r.smoothed_path)), 3)
        << " deg; blended path " << fixed(radToDeg(r.trajectory.path().length()), 3) << " deg ("
        << r.blend_stats.blended << " corners blended, " << r.blend_stats.sharp << " sharp)\n";
    if (r.third_axis) {
      const ThirdAxisRun& ta = *r.third_axis;
      const AxisMotion<>& m = ta.result.motion;
      const JerkLimits& l = ta.jerk_limits;
      s << "trajectory    " << fixed(m.duration(), 4) << " s jerk-limited, " << ta.samples.size() << " samples every "
        << r.scenario.sample_period_s << " s; XY " << fixed(m.xy.duration(), 4) << " s from t = " << fixed(m.xy_start, 4)
        << " s, " << ta.result.via_stats.stops << " stops; limits " << fixed(radToDeg(l.max_velocity[0]), 0) << " / "
        << fixed(radToDeg(l.max_velocity[1]), 0) << " deg/s, " << fixed(radToDeg(l.max_acceleration[0]), 0) << " / "
        << fixed(radToDeg(l.max_acceleration[1]), 0) << " deg/s^2, " << fixed(radToDeg(l.max_jerk[0]), 0) << " / "
        << fixed(radToDeg(l.max_jerk[1]), 0) << " deg/s^3" << (r.default_limits && ta.default_jerk ? " (defaults)" : "")
        << "\n";
      if (ta.has_z) {
        const ZMotion& z = m.z;
        s << "third axis    arm underside " << ta.axis.arm_bottom_z << " m, stroke [" << ta.axis.z_min << ", "
          << ta.axis.z_max << "] m, tool radius " << ta.axis.tool_radius << " m, z " << ta.start_z << " -> "
          << ta.goal_z << " m; Z limits " << ta.z_limits.velocity << " m/s, " << ta.z_limits.acceleration
          << " m/s^2, " << ta.z_limits.jerk << " m/s^3" << (ta.default_z_limits ? " (defaults)" : "") << "\n";
        s << "z profile     peak " << fixed(z.peak, 4) << " m; rises " << fixed(z.rise_start, 4) << " - "
          << fixed(z.rise_start + z.rise.duration(), 4) << " s, descends " << fixed(z.descend_start, 4) << " - "
          << fixed(z.descend_start + z.descend.duration(), 4) << " s; " << ta.result.intervals.size()
          << " intervals over obstacles";
        for (const HeightInterval& h : ta.result.intervals)
          s << "; " << obstacleKey(r.scenario, h.obstacle) << " (" << fixed(h.height, 3) << " m) "
            << fixed(m.xy_start + h.t_begin, 4) << " - " << fixed(m.xy_start + h.t_end, 4) << " s";
        s << "\n";
        s << "levels        ";
        for (std::size_t i = 0; i < ta.result.levels.size(); ++i) {
          const LevelResult& lv = ta.result.levels[i];
          s << (i ? "; " : "") << fixed(lv.level, 3) << " m ";
          if (lv.status == Status::kOk) s << fixed(lv.duration, 4) << " s";
          else s << toKey(lv.status);
          if (i == ta.result.chosen) s << " (chosen)";
        }
        s << "\n";
      }
      const TimeBounds& tb = ta.result.bounds;
      s << "bounds        acceleration-limited layer on the same route "
        << (std::isfinite(tb.accel_limited) ? fixed(tb.accel_limited, 4) + " s" : std::string("failed"))
        << "; rest to rest J1 " << fixed(tb.joint_rest_to_rest[0], 4) << " s, J2 " << fixed(tb.joint_rest_to_rest[1], 4)
        << " s";
      if (ta.has_z) s << ", Z " << fixed(tb.z_rest_to_rest, 4) << " s";
      s << "\n";
    } else {
    s << "trajectory    " << fixed(r.trajectory.duration(), 4) << " s, " << r.samples.size() << " samples every "
      << r.scenario.sample_period_s << " s, limits " << fixed(radToDeg(r.limits.max_velocity[0]), 0) << " / "
      << fixed(radToDeg(r.limits.max_velocity[1]), 0) << " deg/s, " << fixed(radToDeg(r.limits.max_acceleration[0]), 0)
      << " / " << fixed(radToDeg(r.limits.max_acceleration[1]), 0) << " deg/s^2"
      << (r.default_limits ? " (defaults)" : "") << "\n";
    }
    if (std::isfinite(r.clearance.min.value))
      s << "clearance     min " << fixed(r.clearance.min.value, 6) << " m at t = " << fixed(r.clearance_time_s, 4)
        << " s, (" << fixed(radToDeg(r.clearance.min.q.x()), 2) << ", " << fixed(radToDeg(r.clearance.min.q.y()), 2)
        << ") deg, obstacle " << r.clearance.min.obstacle << " (" << obstacleKey(r.scenario, r.clearance.min.obstacle)
        << ", " << obstacleKind(r.scenario, r.clearance.min.obstacle) << "), "
        << (r.clearance.min.link == 0 ? "upper arm" : "forearm")
        << " (required " << r.scenario.clearance << " m)\n";
    else if (r.third_axis && !r.scenario.obstacles.empty())
      s << "clearance     no obstacle is tall enough to reach the links\n";
    else
      s << "clearance     no obstacles\n";
    s << "elbow flips   " << r.elbow_flips.size();
    for (const ElbowFlip& f : r.elbow_flips)
      s << "; to " << (f.to_right ? "right" : "left") << " at t = " << fixed(f.t, 4) << " s, ("
        << fixed(radToDeg(f.q.x()), 2) << ", " << fixed(radToDeg(f.q.y()), 2) << ") deg";
    s << "\n";
    if (r.goal_elbow)
      s << "goal          " << toString(*r.goal_elbow) << " elbow " << "(" << fixed(radToDeg(r.goal.x()), 4) << ", "
        << fixed(radToDeg(r.goal.y()), 4) << ") deg, tip error " << r.tip_error_m << " m\n";
  }
  if (r.path.algorithm == SearchAlgorithm::kJumpPoint)
    s << "expanded      " << r.path.expanded << " jump points (jump point search, " << r.path.scanned
      << " cells scanned)\n";
  else
    s << "expanded      " << r.path.expanded << " cells (A*)\n";
  s << "timing        C-space " << fixed(r.times.cspace_us, 1) << " us, search " << fixed(r.times.search_us, 1)
    << " us, path " << fixed(r.times.path_us, 1) << " us, shorten " << fixed(r.times.shorten_us, 1) << " us, blend "
    << fixed(r.times.blend_us, 1) << " us, parameterize " << fixed(r.times.parameterize_us, 1) << " us, total "
    << fixed(r.times.total_us, 1) << " us\n";
  return s.str();
}

}  // namespace scara_planner
