#include "plot/plot_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "scenario_runner.hpp"

namespace scara_planner {
namespace plot {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string deg(const JointVector& q) {
  return "(" + fmt("%.3f", radToDeg(q.x())) + ", " + fmt("%.3f", radToDeg(q.y())) + ") deg";
}

/// Per-column runs of the blocked ids (row-major, 1-based) of the report.
std::vector<CellRun> runsOfIds(const GridGeometry& g, const std::vector<CellId>& ids) {
  std::vector<CellRun> runs;
  const std::size_t n = g.cellCount();
  if (n == 0 || ids.empty()) return runs;
  std::vector<bool> bit(n, false);  // column-major, like the core
  for (CellId id : ids) {
    if (id < 1 || id > n) continue;
    const CellId z = id - 1;
    const int row = static_cast<int>(z / static_cast<CellId>(g.cols()));
    const int col = static_cast<int>(z % static_cast<CellId>(g.cols()));
    bit[g.index(Cell{col, row})] = true;
  }
  for (int col = 0; col < g.cols(); ++col) {
    const std::size_t base = static_cast<std::size_t>(col) * static_cast<std::size_t>(g.rows());
    int row = 0;
    while (row < g.rows()) {
      if (!bit[base + row]) { ++row; continue; }
      int end = row;
      while (end + 1 < g.rows() && bit[base + end + 1]) ++end;
      runs.push_back(CellRun{col, row, end - row + 1, 1});
      row = end + 1;
    }
  }
  return runs;
}

/// Collects runs column by column, widening a run of the previous column with the same rows
/// instead of starting a new one (upper-arm hits block whole columns, so they merge well).
class RunMerger {
 public:
  explicit RunMerger(std::vector<CellRun>* runs) : runs_(runs) {}
  void add(const CellRun& r) {
    for (std::size_t i : active_) {
      CellRun& p = (*runs_)[i];
      if (p.col + p.cols == r.col && p.row == r.row && p.rows == r.rows) {
        ++p.cols;
        next_.push_back(i);
        return;
      }
    }
    runs_->push_back(r);
    next_.push_back(runs_->size() - 1);
  }
  void endColumn() {
    active_.swap(next_);
    next_.clear();
  }

