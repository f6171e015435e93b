// The workcell benchmark: a realistic SCARA cell (a conveyor, a feeder, two trays, a column
// and a camera post, all boxes, inside a fence; links with radii) at 6, 1 and 0.1 deg.
//   - exact polygon C-space (every column, conservative) against the per-cell test (each
//     cell centre's configuration checked against every shape: the straightforward method);
//   - end to end (configure + setObstacles + plan, warm, deferred columns as by default);
//   - the same boxes covered by circles (the only way to model them without polygons): the
//     free cells that cover loses, and its C-space time;
//   - OMPL RRTConnect with an exact polygon validity checker (motions sampled every 0.1 deg):
//     time to a first path against the end to end above.
// Usage: bench_workcell [--quick] [--json FILE]. Prints a Markdown table; bench/README.md.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "scara_planner/scara_planner.hpp"

namespace {

namespace sp = scara_planner;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

struct Workcell {
  sp::Robot robot;
  std::vector<sp::Shape> shapes;  ///< boxes first, the fence last
  std::size_t boxes = 0;
  sp::JointVector start, goal;
};

struct BoxSpec {
  double cx, cy, w, h, yaw_deg;
};

const BoxSpec kBoxes[] = {
    {0.00, 0.53, 0.90, 0.12, 0.0},     // conveyor along the top of the cell
    {0.46, 0.02, 0.10, 0.22, 0.0},     // part feeder on the right
    {-0.36, -0.30, 0.16, 0.12, 20.0},  // tray 1
    {0.18, -0.45, 0.14, 0.10, -10.0},  // tray 2
    {-0.45, 0.22, 0.07, 0.07, 45.0},   // column
    {0.33, 0.36, 0.05, 0.05, 0.0},     // camera post
};

Workcell makeWorkcell() {
  Workcell c;
  c.robot.link_radius = {0.02, 0.015};
  for (const BoxSpec& b : kBoxes)
    c.shapes.push_back(sp::Shape::makeBox(b.cx, b.cy, b.w, b.h, sp::degToRad(b.yaw_deg)));
  c.boxes = c.shapes.size();
  const sp::Point2 fence[4] = {{-0.56, -0.58}, {0.58, -0.58}, {0.58, 0.62}, {-0.56, 0.62}};
  c.shapes.push_back(sp::Shape::makeKeepIn(fence, 4));
  // From above tray 1 to above the feeder's pick point, the long way round.
  c.start = sp::JointVector(sp::degToRad(-150.0 + 30.0), sp::degToRad(-30.0));
  c.goal = sp::JointVector(sp::degToRad(20.0), sp::degToRad(40.0));
  return c;
}

/// Circles covering box b: n circles along its longer side, each the circumcircle of an
/// equal piece (so the box lies inside their union).
std::vector<sp::CircleObstacle> coverBox(const BoxSpec& b) {
  const double long_side = std::max(b.w, b.h), short_side = std::min(b.w, b.h);
  const int n = static_cast<int>(std::ceil(long_side / short_side));
  const double piece = long_side / n, r = 0.5 * std::hypot(piece, short_side);
  const double yaw = sp::degToRad(b.yaw_deg) + (b.w >= b.h ? 0.0 : 0.5 * sp::kPi);
  std::vector<sp::CircleObstacle> out;
  for (int i = 0; i < n; ++i) {
    const double along = -0.5 * long_side + (i + 0.5) * piece;
    out.push_back({b.cx + along * std::cos(yaw), b.cy + along * std::sin(yaw), r});
  }
  return out;
}

template <typename F>
double medianMs(int reps, F&& f) {
  std::vector<double> t;
  f();  // warm
  for (int i = 0; i < reps; ++i) {
    const auto t0 = Clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

sp::PlannerConfig configFor(const Workcell& c, double step_deg) {
  sp::PlannerConfig cfg;
  cfg.robot = c.robot;
  cfg.step = {sp::degToRad(step_deg), sp::degToRad(step_deg)};
  return cfg;
}

sp::GridGeometry gridFor(const sp::Robot& robot, double step_deg) {
  sp::GridSpec spec = sp::GridSpec::fromRobot(robot, 0.0);
  spec.step = {sp::degToRad(step_deg), sp::degToRad(step_deg)};
  sp::GridGeometry g;
  if (sp::GridGeometry::make(spec, &g) != sp::Status::kOk) std::abort();
  return g;
}

/// RRTConnect's median time to a first path (ms), or -1 when a solve failed.
double rrtConnectMs(const Workcell& c, int reps) {
  std::vector<double> t;
  for (int i = 0; i < reps + 1; ++i) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    for (int k = 0; k < 2; ++k) {
      bounds.setLow(k, c.robot.limits[k].lower);
      bounds.setHigh(k, c.robot.limits[k].upper);
    }
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    const sp::Robot robot = c.robot;
    const std::vector<sp::Shape>* shapes = &c.shapes;
    ss.setStateValidityChecker([robot, shapes](const ob::State* st) {
      const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
      const sp::ArmPose pose = sp::forwardKinematics(robot, sp::JointVector(v->values[0], v->values[1]));
      for (const sp::Shape& s : *shapes)
        if (sp::configurationMargin(robot, pose, s, 0.0) < 0.0) return false;
      return true;
    });
    ss.getSpaceInformation()->setStateValidityCheckingResolution(sp::degToRad(0.1) / space->getMaximumExtent());
    ob::ScopedState<> start(space), goal(space);
    start[0] = c.start.x();
    start[1] = c.start.y();
    goal[0] = c.goal.x();
    goal[1] = c.goal.y();
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
    ss.setup();
    const auto t0 = Clock::now();
    if (ss.solve(10.0) != ob::PlannerStatus::EXACT_SOLUTION) return -1.0;
    if (i > 0) t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string json_path;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc) json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_workcell [--quick] [--json FILE]\n");
      return 2;
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(7);  // once, before any sampling: RRTConnect's runs are repeatable
  const Workcell cell = makeWorkcell();
  std::vector<sp::CircleObstacle> cover;
  for (const BoxSpec& b : kBoxes)
    for (const sp::CircleObstacle& c : coverBox(b)) cover.push_back(c);
  std::vector<sp::Shape> covered;
  for (const sp::CircleObstacle& c : cover) covered.push_back(sp::Shape::makeCircle(c));
  covered.push_back(cell.shapes.back());  // the fence stays a polygon

  std::printf("| step | cells | exact C-space ms | per-cell test ms | ratio | end to end ms | free cells exact | "
              "free cells circle cover (lost) | cover C-space ms | RRTConnect ms | first path ratio |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::string json = "[";
  for (double step : {6.0, 1.0, 0.1}) {
    const sp::GridGeometry grid = gridFor(cell.robot, step);
    const int reps = quick ? 2 : (step >= 1.0 ? 101 : 11);
    sp::ObstacleMap<> map;
    sp::CSpaceOptions opt;
    if (map.configure(cell.robot, grid, opt) != sp::Status::kOk) return 1;
    const double exact_ms = medianMs(reps, [&] {
      if (map.assign(cell.shapes.data(), cell.shapes.size()) != sp::Status::kOk) std::abort();
    });
    const std::size_t free_exact = grid.cellCount() - map.blockedCount();
    // Per-cell test: each centre against every shape (the cells of centre mode).
    std::vector<std::uint8_t> blocked(grid.cellCount());
    const double per_cell_ms = medianMs(quick ? 1 : (step >= 1.0 ? 11 : 3), [&] {
      for (int col = 0; col < grid.cols(); ++col)
        for (int row = 0; row < grid.rows(); ++row) {
          const sp::ArmPose pose = sp::forwardKinematics(cell.robot, grid.centre(sp::Cell{col, row}));
          bool hit = false;
          for (const sp::Shape& s : cell.shapes)
            if (sp::configurationMargin(cell.robot, pose, s, 0.0) < 0.0) { hit = true; break; }
          blocked[grid.index(sp::Cell{col, row})] = hit;
        }
    });
    sp::ObstacleMap<> cover_map;
    if (cover_map.configure(cell.robot, grid, opt) != sp::Status::kOk) return 1;
    const double cover_ms = medianMs(reps, [&] {
      if (cover_map.assign(covered.data(), covered.size()) != sp::Status::kOk) std::abort();
    });
    const std::size_t free_cover = grid.cellCount() - cover_map.blockedCount();
    sp::Planner<> planner;
    sp::PathResult<> path;
    const sp::PlannerConfig cfg = configFor(cell, step);
    sp::Status st = sp::Status::kOk;
    const double e2e_ms = medianMs(reps, [&] {
      if (planner.configure(cfg) != sp::Status::kOk) std::abort();
      if (planner.setObstacles(cell.shapes.data(), cell.shapes.size()) != sp::Status::kOk) std::abort();
      st = planner.plan(cell.start, cell.goal, &path);
    });
    if (st != sp::Status::kOk) {
      std::fprintf(stderr, "bench_workcell: plan at %g deg: %s\n", step, sp::toString(st));
      return 1;
    }
    const double rrt_ms = rrtConnectMs(cell, quick ? 2 : 11);
    std::printf("| %g | %zu | %.4f | %.3f | %.0fx | %.4f | %zu | %zu (%zu) | %.4f | %.3f | %.1fx |\n", step,
                grid.cellCount(), exact_ms, per_cell_ms, per_cell_ms / exact_ms, e2e_ms, free_exact, free_cover,
                free_exact - free_cover, cover_ms, rrt_ms, rrt_ms / e2e_ms);
    char row[512];
    std::snprintf(row, sizeof row,
                  "%s{\"step_deg\": %g, \"cells\": %zu, \"exact_cspace_ms\": %.6f, \"per_cell_ms\": %.6f, "
                  "\"end_to_end_ms\": %.6f, \"free_exact\": %zu, \"free_circle_cover\": %zu, \"cover_cspace_ms\": %.6f, "
                  "\"rrtconnect_ms\": %.6f, \"path_cost_deg\": %.6f}",
                  json.size() > 1 ? ", " : "", step, grid.cellCount(), exact_ms, per_cell_ms, e2e_ms, free_exact,
                  free_cover, cover_ms, rrt_ms, sp::radToDeg(path.cost));
    json += row;
  }
  json += "]\n";
  if (!json_path.empty()) std::ofstream(json_path) << json;
  return 0;
}
