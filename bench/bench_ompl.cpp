// OMPL peers on the continuous problem: RRTConnect (time to a first path, its length after
// OMPL's own simplification) and RRT* (path length at fixed time budgets). The state validity
// checker is exact (the core's configuration margin against every circle) and the motion
// check samples every 0.1 deg of joint-space travel.
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bench_common.hpp"
#include "scara_planner/scara_planner.hpp"

namespace scara_bench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using scara_planner::ArmPose;
using scara_planner::configurationMargin;
using scara_planner::forwardKinematics;
using scara_planner::Shape;
using scara_planner::radToDeg;

constexpr double kMotionResolutionDeg = 0.1;

std::shared_ptr<og::SimpleSetup> makeSetup(const Scenario& s) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  for (int k = 0; k < 2; ++k) {
    bounds.setLow(k, s.robot.limits[k].lower);
    bounds.setHigh(k, s.robot.limits[k].upper);
  }
  space->setBounds(bounds);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  const Robot robot = s.robot;
  const std::vector<Shape> shapes = plannerShapes(s);  // circles, polygons, boxes and the fence
  const double clearance = s.clearance;
  ss->setStateValidityChecker([robot, shapes, clearance](const ob::State* st) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
    const ArmPose pose = forwardKinematics(robot, JointVector(v->values[0], v->values[1]));
    for (const Shape& c : shapes)
      if (configurationMargin(robot, pose, c, clearance) < 0.0) return false;
    return true;
  });
  // The motion validator samples every `fraction * maximum extent` of a motion.
  const double fraction = scara_planner::degToRad(kMotionResolutionDeg) / space->getMaximumExtent();
  ss->getSpaceInformation()->setStateValidityCheckingResolution(fraction);
  ob::ScopedState<> start(space), goal(space);
  start[0] = s.start.x();
  start[1] = s.start.y();
  goal[0] = s.goal->x();
  goal[1] = s.goal->y();
  ss->setStartAndGoalStates(start, goal);
  return ss;
}

/// One RRTConnect solve on a fresh setup: *ms the solve() time, *length_deg its path's length;
/// false when it found no exact path within 10 s.
bool rrtConnectOnce(const Scenario& s, double* ms, double* length_deg) {
  auto ss = makeSetup(s);
  ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
  ss->setup();
  const auto t0 = Clock::now();
  const ob::PlannerStatus st = ss->solve(10.0);
  const auto t1 = Clock::now();
  if (st != ob::PlannerStatus::EXACT_SOLUTION) return false;
  *ms = msBetween(t0, t1);
  *length_deg = radToDeg(ss->getSolutionPath().length());
  return true;
}

}  // namespace

Json runPairedChild(const Problem& pr, bool quick) {
  // The time-to-first-path comparison, measured in one process: alternating blocks of the planner's
  // end to end (configure + setObstacles + plan on a reused Planner) and of RRTConnect solves, each
  // block one untimed run and then timed ones, so that both are timed warm, as in their own
  // children, and both over the same stretch of time (the machine's speed drifts).
  namespace sp = scara_planner;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(54321);  // a different seed sequence from the ompl child's
  const int blocks = quick ? 2 : 5;
  const int per_block = quick ? 2 : 8;
  const Scenario& s = pr.scenario;
  const sp::PlannerConfig cfg = configOf(s, sp::CellMode::kConservative);
  sp::Planner<> planner;
  sp::PathResult<> res;
  auto ours = [&]() {
    const auto t0 = Clock::now();
    const sp::Status a = planner.configure(cfg);
    const sp::Status b = planner.setObstacles(s.obstacles.data(), s.obstacles.size());
    const sp::Status c = planner.plan(s.start, *s.goal, &res);
    const auto t1 = Clock::now();
    if (a != sp::Status::kOk || b != sp::Status::kOk || c != sp::Status::kOk)
      die(pr, std::string("planning failed: ") + sp::toKey(c));
    return msBetween(t0, t1);
  };
  std::vector<double> ours_ms, rrtc_ms, rrtc_len;
  int failures = 0;
  auto oursBlock = [&]() {
    for (int i = 0; i <= per_block; ++i) {
      const double ms = ours();
      if (i > 0) ours_ms.push_back(ms);
    }
  };
  auto rrtcBlock = [&]() {
    for (int i = 0; i <= per_block; ++i) {
      double ms = 0.0, len = 0.0;
      const bool solved = rrtConnectOnce(s, &ms, &len);
      if (i == 0) continue;
      if (!solved) {
        ++failures;
        continue;
      }
      rrtc_ms.push_back(ms);
      rrtc_len.push_back(len);
    }
  };
  for (int b = 0; b < blocks; ++b) {
    if (b % 2 == 0) {
      oursBlock();
      rrtcBlock();
    } else {
      rrtcBlock();
      oursBlock();
    }
  }
  Json rows = Json::array();
  Json r = makeRow(pr, "scara", "end_to_end_paired");
  setTimes(&r, statsOf(ours_ms));
  r["expanded"] = res.expanded;
  r["cost_deg"] = radToDeg(res.cost);
  r["length_deg"] = radToDeg(res.length);
  r["cells"] = planner.grid().cellCount();
  r["note"] = "as end_to_end, in blocks alternating with ompl_rrtconnect/first_path_paired in one process";
  rows.push_back(r);
  r = makeRow(pr, "ompl_rrtconnect", "first_path_paired");
  setTimes(&r, statsOf(rrtc_ms));
  r["length_deg"] = jnum(statsOf(rrtc_len).median);
  r["status"] = failures ? "some_failed" : "ok";
  r["note"] = "as first_path, in blocks alternating with scara/end_to_end_paired in one process; " +
              std::to_string(failures) + " failures (10 s limit)";
  rows.push_back(r);
  return rows;
}

