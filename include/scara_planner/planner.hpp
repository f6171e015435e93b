// The facade that wires the pieces: robot + grid -> obstacle map (C-space) -> A* -> path.
// Configure once, update obstacles incrementally, plan many times. MaxCells / MaxObstacles > 0
// give fully static storage: after configure() nothing in the planner allocates (with a
// fixed-size PathResult, plan() allocates nothing either); MaxOpen bounds the cells a search
// holds open at once (see SearchWorkspace). doc/firmware.md lists the bytes of each part.
#pragma once

#include <algorithm>
#include <cstdlib>

#include "scara_planner/astar.hpp"
#include "scara_planner/jump_point.hpp"
#include "scara_planner/obstacle_map.hpp"
#include "scara_planner/path.hpp"

namespace scara_planner {

/// What a grid path's cost measures (PlannerConfig::cost).
enum class CostModel : std::uint8_t {
  kJointDistance,  ///< Euclidean joint-space length (radians)
  kMotionTime,     ///< max(|dq1| / v1, |dq2| / v2): both joints move at once (seconds)
};

/// "joint_distance" or "motion_time", as the CLI, the scenario files and the ROS parameter spell it.
constexpr const char* toString(CostModel c) { return c == CostModel::kJointDistance ? "joint_distance" : "motion_time"; }

/// Everything Planner::configure needs: the arm, the grid step, the C-space, search and cost
/// options, and whether the C-space is deferred.
struct PlannerConfig {
  Robot robot;  ///< the arm: link lengths and radii, joint limits (the grid spans them)
  /// Grid step per joint, radians; the grid spans the robot's joint limits.
  std::array<double, 2> step{degToRad(6.0), degToRad(6.0)};
  CSpaceOptions cspace;  ///< cell rule, clearance and rounding allowance of the C-space
  SearchOptions search;  ///< algorithm, corner rule, budget of the search
  CostModel cost = CostModel::kJointDistance;  ///< what a path's cost measures
  /// Joint speed limits used by kMotionTime, rad/s (> 0).
  std::array<double, 2> max_velocity{degToRad(360.0), degToRad(540.0)};
  /// Rasterise lazily: obstacle changes only mark columns pending, and plan() rasterises the
  /// columns a query can need (see Planner::plan). Same paths and costs either way; off, every
  /// change is rasterised at once (setObstacles() then costs what plan() saves).
  bool deferred_cspace = true;
};

/// Phases reported to PlanHooks::on_phase so that callers can time them (the core has no clock).
enum class PlanPhase : std::uint8_t { kSearchBegin, kSearchEnd, kPathEnd };

/// Blocking on top of the obstacle map, for bodies the map does not model (the tool of
/// third_axis.hpp). Every test must be conservative: a cell reported free holds no blocked
/// configuration (in centre mode: its centre is free), a motion reported free is free.
struct BlockingOverlay {
  void* ctx = nullptr;  ///< the overlay's state, passed to each test
  bool (*cell_blocked)(void* ctx, const Cell& cell) = nullptr;             ///< the whole closed cell
  bool (*configuration_blocked)(void* ctx, const JointVector& q) = nullptr;  ///< one configuration
  bool (*motion_blocked)(void* ctx, const JointVector& a, const JointVector& b) = nullptr;  ///< straight motion
};

/// The caller's hooks into plan(): a stop predicate, a callback at each PlanPhase and an
/// optional blocking overlay (with one, the search is A*: jump points read the map's bits).
struct PlanHooks {
  StopPredicate stop;  ///< polled during the search and the rasterisation plan() does; true ends it with kStopped
  const BlockingOverlay* overlay = nullptr;  ///< extra blocking; nullptr: the map alone
  void (*on_phase)(void* ctx, PlanPhase phase) = nullptr;  ///< called with ctx at each phase; nullptr: none
  void* ctx = nullptr;  ///< the caller's state, passed to on_phase
  /// Calls on_phase(ctx, p) when set.
  void phase(PlanPhase p) const {
    if (on_phase) on_phase(ctx, p);
  }
};

namespace detail {

/// The least obstacle-free cost (detail::OctileHeuristic: exact on a free grid) from cell s to
/// cell g through a cell of column col of a grid with `rows` rows. As a function of the row it
/// is convex and piecewise linear with its kinks at the rows of s and g and one column distance
/// away from them, so the least is at one of those (clamped to the grid). It does not decrease
/// as col moves away from the columns of s and g.
inline double detourCost(const MoveCosts& costs, const Cell& s, const Cell& g, int col, int rows) {
  const OctileHeuristic hs{s.col, s.row, costs.along_q1, costs.along_q2, costs.diagonal};
  const OctileHeuristic hg{g.col, g.row, costs.along_q1, costs.along_q2, costs.diagonal};
  const int ds = std::abs(col - s.col), dg = std::abs(col - g.col);
  const int candidates[6] = {s.row, s.row - ds, s.row + ds, g.row, g.row - dg, g.row + dg};
  double best = std::numeric_limits<double>::infinity();
  for (int r : candidates) {
    r = r < 0 ? 0 : (r > rows - 1 ? rows - 1 : r);
    best = std::min(best, hs(col, r) + hg(col, r));
  }
  return best;
}

}  // namespace detail

/// The facade that wires the layers: configure() once, then setObstacles() (or add / move /
/// remove through obstacleMap()), then plan() from a start to a goal configuration. Owns the
/// ObstacleMap and the SearchWorkspace; with MaxCells and MaxObstacles > 0 every buffer is
/// static and planning never allocates. MaxOpen: the open-list bound of a fixed-size search
/// (see SearchWorkspace); MaxVertices: the polygon capacity of each obstacle (0 = circles
/// only, or 3..64; 64 for a growable map, 0 for a fixed-size one unless given).
template <std::size_t MaxCells = 0, std::size_t MaxObstacles = 0, std::size_t MaxOpen = defaultOpenCapacity(MaxCells),
          std::size_t MaxVertices = defaultVertexCapacity(MaxObstacles)>
class Planner {
 public:
  using Map = ObstacleMap<MaxCells, MaxObstacles, MaxVertices>;  ///< the obstacle map type
  using ShapeType = typename Map::ShapeType;  ///< the obstacle value type setObstacles() takes
  using Workspace = SearchWorkspace<MaxCells, MaxOpen>;  ///< the search state type
  /// A result that holds a path over every cell; plan() takes a PathResult of any capacity.
  using Result = PathResult<MaxCells>;

