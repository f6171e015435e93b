// The grid peers: this planner (phase by phase), Boost.Graph astar_search on the same grid, a
// plain Dijkstra (the correctness reference for the optimal cost) and a flood fill (the cost of
// touching every reachable cell once). Each function is one child process's work.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <queue>

#include <boost/graph/astar_search.hpp>

#include "bench_common.hpp"
#include "boost_grid_graph.hpp"
#include "scara_planner/scara_planner.hpp"
// Shortening and time parameterisation are measured when their layers exist.
#if __has_include("scara_planner/shortcut.hpp") && __has_include("scara_planner/trajectory.hpp")
#include "scara_planner/shortcut.hpp"
#include "scara_planner/trajectory.hpp"
#define SCARA_BENCH_HAVE_TRAJECTORY 1
#else
#define SCARA_BENCH_HAVE_TRAJECTORY 0
#endif

namespace scara_bench {
namespace {

using namespace scara_planner;

/// The conservative C-space of a problem and the start/goal cells the planner picks; every grid
/// peer searches this.
struct SharedGrid {
  std::unique_ptr<Planner<>> planner = std::make_unique<Planner<>>();
  GridGeometry grid;
  CellIndex start = 0, goal = 0;
  MoveCosts costs;
  std::vector<std::uint8_t> blocked_bytes;  ///< the same C-space, one byte per cell (for Boost)
};

SharedGrid makeSharedGrid(const Problem& pr, bool want_bytes) {
  SharedGrid sg;
  const Scenario& s = pr.scenario;
  if (sg.planner->configure(configOf(s, CellMode::kConservative)) != Status::kOk) die(pr, "configure failed");
  if (sg.planner->setObstacles(s.obstacles.data(), s.obstacles.size()) != Status::kOk) die(pr, "obstacles rejected");
  PathResult<> res;
  const Status st = sg.planner->plan(s.start, *s.goal, &res);
  if (st != Status::kOk) die(pr, std::string("the planner finds no path: ") + toString(st));
  sg.grid = sg.planner->grid();
  Cell c;
  sg.grid.cellOfId(res.start_cell, &c);
  sg.start = sg.grid.index(c);
  sg.grid.cellOfId(res.goal_cell, &c);
  sg.goal = sg.grid.index(c);
  sg.costs = sg.planner->moveCosts();
  if (want_bytes) {
    const std::size_t n = sg.grid.cellCount();
    sg.blocked_bytes.resize(n);
    for (std::size_t i = 0; i < n; ++i) sg.blocked_bytes[i] = sg.planner->cspace().blocked(static_cast<CellIndex>(i));
  }
  return sg;
}

double deg(double rad) { return radToDeg(rad); }

void moveCostArray(const MoveCosts& c, double out[8]) {
  const double v[8] = {c.along_q1, c.along_q1, c.along_q2, c.along_q2, c.diagonal, c.diagonal, c.diagonal, c.diagonal};
  for (int k = 0; k < 8; ++k) out[k] = v[k];
}

[[maybe_unused]] Json notMeasured(const Problem& pr, const std::string& phase, const std::string& why) {
  Json r = makeRow(pr, "scara", phase);
  r["status"] = "not_measured";
  r["note"] = "TODO: not measured: " + why;
  return r;
}

// ---------------------------------------------------------------------------------------------
// Boost.Graph astar_search on a BoostGrid.

struct FoundGoal {};

class GoalVisitor : public boost::default_astar_visitor {
 public:
  GoalVisitor(std::uint32_t goal, std::size_t* examined) : goal_(goal), examined_(examined) {}
  void examine_vertex(std::uint32_t u, const BoostGrid&) {
    ++*examined_;
    if (u == goal_) throw FoundGoal{};  // Boost.Graph's documented way to end a search early
  }