Json runOmplChild(const Problem& pr, bool quick) {
  Json rows = Json::array();
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(12345);  // one fixed seed per child: the whole sequence of runs is repeatable
  const int connect_runs = quick ? 3 : 21;
  const int star_runs = quick ? 1 : 5;

  // RRTConnect: time to the first path, then OMPL's simplification of that path.
  {
    std::vector<double> solve_ms, simplify_ms, raw_len, simple_len;
    int failures = 0;
    for (int i = 0; i < connect_runs + 1; ++i) {  // run 0 is the warm-up
      auto ss = makeSetup(pr.scenario);
      ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
      ss->setup();
      const auto t0 = Clock::now();
      const ob::PlannerStatus st = ss->solve(10.0);
      const auto t1 = Clock::now();
      if (st != ob::PlannerStatus::EXACT_SOLUTION) {
        ++failures;
        continue;
      }
      const double len0 = radToDeg(ss->getSolutionPath().length());
      const auto t2 = Clock::now();
      ss->simplifySolution();
      const auto t3 = Clock::now();
      if (i == 0) continue;
      solve_ms.push_back(msBetween(t0, t1));
      simplify_ms.push_back(msBetween(t2, t3));
      raw_len.push_back(len0);
      simple_len.push_back(radToDeg(ss->getSolutionPath().length()));
    }
    const Stats rl = statsOf(raw_len), sl = statsOf(simple_len);
    Json r = makeRow(pr, "ompl_rrtconnect", "first_path");
    setTimes(&r, statsOf(solve_ms));
    r["length_deg"] = jnum(rl.median);
    r["length_min_deg"] = jnum(rl.min);
    r["length_max_deg"] = jnum(rl.max);
    r["status"] = failures ? "some_failed" : "ok";
    r["note"] = "solve() to the first exact path; motion check every 0.1 deg; " + std::to_string(failures) +
                " failures (10 s limit)";
    rows.push_back(r);
    r = makeRow(pr, "ompl_rrtconnect", "simplified");
    setTimes(&r, statsOf(simplify_ms));
    r["length_deg"] = jnum(sl.median);
    r["length_min_deg"] = jnum(sl.min);
    r["length_max_deg"] = jnum(sl.max);
    r["note"] = "SimpleSetup::simplifySolution() of the first path (time is the simplification alone)";
    rows.push_back(r);
  }

  // RRT*: the best path length after a fixed budget.
  for (double budget : {0.1, 1.0}) {
    std::vector<double> len, ms;
    int failures = 0;
    for (int i = 0; i < star_runs; ++i) {
      auto ss = makeSetup(pr.scenario);
      ss->setPlanner(std::make_shared<og::RRTstar>(ss->getSpaceInformation()));
      ss->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation()));
      ss->setup();
      const auto t0 = Clock::now();
      const ob::PlannerStatus st = ss->solve(budget);
      const auto t1 = Clock::now();
      if (st != ob::PlannerStatus::EXACT_SOLUTION) {
        ++failures;
        continue;
      }
      ms.push_back(msBetween(t0, t1));
      len.push_back(radToDeg(ss->getSolutionPath().length()));
    }
    const Stats l = statsOf(len);
    char phase[32];
    std::snprintf(phase, sizeof phase, "budget_%gs", budget);
    Json r = makeRow(pr, "ompl_rrtstar", phase);
    setTimes(&r, statsOf(ms));
    r["length_deg"] = jnum(l.median);
    r["length_min_deg"] = jnum(l.min);
    r["length_max_deg"] = jnum(l.max);
    r["status"] = failures ? "some_failed" : "ok";
    r["note"] = "median of " + std::to_string(star_runs) + " runs; no exact path in " + std::to_string(failures);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace scara_bench