  /// Validates and applies the configuration; removes all obstacles. kInvalidRobot,
  /// kInvalidGrid, kInvalidArgument (also: SearchAlgorithm::kJumpPoint where it does not
  /// apply, i.e. no corner cutting, move costs outside its rule, or centre cells in a
  /// fixed-size planner), kCapacityExceeded. With centre cells, jump point search runs first
  /// and its path is kept when every move of it passes the move check (it is optimal then);
  /// otherwise A* with the checks decides.
  [[nodiscard]] Status configure(const PlannerConfig& config) {
    configured_ = false;
    Status s = validate(config.robot);
    if (s != Status::kOk) return s;
    GridSpec spec = GridSpec::fromRobot(config.robot, 0.0);
    spec.step = config.step;
    GridGeometry grid;
    s = GridGeometry::make(spec, &grid);
    if (s != Status::kOk) return s;
    if (MaxCells != 0 && grid.cellCount() > MaxCells) return Status::kCapacityExceeded;
    if (config.cost == CostModel::kMotionTime) {
      for (double v : config.max_velocity)
        if (!isFinite(v) || !(v > 0.0)) return Status::kInvalidArgument;
      // A speed so small that a path over every cell would cost more than a double holds
      // (e.g. a denormal) would make every cost +inf and the search meaningless.
      const double worst = std::max(grid.step(0) / config.max_velocity[0], grid.step(1) / config.max_velocity[1]);
      if (!isFinite(worst * static_cast<double>(grid.cellCount()))) return Status::kInvalidArgument;
    }
    s = map_.configure(config.robot, grid, config.cspace);
    if (s != Status::kOk) return s;
    map_.setDeferred(config.deferred_cspace);
    s = workspace_.reserve(grid.cellCount());
    if (s != Status::kOk) return s;
    const double s1 = grid.step(0), s2 = grid.step(1);
    MoveCosts costs;
    if (config.cost == CostModel::kJointDistance) {
      costs = MoveCosts{s1, s2, std::sqrt(s1 * s1 + s2 * s2)};
    } else {
      const double t1 = s1 / config.max_velocity[0], t2 = s2 / config.max_velocity[1];
      costs = MoveCosts{t1, t2, t1 > t2 ? t1 : t2};
    }
    // Centre cells take jump points in growable planners (fixed-size ones keep A*: no second
    // search in the firmware's flash).
    const bool jump_ok = jumpPointApplies(costs, config.search.corner_cutting) &&
                         (MaxCells == 0 || config.cspace.mode == CellMode::kConservative);
    if (config.search.algorithm == SearchAlgorithm::kJumpPoint && !jump_ok) return Status::kInvalidArgument;
    use_jump_point_ = jump_ok && config.search.algorithm != SearchAlgorithm::kAStar;
    if (use_jump_point_) {
      s = workspace_.reserveJumpPoint(static_cast<std::size_t>(grid.cols()), static_cast<std::size_t>(grid.rows()));
      if (s != Status::kOk) return s;
    }
    config_ = config;
    costs_ = costs;
    configured_ = true;
    return Status::kOk;
  }