 private:
  std::uint32_t goal_;
  std::size_t* examined_;
};

/// The planner's heuristic, evaluated the same way (octile distance with the three move costs).
class OctileHeuristic : public boost::astar_heuristic<BoostGrid, double> {
 public:
  OctileHeuristic(const BoostGrid& g, std::uint32_t goal) : rows_(g.rows), c1_(g.move_cost[0]), c2_(g.move_cost[2]),
                                                            cd_(g.move_cost[4]) {
    goal_col_ = static_cast<int>(goal / static_cast<std::uint32_t>(rows_));
    goal_row_ = static_cast<int>(goal - static_cast<std::uint32_t>(goal_col_) * rows_);
  }
  double operator()(std::uint32_t v) const {
    const int col = static_cast<int>(v / static_cast<std::uint32_t>(rows_));
    const int row = static_cast<int>(v - static_cast<std::uint32_t>(col) * rows_);
    const int dc = col > goal_col_ ? col - goal_col_ : goal_col_ - col;
    const int dr = row > goal_row_ ? row - goal_row_ : goal_row_ - row;
    const int m = dc < dr ? dc : dr;
    return m * cd_ + (dc - m) * c1_ + (dr - m) * c2_;
  }

 private:
  int rows_, goal_col_ = 0, goal_row_ = 0;
  double c1_, c2_, cd_;
};

/// Caller-owned maps (allocated once per problem, as a user of the library would).
struct BoostMaps {
  std::vector<std::uint32_t> pred;
  std::vector<double> dist, rank;
  std::vector<boost::default_color_type> color;
  explicit BoostMaps(std::size_t n) : pred(n), dist(n), rank(n), color(n) {}
};

struct BoostResult {
  bool found = false;
  double cost = std::numeric_limits<double>::infinity();
  std::size_t examined = 0;
};

BoostResult boostAstar(const BoostGrid& g, std::uint32_t start, std::uint32_t goal, BoostMaps* m) {
  BoostResult r;
  boost::typed_identity_property_map<std::uint32_t> index;
  auto pred = boost::make_iterator_property_map(m->pred.begin(), index);
  auto dist = boost::make_iterator_property_map(m->dist.begin(), index);
  auto rank = boost::make_iterator_property_map(m->rank.begin(), index);
  auto color = boost::make_iterator_property_map(m->color.begin(), index);
  BoostGridWeightMap weight{g.move_cost};
  try {
    boost::astar_search(g, start, OctileHeuristic(g, goal), GoalVisitor(goal, &r.examined), pred, rank, dist, weight,
                        index, color, std::less<double>(), boost::closed_plus<double>(),
                        std::numeric_limits<double>::infinity(), 0.0);
  } catch (const FoundGoal&) {
    r.found = true;
    r.cost = m->dist[goal];
  }
  return r;
}

BoostGrid boostGridOf(const GridGeometry& grid, const std::uint8_t* blocked, const MoveCosts& costs) {
  BoostGrid g;
  g.cols = grid.cols();
  g.rows = grid.rows();
  g.blocked = blocked;
  g.corner_cutting = true;
  moveCostArray(costs, g.move_cost);
  return g;
}

/// The straightforward C-space: each cell blocked when its centre configuration's exact margin
/// to some obstacle is negative (the same test as the planner's kCenter mode, cell by cell).
void perCellCSpace(const Scenario& s, const GridGeometry& grid, std::vector<std::uint8_t>* out) {
  const std::size_t n = grid.cellCount();
  out->assign(n, 0);
  for (int col = 0; col < grid.cols(); ++col) {
    for (int row = 0; row < grid.rows(); ++row) {
      const JointVector q = grid.centre(Cell{col, row});
      bool hit = false;
      const ArmPose pose = forwardKinematics(s.robot, q);
      for (const Shape& c : s.obstacles) {
        if (configurationMargin(s.robot, pose, c, s.clearance) < 0.0) {
          hit = true;
          break;
        }
      }
      (*out)[grid.index(Cell{col, row})] = hit;
    }
  }
}

bool sameCost(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a)); }

}  // namespace

// ---------------------------------------------------------------------------------------------

