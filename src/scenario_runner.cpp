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

/// Sums the search and path phases over several plan() calls (planThirdAxis plans once per level).
struct SummingClock {
  Clock::time_point begin, search_end;
  double search_us = 0.0, path_us = 0.0;
  static void onPhase(void* ctx, PlanPhase p) {
    auto* self = static_cast<SummingClock*>(ctx);
    const auto now = Clock::now();
    if (p == PlanPhase::kSearchBegin) self->begin = now;
    if (p == PlanPhase::kSearchEnd) {
      self->search_end = now;
      self->search_us += microseconds(self->begin, now);
    }
    if (p == PlanPhase::kPathEnd) self->path_us += microseconds(self->search_end, now);
  }
};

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
  ThirdAxisResult third;  ///< a third-axis run's result (path, route, motion)
  double duration() const { return third.status == Status::kOk ? third.motion.duration() : trajectory.duration(); }
};

/// The XY motion of a ViaTrajectory as a curve of joint-space arc length bound (for
/// minimumClearance): s = speed * t with speed the norm of the velocity limits, so |dq/ds| <= 1
/// (every joint stays within its velocity limit at every instant).
class ViaCurve {
 public:
  explicit ViaCurve(const ViaTrajectory<>& xy) : xy_(&xy) {
    const JerkLimits& l = xy.limits();
    speed_ = std::hypot(l.max_velocity[0], l.max_velocity[1]);
  }
  double length() const { return speed_ * xy_->duration(); }
  JointVector position(double s) const { return xy_->evaluate(s / speed_).q; }
  double timeAt(double s) const { return s / speed_; }

 private:
  const ViaTrajectory<>* xy_;
  double speed_ = 1.0;
};

/// Where q2 changes sign between neighbouring samples of the motion, refined by bisection on
/// the motion itself.
void elbowFlipsOf(const AxisMotion<>& m, const std::vector<AxisState>& samples, std::vector<ElbowFlip>* out) {
  auto sign = [](double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); };
  int last = 0;
  double last_t = 0.0;
  for (const AxisState& x : samples) {
    const int sg = sign(x.joints.q.y());
    if (sg == 0) continue;
    if (last != 0 && sg != last) {
      double lo = last_t, hi = x.joints.t;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (sign(evaluate(m, mid).joints.q.y()) == last) lo = mid;
        else hi = mid;
      }
      ElbowFlip f;
      f.t = hi;
      f.q = evaluate(m, hi).joints.q;
      f.to_right = sg > 0;
      out->push_back(f);
    }
    last = sg;
    last_t = x.joints.t;
  }
}

