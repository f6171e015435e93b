// search_steps: the searches alone on the reference case at every benchmark step, obstacles
// unchanged between plans (so the jump point search reuses its bordered copies of the
// C-space): conservative cells with the default search (jump points) and plain A*, and centre
// cells (the paper's method) with the default search (jump points, their path's moves then
// checked) and A* checking every move. Prints expansions, cells scanned, the search that ran,
// the mean time of one Planner::plan and the cost. Usage: search_steps [PLANS_PER_STEP (default 50)]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "scara_planner/planner.hpp"
#include "scenario.hpp"

int main(int argc, char** argv) {
  namespace sp = scara_planner;
  const int plans = argc > 1 ? std::atoi(argv[1]) : 50;
  if (plans < 1) {
    std::fprintf(stderr, "usage: search_steps [PLANS_PER_STEP >= 1]\n");
    return 2;
  }
  const sp::Scenario s = sp::referenceScenario();
  std::printf("%-6s %-13s %-10s %-10s %10s %10s %12s %12s\n", "step", "cells", "search", "ran", "expanded", "scanned",
              "ms per plan", "cost deg");
  for (double step : {6.0, 2.0, 1.0, 0.5, 0.25, 0.1}) {
    for (int k = 0; k < 4; ++k) {
      const sp::CellMode mode = k < 2 ? sp::CellMode::kConservative : sp::CellMode::kCenter;
      const sp::SearchAlgorithm alg = k % 2 == 0 ? sp::SearchAlgorithm::kJumpPoint : sp::SearchAlgorithm::kAStar;
      sp::PlannerConfig cfg;
      cfg.robot = s.robot;
      cfg.step = {sp::degToRad(step), sp::degToRad(step)};
      cfg.cspace.mode = mode;
      cfg.search.algorithm = alg;
      sp::Planner<> p;
      if (p.configure(cfg) != sp::Status::kOk || p.setObstacles(s.obstacles.data(), s.obstacles.size()) != sp::Status::kOk)
        return 1;
      const double h = step / 2;  // first and last cell centres, as in scara_bench
      const sp::JointVector a(sp::degToRad(-120 + h), sp::degToRad(-120 + h));
      const sp::JointVector b(sp::degToRad(120 - h), sp::degToRad(120 - h));
      sp::PathResult<> r;
      if (p.plan(a, b, &r) != sp::Status::kOk) return 1;  // warm-up
      // A* at 0.1 deg: about 1 s a plan (2 s with centre cells' move checks).
      const int n = alg == sp::SearchAlgorithm::kAStar && step < 0.5 ? 3 : plans;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < n; ++i)
        if (p.plan(a, b, &r) != sp::Status::kOk) return 1;
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / n;
      std::printf("%-6g %-13s %-10s %-10s %10zu %10zu %12.4f %12.6f\n", step, sp::toString(mode), sp::toString(alg),
                  sp::toString(r.algorithm), r.expanded, r.scanned, ms, sp::radToDeg(r.cost));
    }
  }
  return 0;
}
