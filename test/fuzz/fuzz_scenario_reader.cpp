// libFuzzer target: arbitrary bytes -> parseScenario -> (when it parses and the grid is small)
// runScenario in both cell modes. Invariants checked beyond "no crash, no sanitizer report":
//  * a rejected file always comes with an error naming the source;
//  * a parsed scenario is one the core accepts: finite values, a valid robot, valid circles, a
//    valid grid (the reader is the strict gate, the core must not be the first to object);
//  * a run's status is a real Status; a kOk path starts exactly at the start, ends exactly at
//    the goal, and every waypoint is inside the joint limits.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scenario.hpp"
#include "scenario_runner.hpp"

namespace {

using namespace scara_planner;

// runScenario also reports the trajectory's certified minimum clearance (up to 400000
// configuration evaluations: ~70 ms for 003_overlap.yaml in Release, seconds under the
// fuzzer's instrumentation), so runs are kept small and use one cell mode per input.
constexpr std::size_t kMaxRunCells = 5000;
constexpr std::size_t kMaxRunObstacles = 16;
// Centre-mode move checks cost ~ L2 * |dq| / margin evaluations (up to 200000 per circle), so a
// km-long forearm makes one plan take seconds (regressions/slow_center_long_forearm.yaml, see
// doc/reliability.md). Arms longer than this are parsed but not run, so the fuzzer keeps looking
// for other problems instead of rediscovering that one.
constexpr double kMaxRunReach = 1000.0;

[[noreturn]] void failInvariant(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scenario_reader invariant violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

bool validStatus(Status s) { return static_cast<unsigned>(s) <= static_cast<unsigned>(Status::kTrajectoryFailed); }

void checkRun(const Scenario& s, const RunReport& r) {
  if (!validStatus(r.status)) failInvariant("status out of range", r.message);
  if (r.message.empty()) failInvariant("empty message", toKey(r.status));
  if (r.status != Status::kOk) {
    if (!r.path.waypoints.empty()) failInvariant("waypoints on failure", r.message);
    return;
  }
  const auto& w = r.path.waypoints;
  if (w.empty()) failInvariant("kOk with no waypoints", s.name);
  if (w[0] != s.start) failInvariant("path does not start at the start", r.message);
  if (w[w.size() - 1] != r.goal) failInvariant("path does not end at the goal", r.message);
  if (r.path.cell_ids.empty()) failInvariant("kOk with no cells", r.message);
  if (!std::isfinite(r.path.cost) || r.path.cost < 0.0) failInvariant("bad cost", r.message);
  for (std::size_t i = 0; i < w.size(); ++i)
    if (!w[i].allFinite() || !s.robot.withinLimits(w[i])) failInvariant("waypoint outside limits", r.message);
  // The trajectory layer: exact ends, samples within the joint limits, a clearance bound that
  // is not negative (a negative proven lower bound would mean a colliding trajectory).
  const auto& sm = r.smoothed_path;
  if (sm.empty() || sm[0] != s.start || sm[sm.size() - 1] != r.goal) failInvariant("shortened path ends", r.message);
  // A jerk-limited run (limits.max_jerk_deg_s3 or a Z axis) goes through planThirdAxis: its
  // motion is the third-axis one, and `trajectory` stays empty.
  const double T = motionDuration(r);
  if (!std::isfinite(T) || T < 0.0) failInvariant("trajectory duration", r.message);
  if (r.third_axis) {
    const AxisMotion<>& m = r.third_axis->result.motion;
    if (evaluate(m, 0.0).joints.q != s.start || evaluate(m, T).joints.q != r.goal)
      failInvariant("jerk-limited motion does not run exactly from start to goal", r.message);
  } else if (r.trajectory.evaluate(0.0).q != s.start || r.trajectory.evaluate(T).q != r.goal) {
    failInvariant("trajectory does not run exactly from start to goal", r.message);
  }
  if (r.samples.empty() || r.samples[0].q != s.start || r.samples[r.samples.size() - 1].q != r.goal)
    failInvariant("samples do not run exactly from start to goal", r.message);
  for (std::size_t i = 0; i < r.samples.size(); ++i)
    if (!r.samples[i].q.allFinite() || !s.robot.withinLimits(r.samples[i].q))
      failInvariant("trajectory sample outside the joint limits", r.message);
  // min.value is attained (an upper bound on the true minimum): below zero is a collision.
  // lower_bound is proven; it may only be negative when the evaluation budget ran out.
  if (r.clearance.min.value < -1e-9 || (r.clearance.exact && r.clearance.lower_bound < -1e-9)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "min %.3g lower bound %.3g exact %d", r.clearance.min.value,
                  r.clearance.lower_bound, static_cast<int>(r.clearance.exact));
    failInvariant("trajectory clearance below zero", r.message + " " + buf);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 16384) return 0;  // big inputs only slow the search down
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  std::string error;
  if (!parseScenario(text, "fuzz.yaml", &s, &error)) {
    if (error.rfind("fuzz.yaml:", 0) != 0) failInvariant("error without source name", error);
    return 0;
  }
  if (validate(s.robot) != Status::kOk) failInvariant("parsed robot rejected by the core", text);
  for (const Shape& c : plannerShapes(s))  // circles, polygons, boxes and the fence
    if (validate(c) != Status::kOk) failInvariant("parsed obstacle rejected by the core", text);
  if (!s.start.allFinite() || (s.goal && !s.goal->allFinite()) || !std::isfinite(s.clearance))
    failInvariant("non-finite start/goal/clearance", text);
  GridSpec spec = GridSpec::fromRobot(s.robot, 0.0);
  spec.step = s.step;
  GridGeometry grid;
  if (GridGeometry::make(spec, &grid) != Status::kOk) failInvariant("parsed grid rejected by the core", text);
  if (grid.cellCount() > kMaxRunCells || s.obstacles.size() > kMaxRunObstacles || s.robot.reach() > kMaxRunReach)
    return 0;

  RunOptions opt;
  opt.cell_mode = (data[size - 1] & 1u) ? CellMode::kCenter : CellMode::kConservative;
  opt.corner_cutting = (data[size - 1] & 2u) == 0u;
  const RunReport r = runScenario(s, opt);
  checkRun(s, r);
  (void)exitCodeOf(r.status);
  return 0;
}