template <typename Map>
void smooth(const Map& map, const JointLimits& limits, Outcome* o) {
  smoothPath(map, o->path.waypoints, limits, o, StopPredicate{}, steadyClock());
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
    r.limits.max_velocity = scenario.limits->max_velocity;
    r.limits.max_acceleration = scenario.limits->max_acceleration;
    r.default_limits = false;
  }
  // A Z axis, or jerk limits: the run goes through planThirdAxis. Without a Z axis it is planar:
  // a stroke of [0, 0] under links at height 0, and (heights need a stroke) every obstacle is
  // full height, so the links see the same obstacles as in a planar run and the tool adds nothing.
  if (scenario.z_axis || (scenario.limits && scenario.limits->max_jerk)) {
    ThirdAxisRun ta;
    ta.has_z = static_cast<bool>(scenario.z_axis);
    if (scenario.z_axis) {
      ta.axis = scenario.z_axis->axis;
      ta.start_z = scenario.z_axis->start_z;
      ta.goal_z = scenario.z_axis->goal_z;
    } else {
      ta.axis = ThirdAxis{0.0, 0.0, 0.0, 0.0};
    }
    ta.jerk_limits.max_velocity = r.limits.max_velocity;
    ta.jerk_limits.max_acceleration = r.limits.max_acceleration;
    if (scenario.limits && scenario.limits->max_jerk) {
      ta.jerk_limits.max_jerk = *scenario.limits->max_jerk;
      ta.default_jerk = false;
    }
    if (scenario.limits && scenario.limits->z) {
      ta.z_limits = *scenario.limits->z;
      ta.default_z_limits = false;
    }
    const ThirdAxisError e = validate(ta.axis, ta.start_z, ta.goal_z, ta.z_limits);
    if (e != ThirdAxisError::kNone || validate(ta.jerk_limits) != Status::kOk) {
      r.status = Status::kInvalidArgument;
      r.message = e != ThirdAxisError::kNone ? std::string(keyOf(e)) + ": " + toString(e)
                                             : std::string("limits: jerk limits must be finite and > 0");
      return r;
    }
    r.third_axis = ta;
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
  if (r.third_axis) cfg.cspace.link_underside_z = r.third_axis->axis.arm_bottom_z;
  // The whole C-space in setObstacles, so that the reported C-space and search times are each
  // their own (deferral would move part of the first into the second).
  cfg.deferred_cspace = false;

  Planner<> planner;
  const std::vector<Shape> shapes = plannerShapes(scenario);
  Status s = planner.configure(cfg);
  if (s == Status::kOk) {
    r.grid = planner.grid();
    std::size_t bad = 0;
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
    if (r.third_axis) {
      const ThirdAxisRun& ta = *r.third_axis;
      SummingClock clock;
      PlanHooks hooks;
      hooks.on_phase = &SummingClock::onPhase;
      hooks.ctx = &clock;
      const auto p0 = Clock::now();
      o.status = planThirdAxis(planner, shapes.data(), shapes.size(), ta.axis, start, ta.start_z, goals[g], ta.goal_z,
                               ta.jerk_limits, ta.z_limits, ThirdAxisOptions{}, &o.third, hooks);
      o.times.search_us = clock.search_us;
      o.times.path_us = clock.path_us;
      // Shortening, jerk-limited timing, tool intervals and the Z schedule of every level.
      o.times.parameterize_us = std::max(0.0, microseconds(p0, Clock::now()) - clock.search_us - clock.path_us);
      o.searched = clock.search_us > 0.0;
      if (o.status == Status::kOk) {
        o.path = o.third.path;
        o.smoothed = o.third.shortened;
        o.shortcut_stats = o.third.shortcut_stats;
        o.blend_stats.corners = o.third.via_stats.corners;
        o.blend_stats.sharp = o.third.via_stats.stops;
        o.blend_stats.blended = o.third.via_stats.corners - o.third.via_stats.stops;
        o.blend_stats.chord_checks = o.third.via_stats.chord_checks;
      }
      r.times.search_us += o.times.search_us;
      if (!goal_of.empty()) {
        GoalCandidate& c = r.goal_candidates[goal_of[g]];
        c.status = o.status;
        if (o.status == Status::kOk) c.duration_s = o.duration();
      }
      if (o.status == Status::kOk && (best == goals.size() || o.duration() < outcomes[best].duration())) best = g;
      continue;
    }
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
  if (r.status == Status::kOk && r.third_axis) {
    ThirdAxisRun& ta = *r.third_axis;
    ta.result = o.third;
    r.smoothed_path = o.smoothed;
    r.shortcut_stats = o.shortcut_stats;
    r.blend_stats = o.blend_stats;
    const AxisMotion<>& m = ta.result.motion;
    const double end = m.duration();
    const detail::SampleTimes st = detail::sampleTimes(end, scenario.sample_period_s);
    if (st.status != Status::kOk || st.count() > kMaxSamples) {
      r.status = st.status != Status::kOk ? st.status : Status::kCapacityExceeded;
      std::ostringstream msg;
      msg << toString(r.status) << ": sampling a " << end << " s trajectory every " << scenario.sample_period_s
          << " s needs more than " << kMaxSamples << " samples (raise sample_period_s)";
      r.message = msg.str();
      r.path = PathResult<>{};
      return r;
    }
    for (std::size_t k = 0; k < st.n || (k == st.n && st.extra); ++k)
      ta.samples.push_back(evaluate(m, std::min(end, static_cast<double>(k) * scenario.sample_period_s)));
    ta.samples.push_back(evaluate(m, end));
    for (const AxisState& x : ta.samples) {
      TrajectoryState q;
      q.t = x.joints.t;
      q.q = x.joints.q;
      q.qd = x.joints.qd;
      q.qdd = x.joints.qdd;
      (void)r.samples.pushBack(q);
    }
    // The links' clearance along the XY motion (obstacles the links pass over do not count).
    const MapCollisionChecker<Planner<>::Map> checker(planner.cspace());
    ClearanceOptions co;
    const std::size_t n = planner.cspace().obstacleCount();
    co.max_evaluations = std::max<std::size_t>(1000, std::min<std::size_t>(co.max_evaluations, 40000000 / (n + 1)));
    const ViaCurve curve(m.xy);
    r.clearance = minimumClearance(checker, curve, co);
    r.clearance_time_s = m.xy_start + curve.timeAt(r.clearance.min.s);
    elbowFlipsOf(m, ta.samples, &r.elbow_flips);
  } else if (r.status == Status::kOk) {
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
