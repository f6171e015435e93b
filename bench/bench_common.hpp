// Shared pieces of the benchmark: the problem list, repeated timing with a warm-up, and result
// rows (JSON objects with the fields bench/README.md documents). Each peer runs in its own
// child process so that its peak RSS is its own; children print their rows as JSON on stdout.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scara_planner/planner.hpp"
#include "scenario.hpp"

namespace scara_bench {

using scara_planner::Cell;
using scara_planner::CellIndex;
using scara_planner::CircleObstacle;
using scara_planner::GridGeometry;
using scara_planner::JointVector;
using scara_planner::Robot;
using scara_planner::Scenario;
using Json = nlohmann::json;

/// One planning problem at one grid step. Every peer gets the same robot, obstacles, start and
/// goal; the grid peers also get the same start and goal cells (`start_cell`, `goal_cell`).
struct Problem {
  std::string name;         ///< e.g. "reference_mr401"
  double step_deg = 0.0;
  Scenario scenario;        ///< step set to step_deg; start/goal in radians
  bool run_ompl = true;     ///< OMPL ignores the grid: run it once per distinct start/goal
  std::string start_rule;   ///< how start/goal were chosen, for the README and the JSON
};

/// Every problem of the benchmark, in table order.
std::vector<Problem> allProblems();

/// The planner configuration every scara row uses: the problem's robot, step and clearance,
/// the given cell mode, corner cutting, joint-distance costs, the default search.
inline scara_planner::PlannerConfig configOf(const Scenario& s, scara_planner::CellMode mode) {
  scara_planner::PlannerConfig cfg;
  cfg.robot = s.robot;
  cfg.step = s.step;
  cfg.cspace.mode = mode;
  cfg.cspace.clearance = s.clearance;
  cfg.search.corner_cutting = true;
  cfg.cost = scara_planner::CostModel::kJointDistance;
  return cfg;
}

/// Ends a child with status 3 and a message naming the problem.
[[noreturn]] inline void die(const Problem& pr, const std::string& what) {
  std::fprintf(stderr, "scara_bench: %s @ %g deg: %s\n", pr.name.c_str(), pr.step_deg, what.c_str());
  std::exit(3);
}

/// Wall-clock milliseconds between two steady_clock points.
using Clock = std::chrono::steady_clock;
inline double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

struct Stats {
  double median = std::numeric_limits<double>::quiet_NaN();
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;
};

inline Stats statsOf(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.n = v.size();
  s.min = v.front();
  s.max = v.back();
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  return s;
}

/// How many timed repetitions to run: at least min_reps, at most max_reps, and stop early once
/// budget_ms of timed work is spent. One untimed warm-up call always comes first.
struct RepeatPolicy {
  int min_reps = 5;
  int max_reps = 2001;
  double budget_ms = 1500.0;
};

/// Calls body() once to warm up, then repeatedly; body() returns the milliseconds it measured
/// (so that it can exclude its own set-up). Returns the timed samples.
template <typename Body>
std::vector<double> repeat(const RepeatPolicy& p, Body&& body) {
  body();
  std::vector<double> samples;
  double spent = 0.0;
  for (int i = 0; i < p.max_reps; ++i) {
    const double ms = body();
    samples.push_back(ms);
    spent += ms;
    if (i + 1 >= p.min_reps && spent >= p.budget_ms) break;
  }
  return samples;
}

/// A result row with every documented key present (null when not applicable).
inline Json makeRow(const Problem& pr, const std::string& peer, const std::string& phase) {
  Json r;
  r["problem"] = pr.name;
  r["step_deg"] = pr.step_deg;
  r["peer"] = peer;
  r["phase"] = phase;
  r["median_ms"] = nullptr;
  r["min_ms"] = nullptr;
  r["max_ms"] = nullptr;
  r["reps"] = 0;
  r["expanded"] = nullptr;
  r["ns_per_expansion"] = nullptr;
  r["cost_deg"] = nullptr;
  r["length_deg"] = nullptr;
  r["peak_rss_kb"] = nullptr;
  r["cells"] = nullptr;
  r["status"] = "ok";
  r["note"] = "";
  return r;
}

inline Json jnum(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

inline void setTimes(Json* r, const Stats& s) {
  (*r)["median_ms"] = jnum(s.median);
  (*r)["min_ms"] = jnum(s.min);
  (*r)["max_ms"] = jnum(s.max);
  (*r)["reps"] = s.n;
}

/// Repetitions scaled to the grid: many for small grids, a few for the 0.1 deg one.
RepeatPolicy policyFor(std::size_t cells, bool quick);

// Children: each prints a JSON array of rows on stdout. `quick` shortens every loop (smoke test).
Json runScaraChild(const Problem& pr, bool quick);
Json runScaraFreshChild(const Problem& pr, bool quick);
Json runBoostChild(const Problem& pr, bool quick);
Json runFloodChild(const Problem& pr, bool quick);
Json runDijkstraChild(const Problem& pr, bool quick);
Json runOmplChild(const Problem& pr, bool quick);
Json runPairedChild(const Problem& pr, bool quick);

}  // namespace scara_bench