Json runScaraChild(const Problem& pr, bool quick) {
  Json rows = Json::array();
  const Scenario& s = pr.scenario;
  const PlannerConfig cfg = configOf(s, CellMode::kConservative);
  // The phases are timed with deferral off, so that the C-space is built in setObstacles and
  // the search is only the search; end to end is timed both ways (deferral is the default).
  PlannerConfig eager = cfg;
  eager.deferred_cspace = false;
  Planner<> planner;
  PathResult<> res;

  struct PhaseClock {
    Clock::time_point begin, end, path;
    static void on(void* ctx, PlanPhase p) {
      auto* self = static_cast<PhaseClock*>(ctx);
      const auto now = Clock::now();
      if (p == PlanPhase::kSearchBegin) self->begin = now;
      if (p == PlanPhase::kSearchEnd) self->end = now;
      if (p == PlanPhase::kPathEnd) self->path = now;
    }
  } clock;
  PlanHooks hooks;
  hooks.on_phase = &PhaseClock::on;
  hooks.ctx = &clock;

  // Warm-up and sizes.
  if (planner.configure(eager) != Status::kOk) die(pr, "configure failed");
  const std::size_t cells = planner.grid().cellCount();
  const RepeatPolicy policy = policyFor(cells, quick);

  std::vector<double> cs, se, pa, e2e;
  Status st = Status::kOk;
  auto body = [&]() {
    const auto t0 = Clock::now();
    Status a = planner.configure(eager);
    Status b = planner.setObstacles(s.obstacles.data(), s.obstacles.size());
    const auto t1 = Clock::now();
    st = planner.plan(s.start, *s.goal, &res, hooks);
    const auto t2 = Clock::now();
    if (a != Status::kOk || b != Status::kOk || st != Status::kOk) die(pr, std::string("planning failed: ") + toKey(st));
    cs.push_back(msBetween(t0, t1));
    se.push_back(msBetween(clock.begin, clock.end));
    pa.push_back(msBetween(clock.end, clock.path));
    e2e.push_back(msBetween(t0, t2));
    return e2e.back();
  };
  repeat(policy, body);
  for (auto* v : {&cs, &se, &pa, &e2e}) v->erase(v->begin());  // the warm-up

  // End to end as configured by default: setObstacles only marks columns, plan() rasterises
  // those the query can need.
  Planner<> lazy;
  PathResult<> lres;
  std::size_t lazy_columns = 0;
  std::vector<double> le2e = repeat(policy, [&]() {
    const auto t0 = Clock::now();
    Status a = lazy.configure(cfg);
    Status b = lazy.setObstacles(s.obstacles.data(), s.obstacles.size());
    Status c = lazy.plan(s.start, *s.goal, &lres);
    const auto t1 = Clock::now();
    if (a != Status::kOk || b != Status::kOk || c != Status::kOk) die(pr, std::string("planning failed: ") + toKey(c));
    lazy_columns = lazy.obstacleMap().columnsRasterized();
    return msBetween(t0, t1);
  });
  const std::size_t eager_columns = planner.obstacleMap().columnsRasterized();

  const Stats search = statsOf(se);
  Json r = makeRow(pr, "scara", "cspace");
  setTimes(&r, statsOf(cs));
  r["cells"] = cells;
  r["note"] = "conservative cells (closed cell collision-free); configure + setObstacles, deferral off (" +
              std::to_string(eager_columns) + " columns x circles)";
  rows.push_back(r);
  r = makeRow(pr, "scara", "search");
  setTimes(&r, search);
  r["expanded"] = res.expanded;
  r["scanned"] = res.scanned;
  r["ns_per_expansion"] = jnum(search.median * 1e6 / static_cast<double>(res.expanded));
  r["cost_deg"] = deg(res.cost);
  r["cells"] = cells;
  r["note"] = std::string("the default search (") + toString(res.algorithm) + ", " + std::to_string(res.scanned) +
              " cells scanned) on the conservative grid";
  rows.push_back(r);
  r = makeRow(pr, "scara", "path");
  setTimes(&r, statsOf(pa));
  r["length_deg"] = deg(res.length);
  r["note"] = std::to_string(res.waypoints.size()) + " waypoints";
  rows.push_back(r);
  r = makeRow(pr, "scara", "end_to_end");
  setTimes(&r, statsOf(le2e));
  r["expanded"] = lres.expanded;
  r["cost_deg"] = deg(lres.cost);
  r["length_deg"] = deg(lres.length);
  r["cells"] = cells;
  r["note"] = "configure + setObstacles + plan on a reused Planner, default options (deferred C-space: " +
              std::to_string(lazy_columns) + " of " + std::to_string(eager_columns) + " columns x circles rasterised)";
  rows.push_back(r);
  r = makeRow(pr, "scara", "end_to_end_eager");
  setTimes(&r, statsOf(e2e));
  r["expanded"] = res.expanded;
  r["cost_deg"] = deg(res.cost);
  r["length_deg"] = deg(res.length);
  r["cells"] = cells;
  r["note"] = "as end_to_end with deferral off: the sum of the cspace, search and path rows";
  rows.push_back(r);

  // The same search with plain A* (SearchAlgorithm::kAStar): every reached cell is expanded.
  {
    PlannerConfig acfg = eager;
    acfg.search.algorithm = SearchAlgorithm::kAStar;
    Planner<> astar;
    if (astar.configure(acfg) != Status::kOk ||
        astar.setObstacles(s.obstacles.data(), s.obstacles.size()) != Status::kOk)
      die(pr, "A* configure failed");
    PathResult<> ares;
    const std::vector<double> t = repeat(policy, [&]() {
      if (astar.plan(s.start, *s.goal, &ares, hooks) != Status::kOk) die(pr, "A* planning failed");
      return msBetween(clock.begin, clock.end);
    });
    const Stats as = statsOf(t);
    r = makeRow(pr, "scara", "search_astar");
    setTimes(&r, as);
    r["expanded"] = ares.expanded;
    r["ns_per_expansion"] = jnum(as.median * 1e6 / static_cast<double>(ares.expanded));
    r["cost_deg"] = deg(ares.cost);
    r["cells"] = cells;
    r["note"] = "plain A* (search: astar) on the conservative grid, same open list";
    rows.push_back(r);
  }

  // C-space in centre mode: like for like with the per-cell test.
  {
    ObstacleMap<> map;
    const GridGeometry grid = planner.grid();
    CSpaceOptions opt;
    opt.mode = CellMode::kCenter;
    opt.clearance = s.clearance;
    std::vector<double> t = repeat(policy, [&]() {
      const auto t0 = Clock::now();
      Status a = map.configure(s.robot, grid, opt);
      Status b = map.assign(s.obstacles.data(), s.obstacles.size());
      const auto t1 = Clock::now();
      if (a != Status::kOk || b != Status::kOk) die(pr, "centre C-space failed");
      return msBetween(t0, t1);
    });
    r = makeRow(pr, "scara", "cspace_center");
    setTimes(&r, statsOf(t));
    r["cells"] = cells;
    r["note"] = "centre cells (same cell test as the per-cell baseline), closed form per column";
    rows.push_back(r);
  }

  // Incremental update: move one circle by 1 cm and back; each move re-rasterises only the
  // columns of the old and the new footprint.
  {
    auto& map = planner.obstacleMap();
    if (planner.setObstacles(s.obstacles.data(), s.obstacles.size()) != Status::kOk) die(pr, "obstacles");
    const CircleObstacle c0 = s.obstacles.front().circle;
    CircleObstacle c1 = c0;
    c1.x += 0.01;
    bool there = false;
    const std::size_t cols0 = map.columnsRasterized();
    std::size_t moves = 0;
    std::vector<double> t = repeat(policy, [&]() {
      const auto t0 = Clock::now();
      Status a = map.move(0, there ? c0 : c1);
      const auto t1 = Clock::now();
      if (a != Status::kOk) die(pr, "move failed");
      there = !there;
      ++moves;
      return msBetween(t0, t1);
    });
    r = makeRow(pr, "scara", "cspace_move_one");
    setTimes(&r, statsOf(t));
    r["cells"] = cells;
    r["note"] = "ObstacleMap::move of one circle by 1 cm; " +
                std::to_string((map.columnsRasterized() - cols0) / std::max<std::size_t>(moves, 1)) +
                " columns rasterised per move of " + std::to_string(planner.grid().cols());
    rows.push_back(r);
  }

#if SCARA_BENCH_HAVE_TRAJECTORY
  // The whole pipeline with the default options of each layer (as scara_plan uses them):
  // C-space + search + path, then shortenPath, blendPath, timeParameterize.
  {
    Buffer<JointVector, 0> shortened;
    BlendedPath<> blended;
    Trajectory<> trajectory;
    ShortcutStats sh_stats;
    BlendStats bl_stats;
    const JointLimits limits;
    Buffer<TrajectoryState, 0> samples;
    std::vector<double> sh, bl, tp, sa, all;
    std::string failed;
    repeat(policy, [&]() {
      const auto t0 = Clock::now();
      Status a = planner.configure(cfg);
      Status b = planner.setObstacles(s.obstacles.data(), s.obstacles.size());
      Status c = planner.plan(s.start, *s.goal, &res);
      const auto t1 = Clock::now();
      const MapCollisionChecker<ObstacleMap<>> checker(planner.obstacleMap());  // circles only
      Status d = shortenPath(checker, res.waypoints, ShortcutOptions{}, &shortened, &sh_stats);
      const auto t2 = Clock::now();
      Status e = d == Status::kOk ? blendPath(checker, shortened, BlendOptions{}, &blended, &bl_stats) : d;
      const auto t3 = Clock::now();
      Status f = e == Status::kOk ? timeParameterize(blended, limits, TimingOptions{}, &trajectory) : e;
      const auto t4 = Clock::now();
      // Sampling (as the ROS node sends it, every 4 ms), timed apart: not part of `pipeline`.
      Status g = f == Status::kOk ? sampleTrajectory(trajectory, 0.004, &samples) : f;
      const auto t5 = Clock::now();
      if (a != Status::kOk || b != Status::kOk || c != Status::kOk) die(pr, "planning failed");
      if (g != Status::kOk)
        failed = std::string(d != Status::kOk ? "shortening" : e != Status::kOk ? "blending" : f != Status::kOk ? "timing" : "sampling") +
                 ": " + toKey(g);
      sh.push_back(msBetween(t1, t2));
      bl.push_back(msBetween(t2, t3));
      tp.push_back(msBetween(t3, t4));
      sa.push_back(msBetween(t4, t5));
      all.push_back(msBetween(t0, t4));
      return all.back();
    });
    for (auto* v : {&sh, &bl, &tp, &sa, &all}) v->erase(v->begin());
    const std::string status = failed.empty() ? "ok" : "failed";
    r = makeRow(pr, "scara", "shorten");
    setTimes(&r, statsOf(sh));
    r["length_deg"] = deg(sh_stats.output_length);
    r["status"] = status;
    r["note"] = "shortenPath, default ShortcutOptions: " + std::to_string(sh_stats.input_points) + " -> " +
                std::to_string(sh_stats.output_points) + " points, " + std::to_string(sh_stats.checks) +
                " certified checks" + (failed.empty() ? "" : "; FAILED " + failed);
    rows.push_back(r);
    r = makeRow(pr, "scara", "blend");
    setTimes(&r, statsOf(bl));
    r["status"] = status;
    r["note"] = "blendPath, default BlendOptions: " + std::to_string(bl_stats.blended) + " of " +
                std::to_string(bl_stats.corners) + " corners blended";
    rows.push_back(r);
    r = makeRow(pr, "scara", "time_parameterise");
    setTimes(&r, statsOf(tp));
    r["status"] = status;
    r["note"] = "timeParameterize, default JointLimits: trajectory of " + std::to_string(trajectory.duration()) + " s";
    rows.push_back(r);
    r = makeRow(pr, "scara", "sample");
    setTimes(&r, statsOf(sa));
    r["status"] = status;
    r["note"] = "sampleTrajectory every 0.004 s (the ROS node's default): " + std::to_string(samples.size()) +
                " samples; not part of the pipeline row";
    rows.push_back(r);
    r = makeRow(pr, "scara", "pipeline");
    setTimes(&r, statsOf(all));
    r["cost_deg"] = deg(res.cost);
    r["length_deg"] = deg(sh_stats.output_length);
    r["status"] = status;
    r["note"] = "C-space + search + path + shorten + blend + time parameterisation";
    rows.push_back(r);
  }
#else
  // Built without the trajectory layer: its rows say so.
  rows.push_back(notMeasured(pr, "shorten", "layer not available (include/scara_planner/shortcut.hpp)"));
  rows.push_back(notMeasured(pr, "time_parameterise", "layer not available (include/scara_planner/trajectory.hpp)"));
  rows.push_back(notMeasured(pr, "pipeline", "layer not available (needs shortening and time parameterisation)"));
#endif
  return rows;
}