  /// True after a successful configure().
  bool configured() const { return configured_; }
  /// The configuration last applied.
  const PlannerConfig& config() const { return config_; }
  /// The grid of that configuration.
  const GridGeometry& grid() const { return map_.grid(); }
  /// The move costs of that configuration's cost model.
  const MoveCosts& moveCosts() const { return costs_; }
  /// The search plan() runs: kJumpPoint or kAStar (kAuto resolved at configure()).
  SearchAlgorithm searchAlgorithm() const { return use_jump_point_ ? SearchAlgorithm::kJumpPoint : SearchAlgorithm::kAStar; }
  /// The search state of the last plan() (costs, parents, jump point copies), read-only.
  const Workspace& workspace() const { return workspace_; }
  /// The exact C-space, to read cells (blocked(), bits(), blockedCount()): every column that
  /// deferral left pending is rasterised first, so the cells are exact. Not safe to call from
  /// two threads at once while columns are pending.
  const Map& cspace() const {
    map_.rasterizeAll();
    return map_;
  }
  /// The obstacles and the collision queries, as they stand: add / move / remove (deferred to
  /// the next plan() or cspace()), configurationFree, motionFree, clearanceAt, and what deferral
  /// left undone (pendingColumns(), columnsRasterized()). Nothing is rasterised; cells read here
  /// count pending columns as blocked, so read cells through cspace().
  Map& obstacleMap() { return map_; }
  /// As obstacleMap() above, read-only.
  const Map& obstacleMap() const { return map_; }

  /// Exchanges the obstacle map with `other`, which must have the same configuration
  /// (ObstacleMap::sameConfiguration; make it with configure(robot(), grid(), options()) of
  /// obstacleMap()): kInvalidArgument otherwise, and nothing changes. Lets a caller build and
  /// prepare() a new obstacle set apart, while this planner goes on planning against the
  /// current one, and then switch to it at once. The map keeps this planner's deferral setting.
  [[nodiscard]] Status swapObstacleMap(Map& other) {
    if (!configured_) return Status::kNotConfigured;
    if (!map_.sameConfiguration(other)) return Status::kInvalidArgument;
    map_.swap(other);
    map_.setDeferred(config_.deferred_cspace);  // the planner's setting, whatever other's was
    return Status::kOk;
  }

