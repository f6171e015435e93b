// many_obstacles: the node's whole plan (setObstacles, grid search, shortenPath, blendPath,
// timeParameterize, sampling every 4 ms: the pipeline of src/ros/planner_ros.cpp) on the
// reference case with many small circles, each phase timed separately, plus the checks the
// node runs on a published trajectory when obstacles change (pieceFree of every piece, the
// path's minimumClearance). Prints the minimum and the median of each phase.
//
//   many_obstacles [CASE] [COUNT (default 10000)] [STEP_DEG (default 6)] [REPETITIONS (default 20)] [SEED]
//                  [--clearance]
//
// Each repetition sets the obstacles, plans (the first search after new obstacles also
// rasterises the C-space columns it needs), runs the trajectory layer and samples, then
// searches again on the same obstacles (what every later plan against them costs). Then the
// node's way (src/ros/planner_ros.cpp): the new set filled and prepared in a map of its own,
// swapped in, and the whole plan after it.
// --clearance also times minimumClearance over every piece of the path once (the node's
// replanning check falls back to it for a piece whose certificate no longer holds).
//
// CASE: filled   COUNT circles of radius 5 mm filling K1 (0.35, 0.40, r 0.08) and K2
//                (0.20, -0.42, r 0.06) (bench/many_circles.hpp)
//       outside  COUNT circles of radius 5 mm at 0.7 to 1.0 m from the base (out of reach),
//                plus K1 and K2
//       none     K1 and K2 only
// Start and goal are the reference's (-117, -117) and (117, 117) deg.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "many_circles.hpp"
#include "scara_planner/clearance.hpp"
#include "scara_planner/planner.hpp"
#include "scenario_runner.hpp"

namespace {
namespace sp = scara_planner;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double least(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

struct PieceCurve {
  const sp::PathPiece* piece;
  double length() const { return piece->length; }
  sp::JointVector position(double s) const { return piece->position(s); }
};
}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "filled";
  const std::size_t count = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 10000;
  const double step = argc > 3 ? std::atof(argv[3]) : 6.0;
  const int reps = argc > 4 ? std::atoi(argv[4]) : 20;
  const unsigned long long seed = argc > 5 ? std::strtoull(argv[5], nullptr, 10) : 22;
  bool with_clearance = false;
  for (int i = 1; i < argc; ++i) with_clearance |= std::string(argv[i]) == "--clearance";
  if ((which != "filled" && which != "outside" && which != "none") || !(step > 0.0) || reps < 1) {
    std::fprintf(stderr, "usage: many_obstacles [filled|outside|none] [COUNT] [STEP_DEG] [REPETITIONS] [SEED]\n");
    return 2;
  }
  std::vector<many_circles::Circle> circles;
  if (which == "filled") circles = many_circles::fillDiscs(many_circles::referenceDiscs(), count, 0.005, seed);
  if (which == "outside") {
    circles = many_circles::annulus(0.7, 1.0, count > 2 ? count - 2 : 0, 0.005, seed);
    for (const auto& d : many_circles::referenceDiscs()) circles.push_back(d);
  }
  if (which == "none") circles = many_circles::referenceDiscs();
  std::vector<sp::CircleObstacle> obstacles;
  for (const auto& c : circles) obstacles.push_back(sp::CircleObstacle{c.x, c.y, c.radius});

