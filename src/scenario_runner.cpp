#include "scenario_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace scara_planner {
namespace {

using Clock = std::chrono::steady_clock;

double microseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

struct PhaseClock {
  Clock::time_point search_begin, search_end, path_end;
  static void onPhase(void* ctx, PlanPhase p) {
    auto* self = static_cast<PhaseClock*>(ctx);
    const auto now = Clock::now();
    if (p == PlanPhase::kSearchBegin) self->search_begin = now;
    if (p == PlanPhase::kSearchEnd) self->search_end = now;
    if (p == PlanPhase::kPathEnd) self->path_end = now;
  }
};

std::string degPair(const JointVector& q) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << radToDeg(q.x()) << ", " << radToDeg(q.y()) << ") deg";
  return s.str();
}

std::string explain(const RunReport& r, const JointVector& start, const JointVector& goal) {
  std::ostringstream s;
  s << toString(r.status);
  switch (r.status) {
    case Status::kStartOutOfLimits: s << ": start " << degPair(start); break;
    case Status::kGoalOutOfLimits: s << ": goal " << degPair(goal); break;
    case Status::kStartInCollision: s << ": start " << degPair(start); break;
    case Status::kGoalInCollision: s << ": goal " << degPair(goal); break;
    case Status::kStartCellBlocked: s << " (cell " << r.path.start_cell << ")"; break;
    case Status::kGoalCellBlocked: s << " (cell " << r.path.goal_cell << ")"; break;
    case Status::kNoPath:
      s << "; the start cell " << r.path.start_cell << " reaches " << r.path.reachable_cells << " of "
        << (r.grid.cellCount() - r.blocked_cells) << " free cells, not the goal cell " << r.path.goal_cell;
      break;
    case Status::kBudgetExhausted: s << " after " << r.path.expanded << " expansions"; break;
    default: break;
  }
  return s.str();
}

/// What planning and the trajectory layer made of one joint goal.
struct Outcome : SmoothedPath {
  PathResult<> path;
  PhaseTimes times;
  bool searched = false;
};

template <typename Map>
void smooth(const Map& map, const JointLimits& limits, Outcome* o) {
  smoothPath(map, o->path.waypoints, limits, o);
  o->times.shorten_us = o->shorten_us;
  o->times.blend_us = o->blend_us;
  o->times.parameterize_us = o->parameterize_us;
}


}  // namespace

int exitCodeOf(Status status) {
  if (status == Status::kOk) return 0;
  if (isInputError(status) || status == Status::kStartOutOfLimits || status == Status::kGoalOutOfLimits) return 2;
  return 1;
}