 private:
  std::vector<CellRun>* runs_;
  std::vector<std::size_t> active_, next_;
};

void attribute(PlotData* d) {
  d->attribution.clear();
  d->attribution_complete = false;
  if (!d->has_grid || d->obstacles.empty()) {
    d->attribution_complete = d->has_grid;
    return;
  }
  if (d->obstacles.size() * static_cast<std::size_t>(d->grid.cols()) > kMaxAttributionWork) return;
  ObstacleMap<> map;
  CSpaceOptions o;
  o.mode = d->mode;
  o.clearance = d->clearance;
  o.link_underside_z = d->link_underside_z;
  if (map.configure(d->robot, d->grid, o) != Status::kOk) return;
  const double reach = d->robot.reach() + std::max(d->robot.link_radius[0], d->robot.link_radius[1]) + d->clearance;
  d->attribution.resize(d->obstacles.size());
  for (std::size_t k = 0; k < d->obstacles.size(); ++k) {
    const Shape& shape = d->obstacles[k];
    ObstacleCells& out = d->attribution[k];
    bool bounded = true;
    const CircleObstacle c = boundingCircle(shape, &bounded);
    if (bounded && std::hypot(c.x, c.y) - c.radius >= reach) continue;  // out of reach: nothing to ask
    RunMerger upper(&out.upper_arm), fore(&out.forearm);
    std::vector<std::pair<int, int>> spans;
    // columnRuns may report overlapping runs within one column (one per q2 span of the
    // shape); they are merged first so that every cell is drawn and counted once.
    auto addColumn = [&](int col, unsigned links, RunMerger* merger, std::size_t* cells) {
      spans.clear();
      map.columnRuns(shape, col, links, [&](int first, int last) { spans.emplace_back(first, last); });
      std::sort(spans.begin(), spans.end());
      for (std::size_t i = 0; i < spans.size();) {
        int first = spans[i].first, last = spans[i].second;
        for (++i; i < spans.size() && spans[i].first <= last + 1; ++i) last = std::max(last, spans[i].second);
        merger->add(CellRun{col, first, last - first + 1, 1});
        *cells += static_cast<std::size_t>(last - first + 1);
      }
      merger->endColumn();
    };
    for (int col = 0; col < d->grid.cols(); ++col) {
      addColumn(col, kUpperArm, &upper, &out.upper_arm_cells);
      addColumn(col, kForearm, &fore, &out.forearm_cells);
    }
  }
  d->attribution_complete = true;
}

void buildTimeline(PlotData* d) {
  d->timeline.clear();
  const std::vector<JointVector>& pts = !d->smoothed.empty() ? d->smoothed : d->path;
  if (pts.empty()) {
    d->timeline.push_back(TimedPose{0.0, d->start});
    d->timeline.push_back(TimedPose{1.0, d->start});
    d->duration = 1.0;
    return;
  }
  if (pts.size() == 1) {
    d->timeline.push_back(TimedPose{0.0, pts[0]});
    d->timeline.push_back(TimedPose{1.0, pts[0]});
    d->duration = 1.0;
    return;
  }
  // Uniform time per waypoint; the whole motion lasts 2..12 s so that it can be watched.
  const double n = static_cast<double>(pts.size() - 1);
  d->duration = std::clamp(0.15 * n, 2.0, 12.0);
  for (std::size_t i = 0; i < pts.size(); ++i)
    d->timeline.push_back(TimedPose{d->duration * static_cast<double>(i) / n, pts[i]});
}

/// Closest points of the segments [a, b] and [c, e]: *p on the first, *q on the second.
void closestPoints(const Point2& a, const Point2& b, const Point2& c, const Point2& e, Point2* p, Point2* q) {
  auto project = [](const Point2& x, const Point2& s0, const Point2& s1) {
    const Point2 d = s1 - s0;
    const double len2 = d.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((x - s0).dot(d) / len2, 0.0, 1.0) : 0.0;
    return Point2(s0 + u * d);
  };
  // Crossing segments meet at one point; otherwise the closest pair has an end point in it.
  const Point2 r = b - a, s = e - c;
  const double den = r.x() * s.y() - r.y() * s.x();
  if (den != 0.0) {
    const Point2 ca = c - a;
    const double t = (ca.x() * s.y() - ca.y() * s.x()) / den, u = (ca.x() * r.y() - ca.y() * r.x()) / den;
    if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0) {
      *p = *q = a + t * r;
      return;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const Point2& on_first, const Point2& on_second) {
    const double dist = (on_first - on_second).norm();
    if (dist < best) {
      best = dist;
      *p = on_first;
      *q = on_second;
    }
  };
  consider(a, project(a, c, e));
  consider(b, project(b, c, e));
  consider(project(c, a, b), c);
  consider(project(e, a, b), e);
}

void findApproaches(PlotData* d) {
  d->approaches.assign(d->obstacles.size(), Approach{});
  d->tightest = Approach{};
  if (d->obstacles.empty()) return;
  std::size_t work = 0;  // vertices (a circle counts as one) per sample
  for (const Shape& s : d->obstacles) work += s.isPolygon() ? s.size() : 1;
  const std::size_t max_points = std::max<std::size_t>(200, std::min<std::size_t>(20000, 20000000 / work));
  const std::vector<TimedPose> samples = denseTimeline(*d, degToRad(0.25), max_points);
  for (const TimedPose& s : samples) {
    const ArmPose pose = forwardKinematics(d->robot, s.q);
    const Point2 ends[3] = {Point2::Zero(), pose.elbow, pose.tip};
    for (std::size_t k = 0; k < d->obstacles.size(); ++k) {
      const Shape& shape = d->obstacles[k];
      if (shape.height <= d->link_underside_z) continue;  // the links pass over it
      for (int link = 0; link < 2; ++link) {
        // The report's measure (surface of the link to the forbidden region; negative inside).
        const double dist = linkMargin(shape, pose, link, d->robot.link_radius[link]);
        Approach& ap = d->approaches[k];
        if (ap.valid && !(dist < ap.distance)) continue;
        const Point2& a = ends[link];
        const Point2& b = ends[link + 1];
        Point2 on_link = a, on_obstacle = a;
        if (shape.isPolygon()) {
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i < shape.size(); ++i) {
            Point2 p, q;
            closestPoints(a, b, shape.vertices[i], shape.vertices[(i + 1) % shape.size()], &p, &q);
            if ((p - q).norm() < best) {
              best = (p - q).norm();
              on_link = p;
              on_obstacle = q;
            }
          }
        } else {
          const Point2 centre(shape.circle.x, shape.circle.y);
          closestPoints(a, b, centre, centre, &on_link, &on_obstacle);
          const Point2 away = on_link - centre;
          on_obstacle = centre + shape.circle.radius * (away.norm() > 0.0 ? Point2(away.normalized()) : Point2(1, 0));
        }
        ap.valid = true;
        ap.obstacle = static_cast<int>(k);
        ap.link = link == 0 ? kUpperArm : kForearm;
        ap.distance = dist;
        ap.t = s.t;
        ap.q = s.q;
        ap.on_link = on_link;
        ap.on_obstacle = on_obstacle;
      }
    }
  }
  for (const Approach& a : d->approaches)
    if (a.valid && (!d->tightest.valid || a.distance < d->tightest.distance)) d->tightest = a;
}

void findElbowFlips(PlotData* d) {
  d->elbow_flips.clear();
  double last_sign = 0.0;
  std::size_t last_i = 0;
  for (std::size_t i = 0; i < d->timeline.size(); ++i) {
    const double q2 = d->timeline[i].q.y();
    const double sign = q2 > 0.0 ? 1.0 : (q2 < 0.0 ? -1.0 : 0.0);
    if (sign == 0.0) continue;
    if (last_sign != 0.0 && sign != last_sign) {
      // Crossing between last_i and i: interpolate to q2 = 0 on the straight joint segment.
      const TimedPose& a = d->timeline[last_i];
      const TimedPose& b = d->timeline[i];
      const double u = a.q.y() / (a.q.y() - b.q.y());
      d->elbow_flips.push_back(TimedPose{a.t + u * (b.t - a.t), a.q + u * (b.q - a.q)});
    }
    last_sign = sign;
    last_i = i;
  }
}

void fillNumbers(PlotData* d, const RunReport& r) {
  auto& n = d->numbers;
  auto add = [&](const std::string& k, const std::string& v) { n.emplace_back(k, v); };
  add("scenario", d->name);
  add("status", d->status_key + " (exit code " + std::to_string(exitCodeOf(d->status)) + ")");
  add("message", d->message);
  add("links", fmt("%.4g", d->robot.link_length[0]) + " m + " + fmt("%.4g", d->robot.link_length[1]) +
                   " m, radii " + fmt("%.4g", d->robot.link_radius[0]) + " / " +
                   fmt("%.4g", d->robot.link_radius[1]) + " m");
  add("joint limits", "q1 [" + fmt("%.6g", radToDeg(d->robot.limits[0].lower)) + ", " +
                          fmt("%.6g", radToDeg(d->robot.limits[0].upper)) + "] deg, q2 [" +
                          fmt("%.6g", radToDeg(d->robot.limits[1].lower)) + ", " +
                          fmt("%.6g", radToDeg(d->robot.limits[1].upper)) + "] deg");
  if (d->has_grid) {
    add("grid", std::to_string(d->grid.cols()) + " x " + std::to_string(d->grid.rows()) + " cells, step " +
                    fmt("%.6g", radToDeg(d->grid.step(0))) + " x " + fmt("%.6g", radToDeg(d->grid.step(1))) +
                    " deg, " + toString(d->mode) + " cells");
    add("blocked cells", std::to_string(d->blocked_cells) + " of " + std::to_string(d->grid.cellCount()) + " (" +
                             fmt("%.2f", 100.0 * static_cast<double>(d->blocked_cells) /
                                             static_cast<double>(d->grid.cellCount())) +
                             " %)");
  }
  {
    std::size_t n_obstacles = 0;
    for (const std::string& k : d->obstacle_kinds) n_obstacles += k != "keep_in";
    add("obstacles", std::to_string(n_obstacles) + (n_obstacles == d->obstacles.size() ? "" : " and a keep-in fence") +
                         ", clearance " + fmt("%.4g", d->clearance) + " m");
  }
  add("start", deg(d->start) + (d->start_cell ? ", cell " + std::to_string(d->start_cell) : std::string()));
  if (d->has_goal) add("goal", deg(d->goal) + (d->goal_cell ? ", cell " + std::to_string(d->goal_cell) : std::string()));
  if (d->path_found) {
    add("grid path", std::to_string(d->path_cells.size()) + " cells, " + std::to_string(d->path.size()) +
                         " waypoints, joint length " + fmt("%.2f", radToDeg(d->path_length)) + " deg");
    add("search", std::string(toString(r.path.algorithm)) + ", " + std::to_string(d->expanded) + " expansions, cost " + fmt("%.6g", d->path_cost) +
                      (r.scenario.cost == CostModel::kMotionTime ? " s" : " rad"));
  } else if (d->status == Status::kNoPath) {
    add("search", std::string(toString(r.path.algorithm)) + ", " + std::to_string(d->expanded) + " expansions, " + std::to_string(d->reachable_cells) +
                      " cells reachable from the start");
  }
  if (!d->smoothed.empty())
    add("smoothed path", std::to_string(d->smoothed.size()) + " points, joint length " +
                             fmt("%.2f", radToDeg(polylineLength(d->smoothed))) + " deg; " +
                             std::to_string(r.blend_stats.blended) + " of " + std::to_string(r.blend_stats.corners) +
                             " corners blended");
  if (d->timeline_is_trajectory && r.third_axis) {
    const ThirdAxisRun& ta = *r.third_axis;
    const JerkLimits& l = ta.jerk_limits;
    add("trajectory", fmt("%.3f", motionDuration(r)) + " s jerk-limited, " + std::to_string(r.samples.size()) +
                          " samples every " + fmt("%.4g", 1000.0 * r.scenario.sample_period_s) + " ms, limits v " +
                          fmt("%.0f", radToDeg(l.max_velocity[0])) + " / " + fmt("%.0f", radToDeg(l.max_velocity[1])) +
                          " deg/s, a " + fmt("%.0f", radToDeg(l.max_acceleration[0])) + " / " +
                          fmt("%.0f", radToDeg(l.max_acceleration[1])) + " deg/s^2, j " +
                          fmt("%.0f", radToDeg(l.max_jerk[0])) + " / " + fmt("%.0f", radToDeg(l.max_jerk[1])) +
                          " deg/s^3");
    const TimeBounds& tb = ta.result.bounds;
    add("lower bounds", "acceleration-limited layer " +
                            (std::isfinite(tb.accel_limited) ? fmt("%.3f", tb.accel_limited) + " s" : std::string("failed")) +
                            ", rest to rest J1 " + fmt("%.3f", tb.joint_rest_to_rest[0]) + " s, J2 " +
                            fmt("%.3f", tb.joint_rest_to_rest[1]) + " s" +
                            (ta.has_z ? ", Z " + fmt("%.3f", tb.z_rest_to_rest) + " s" : std::string()));
    if (ta.has_z) {
      const ZMotion& z = ta.result.motion.z;
      add("z profile", "peak " + fmt("%.1f", 1000.0 * z.peak) + " mm, rises " + fmt("%.3f", z.rise_start) + " - " +
                           fmt("%.3f", z.rise_start + z.rise.duration()) + " s, descends " +
                           fmt("%.3f", z.descend_start) + " - " + fmt("%.3f", z.descend_start + z.descend.duration()) +
                           " s, XY from " + fmt("%.3f", ta.result.motion.xy_start) + " s");
      std::string levels;
      for (std::size_t i = 0; i < ta.result.levels.size(); ++i) {
        const LevelResult& lv = ta.result.levels[i];
        levels += (i ? "; " : "") + fmt("%.1f", 1000.0 * lv.level) + " mm " +
                  (lv.status == Status::kOk ? fmt("%.3f", lv.duration) + " s" : std::string(toKey(lv.status))) +
                  (i == ta.result.chosen ? " (chosen)" : "");
      }
      add("levels tried", levels);
    }
  } else if (d->timeline_is_trajectory)
    add("trajectory", fmt("%.3f", r.trajectory.duration()) + " s, " + std::to_string(r.samples.size()) +
                          " samples every " + fmt("%.4g", 1000.0 * r.scenario.sample_period_s) + " ms, " +
                          (r.default_limits ? "default" : "scenario") + " limits (v " +
                          fmt("%.0f", radToDeg(r.limits.max_velocity[0])) + " / " +
                          fmt("%.0f", radToDeg(r.limits.max_velocity[1])) + " deg/s, a " +
                          fmt("%.0f", radToDeg(r.limits.max_acceleration[0])) + " / " +
                          fmt("%.0f", radToDeg(r.limits.max_acceleration[1])) + " deg/s^2)");
  add("animation timeline", d->timeline_is_trajectory
                                ? "timed trajectory, " + std::to_string(d->timeline.size()) + " samples, " +
                                      fmt("%.3f", d->duration) + " s"
                                : "uniform time per waypoint (no timed trajectory in the report), " +
                                      fmt("%.3f", d->duration) + " s");
  if (d->tightest.valid)
    add("closest approach (sampled)", fmt("%.1f", 1000.0 * d->tightest.distance) + " mm to " +
                                         obstacleLabel(*d, static_cast<std::size_t>(d->tightest.obstacle)) + " (" +
                                         (d->tightest.link == kUpperArm ? "upper arm" : "forearm") + ") at " +
                                         deg(d->tightest.q));
  if (d->has_report_clearance)
    add("min clearance (report)", fmt("%.2f", 1000.0 * d->report_min_clearance) + " mm to " +
                                      obstacleLabel(*d, static_cast<std::size_t>(d->report_clearance_obstacle)) + " (" +
                                      (d->report_clearance_link == kUpperArm ? "upper arm" : "forearm") + ") at t = " +
                                      fmt("%.3f", d->report_clearance_t) + " s, " + deg(d->report_clearance_q) +
                                      (r.clearance.exact ? "" : " (not exact: evaluation budget ran out)"));
  add("elbow flips", std::to_string(d->elbow_flips.size()));
  add("times", "C-space " + fmt("%.1f", r.times.cspace_us) + " us, search " + fmt("%.1f", r.times.search_us) +
                   " us, path " + fmt("%.1f", r.times.path_us) + " us, total " + fmt("%.1f", r.times.total_us) +
                   " us");
}

}  // namespace