Json runScaraFreshChild(const Problem& pr, bool quick) {
  Json rows = Json::array();
  const Scenario& s = pr.scenario;
  const PlannerConfig cfg = configOf(s, CellMode::kConservative);
  PathResult<> res;
  GridGeometry grid;
  {
    Planner<> p;
    if (p.configure(cfg) != Status::kOk) die(pr, "configure failed");
    grid = p.grid();
  }
  const RepeatPolicy policy = policyFor(grid.cellCount(), quick);
  // A new Planner each time: allocation and the first touch of its memory included. Its own
  // child, so that its peak RSS is one planner's (the reused planner of runScaraChild is gone).
  std::vector<double> fresh = repeat(policy, [&]() {
    const auto t0 = Clock::now();
    auto p = std::make_unique<Planner<>>();
    Status a = p->configure(cfg);
    Status b = p->setObstacles(s.obstacles.data(), s.obstacles.size());
    Status c = p->plan(s.start, *s.goal, &res);
    const auto t1 = Clock::now();
    if (a != Status::kOk || b != Status::kOk || c != Status::kOk) die(pr, std::string("planning failed: ") + toKey(c));
    return msBetween(t0, t1);
  });
  Json r = makeRow(pr, "scara", "end_to_end_fresh");
  setTimes(&r, statsOf(fresh));
  r["expanded"] = res.expanded;
  r["cost_deg"] = deg(res.cost);
  r["length_deg"] = deg(res.length);
  r["cells"] = grid.cellCount();
  r["note"] = "new Planner + configure + setObstacles + plan each time (allocation, first touch of memory)";
  rows.push_back(r);
  return rows;
}

