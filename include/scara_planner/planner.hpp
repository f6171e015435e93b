// The facade that wires the pieces: robot + grid -> obstacle map (C-space) -> A* -> path.
// Configure once, update obstacles incrementally, plan many times. MaxCells / MaxObstacles > 0
// give fully static storage: after configure() nothing in the planner allocates.
#pragma once

#include <algorithm>

#include "scara_planner/astar.hpp"
#include "scara_planner/jump_point.hpp"
#include "scara_planner/obstacle_map.hpp"
#include "scara_planner/path.hpp"

namespace scara_planner {

enum class CostModel : std::uint8_t {
  kJointDistance,  ///< Euclidean joint-space length (radians)
  kMotionTime,     ///< max(|dq1| / v1, |dq2| / v2): both joints move at once (seconds)
};

constexpr const char* toString(CostModel c) { return c == CostModel::kJointDistance ? "joint_distance" : "motion_time"; }

struct PlannerConfig {
  Robot robot;
  /// Grid step per joint, radians; the grid spans the robot's joint limits.
  std::array<double, 2> step{degToRad(6.0), degToRad(6.0)};
  CSpaceOptions cspace;
  SearchOptions search;
  CostModel cost = CostModel::kJointDistance;
  /// Joint speed limits used by kMotionTime, rad/s (> 0).
  std::array<double, 2> max_velocity{degToRad(360.0), degToRad(540.0)};
};

/// Phases reported to PlanHooks::on_phase so that callers can time them (the core has no clock).
enum class PlanPhase : std::uint8_t { kSearchBegin, kSearchEnd, kPathEnd };

struct PlanHooks {
  StopPredicate stop;
  void (*on_phase)(void* ctx, PlanPhase phase) = nullptr;
  void* ctx = nullptr;
  void phase(PlanPhase p) const {
    if (on_phase) on_phase(ctx, p);
  }
};

template <std::size_t MaxCells = 0, std::size_t MaxObstacles = 0>
class Planner {
 public:
  using Map = ObstacleMap<MaxCells, MaxObstacles>;
  using Result = PathResult<MaxCells>;

  /// Validates and applies the configuration; removes all obstacles. kInvalidRobot,
  /// kInvalidGrid, kInvalidArgument (also: SearchAlgorithm::kJumpPoint where it does not
  /// apply, i.e. centre cells, no corner cutting, or move costs outside its rule),
  /// kCapacityExceeded.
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
    s = workspace_.reserve(grid.cellCount());
    if (s != Status::kOk) return s;
    if (!scratch_.reserve(grid.cellCount())) return Status::kCapacityExceeded;
    const double s1 = grid.step(0), s2 = grid.step(1);
    MoveCosts costs;
    if (config.cost == CostModel::kJointDistance) {
      costs = MoveCosts{s1, s2, std::sqrt(s1 * s1 + s2 * s2)};
    } else {
      const double t1 = s1 / config.max_velocity[0], t2 = s2 / config.max_velocity[1];
      costs = MoveCosts{t1, t2, t1 > t2 ? t1 : t2};
    }
    const bool jump_ok = config.cspace.mode == CellMode::kConservative &&
                         jumpPointApplies(costs, config.search.corner_cutting);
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

  bool configured() const { return configured_; }
  const PlannerConfig& config() const { return config_; }
  const GridGeometry& grid() const { return map_.grid(); }
  const MoveCosts& moveCosts() const { return costs_; }
  /// The search plan() runs: kJumpPoint or kAStar (kAuto resolved at configure()).
  SearchAlgorithm searchAlgorithm() const { return use_jump_point_ ? SearchAlgorithm::kJumpPoint : SearchAlgorithm::kAStar; }
  /// The search state of the last plan() (costs, parents, jump point copies), read-only.
  const SearchWorkspace<MaxCells>& workspace() const { return workspace_; }
  Map& obstacles() { return map_; }
  const Map& obstacles() const { return map_; }

  /// Replaces every obstacle (full C-space rebuild). See ObstacleMap::assign.
  [[nodiscard]] Status setObstacles(const CircleObstacle* circles, std::size_t n, std::size_t* bad_index = nullptr) {
    if (!configured_) return Status::kNotConfigured;
    return map_.assign(circles, n, bad_index);
  }