static std::string outlineDescription(const PlotData& d, std::size_t k);

std::string obstacleLabel(const PlotData& d, std::size_t k) {
  if (isFence(d, k)) return "fence";
  return "K" + std::to_string(k + 1);
}

std::string obstacleDescription(const PlotData& d, std::size_t k) {
  if (k >= d.obstacles.size()) return "";
  const double h = d.obstacles[k].height;
  if (std::isfinite(h)) return outlineDescription(d, k) + ", height " + fmt("%.4g", 1000.0 * h) + " mm";
  return outlineDescription(d, k);
}

static std::string outlineDescription(const PlotData& d, std::size_t k) {
  const Shape& s = d.obstacles[k];
  const std::string kind = k < d.obstacle_kinds.size() ? d.obstacle_kinds[k] : toString(s.kind);
  auto g = [](double v) { return fmt("%.4g", v); };
  if (!s.isPolygon()) return "circle (" + g(s.circle.x) + ", " + g(s.circle.y) + ") r " + g(s.circle.radius);
  if (s.keepIn()) return "keep-in fence, " + std::to_string(s.size()) + " vertices";
  if (kind == "box" && s.size() == 4) {
    // Vertices 0 -> 1 run along the box's own x axis (its width), 1 -> 2 along its height.
    const Point2 c = 0.25 * (s.vertices[0] + s.vertices[1] + s.vertices[2] + s.vertices[3]);
    const Point2 e = s.vertices[1] - s.vertices[0];
    return "box " + g(e.norm()) + " x " + g((s.vertices[2] - s.vertices[1]).norm()) + " at (" + g(c.x()) + ", " +
           g(c.y()) + "), yaw " + fmt("%.4g", radToDeg(std::atan2(e.y(), e.x()))) + " deg";
  }
  return "polygon, " + std::to_string(s.size()) + " vertices";
}