Json runBoostChild(const Problem& pr, bool quick) {
  Json rows = Json::array();
  SharedGrid sg = makeSharedGrid(pr, true);
  const GridGeometry& grid = sg.grid;
  const std::size_t n = grid.cellCount();
  const RepeatPolicy policy = policyFor(n, quick);
  BoostMaps maps(n);

  // 1. Search on the planner's conservative grid: the search-against-search comparison.
  {
    const BoostGrid g = boostGridOf(grid, sg.blocked_bytes.data(), sg.costs);
    BoostResult br;
    std::vector<double> t = repeat(policy, [&]() {
      const auto t0 = Clock::now();
      br = boostAstar(g, sg.start, sg.goal, &maps);
      const auto t1 = Clock::now();
      if (!br.found) die(pr, "Boost finds no path");
      return msBetween(t0, t1);
    });
    const Stats st = statsOf(t);
    Json r = makeRow(pr, "boost", "search");
    setTimes(&r, st);
    r["expanded"] = br.examined;
    r["ns_per_expansion"] = jnum(st.median * 1e6 / static_cast<double>(br.examined));
    r["cost_deg"] = deg(br.cost);
    r["cells"] = n;
    r["note"] = "astar_search (implicit grid graph, caller-owned maps) on the planner's conservative grid";
    rows.push_back(r);
  }

  // 2. End to end the straightforward way: per-cell C-space (centre test), then astar_search.
  {
    std::vector<std::uint8_t> blocked;
    std::vector<double> cs, se, e2e;
    BoostResult br;
    repeat(policy, [&]() {
      const auto t0 = Clock::now();
      perCellCSpace(pr.scenario, grid, &blocked);
      const auto t1 = Clock::now();
      const BoostGrid g = boostGridOf(grid, blocked.data(), sg.costs);
      br = boostAstar(g, sg.start, sg.goal, &maps);
      const auto t2 = Clock::now();
      cs.push_back(msBetween(t0, t1));
      se.push_back(msBetween(t1, t2));
      e2e.push_back(msBetween(t0, t2));
      return e2e.back();
    });
    for (auto* v : {&cs, &se, &e2e}) v->erase(v->begin());

    // Cross-checks on the centre grid: the planner's closed-form kCenter C-space should equal
    // the per-cell test, and the planner's A* must find Boost's cost on the per-cell grid.
    ObstacleMap<> map;
    CSpaceOptions opt;
    opt.mode = CellMode::kCenter;
    opt.clearance = pr.scenario.clearance;
    if (map.configure(pr.scenario.robot, grid, opt) != Status::kOk ||
        map.assign(pr.scenario.obstacles.data(), pr.scenario.obstacles.size()) != Status::kOk)
      die(pr, "centre map failed");
    std::size_t mismatched = 0;
    for (std::size_t i = 0; i < n; ++i) mismatched += map.blocked(static_cast<CellIndex>(i)) != (blocked[i] != 0);
    std::string cost_check = "no path on the per-cell grid";
    std::string status = "ok";
    if (br.found) {
      SearchWorkspace<> ws;
      auto is_blocked = [&](CellIndex c) { return blocked[c] != 0; };
      const SearchResult ours =
          aStar(grid, is_blocked, AnyMoveAllowed{}, sg.start, sg.goal, sg.costs, SearchOptions{}, StopPredicate{}, &ws);
      if (ours.status != Status::kOk || !sameCost(ours.cost, br.cost)) {
        status = "COST_MISMATCH";
        cost_check = "COST MISMATCH on the per-cell grid: planner A* " + std::to_string(deg(ours.cost)) +
                     " deg vs Boost " + std::to_string(deg(br.cost)) + " deg";
      } else {
        cost_check = "planner A* finds the same cost on this grid";
      }
    }
    Json r = makeRow(pr, "boost", "cspace_per_cell");
    setTimes(&r, statsOf(cs));
    r["cells"] = n;
    r["note"] = "per-cell test of each centre against each circle; differs from scara kCenter in " +
                std::to_string(mismatched) + " cells";
    rows.push_back(r);
    r = makeRow(pr, "boost", "search_center");
    const Stats st = statsOf(se);
    setTimes(&r, st);
    r["expanded"] = br.examined;
    r["ns_per_expansion"] = jnum(st.median * 1e6 / static_cast<double>(std::max<std::size_t>(br.examined, 1)));
    r["cost_deg"] = br.found ? jnum(deg(br.cost)) : Json(nullptr);
    r["status"] = status;
    r["note"] = "astar_search on the per-cell (centre) grid; " + cost_check;
    rows.push_back(r);
    r = makeRow(pr, "boost", "end_to_end");
    setTimes(&r, statsOf(e2e));
    r["cost_deg"] = br.found ? jnum(deg(br.cost)) : Json(nullptr);
    r["note"] = "per-cell C-space + astar_search (centre cells; no path extraction)";
    rows.push_back(r);
  }
  return rows;
}