  /// Replaces every obstacle (full C-space rebuild, or with deferral only the bookkeeping):
  /// circles, or shapes (BasicShape of any capacity: circles, polygons, boxes, a keep-in
  /// fence). See ObstacleMap::assign.
  [[nodiscard]] Status setObstacles(const CircleObstacle* circles, std::size_t n, std::size_t* bad_index = nullptr) {
    if (!configured_) return Status::kNotConfigured;
    return map_.assign(circles, n, bad_index);
  }
  /// The same for shapes (circles, polygons, boxes, a fence).
  template <std::size_t V>
  [[nodiscard]] Status setObstacles(const BasicShape<V>* shapes, std::size_t n, std::size_t* bad_index = nullptr) {
    if (!configured_) return Status::kNotConfigured;
    return map_.assign(shapes, n, bad_index);
  }

  /// Plans from `start` to `goal` (radians, any configurations inside the limits). The path
  /// runs start -> start cell centre -> ... -> goal cell centre -> goal, every piece
  /// collision-free. Statuses: kOk, kInvalidArgument, kNotConfigured, kStartOutOfLimits,
  /// kGoalOutOfLimits, kStartInCollision, kGoalInCollision, kStartCellBlocked,
  /// kGoalCellBlocked, kNoPath (with reachable_cells), kBudgetExhausted, kStopped,
  /// kCapacityExceeded (more than MaxOpen cells open at once, or a path of more cells than
  /// `out` holds: PathResult<P> holds P cells and P + 2 waypoints).
  ///
  /// With deferral (PlannerConfig::deferred_cspace), pending columns read as blocked, so a
  /// search never enters one. plan() first rasterises the columns of the start and goal cells,
  /// those between them and a margin (all columns if that is half of them or more). A path
  /// found then is optimal if every path through a pending column costs more, which
  /// detail::detourCost of the nearest pending column either side bounds (the octile
  /// heuristic is exact on a free grid). Otherwise plan() rasterises every column that bound
  /// does not rule out (all of them after kNoPath) and searches again; the second result is
  /// then optimal (a third search, after all columns, only if rounding made the bound fail
  /// again). expanded and scanned count every search; searches says how many ran.
  template <std::size_t MaxPathCells>
  [[nodiscard]] Status plan(const JointVector& start, const JointVector& goal, PathResult<MaxPathCells>* out,
                            const PlanHooks& hooks = PlanHooks{}) {
    out->waypoints.clear();
    out->cell_ids.clear();
    out->cost = out->length = std::numeric_limits<double>::infinity();
    out->expanded = out->reachable_cells = out->scanned = out->searches = 0;
    out->start_cell = out->goal_cell = 0;
    out->status = checkEndpoints(start, goal, out, hooks);
    if (out->status != Status::kOk) return out->status;
    const GridGeometry& grid = map_.grid();
    const CellIndex s = grid.index(start_cell_), g = grid.index(goal_cell_);

    hooks.phase(PlanPhase::kSearchBegin);
    SearchResult sr = search(s, g, hooks);
    out->expanded = sr.expanded;
    out->scanned = sr.scanned;
    out->searches = 1;
    for (bool grown = false; map_.pendingColumns() != 0 && (sr.status == Status::kOk || sr.status == Status::kNoPath);
         grown = true) {
      // Relative slack: the found cost is a sum of many steps, the bound a few products.
      const double inf = std::numeric_limits<double>::infinity();
      const double bound = sr.status == Status::kOk ? sr.cost * (1.0 + 1e-9) : inf;
      if (sr.status == Status::kOk && pendingDetourCost() > bound) break;
      // Once grown, the bound holds but for rounding: then every column, so that this ends.
      if (!rasterizeDetours(grown ? inf : bound, hooks.stop)) {
        sr.status = Status::kStopped;
        break;
      }
      sr = search(s, g, hooks);
      out->expanded += sr.expanded;
      out->scanned += sr.scanned;
      ++out->searches;
    }
    hooks.phase(PlanPhase::kSearchEnd);
    out->algorithm = sr.algorithm;
    if (sr.status != Status::kOk) {
      if (sr.status == Status::kNoPath) out->reachable_cells = sr.reached;
      out->status = sr.status;
      return out->status;
    }
    // A fixed-size result receives the cells in its own storage (no scratch to size), and so
    // does any result of a fixed-size planner; a growable planner's growable result goes
    // through the planner's scratch, which is never zeroed.
    using Ids = decltype(out->cell_ids);
    CellIndex* cells;
    std::size_t capacity;
    if (Ids::kFixed || MaxCells != 0) {
      (void)out->cell_ids.resize(Ids::kFixed ? Ids::capacity() : grid.cellCount());
      cells = out->cell_ids.data();
      capacity = out->cell_ids.size();
    } else {
      (void)scratch_.reserve(grid.cellCount());
      cells = scratch_.data();
      capacity = grid.cellCount();
    }
    const std::size_t len = extractPath(grid, workspace_, g, cells, capacity);
    out->cell_ids.clear();
    // Only a full result makes the walk fail: the search ends at the goal, closed.
    bool fits = len > 0 && out->waypoints.pushBack(start);
    SCARA_PLANNER_ASSERT(fits || capacity < grid.cellCount());
    for (std::size_t i = 0; i < len && fits; ++i) {
      const Cell c = grid.cell(cells[i]);
      fits = out->cell_ids.pushBack(grid.id(c)) && appendDistinct(&out->waypoints, grid.centre(c), false);
    }
    fits = fits && appendDistinct(&out->waypoints, goal, true);
    if (!fits) {
      out->status = Status::kCapacityExceeded;
      return out->status;
    }
    out->cost = sr.cost;
    out->length = polylineLength(out->waypoints);
    out->status = Status::kOk;
    hooks.phase(PlanPhase::kPathEnd);
    return out->status;
  }

