// plan_phases: the benchmark's end-to-end loop (configure + setObstacles + plan on one reused
// Planner, conservative cells, the default search) for one problem, timing configure,
// setObstacles and plan separately. Prints the minimum and the median of each over the
// repetitions; the minimum is the steadier figure on a shared machine.
//
//   plan_phases [--eager] [SCENARIO.yaml | reference] STEP_DEG [REPETITIONS (default 300)]
//
// --eager turns PlannerConfig::deferred_cspace off: setObstacles rasterises every column.
//
// "reference" is the reference case with the first and last cell centres as start and goal,
// as in scara_bench; a scenario file keeps its own start and goal.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scara_planner/planner.hpp"
#include "scenario.hpp"

namespace {
namespace sp = scara_planner;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double least(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
}  // namespace

int main(int argc, char** argv) {
  const bool eager = argc > 1 && std::string(argv[1]) == "--eager";
  if (eager) {
    --argc;
    ++argv;
  }
  if (argc < 3) {
    std::fprintf(stderr, "usage: plan_phases [--eager] SCENARIO.yaml|reference STEP_DEG [REPETITIONS]\n");
    return 2;
  }
  const std::string which = argv[1];
  const double step = std::atof(argv[2]);
  const int reps = argc > 3 ? std::atoi(argv[3]) : 300;
  if (!(step > 0.0) || reps < 1) {
    std::fprintf(stderr, "plan_phases: STEP_DEG must be > 0 and REPETITIONS >= 1\n");
    return 2;
  }
  sp::Scenario s;
  if (which == "reference") {
    s = sp::referenceScenario();
    const double h = step / 2;
    s.start = sp::JointVector(sp::degToRad(-120 + h), sp::degToRad(-120 + h));
    s.goal = sp::JointVector(sp::degToRad(120 - h), sp::degToRad(120 - h));
  } else {
    std::string error;
    if (!sp::readScenarioFile(which, &s, &error)) {
      std::fprintf(stderr, "plan_phases: %s\n", error.c_str());
      return 2;
    }
    if (!s.goal) {
      std::fprintf(stderr, "plan_phases: the scenario needs a joint-space goal\n");
      return 2;
    }
  }
  sp::PlannerConfig cfg;
  cfg.robot = s.robot;
  cfg.step = {sp::degToRad(step), sp::degToRad(step)};
  cfg.cspace.clearance = s.clearance;
  cfg.deferred_cspace = !eager;
  sp::Planner<> planner;
  sp::PathResult<> r;
  std::vector<double> t_cfg, t_obs, t_plan, t_all;
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  for (int i = 0; i <= reps; ++i) {  // the first one is a warm-up
    const auto t0 = Clock::now();
    const sp::Status a = planner.configure(cfg);
    const auto t1 = Clock::now();
    const sp::Status b = planner.setObstacles(s.obstacles.data(), s.obstacles.size());
    const auto t2 = Clock::now();
    const sp::Status c = planner.plan(s.start, *s.goal, &r);
    const auto t3 = Clock::now();
    if (a != sp::Status::kOk || b != sp::Status::kOk || c != sp::Status::kOk) {
      std::fprintf(stderr, "plan_phases: failed (%s, %s, %s)\n", sp::toKey(a), sp::toKey(b), sp::toKey(c));
      return 1;
    }
    if (i == 0) continue;
    t_cfg.push_back(ms(t0, t1));
    t_obs.push_back(ms(t1, t2));
    t_plan.push_back(ms(t2, t3));
    t_all.push_back(ms(t0, t3));
  }
  std::printf("%s @ %g deg: %d cells (%d x %d), %zu expanded (%s, %zu searches), %zu scanned, cost %.6f rad\n", which.c_str(), step,
              static_cast<int>(planner.grid().cellCount()), planner.grid().cols(), planner.grid().rows(), r.expanded,
              sp::toString(r.algorithm), r.searches, r.scanned, r.cost);
  // Work of the last repetition: columns x circles rasterised by its setObstacles and plan,
  // columns it left pending, row-major blocks its search filled (each repetition reconfigures,
  // so every one starts from none).
  std::printf("columns rasterised %zu (%zu of %d left pending), row-major 64 x 64 blocks filled %zu of %zu\n",
              planner.obstacleMap().columnsRasterized(), planner.obstacleMap().pendingColumns(),
              planner.grid().cols(), planner.workspace().rowBlocksFilled(),
              static_cast<std::size_t>((planner.grid().cols() + 63) / 64) * ((planner.grid().rows() + 63) / 64));
  std::printf("%-14s %10s %10s\n", "phase", "min ms", "median ms");
  const char* names[] = {"configure", "setObstacles", "plan", "end to end"};
  const std::vector<double>* v[] = {&t_cfg, &t_obs, &t_plan, &t_all};
  for (int k = 0; k < 4; ++k) std::printf("%-14s %10.4f %10.4f\n", names[k], least(*v[k]), median(*v[k]));
  return 0;
}