Json runFloodChild(const Problem& pr, bool quick) {
  Json rows = Json::array();
  SharedGrid sg = makeSharedGrid(pr, false);
  const GridGeometry& grid = sg.grid;
  const std::size_t n = grid.cellCount();
  const auto& map = sg.planner->cspace();
  const std::uint64_t* bits = map.bits();
  std::vector<std::uint32_t> queue(n);
  std::vector<std::uint64_t> seen((n + 63) / 64);
  const int cols = grid.cols(), rows_n = grid.rows();
  std::size_t reached = 0;
  // Breadth-first over the same 8-neighbourhood: each reachable free cell is enqueued once.
  auto fill = [&]() {
    std::fill(seen.begin(), seen.end(), 0);
    std::size_t head = 0, tail = 0;
    queue[tail++] = sg.start;
    seen[sg.start >> 6] |= 1ull << (sg.start & 63);
    while (head < tail) {
      const std::uint32_t p = queue[head++];
      const int col = static_cast<int>(p / static_cast<std::uint32_t>(rows_n));
      const int row = static_cast<int>(p - static_cast<std::uint32_t>(col) * rows_n);
      for (int k = 0; k < 8; ++k) {
        const int nc = col + kBenchDirCol[k], nr = row + kBenchDirRow[k];
        if (nc < 0 || nc >= cols || nr < 0 || nr >= rows_n) continue;
        const std::uint32_t q = static_cast<std::uint32_t>(nc) * rows_n + nr;
        const std::uint64_t bit = 1ull << (q & 63);
        if ((bits[q >> 6] | seen[q >> 6]) & bit) continue;
        seen[q >> 6] |= bit;
        queue[tail++] = q;
      }
    }
    reached = tail;
  };
  std::vector<double> t = repeat(policyFor(n, quick), [&]() {
    const auto t0 = Clock::now();
    fill();
    const auto t1 = Clock::now();
    return msBetween(t0, t1);
  });
  const Stats st = statsOf(t);
  Json r = makeRow(pr, "flood_fill", "sweep");
  setTimes(&r, st);
  r["expanded"] = reached;
  r["ns_per_expansion"] = jnum(st.median * 1e6 / static_cast<double>(reached));
  r["cells"] = n;
  r["note"] = "BFS from the start cell over every reachable free cell (the floor for a full sweep)";
  rows.push_back(r);
  return rows;
}