 private:
  SearchResult search(CellIndex s, CellIndex g, const PlanHooks& hooks) {
    const GridGeometry& grid = map_.grid();
    if (const BlockingOverlay* o = hooks.overlay) {
      auto blocked = [this, o, &grid](CellIndex c) { return map_.blocked(c) || o->cell_blocked(o->ctx, grid.cell(c)); };
      if (map_.options().mode == CellMode::kConservative)
        return aStar(grid, blocked, AnyMoveAllowed{}, s, g, costs_, config_.search, hooks.stop, &workspace_);
      auto move_ok = [this, o, &grid](CellIndex a, CellIndex b) {
        const JointVector qa = grid.centre(grid.cell(a)), qb = grid.centre(grid.cell(b));
        return map_.motionFree(qa, qb) && !o->motion_blocked(o->ctx, qa, qb);
      };
      return aStar(grid, blocked, move_ok, s, g, costs_, config_.search, hooks.stop, &workspace_);
    }
    const bool centre = map_.options().mode == CellMode::kCenter;
    if (use_jump_point_) {
      SearchResult jr = jumpPointSearch(grid, map_.bits(), map_.borderedBits(), map_.columnBands(), map_.revision(), s,
                                        g, costs_, config_.search, hooks.stop, &workspace_);
      // Centre cells: the search above lets every move between free cells, a relaxation of
      // the moves A* checks one by one, so its cost is a lower bound. When every move of its
      // path passes the check, that path is optimal; otherwise (and for no path, whose
      // component A* counts) A* decides.
      if constexpr (MaxCells == 0) {
        if (centre && jr.status != Status::kStopped && jr.status != Status::kCapacityExceeded &&
            !(jr.status == Status::kOk && jumpPathMovesFree(g))) {
          SearchResult ar = aStarWithMoveChecks(s, g, hooks);
          ar.expanded += jr.expanded;
          ar.scanned += jr.scanned;
          return ar;
        }
      }
      return jr;
    }
    if (centre) return aStarWithMoveChecks(s, g, hooks);
    auto blocked = [this](CellIndex c) { return map_.blocked(c); };
    return aStar(grid, blocked, AnyMoveAllowed{}, s, g, costs_, config_.search, hooks.stop, &workspace_);
  }