RunReport runScenario(const Scenario& scenario, const RunOptions& options) {
  RunReport r;
  r.scenario = scenario;
  r.options = options;
  const auto t0 = Clock::now();

  if (scenario.limits) {
    if (scenario.limits->max_jerk) {
      r.status = Status::kInvalidArgument;
      r.message =
          "limits.max_jerk_deg_s3: jerk limits are not supported; the trajectory layer enforces velocity and "
          "acceleration limits only (remove the key)";
      return r;
    }
    r.limits.max_velocity = scenario.limits->max_velocity;
    r.limits.max_acceleration = scenario.limits->max_acceleration;
    r.default_limits = false;
  }

  const std::string conflict = searchConflict(options.search, options.cell_mode, options.corner_cutting);
  if (!conflict.empty()) {
    r.status = Status::kInvalidArgument;
    r.message = "search " + conflict;
    return r;
  }

  PlannerConfig cfg;
  cfg.robot = scenario.robot;
  cfg.step = scenario.step;
  cfg.cspace.mode = options.cell_mode;
  cfg.cspace.clearance = scenario.clearance;
  cfg.search.corner_cutting = options.corner_cutting;
  cfg.search.algorithm = options.search;
  cfg.cost = scenario.cost;
  cfg.max_velocity = r.limits.max_velocity;
  // The whole C-space in setObstacles, so that the reported C-space and search times are each
  // their own (deferral would move part of the first into the second).
  cfg.deferred_cspace = false;

  Planner<> planner;
  Status s = planner.configure(cfg);
  if (s == Status::kOk) {
    r.grid = planner.grid();
    std::size_t bad = 0;
    const std::vector<Shape> shapes = plannerShapes(scenario);
    s = planner.setObstacles(shapes.data(), shapes.size(), &bad);
    if (s != Status::kOk) {
      r.status = s;
      r.message = std::string(toString(s)) + ": " + obstacleKey(scenario, bad);
      if (bad < shapes.size() && shapeError(shapes[bad]) != ShapeError::kNone)
        r.message += std::string(" (") + toString(shapeError(shapes[bad])) + ")";
      return r;
    }
  } else {
    r.status = s;
    r.message = toString(s);
    return r;
  }
  const auto t1 = Clock::now();
  r.times.cspace_us = microseconds(t0, t1);
  const JointVector start = scenario.start;

  // Joint goals to try: the given one, or the usable IK solutions of goal_xy.
  std::vector<JointVector> goals;
  std::vector<std::size_t> goal_of;  // index into r.goal_candidates (Cartesian goals)
  if (scenario.goal) {
    goals.push_back(*scenario.goal);
  } else {
    const CartesianGoalChoice choice =
        chooseCartesianGoals(scenario.robot, planner.obstacleMap(), *scenario.goal_xy, scenario.elbow, "goal_xy");
    r.goal_candidates = choice.candidates;
    if (choice.status != Status::kOk) {
      r.status = choice.status;
      r.message = std::string(toString(r.status)) + choice.qualifier + ": " + choice.detail;
      return r;
    }
    for (std::size_t i : choice.to_plan) {
      goals.push_back(choice.candidates[i].q);
      goal_of.push_back(i);
    }
  }

  // Plan every joint goal; keep the fastest trajectory (the only one for a joint goal).
  std::vector<Outcome> outcomes(goals.size());
  std::size_t best = goals.size();
  for (std::size_t g = 0; g < goals.size(); ++g) {
    Outcome& o = outcomes[g];
    PhaseClock clock;
    PlanHooks hooks;
    hooks.on_phase = &PhaseClock::onPhase;
    hooks.ctx = &clock;
    o.status = planner.plan(start, goals[g], &o.path, hooks);
    if (clock.search_end != Clock::time_point{}) {
      o.times.search_us = microseconds(clock.search_begin, clock.search_end);
      o.searched = true;
    }
    if (o.status == Status::kOk) {
      o.times.path_us = microseconds(clock.search_end, clock.path_end);
      smooth(planner.obstacleMap(), r.limits, &o);  // shape checks only: nothing to rasterise
    }
    r.times.search_us += o.times.search_us;
    if (!goal_of.empty()) {
      GoalCandidate& c = r.goal_candidates[goal_of[g]];
      c.status = o.status;
      if (o.status == Status::kOk) c.duration_s = o.trajectory.duration();
    }
    if (o.status == Status::kOk &&
        (best == goals.size() || o.trajectory.duration() < outcomes[best].trajectory.duration()))
      best = g;
  }
  const std::size_t chosen = best < goals.size() ? best : 0;
  Outcome& o = outcomes[chosen];
  r.goal = goals[chosen];
  if (!goal_of.empty()) {
    r.goal_elbow = r.goal_candidates[goal_of[chosen]].elbow;
    r.tip_error_m = (forwardKinematics(scenario.robot, r.goal).tip - *scenario.goal_xy).norm();
  }
  r.status = o.status;
  r.path = o.path;
  r.times.path_us = o.times.path_us;
  r.times.shorten_us = o.times.shorten_us;
  r.times.blend_us = o.times.blend_us;
  r.times.parameterize_us = o.times.parameterize_us;
  const auto t2 = Clock::now();
  r.times.total_us = microseconds(t0, t2);

  // Reporting work, outside the timed phases.
  const GridGeometry& grid = planner.grid();
  r.blocked_cells = planner.cspace().blockedCount();
  r.blocked_cell_ids.reserve(r.blocked_cells);
  for (int row = 0; row < grid.rows(); ++row)
    for (int col = 0; col < grid.cols(); ++col)
      if (planner.cspace().blocked(Cell{col, row})) r.blocked_cell_ids.push_back(grid.id(Cell{col, row}));
  if (r.status == Status::kOk) {
    r.smoothed_path = o.smoothed;
    r.shortcut_stats = o.shortcut_stats;
    r.blend_stats = o.blend_stats;
    r.trajectory = o.trajectory;
    const double samples = std::floor(r.trajectory.duration() / scenario.sample_period_s) + 2.0;
    const Status ss = samples > static_cast<double>(kMaxSamples)
                          ? Status::kCapacityExceeded
                          : sampleTrajectory(r.trajectory, scenario.sample_period_s, &r.samples);
    if (ss != Status::kOk) {
      r.status = ss;
      std::ostringstream m;
      m << toString(ss) << ": sampling a " << r.trajectory.duration() << " s trajectory every "
        << scenario.sample_period_s << " s needs more than " << kMaxSamples << " samples (raise sample_period_s)";
      r.message = m.str();
      r.path = PathResult<>{};
      r.samples.clear();
      return r;
    }
    const MapCollisionChecker<Planner<>::Map> checker(planner.cspace());
    // Bound the reporting work on maps with very many obstacles (the bound stays proven).
    ClearanceOptions co;
    const std::size_t n = planner.cspace().obstacleCount();
    co.max_evaluations = std::max<std::size_t>(1000, std::min<std::size_t>(co.max_evaluations, 40000000 / (n + 1)));
    r.clearance = minimumClearance(checker, r.trajectory.path(), co);
    r.clearance_time_s = r.trajectory.timeAt(r.clearance.min.s);
    forEachElbowFlip(r.trajectory, [&](const ElbowFlip& f) { r.elbow_flips.push_back(f); });
  }
  r.message = explain(r, start, r.goal);
  if (!o.failed_stage.empty()) {
    r.message += " (in " + o.failed_stage + ")";
    r.path = PathResult<>{};  // a failed run reports no path, whichever stage failed
  }
  if (goals.size() > 1) {
    std::ostringstream m;
    if (r.status == Status::kOk) m << "; elbow auto: took the " << toString(*r.goal_elbow) << " solution";
    else m << "; elbow auto: no solution could be planned";
    for (const GoalCandidate& c : r.goal_candidates)
      if (c.status == Status::kOk) m << ", " << toString(c.elbow) << " " << c.duration_s << " s";
      else m << ", " << toString(c.elbow) << " " << toKey(c.status);
    r.message += m.str();
  }
  return r;
}

}  // namespace scara_planner