  const sp::Scenario ref = sp::referenceScenario();
  sp::PlannerConfig cfg;  // as config/mr_401_600.yaml
  cfg.robot = ref.robot;
  cfg.step = {sp::degToRad(step), sp::degToRad(step)};
  sp::JointLimits limits;
  limits.max_velocity = {sp::degToRad(90.0), sp::degToRad(120.0)};
  limits.max_acceleration = {sp::degToRad(180.0), sp::degToRad(240.0)};
  cfg.max_velocity = limits.max_velocity;
  sp::Planner<> planner;
  if (planner.configure(cfg) != sp::Status::kOk) {
    std::fprintf(stderr, "many_obstacles: configure failed\n");
    return 1;
  }
  const sp::JointVector start(sp::degToRad(-117.0), sp::degToRad(-117.0)), goal(sp::degToRad(117.0), sp::degToRad(117.0));

  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  std::vector<double> t_obs, t_search, t_shorten, t_blend, t_time, t_sample, t_whole, t_again, t_again_whole, t_piecefree;
  sp::PathResult<> path;
  sp::SmoothedPath smoothed;
  std::size_t samples = 0;
  for (int i = 0; i <= reps; ++i) {  // the first one is a warm-up
    const auto t0 = Clock::now();
    const sp::Status a = planner.setObstacles(obstacles.data(), obstacles.size());
    const auto t1 = Clock::now();
    const sp::Status b = planner.plan(start, goal, &path);
    const auto t2 = Clock::now();
    if (a != sp::Status::kOk || b != sp::Status::kOk) {
      std::fprintf(stderr, "many_obstacles: failed (%s, %s)\n", sp::toKey(a), sp::toKey(b));
      return 1;
    }
    smoothed = sp::SmoothedPath();
    sp::smoothPath(planner.obstacleMap(), path.waypoints, limits, &smoothed, sp::StopPredicate{}, sp::steadyClock());
    const auto t3 = Clock::now();
    sp::Buffer<sp::TrajectoryState, 0> states;
    const sp::Status c = smoothed.status == sp::Status::kOk ? sp::sampleTrajectory(smoothed.trajectory, 0.004, &states)
                                                            : smoothed.status;
    const auto t4 = Clock::now();
    if (c != sp::Status::kOk) {
      std::fprintf(stderr, "many_obstacles: trajectory failed (%s in %s)\n", sp::toKey(c), smoothed.failed_stage.c_str());
      return 1;
    }
    samples = states.size();
    // What the node runs on a published trajectory when obstacles change (planner_ros.cpp).
    const auto checker = sp::makeCollisionChecker(planner.obstacleMap());
    const sp::BlendedPath<>& bp = smoothed.trajectory.path();
    bool all_free = true;
    const auto t5 = Clock::now();
    for (std::size_t k = 0; k < bp.size(); ++k) all_free &= sp::pieceFree(checker, bp[k], sp::defaultBlendOptions());
    const auto t6 = Clock::now();
    if (!all_free) {
      std::fprintf(stderr, "many_obstacles: a piece of the trajectory is not certified free\n");
      return 1;
    }
    const sp::Status d = planner.plan(start, goal, &path);
    const auto t7 = Clock::now();
    if (d != sp::Status::kOk) {
      std::fprintf(stderr, "many_obstacles: second search failed (%s)\n", sp::toKey(d));
      return 1;
    }
    if (i == 0) continue;
    t_obs.push_back(ms(t0, t1));
    t_search.push_back(ms(t1, t2));
    t_shorten.push_back(smoothed.shorten_us * 1e-3);
    t_blend.push_back(smoothed.blend_us * 1e-3);
    t_time.push_back(smoothed.parameterize_us * 1e-3);
    t_sample.push_back(ms(t3, t4));
    t_whole.push_back(ms(t1, t4));
    t_piecefree.push_back(ms(t5, t6));
    t_again.push_back(ms(t6, t7));
    t_again_whole.push_back(ms(t6, t7) + ms(t2, t4));
  }
  // The whole plan as the node runs it (grid search, trajectory layer, sampling every 4 ms):
  // the first status that is not kOk, or kOk.
  auto wholePlan = [&] {
    const sp::Status b = planner.plan(start, goal, &path);
    if (b != sp::Status::kOk) return b;
    smoothed = sp::SmoothedPath();
    sp::smoothPath(planner.obstacleMap(), path.waypoints, limits, &smoothed, sp::StopPredicate{}, sp::steadyClock());
    if (smoothed.status != sp::Status::kOk) return smoothed.status;
    sp::Buffer<sp::TrajectoryState, 0> states;
    return sp::sampleTrajectory(smoothed.trajectory, 0.004, &states);
  };
  // The node's way of taking a new set (src/ros/planner_ros.cpp): a map of its own, filled and
  // prepared (every column rasterised, the broad phase built) while plans go on, then swapped
  // in; the plan after it rasterises nothing.
  std::vector<double> t_update, t_swap, t_after;
  for (int i = 0; i <= reps; ++i) {
    sp::Planner<>::Map staged;
    const auto& live = planner.obstacleMap();
    const auto t0 = Clock::now();
    if (staged.configure(live.robot(), live.grid(), live.options()) != sp::Status::kOk) return 1;
    staged.setDeferred(true);
    if (staged.assign(obstacles.data(), obstacles.size()) != sp::Status::kOk) return 1;
    staged.prepare();
    const auto t1 = Clock::now();
    if (planner.swapObstacleMap(staged) != sp::Status::kOk) return 1;
    const auto t2 = Clock::now();
    const sp::Status b = wholePlan();
    const auto t3 = Clock::now();
    if (b != sp::Status::kOk) {
      std::fprintf(stderr, "many_obstacles: plan after the swap failed (%s)\n", sp::toKey(b));
      return 1;
    }
    if (i == 0) continue;
    t_update.push_back(ms(t0, t1));
    t_swap.push_back(ms(t1, t2));
    t_after.push_back(ms(t2, t3));
  }
  // Plans alone, one after another on the same obstacles (what a client asking again and again
  // sees once the caches hold the map): the least of 200.
  std::vector<double> t_row;
  for (int i = 0; i < 200; ++i) {
    const auto t0 = Clock::now();
    if (wholePlan() != sp::Status::kOk) return 1;
    t_row.push_back(ms(t0, Clock::now()));
  }
  double clearance_ms = -1.0, lowest = 1e300;
  if (with_clearance) {
    const auto checker = sp::makeCollisionChecker(planner.obstacleMap());
    const sp::BlendedPath<>& bp = smoothed.trajectory.path();
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < bp.size(); ++k)
      lowest = std::min(lowest, sp::minimumClearance(checker, PieceCurve{&bp[k]}).lower_bound);
    clearance_ms = ms(t0, Clock::now());
  }
  std::printf("many_obstacles %s: %zu circles (seed %llu, %zu covered by others) @ %g deg; %zu grid cells on the path, "
              "%zu path pieces, %zu checks in shortening, %.4f s, %zu samples\n",
              which.c_str(), obstacles.size(), seed, planner.obstacleMap().coveredCount(), step, path.cell_ids.size(),
              smoothed.trajectory.path().size(), smoothed.shortcut_stats.checks, smoothed.trajectory.duration(), samples);
  std::printf("%-38s %10s %10s\n", "phase", "min ms", "median ms");
  const char* names[] = {"setObstacles",
                         "plan (grid search, rasterising)",
                         "shortenPath",
                         "blendPath",
                         "timeParameterize",
                         "sampleTrajectory (4 ms)",
                         "whole plan, first after new obstacles",
                         "plan again, same obstacles",
                         "whole plan again, same obstacles",
                         "replan check: pieceFree, all",
                         "new set apart: assign + prepare",
                         "swapObstacleMap",
                         "whole plan after the swap",
                         "whole plan, 200 in a row"};
  const std::vector<double>* v[] = {&t_obs,   &t_search,      &t_shorten,   &t_blend,  &t_time,  &t_sample, &t_whole,
                                    &t_again, &t_again_whole, &t_piecefree, &t_update, &t_swap,  &t_after,
                                    &t_row};
  for (int k = 0; k < 14; ++k) std::printf("%-38s %10.4f %10.4f\n", names[k], least(*v[k]), median(*v[k]));
  if (with_clearance)
    std::printf("%-38s %10.4f (once; lower bound %.6f m)\n", "minimumClearance, all pieces", clearance_ms, lowest);
  return 0;
}