  /// The centre-cell move check: is the straight motion between the centres of cells a and b
  /// collision-free (certified)?
  bool centreMoveFree(CellIndex a, CellIndex b) const {
    const GridGeometry& grid = map_.grid();
    return map_.motionFree(grid.centre(grid.cell(a)), grid.centre(grid.cell(b)));
  }

  /// A* over the centre cells, every move checked (certified) as it is met.
  SearchResult aStarWithMoveChecks(CellIndex s, CellIndex g, const PlanHooks& hooks) {
    auto blocked = [this](CellIndex c) { return map_.blocked(c); };
    auto move_ok = [this](CellIndex a, CellIndex b) { return centreMoveFree(a, b); };
    return aStar(map_.grid(), blocked, move_ok, s, g, costs_, config_.search, hooks.stop, &workspace_);
  }

  /// After a jump point search that reached cell g: does every move of its path pass the
  /// centre-cell move check? Each straight run between two jump points is one straight joint
  /// motion, checked whole first and, if that is not proven, move by move.
  bool jumpPathMovesFree(CellIndex g) const {
    using Ws = Workspace;
    const GridGeometry& grid = map_.grid();
    const std::int64_t n2 = grid.rows();
    for (CellIndex c = g;;) {
      const std::uint8_t k = workspace_.parent(c);
      if (k == Ws::kNoParent) return true;
      const std::int64_t step = detail::kDirCol[k] * n2 + detail::kDirRow[k];
      const std::uint32_t len = workspace_.jumpLength(c);
      const CellIndex back = static_cast<CellIndex>(static_cast<std::int64_t>(c) - step * len);
      if (!centreMoveFree(back, c)) {
        if (len == 1) return false;
        for (std::uint32_t j = 0; j < len; ++j) {
          const CellIndex a = static_cast<CellIndex>(static_cast<std::int64_t>(back) + step * j);
          if (!centreMoveFree(a, static_cast<CellIndex>(static_cast<std::int64_t>(a) + step))) return false;
        }
      }
      c = back;
    }
  }

  double detourCost(int col) const { return detail::detourCost(costs_, start_cell_, goal_cell_, col, map_.grid().rows()); }

  /// The columns of the start and goal cells and those between them, which plan() rasterises
  /// before it searches; every pending column lies outside them.
  int spanFirst() const { return std::min(start_cell_.col, goal_cell_.col); }
  int spanLast() const { return std::max(start_cell_.col, goal_cell_.col); }

  /// A lower bound on the cost of any path through a pending column: the detour cost of the
  /// nearest pending column either side (detourCost grows away from the span).
  double pendingDetourCost() const {
    double c = std::numeric_limits<double>::infinity();
    const int below = map_.pendingAtOrBelow(spanFirst() - 1), above = map_.pendingAtOrAbove(spanLast() + 1);
    if (below >= 0) c = std::min(c, detourCost(below));
    if (above < map_.grid().cols()) c = std::min(c, detourCost(above));
    return c;
  }

  /// Rasterises every column whose detour cost is at most `bound` (all of them for +inf);
  /// false when `stop` fired first.
  bool rasterizeDetours(double bound, const StopPredicate& stop) {
    if (!(bound < std::numeric_limits<double>::infinity())) return map_.rasterize(0, map_.grid().cols() - 1, stop);
    int first = spanFirst(), last = spanLast();
    while (first > 0 && detourCost(first - 1) <= bound) --first;
    while (last < map_.grid().cols() - 1 && detourCost(last + 1) <= bound) ++last;
    return map_.rasterize(first, last, stop);
  }

