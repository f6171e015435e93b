// The third axis against the controller's way of doing it. For each cell: planThirdAxis (route,
// Z profile and jerk-limited timing together) against Jump with no arch (rest-to-rest lift,
// joint-interpolated move, descent) and Jump with a fixed arch (the move starts once the lift
// has covered 80 % of its height and the descent starts as early before the move ends), all
// under the same limits. Jump's straight move is checked for the links (the map) and for the
// tool at the gate height; a Jump that collides is reported as such at every gate height tried.
// Also the reference case's jerk-limited duration against its lower bounds at 6, 2, 1 and
// 0.5 deg. Wall-clock time of planThirdAxis is the best of `--reps` runs (default 20).
//   bench_third_axis [--reps N]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <optional>
#include <vector>

#include "scara_planner/scara_planner.hpp"
#include "scara_planner/third_axis.hpp"

using namespace scara_planner;

namespace {

struct Cell3 {
  std::string name;
  double step_deg = 2.0;
  ThirdAxis axis;
  std::vector<Shape> shapes;
  Point2 start_xy, goal_xy;
  double start_z = 0.0, goal_z = 0.0;
  double gate = 0.025;  ///< Jump's lift height above the higher end
  std::optional<Point2> via{};  ///< a via point for two Jumps around an obstacle
};

JointVector ik(const Robot& r, const Point2& p) {
  const IkResult s = inverseKinematics(r, p);
  for (int i = 0; i < s.count; ++i)
    if (s.solutions[i].elbow == Elbow::kRight && s.solutions[i].within_limits) return s.solutions[i].q;
  std::fprintf(stderr, "no IK solution for (%g, %g)\n", p.x(), p.y());
  std::exit(2);
}

/// Jump: rest-to-rest lift to `gate` above the higher end, straight joint move, descent; with
/// `arch`, the move overlaps the last 20 % of the lift's height and the first 20 % of the
/// descent's. Returns the time; *collides: the straight move hits the links' obstacles or the
/// tool meets an obstacle taller than the gate (or, with the arch, the tool is lower than an
/// obstacle it is over at some sampled instant).
template <typename PlannerT>
double jumpTime(const PlannerT& planner, const Cell3& c, const JointVector& a, const JointVector& b, double gate,
                bool arch, bool* collides) {
  const JerkLimits lim;
  const AxisLimits zl = defaultZLimits();
  const double top = std::max(c.start_z, c.goal_z) + gate;
  SCurve up, down, move;
  (void)SCurve::make(top - c.start_z, zl, &up);
  (void)SCurve::make(top - c.goal_z, zl, &down);
  const JointVector d = b - a;
  (void)SCurve::make(1.0, straightMoveLimits(d, lim), &move);
  const double o_up = arch ? up.duration() - up.timeAt(0.8 * (top - c.start_z)) : 0.0;
  const double o_down = arch ? down.timeAt(0.2 * (top - c.goal_z)) : 0.0;
  const double t_move = up.duration() - o_up;
  const double t_down = t_move + move.duration() - o_down;
  const double total = t_down + down.duration();
  const auto& map = planner.obstacleMap();
  const ToolModel<> tool(map.robot(), &planner.grid(), c.shapes.data(), c.shapes.size(), c.axis.tool_radius,
                         map.options().clearance, top);
  *collides = !map.motionFree(a, b) || !tool.motionFree(a, b);
  // The arch: the tool below an obstacle it is over at some instant (1 ms samples).
  for (double t = 0.0; t <= total && !*collides; t += 1e-3) {
    const double z = c.start_z + up.evaluate(t).x - down.evaluate(t - t_down).x;
    const JointVector q = a + move.evaluate(t - t_move).x * d;
    const Point2 tip = forwardKinematics(map.robot(), q).tip;
    for (const Shape& s : c.shapes)
      if (s.height > z && toolMargin(s, tip, c.axis.tool_radius, 0.0) < 0.0) *collides = true;
  }
  return total;
}

/// Two Jumps through a via point (what a controller user programs around a column): lift to
/// `top`, move to via, stop, move to the goal, descend; *collides as for jumpTime.
template <typename PlannerT>
double jumpViaTime(const PlannerT& planner, const Cell3& c, const JointVector& a, const JointVector& v,
                   const JointVector& b, double top, bool* collides) {
  const JerkLimits lim;
  const AxisLimits zl = defaultZLimits();
  SCurve up, down;
  (void)SCurve::make(top - c.start_z, zl, &up);
  (void)SCurve::make(top - c.goal_z, zl, &down);
  double t = up.duration() + down.duration();
  const auto& map = planner.obstacleMap();
  const ToolModel<> tool(map.robot(), &planner.grid(), c.shapes.data(), c.shapes.size(), c.axis.tool_radius,
                         map.options().clearance, top);
  *collides = false;
  for (const auto& seg : {std::make_pair(a, v), std::make_pair(v, b)}) {
    SCurve move;
    (void)SCurve::make(1.0, straightMoveLimits(seg.second - seg.first, lim), &move);
    t += move.duration();
    *collides = *collides || !map.motionFree(seg.first, seg.second) || !tool.motionFree(seg.first, seg.second);
  }
  return t;
}

void runCell(const Cell3& c, int reps) {
  PlannerConfig cfg;
  cfg.step = {degToRad(c.step_deg), degToRad(c.step_deg)};
  cfg.cspace.link_underside_z = c.axis.arm_bottom_z;
  Planner<> planner;
  if (planner.configure(cfg) != Status::kOk || planner.setObstacles(c.shapes.data(), c.shapes.size()) != Status::kOk) {
    std::printf("| %s | configure failed |\n", c.name.c_str());
    return;
  }
  const JointVector a = ik(cfg.robot, c.start_xy), b = ik(cfg.robot, c.goal_xy);
  ThirdAxisResult r;
  double best_us = 1e300;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    (void)planThirdAxis(planner, c.shapes.data(), c.shapes.size(), c.axis, a, c.start_z, b, c.goal_z, JerkLimits{},
                        defaultZLimits(), ThirdAxisOptions{}, &r);
    best_us = std::min(best_us, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  bool hit_rr = false, hit_arch = false;
  const double rr = jumpTime(planner, c, a, b, c.gate, false, &hit_rr);
  const double arch = jumpTime(planner, c, a, b, c.gate, true, &hit_arch);
  // Jump at every gate height the stroke allows (5 mm steps): does any clear the cell?
  int clear_gates = 0, gates = 0;
  double best_clear = 1e300;
  for (double g = 0.005; std::max(c.start_z, c.goal_z) + g <= c.axis.z_max + 1e-12; g += 0.005) {
    bool hit = false;
    const double t = jumpTime(planner, c, a, b, g, false, &hit);
    ++gates;
    if (!hit) {
      ++clear_gates;
      best_clear = std::min(best_clear, t);
    }
  }
  if (r.status != Status::kOk) {
    std::printf("| %s | %s | | | | |\n", c.name.c_str(), toString(r.status));
    return;
  }
  std::string via_note;
  if (c.via) {
    bool hit = false;
    const double top = std::max(c.start_z, c.goal_z) + c.gate;
    const double tv = jumpViaTime(planner, c, a, ik(cfg.robot, *c.via), b, top, &hit);
    char buf[160];
    std::snprintf(buf, sizeof buf, "; two Jumps via (%.2f, %.2f) at %.0f mm: %.4f s%s, planned %.1f %% faster", c.via->x(),
                  c.via->y(), top * 1e3, tv, hit ? " (collides)" : "", 100.0 * (1.0 - r.motion.duration() / tv));
    via_note = buf;
  }
  const double T = r.motion.duration();
  for (const LevelResult& l : r.levels)
    std::fprintf(stderr, "  %s: level %.3f m %s %.4f s\n", c.name.c_str(), l.level, toString(l.status), l.duration);
  char gain[32] = "(Jump collides)";
  if (!hit_rr) std::snprintf(gain, sizeof gain, "%.1f %%", 100.0 * (1.0 - T / rr));
  std::printf("| %s | %.4f | %.3f | %.4f%s | %.4f%s | %s | %d of %d%s | %.0f |\n", c.name.c_str(), T,
              r.motion.z.peak * 1e3, rr, hit_rr ? " (collides)" : "", arch, hit_arch ? " (collides)" : "", gain,
              clear_gates, gates,
              (clear_gates ? (" (best " + std::to_string(best_clear).substr(0, 6) + " s)") : std::string()).c_str(), best_us);
  if (!via_note.empty()) std::printf("\n%s%s\n\n", c.name.c_str(), via_note.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 20;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: bench_third_axis [--reps N]\n");
      return 2;
    }
  }
  ThirdAxis axis;  // MR-401-600 class: links' underside 0.25 m, stroke [0, 0.2] m
  axis.arm_bottom_z = 0.25;
  axis.z_min = 0.0;
  axis.z_max = 0.2;
  axis.tool_radius = 0.0;

  // The datasheet cycle: 25 mm up, 305 mm across, 25 mm down; a 25 mm block on the way, 20 mm
  // short of either end, is what the lift clears.
  Cell3 cycle{"standard cycle (one way)", 2.0, axis, {}, Point2(0.40, -0.1525), Point2(0.40, 0.1525), 0.0, 0.0, 0.025};
  Shape block = Shape::makeBox(0.40, 0.0, 0.06, 0.265, 0.0);
  block.height = 0.025;
  cycle.shapes.push_back(block);

  // A tall column on the straight joint line, low trays beside it: Jump collides at any gate.
  Cell3 column{"column and trays", 2.0, axis, {}, Point2(0.45, -0.25), Point2(0.45, 0.25), 0.01, 0.01, 0.025};
  column.axis.tool_radius = 0.01;
  Shape pillar = Shape::makeCircle(0.47, 0.0, 0.04);  // full height
  Shape tray1 = Shape::makeBox(0.32, 0.0, 0.20, 0.30, 0.0);  // inner side, x 0.22 .. 0.42
  tray1.height = 0.04;
  Shape tray2 = Shape::makeBox(0.565, 0.0, 0.09, 0.30, 0.0);  // outer side, x 0.52 .. 0.61
  tray2.height = 0.03;
  column.shapes = {pillar, tray1, tray2};
  column.via = Point2(0.36, 0.0);  // over the inner tray, clear of the column
  column.gate = 0.035;             // 45 mm: above the 40 mm tray

  std::printf("| cell | planned s | peak z mm | Jump rest-to-rest s | Jump with arch s | faster than rest-to-rest | Jump gates clear | plan us |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  runCell(cycle, reps);
  runCell(column, reps);

  // The reference case (planar): jerk-limited duration against its bounds, on the reference
  // grid (6 deg) and finer ones.
  std::printf("\n");
  for (double step : {6.0, 2.0, 1.0, 0.5}) {
    PlannerConfig cfg;
    cfg.step = {degToRad(step), degToRad(step)};
    cfg.cspace.link_underside_z = axis.arm_bottom_z;
    Planner<> planner;
    std::vector<Shape> ref{Shape::makeCircle(0.35, 0.40, 0.08), Shape::makeCircle(0.20, -0.42, 0.06)};
    if (planner.configure(cfg) != Status::kOk || planner.setObstacles(ref.data(), ref.size()) != Status::kOk) return 1;
    ThirdAxisResult r;
    const JointVector s(degToRad(-117.0), degToRad(-117.0)), g(degToRad(117.0), degToRad(117.0));
    if (planThirdAxis(planner, ref.data(), ref.size(), axis, s, 0.0, g, 0.0, JerkLimits{}, defaultZLimits(),
                      ThirdAxisOptions{}, &r) != Status::kOk)
      return 1;
    std::printf("reference case at %g deg, jerk-limited: %.4f s; accel-limited layer on the same polyline %.4f s; "
                "rest-to-rest J1 %.4f s, J2 %.4f s; ratio to the largest bound %.4f; corners %zu, stops %zu\n",
                step, r.motion.duration(), r.bounds.accel_limited, r.bounds.joint_rest_to_rest[0],
                r.bounds.joint_rest_to_rest[1], r.motion.duration() / r.bounds.largest(), r.via_stats.corners,
                r.via_stats.stops);
  }
  return 0;
}