  /// Plans from `start` to `goal` (radians, any configurations inside the limits). The path
  /// runs start -> start cell centre -> ... -> goal cell centre -> goal, every piece
  /// collision-free. Statuses: kOk, kInvalidArgument, kNotConfigured, kStartOutOfLimits,
  /// kGoalOutOfLimits, kStartInCollision, kGoalInCollision, kStartCellBlocked,
  /// kGoalCellBlocked, kNoPath (with reachable_cells), kBudgetExhausted, kStopped,
  /// kCapacityExceeded.
  [[nodiscard]] Status plan(const JointVector& start, const JointVector& goal, Result* out,
                            const PlanHooks& hooks = PlanHooks{}) {
    out->waypoints.clear();
    out->cell_ids.clear();
    out->cost = out->length = std::numeric_limits<double>::infinity();
    out->expanded = out->reachable_cells = out->scanned = 0;
    out->start_cell = out->goal_cell = 0;
    out->status = checkEndpoints(start, goal, out);
    if (out->status != Status::kOk) return out->status;
    const GridGeometry& grid = map_.grid();
    const CellIndex s = grid.index(start_cell_), g = grid.index(goal_cell_);

    hooks.phase(PlanPhase::kSearchBegin);
    SearchResult sr;
    auto blocked = [this](CellIndex c) { return map_.blocked(c); };
    if (use_jump_point_) {
      sr = jumpPointSearch(grid, map_.bits(), map_.borderedBits(), map_.columnBands(), map_.revision(), s, g, costs_,
                           config_.search, hooks.stop, &workspace_);
    } else if (map_.options().mode == CellMode::kConservative) {
      sr = aStar(grid, blocked, AnyMoveAllowed{}, s, g, costs_, config_.search, hooks.stop, &workspace_);
    } else {
      auto move_ok = [this, &grid](CellIndex a, CellIndex b) {
        return map_.motionFree(grid.centre(grid.cell(a)), grid.centre(grid.cell(b)));
      };
      sr = aStar(grid, blocked, move_ok, s, g, costs_, config_.search, hooks.stop, &workspace_);
    }
    hooks.phase(PlanPhase::kSearchEnd);
    out->expanded = sr.expanded;
    out->scanned = sr.scanned;
    out->algorithm = sr.algorithm;
    if (sr.status != Status::kOk) {
      if (sr.status == Status::kNoPath) out->reachable_cells = sr.reached;
      out->status = sr.status;
      return out->status;
    }
    const std::size_t len = extractPath(grid, workspace_, g, scratch_.data(), grid.cellCount());
    SCARA_PLANNER_ASSERT(len > 0);
    bool fits = out->waypoints.pushBack(start);
    for (std::size_t i = 0; i < len && fits; ++i) {
      const Cell c = grid.cell(scratch_.data()[i]);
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
  bool pickCell(const JointVector& q, Cell* out) const {
    const GridGeometry& grid = map_.grid();
    Cell cand[4];
    const int n = grid.cellsContaining(q, cand);
    for (int i = 0; i < n; ++i) {
      if (map_.blocked(cand[i])) continue;
      // In conservative mode the closed cell is free and convex, so the join is free.
      if (map_.options().mode == CellMode::kCenter && !map_.motionFree(q, grid.centre(cand[i]))) continue;
      *out = cand[i];
      return true;
    }
    if (n > 0) *out = cand[0];
    return false;
  }

  Status checkEndpoints(const JointVector& start, const JointVector& goal, Result* out) {
    if (!configured_) return Status::kNotConfigured;
    if (!start.allFinite() || !goal.allFinite()) return Status::kInvalidArgument;
    const Robot& robot = map_.robot();
    if (!robot.withinLimits(start)) return Status::kStartOutOfLimits;
    if (!robot.withinLimits(goal)) return Status::kGoalOutOfLimits;
    if (!map_.configurationFree(start)) return Status::kStartInCollision;
    if (!map_.configurationFree(goal)) return Status::kGoalInCollision;
    const GridGeometry& grid = map_.grid();
    const bool start_ok = pickCell(start, &start_cell_);
    out->start_cell = grid.id(start_cell_);
    if (!start_ok) return Status::kStartCellBlocked;
    const bool goal_ok = pickCell(goal, &goal_cell_);
    out->goal_cell = grid.id(goal_cell_);
    if (!goal_ok) return Status::kGoalCellBlocked;
    return Status::kOk;
  }

  PlannerConfig config_{};
  Map map_;
  SearchWorkspace<MaxCells> workspace_;
  ScratchArray<CellIndex, MaxCells> scratch_;  // path cells, written before read: never zeroed
  MoveCosts costs_{};
  Cell start_cell_{}, goal_cell_{};
  bool configured_ = false;
  bool use_jump_point_ = false;
};

}  // namespace scara_planner