PlotData plotDataFrom(const RunReport& r) {
  PlotData d;
  // Titles show the file name, not the directory it was read from.
  d.name = r.scenario.name;
  const std::size_t slash = d.name.find_last_of('/');
  if (slash != std::string::npos && slash + 1 < d.name.size()) d.name = d.name.substr(slash + 1);
  d.status = r.status;
  d.status_key = toKey(r.status);
  d.message = r.message;
  d.path_found = r.status == Status::kOk;
  d.robot = r.scenario.robot;
  d.clearance = r.scenario.clearance;
  d.mode = r.options.cell_mode;
  d.grid = r.grid;
  d.has_grid = r.grid.cellCount() > 0;
  d.obstacles = plannerShapes(r.scenario);
  for (std::size_t k = 0; k < d.obstacles.size(); ++k) d.obstacle_kinds.push_back(obstacleKind(r.scenario, k));
  d.blocked_cells = r.blocked_cells;
  d.blocked_runs = runsOfIds(r.grid, r.blocked_cell_ids);
  d.start = r.scenario.start;
  d.has_goal = static_cast<bool>(r.scenario.goal);
  d.goal = d.has_goal ? r.goal : d.start;
  d.start_cell = r.path.start_cell;
  d.goal_cell = r.path.goal_cell;
  for (std::size_t i = 0; i < r.path.waypoints.size(); ++i) d.path.push_back(r.path.waypoints[i]);
  for (std::size_t i = 0; i < r.path.cell_ids.size(); ++i) d.path_cells.push_back(r.path.cell_ids[i]);
  d.path_cost = r.path.cost;
  d.path_length = r.path.length;
  d.expanded = r.path.expanded;
  d.reachable_cells = r.path.reachable_cells;

  // Trajectory layer (filled by the runner when a path was found).
  for (std::size_t i = 0; i < r.smoothed_path.size(); ++i) d.smoothed.push_back(r.smoothed_path[i]);
  if (r.samples.size() >= 2) {
    for (std::size_t i = 0; i < r.samples.size(); ++i) d.timeline.push_back(TimedPose{r.samples[i].t, r.samples[i].q});
    d.timeline_is_trajectory = true;
    d.duration = d.timeline.back().t - d.timeline.front().t;
  }
  if (std::isfinite(r.clearance.min.value) && d.timeline_is_trajectory) {
    d.has_report_clearance = true;
    d.report_min_clearance = r.clearance.min.value;
    d.report_clearance_obstacle = static_cast<int>(r.clearance.min.obstacle);
    d.report_clearance_link = r.clearance.min.link == 0 ? kUpperArm : kForearm;
    d.report_clearance_t = r.clearance_time_s;
    d.report_clearance_q = r.clearance.min.q;
  }

  if (r.third_axis) d.link_underside_z = r.third_axis->axis.arm_bottom_z;
  if (r.third_axis && r.third_axis->has_z && r.status == Status::kOk) {
    const ThirdAxisRun& ta = *r.third_axis;
    const AxisMotion<>& m = ta.result.motion;
    SideView& sv = d.side;
    sv.present = true;
    sv.arm_bottom_z = ta.axis.arm_bottom_z;
    sv.z_min = ta.axis.z_min;
    sv.z_max = ta.axis.z_max;
    sv.tool_radius = ta.axis.tool_radius;
    sv.peak = m.z.peak;
    sv.xy_start = m.xy_start;
    sv.xy_end = m.xy_start + m.xy.duration();
    sv.duration = m.duration();
    double length = 0.0;
    Point2 last = forwardKinematics(d.robot, ta.samples.empty() ? d.start : ta.samples.front().joints.q).tip;
    for (const AxisState& x : ta.samples) {
      const Point2 tip = forwardKinematics(d.robot, x.joints.q).tip;
      length += (tip - last).norm();
      last = tip;
      sv.z.emplace_back(x.joints.t, x.z.x);
      sv.path_m.push_back(length);
    }
    for (const HeightInterval& h : ta.result.intervals)
      sv.bands.push_back(HeightBand{m.xy_start + h.t_begin, m.xy_start + h.t_end, h.height, h.obstacle});
  }

  attribute(&d);
  if (d.timeline.empty()) buildTimeline(&d);
  findApproaches(&d);
  if (d.timeline_is_trajectory) {
    // The report's flips are exact (on the blended path); the sampled ones are for the others.
    for (const ElbowFlip& f : r.elbow_flips) d.elbow_flips.push_back(TimedPose{f.t, f.q});
  } else {
    findElbowFlips(&d);
  }
  fillNumbers(&d, r);
  return d;
}