  /// With deferral: rasterises the columns of every cell the start and the goal may be
  /// placed in, those between them, and a margin either side of a sixteenth of that span
  /// plus eight columns, so that a path with a small detour needs no second search; every
  /// column when those are half of them or more.
  bool rasterizeEndpointColumns(const JointVector& start, const JointVector& goal, const StopPredicate& stop) {
    if (map_.pendingColumns() == 0) return true;
    const GridGeometry& grid = map_.grid();
    Cell cand[4];
    int first = grid.cols(), last = -1;
    for (const JointVector* q : {&start, &goal}) {
      const int n = grid.cellsContaining(*q, cand);
      for (int i = 0; i < n; ++i) {
        first = std::min(first, cand[i].col);
        last = std::max(last, cand[i].col);
      }
    }
    if (last < first) return true;
    const int margin = 8 + (last - first) / 16;
    first = std::max(first - margin, 0);
    last = std::min(last + margin, grid.cols() - 1);
    // Where that is half the grid or more, a second search would cost more than the columns
    // left out save: all of them.
    if (2 * (last - first + 1) >= grid.cols()) return map_.rasterize(0, grid.cols() - 1, stop);
    return map_.rasterize(first, last, stop);
  }

  /// Appends q unless it repeats the last waypoint (within kSamePoint rad, far below any grid
  /// step); on a repeat, `exact` says q replaces it (the exact goal wins over its cell centre).
  template <typename Points>
  static bool appendDistinct(Points* pts, const JointVector& q, bool exact) {
    constexpr double kSamePoint = 1e-9;
    if (!pts->empty() && (pts->back() - q).template lpNorm<Eigen::Infinity>() <= kSamePoint) {
      if (exact) pts->back() = q;
      return true;
    }
    return pts->pushBack(q);
  }

  /// Picks a free cell holding q whose centre q can reach in a straight, free line.
  bool pickCell(const JointVector& q, Cell* out, const BlockingOverlay* o) const {
    const GridGeometry& grid = map_.grid();
    Cell cand[4];
    const int n = grid.cellsContaining(q, cand);
    for (int i = 0; i < n; ++i) {
      if (map_.blocked(cand[i]) || (o && o->cell_blocked(o->ctx, cand[i]))) continue;
      // In conservative mode the closed cell is free and convex, so the join is free.
      if (map_.options().mode == CellMode::kCenter &&
          (!map_.motionFree(q, grid.centre(cand[i])) || (o && o->motion_blocked(o->ctx, q, grid.centre(cand[i])))))
        continue;
      *out = cand[i];
      return true;
    }
    if (n > 0) *out = cand[0];
    return false;
  }

  template <typename R>
  Status checkEndpoints(const JointVector& start, const JointVector& goal, R* out, const PlanHooks& hooks) {
    const BlockingOverlay* o = hooks.overlay;
    if (!configured_) return Status::kNotConfigured;
    if (!start.allFinite() || !goal.allFinite()) return Status::kInvalidArgument;
    const Robot& robot = map_.robot();
    if (!robot.withinLimits(start)) return Status::kStartOutOfLimits;
    if (!robot.withinLimits(goal)) return Status::kGoalOutOfLimits;
    if (!map_.configurationFree(start) || (o && o->configuration_blocked(o->ctx, start))) return Status::kStartInCollision;
    if (!map_.configurationFree(goal) || (o && o->configuration_blocked(o->ctx, goal))) return Status::kGoalInCollision;
    if (!rasterizeEndpointColumns(start, goal, hooks.stop)) return Status::kStopped;
    const GridGeometry& grid = map_.grid();
    const bool start_ok = pickCell(start, &start_cell_, o);
    out->start_cell = grid.id(start_cell_);
    if (!start_ok) return Status::kStartCellBlocked;
    const bool goal_ok = pickCell(goal, &goal_cell_, o);
    out->goal_cell = grid.id(goal_cell_);
    if (!goal_ok) return Status::kGoalCellBlocked;
    return Status::kOk;
  }

  PlannerConfig config_{};
  mutable Map map_;  // mutable: cspace() rasterises pending columns
  Workspace workspace_;
  // Path cells of a growable planner's growable result, written before read: never zeroed.
  struct NoScratch {
    bool reserve(std::size_t) { return false; }
    CellIndex* data() { return nullptr; }
  };
  typename std::conditional<MaxCells == 0, ScratchArray<CellIndex, 0>, NoScratch>::type scratch_;
  MoveCosts costs_{};
  Cell start_cell_{}, goal_cell_{};
  bool configured_ = false;
  bool use_jump_point_ = false;
};

}  // namespace scara_planner