Json runDijkstraChild(const Problem& pr, bool quick) {
  Json rows = Json::array();
  SharedGrid sg = makeSharedGrid(pr, false);
  const GridGeometry& grid = sg.grid;
  const std::size_t n = grid.cellCount();
  const auto& map = sg.planner->cspace();
  double cost[8];
  moveCostArray(sg.costs, cost);
  const int cols = grid.cols(), rows_n = grid.rows();
  auto free = [&](int c, int r) {
    return c >= 0 && c < cols && r >= 0 && r < rows_n && !map.blocked(static_cast<CellIndex>(c) * rows_n + r);
  };
  std::vector<double> dist(n);
  std::vector<std::uint8_t> done(n);
  double found = std::numeric_limits<double>::infinity();
  std::size_t settled = 0;
  // Textbook Dijkstra with a binary heap and lazy deletion; no heuristic, no tie rules.
  auto run = [&]() {
    std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
    std::fill(done.begin(), done.end(), 0);
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    dist[sg.start] = 0.0;
    open.push({0.0, sg.start});
    settled = 0;
    found = std::numeric_limits<double>::infinity();
    while (!open.empty()) {
      const auto [d, p] = open.top();
      open.pop();
      if (done[p]) continue;
      done[p] = 1;
      ++settled;
      if (p == sg.goal) {
        found = d;
        return;
      }
      const int col = static_cast<int>(p / static_cast<std::uint32_t>(rows_n));
      const int row = static_cast<int>(p - static_cast<std::uint32_t>(col) * rows_n);
      for (int k = 0; k < 8; ++k) {
        const int nc = col + kBenchDirCol[k], nr = row + kBenchDirRow[k];
        if (!free(nc, nr)) continue;
        const std::uint32_t q = static_cast<std::uint32_t>(nc) * rows_n + nr;
        const double nd = d + cost[k];
        if (nd < dist[q]) {
          dist[q] = nd;
          open.push({nd, q});
        }
      }
    }
  };
  RepeatPolicy policy = policyFor(n, quick);
  policy.max_reps = std::min(policy.max_reps, 7);
  policy.min_reps = std::min(policy.min_reps, 3);
  std::vector<double> t = repeat(policy, [&]() {
    const auto t0 = Clock::now();
    run();
    const auto t1 = Clock::now();
    return msBetween(t0, t1);
  });
  const Stats st = statsOf(t);
  Json r = makeRow(pr, "dijkstra", "search");
  setTimes(&r, st);
  r["expanded"] = settled;
  r["ns_per_expansion"] = jnum(st.median * 1e6 / static_cast<double>(std::max<std::size_t>(settled, 1)));
  r["cost_deg"] = std::isfinite(found) ? Json(deg(found)) : Json(nullptr);
  r["cells"] = n;
  r["note"] = "reference for the optimal cost: plain Dijkstra, std::priority_queue, lazy deletion";
  if (!std::isfinite(found)) r["status"] = "no_path";
  rows.push_back(r);
  return rows;
}

}  // namespace scara_bench