double SideView::pathAt(double t) const {
  if (z.empty()) return 0.0;
  if (t <= z.front().first) return path_m.front();
  if (t >= z.back().first) return path_m.back();
  const auto it = std::upper_bound(z.begin(), z.end(), t, [](double v, const std::pair<double, double>& p) { return v < p.first; });
  const std::size_t i = static_cast<std::size_t>(it - z.begin());
  const double t0 = z[i - 1].first, t1 = z[i].first;
  const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return path_m[i - 1] + f * (path_m[i] - path_m[i - 1]);
}

JointVector poseAt(const PlotData& d, double t) {
  const auto& tl = d.timeline;
  if (tl.empty()) return d.start;
  if (t <= tl.front().t) return tl.front().q;
  if (t >= tl.back().t) return tl.back().q;
  const auto it = std::upper_bound(tl.begin(), tl.end(), t, [](double v, const TimedPose& p) { return v < p.t; });
  const TimedPose& b = *it;
  const TimedPose& a = *(it - 1);
  const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  return a.q + u * (b.q - a.q);
}

std::vector<TimedPose> denseTimeline(const PlotData& d, double max_step_rad, std::size_t max_points) {
  std::vector<TimedPose> out;
  const auto& tl = d.timeline;
  if (tl.empty()) return out;
  double total = 0.0;
  for (std::size_t i = 1; i < tl.size(); ++i) total += (tl[i].q - tl[i - 1].q).cwiseAbs().maxCoeff();
  // Coarsen the step when the cap would be exceeded, but never skip a timeline point.
  double step = max_step_rad;
  if (max_points > tl.size() && total / step > static_cast<double>(max_points - tl.size()))
    step = total / static_cast<double>(max_points - tl.size());
  out.push_back(tl.front());
  for (std::size_t i = 1; i < tl.size(); ++i) {
    const TimedPose& a = tl[i - 1];
    const TimedPose& b = tl[i];
    const double span = (b.q - a.q).cwiseAbs().maxCoeff();
    const int n = std::max(1, static_cast<int>(std::ceil(span / step)));
    for (int k = 1; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      out.push_back(TimedPose{a.t + u * (b.t - a.t), a.q + u * (b.q - a.q)});
    }
  }
  return out;
}

}  // namespace plot
}  // namespace scara_planner
