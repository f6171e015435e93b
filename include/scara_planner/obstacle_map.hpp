// The C-space: obstacles in the XY plane (circles, polygons and a keep-in fence, see
// shape.hpp) mapped, in closed form, to blocked joint-space cells.
// Storage is one bit per cell, column-major, so a joint-1 column is a contiguous bit run; a
// second copy in the bordered layout that jump point search scans (detail::BorderedBits) is
// kept in step with it, and so is a summary of which 64 x 64 blocks hold any blocked cell.
// Each obstacle remembers the columns it can touch (its footprint); adding, removing or moving
// one obstacle re-rasterises only those columns. With deferral on (setDeferred), those columns
// are only marked pending, read as blocked, and rasterised when asked for (rasterize()): a
// planner then builds just the columns a query can need. MaxCells / MaxObstacles > 0 select
// fixed-size storage (no heap); 0 selects growable storage.
#pragma once

#include <cstdint>
#include <cstring>

#include "scara_planner/cell_mode.hpp"
#include "scara_planner/collision.hpp"
#include "scara_planner/detail/bounding_tree.hpp"
#include "scara_planner/detail/circle_cover.hpp"
#include "scara_planner/detail/bordered_bits.hpp"
#include "scara_planner/detail/cspace_column.hpp"
#include "scara_planner/detail/shape_column.hpp"
#include "scara_planner/grid.hpp"
#include "scara_planner/shape.hpp"
#include "scara_planner/storage.hpp"

namespace scara_planner {

/// Handle of a circle in an ObstacleMap, stable until the circle is removed.
using ObstacleId = std::uint32_t;
/// No circle: what lookups report when no circle applies.
constexpr ObstacleId kNoObstacle = 0xFFFFFFFFu;

/// How the C-space is built: the cell rule, the clearance and the rounding allowance.
struct CSpaceOptions {
  CellMode mode = CellMode::kConservative;  ///< cell rule (cell_mode.hpp)
  double clearance = 0.0;     ///< metres every link keeps from every obstacle, >= 0
  /// Metres added to every collision distance while rasterising, so that rounding can never
  /// free a colliding cell; it may block a cell whose closest configuration is this close.
  double tolerance = 1e-10;
  /// Height (metres) of the links' underside above the base plane: obstacles whose height
  /// does not exceed it pass under the links and block nothing. -inf: every obstacle counts.
  double link_underside_z = -std::numeric_limits<double>::infinity();
};

/// kOk, or kInvalidArgument for a negative, non-finite or too large clearance, or a tolerance
/// outside [0, 1e-6].
[[nodiscard]] inline Status validate(const CSpaceOptions& o) {
  if (!isFinite(o.clearance) || o.clearance < 0.0 || o.clearance > kMaxCoordinate) return Status::kInvalidArgument;
  if (!isFinite(o.tolerance) || o.tolerance < 0.0 || o.tolerance > 1e-6) return Status::kInvalidArgument;
  if (std::isnan(o.link_underside_z) || o.link_underside_z > kMaxCoordinate) return Status::kInvalidArgument;
  return Status::kOk;
}

/// The polygon capacity of an obstacle slot unless given: 64 (kMaxPolygonVertices) in a
/// growable map; 0 (circles only) in a fixed-size one, whose firmware image then holds no
/// polygon code (about 15 KB of Cortex-M7 flash). A fixed-size map given a capacity (e.g. 8
/// for boxes and simple fixtures; 16 bytes of RAM per vertex and slot) takes polygons too.
constexpr std::size_t defaultVertexCapacity(std::size_t max_obstacles) {
  return max_obstacles == 0 ? kMaxPolygonVertices : 0;
}

/// The C-space of one robot on one grid: one bit per cell, set when the cell is blocked by some
/// obstacle (by the rule of CSpaceOptions::mode), each obstacle rasterised in closed form one
/// q1 column at a time. add / move / remove re-rasterise only the columns an obstacle touches;
/// with setDeferred(true) columns are only marked pending and rasterised on demand. Fixed-size
/// (no heap) when MaxCells and MaxObstacles are > 0. MaxVertices: the polygon capacity of each
/// obstacle slot (0 or 3..64).
template <std::size_t MaxCells = 0, std::size_t MaxObstacles = 0,
          std::size_t MaxVertices = defaultVertexCapacity(MaxObstacles)>
class ObstacleMap {
  static constexpr std::size_t kWords = MaxCells == 0 ? 0 : (MaxCells + 63) / 64;
  // (cols + 2)(rows + 2) <= 3 MaxCells + 6 for any grid of at most MaxCells cells.
  static constexpr std::size_t kBorderedWords = MaxCells == 0 ? 0 : (64 + 3 * MaxCells + 6 + 63) / 64 + 2;
  // One word per 64 x 64 block: (cols / 64 + 1)(rows / 64 + 1) <= M / 4096 + (M + 1) / 64 + 1.
  static constexpr std::size_t kBandWords = MaxCells == 0 ? 0 : MaxCells / 4096 + (MaxCells + 1) / 64 + 2;
  // One bit per column (cols <= MaxCells).
  static constexpr std::size_t kColumnWords = MaxCells == 0 ? 0 : (MaxCells + 63) / 64;

 public:
  using ShapeType = BasicShape<MaxVertices>;  ///< the obstacle value type a slot holds

  /// Sets robot, grid and options and removes every obstacle. Fails with kInvalidRobot,
  /// kInvalidGrid (grid range must equal the robot's joint limits), kInvalidArgument or
  /// kCapacityExceeded.
  [[nodiscard]] Status configure(const Robot& robot, const GridGeometry& grid, const CSpaceOptions& options) {
    configured_ = false;
    Status s = validate(robot);
    if (s != Status::kOk) return s;
    s = validate(options);
    if (s != Status::kOk) return s;
    for (int k = 0; k < 2; ++k) {
      const double tol = 1e-9 * (1.0 + std::fabs(robot.limits[k].width()));
      if (grid.count(k) < 1 || std::fabs(grid.lower(k) - robot.limits[k].lower) > tol ||
          std::fabs(grid.upper(k) - robot.limits[k].upper) > tol)
        return Status::kInvalidGrid;
    }
    // The same layout as before: the bitmaps need only their written columns cleared.
    const bool same_layout = layout_valid_ && grid.cols() == grid_.cols() && grid.rows() == grid_.rows();
    layout_valid_ = false;
    const std::size_t words = (grid.cellCount() + 63) / 64;
    const std::size_t bordered_words =
        detail::borderedWords(static_cast<std::size_t>(grid.cols()), static_cast<std::size_t>(grid.rows()));
    const std::size_t blocks =
        detail::blockCount(static_cast<std::size_t>(grid.cols()), static_cast<std::size_t>(grid.rows()));
    const std::size_t col_words = (static_cast<std::size_t>(grid.cols()) + 63) / 64;
    if (!bits_.resize(words) || !bordered_.resize(bordered_words) || !bands_.resize(blocks) ||
        !pending_.resize(col_words) || !fenced_.resize(col_words) || !dirty_.resize(col_words))
      return Status::kCapacityExceeded;
    robot_ = robot;
    grid_ = grid;
    options_ = options;
    slots_.clear();
    free_slots_.clear();
    tree_valid_ = false;
    active_count_ = 0;
    columns_rasterized_ = 0;
    configured_ = true;
    clearBitmaps(!same_layout);
    layout_valid_ = true;
    ++revision_;
    return Status::kOk;
  }

  /// True after a successful configure().
  bool configured() const { return configured_; }
  /// The robot it was configured for.
  const Robot& robot() const { return robot_; }
  /// The grid it was configured for.
  const GridGeometry& grid() const { return grid_; }
  /// The C-space options it was configured with.
  const CSpaceOptions& options() const { return options_; }

  /// Adds a circle; *id (optional) receives its handle. kInvalidObstacle, kCapacityExceeded.
  [[nodiscard]] Status add(const CircleObstacle& c, ObstacleId* id = nullptr) {
    return add(ShapeType::makeCircle(c), id);
  }
  /// Adds any shape (circle, polygon, fence); *id (optional) receives its handle.
  /// kInvalidObstacle (shapeError() says why), kCapacityExceeded (too many obstacles, or more
  /// vertices than MaxVertices).
  template <std::size_t V>
  [[nodiscard]] Status add(const BasicShape<V>& shape, ObstacleId* id = nullptr) {
    if (!configured_) return Status::kNotConfigured;
    const Status s = validate(shape);
    if (s != Status::kOk) return s;
    if (shape.vertex_count > MaxVertices) return Status::kCapacityExceeded;  // ShapeType::assign's test
    if (active_count_ >= kMaxObstacles) return Status::kCapacityExceeded;
    std::size_t slot;
    if (!free_slots_.empty()) {
      slot = free_slots_.back();
      free_slots_.popBack();
    } else {
      slot = slots_.size();
      if (!slots_.resize(slot + 1)) return Status::kCapacityExceeded;  // a new slot, made in place
    }
    place(slot, shape);
    if (id) *id = static_cast<ObstacleId>(slot);
    return Status::kOk;
  }

  /// Removes a circle and re-rasterises only the columns it touched. kInvalidArgument for a
  /// stale or unknown id.
  [[nodiscard]] Status remove(ObstacleId id) {
    if (!configured_) return Status::kNotConfigured;
    if (id >= slots_.size() || !slots_[id].active) return Status::kInvalidArgument;
    Slot& gone = slots_[id];
    if (gone.covered) {
      gone.covered = false;
      --covered_count_;
    } else if (covered_count_ != 0 && gone.shape.kind == ShapeKind::kCircle) {
      uncoverAround(gone);  // only circles cover
    }
    gone.active = false;
    tree_valid_ = false;
    ++revision_;
    --active_count_;
    const bool pushed = free_slots_.pushBack(id);  // capacity equals the slots' capacity
    SCARA_PLANNER_ASSERT(pushed);
    (void)pushed;
    for (int r = 0; r < gone.n_ranges; ++r) {
      const ColumnRange& cr = gone.ranges[r];
      if (deferred_) {
        markPending(cr.first, cr.last);
        continue;
      }
      clearColumns(cr.first, cr.last);
      // Re-rasterise every other circle over the part of its footprint that was cleared.
      for (const Slot& other : slots_) {
        if (!other.active || other.covered) continue;
        for (int k = 0; k < other.n_ranges; ++k) {
          const int first = std::max(cr.first, other.ranges[k].first);
          const int last = std::min(cr.last, other.ranges[k].last);
          if (first <= last) rasterizeColumns(other, first, last);
        }
      }
    }
    return Status::kOk;
  }

  /// Moves (replaces) an obstacle; the id stays valid. Touches only the old and the new
  /// footprint.
  [[nodiscard]] Status move(ObstacleId id, const CircleObstacle& c) { return move(id, ShapeType::makeCircle(c)); }
  /// Moves (replaces) an obstacle by any shape; as add() for the statuses.
  template <std::size_t V>
  [[nodiscard]] Status move(ObstacleId id, const BasicShape<V>& shape) {
    if (!configured_) return Status::kNotConfigured;
    if (id >= slots_.size() || !slots_[id].active) return Status::kInvalidArgument;
    const Status s = validate(shape);
    if (s != Status::kOk) return s;
    if (shape.vertex_count > MaxVertices) return Status::kCapacityExceeded;  // as add()
    const Status r = remove(id);
    if (r != Status::kOk) return r;
    SCARA_PLANNER_ASSERT(!free_slots_.empty() && free_slots_.back() == id);
    free_slots_.popBack();
    place(id, shape);
    return Status::kOk;
  }

  /// Replaces all obstacles. On failure (a bad obstacle or capacity) the map is left empty and
  /// the index of the first offending one is stored in *bad_index when given.
  template <typename T>
  [[nodiscard]] Status assign(const T* circles, std::size_t n, std::size_t* bad_index = nullptr) {
    if (!configured_) return Status::kNotConfigured;
    clear();
    if (n <= kMaxObstacles) (void)slots_.reserve(n);  // one allocation (growable); a no-op if fixed
    // Rasterised once all are in, after the cull (with deferral off too).
    const bool deferred = deferred_;
    deferred_ = true;
    for (std::size_t i = 0; i < n; ++i) {
      const Status s = add(circles[i]);
      if (s != Status::kOk) {
        deferred_ = deferred;
        if (bad_index) *bad_index = i;
        clear();
        return s;
      }
    }
    cullCoveredCircles();
    deferred_ = deferred;
    if (!deferred_) rasterizeAll();
    return Status::kOk;
  }

  /// Circles that the last assign() found inside the union of other circles at least as tall
  /// (a dense set, such as a depth sensor's, has many). They stay obstacles (obstacleCount(),
  /// forEachObstacle(), their ids), but are never rasterised and the queries skip them: every
  /// cell, motion check and distance is the same with or without them. The growable map culls
  /// sets of at least kCullThreshold circles that can block something; a fixed-size map never
  /// culls. Removing or moving a circle first restores those it may have helped to cover.
  std::size_t coveredCount() const { return covered_count_; }
  /// The fewest circles in reach for assign() to look for covered ones.
  static constexpr std::size_t kCullThreshold = 64;

  /// Removes every circle; the map stays configured, every cell free.
  void clear() {
    slots_.clear();
    free_slots_.clear();
    tree_valid_ = false;
    active_count_ = 0;
    covered_count_ = 0;
    ++revision_;
    clearBitmaps();
  }

  /// Circles held.
  std::size_t obstacleCount() const { return active_count_; }
  /// Visits every active obstacle as f(ObstacleId, const ShapeType&), in ascending id order
  /// (for a map filled by assign(), the input order).
  template <typename F>
  void forEachObstacle(F&& f) const {
    for (std::size_t i = 0; i < slots_.size(); ++i)
      if (slots_[i].active) f(static_cast<ObstacleId>(i), slots_[i].shape);
  }
  /// Does the obstacle block the links at all (its height above the links' underside)?
  bool blocksLinks(const ShapeType& s) const { return !(s.height <= options_.link_underside_z); }

  /// True when flat index i is blocked (a pending column reads blocked).
  bool blocked(CellIndex i) const {
    fence();
    return (bits_.data()[i >> 6] >> (i & 63u)) & 1u;
  }
  /// True when cell c is blocked (a pending column reads blocked).
  bool blocked(const Cell& c) const { return blocked(grid_.index(c)); }
  /// The blocked bits, bit col * rows + row of word (that / 64); pending columns read blocked.
  const std::uint64_t* bits() const {
    fence();
    return bits_.data();
  }
  /// The same cells in the bordered column-major layout (detail::BorderedBits, stride rows + 2,
  /// detail::borderedWords(cols, rows) words, every border bit set).
  const std::uint64_t* borderedBits() const {
    fence();
    return bordered_.data();
  }
  /// Which columns hold a blocked cell in which 64-row band: one word per 64 x 64 block
  /// (numbered as at detail::blockColumns), bit col % 64 set exactly when column col has a
  /// blocked cell in rows [64 band, 64 band + 63]. A zero word is a block without a blocked
  /// cell, which a jump point search then need not read.
  const std::uint64_t* columnBands() const {
    fence();
    return bands_.data();
  }
  /// Blocked cells (pending columns counted as blocked).
  std::size_t blockedCount() const {
    fence();
    std::size_t n = 0;
    for (std::size_t w = 0; w < bits_.size(); ++w) n += static_cast<std::size_t>(__builtin_popcountll(bits_[w]));
    return n;
  }

  /// Changes whenever the blocked cells may have changed (configure, add, remove, move,
  /// assign, clear); lets a search keep state derived from bits() while it stays the same.
  std::uint64_t revision() const { return revision_; }

  /// Columns rasterised since configure(), one per circle and column; lets tests and
  /// benchmarks see incremental (and deferred) work.
  std::size_t columnsRasterized() const { return columns_rasterized_; }

  /// Deferred rasterisation, off after construction. While on, add, remove, move and assign
  /// keep each circle and its footprint but only mark the columns it touches pending. A pending
  /// column reads as wholly blocked in bits(), blocked(), borderedBits(), columnBands() and
  /// blockedCount(), so that no reader ever takes a cell for free that might not be;
  /// rasterize() brings columns up to date. Turning deferral off rasterises every pending
  /// column; configure() and clear() leave none pending (and keep the setting).
  void setDeferred(bool on) {
    deferred_ = on;
    if (!on) rasterizeAll();
  }
  /// True while rasterisation is deferred (setDeferred).
  bool deferred() const { return deferred_; }
  /// Columns marked pending and not yet rasterised.
  std::size_t pendingColumns() const { return pending_count_; }
  /// True when column col is pending.
  bool pending(int col) const { return testColumn(pending_, col); }
  /// The highest pending column <= col, or -1 if there is none.
  int pendingAtOrBelow(int col) const {
    if (pending_count_ == 0 || col < 0) return -1;
    col = col < grid_.cols() ? col : grid_.cols() - 1;
    std::size_t w = static_cast<std::size_t>(col) >> 6;
    std::uint64_t v = pending_.data()[w] & (~0ull >> (63u - (static_cast<unsigned>(col) & 63u)));
    while (v == 0) {
      if (w == 0) return -1;
      v = pending_.data()[--w];
    }
    return static_cast<int>(w * 64 + 63 - static_cast<std::size_t>(__builtin_clzll(v)));
  }
  /// The lowest pending column >= col, or cols if there is none.
  int pendingAtOrAbove(int col) const {
    const int n = grid_.cols();
    if (pending_count_ == 0 || col >= n) return n;
    col = col > 0 ? col : 0;
    std::size_t w = static_cast<std::size_t>(col) >> 6;
    std::uint64_t v = pending_.data()[w] & (~0ull << (static_cast<unsigned>(col) & 63u));
    while (v == 0) {
      if (++w >= pending_.size()) return n;
      v = pending_.data()[w];
    }
    return static_cast<int>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(v)));
  }

  /// Rasterises every pending column in [first_col, last_col] (clamped to the grid) from all
  /// circles; the other columns are left as they are.
  void rasterize(int first_col, int last_col) { (void)rasterize(first_col, last_col, StopPredicate{}); }

  /// rasterize(), polling `stop` before every kStopChunk columns when it is set: false when it
  /// fired, with the columns not reached still pending (every other column is complete).
  bool rasterize(int first_col, int last_col, const StopPredicate& stop) {
    first_col = first_col > 0 ? first_col : 0;
    last_col = last_col < grid_.cols() - 1 ? last_col : grid_.cols() - 1;
    bool changed = false, stopped = false;
    for (int a = pendingAtOrAbove(first_col); a <= last_col; a = pendingAtOrAbove(a)) {
      int b = std::min(last_col, pendingRunEnd(a));
      if (stop.fn != nullptr) {
        if (stop()) {
          stopped = true;
          break;
        }
        b = std::min(b, a + kStopChunk - 1);
      }
      takePending(a, b);
      for (const Slot& s : slots_) {
        if (!s.active || s.covered) continue;
        for (int k = 0; k < s.n_ranges; ++k) {
          const int lo = std::max(a, s.ranges[k].first), hi = std::min(b, s.ranges[k].last);
          if (lo <= hi) rasterizeColumns(s, lo, hi);
        }
      }
      changed = true;
      a = b + 1;
    }
    if (changed) ++revision_;
    return !stopped;
  }
  /// Columns rasterised between two polls of a stop predicate (rasterize()).
  static constexpr int kStopChunk = 4;
  /// rasterize() of every column: afterwards no column is pending.
  void rasterizeAll() {
    if (pending_count_ != 0) rasterize(0, grid_.cols() - 1);
  }

  /// Does now every piece of work the queries would otherwise do on first use: rasterises
  /// every pending column and builds the broad phase. Until the obstacles change next, every
  /// const member then only reads, so the map (or a Planner holding it, through const
  /// queries and plan() with deferral) may be read from several threads at once, and the
  /// next plan() rasterises nothing.
  void prepare() {
    rasterizeAll();  // leaves no column pending, so none to fence either
    if constexpr (MaxObstacles == 0 || MaxObstacles > kTreeThreshold) {
      if (active_count_ > kTreeThreshold) {
        if (!tree_valid_) buildTree();
        if (!far_tree_valid_) buildFarTree();
      }
    }
  }

  /// True when `other` was configured with the same robot, grid and C-space options (bit for
  /// bit), so that its cells and queries mean what this map's mean.
  bool sameConfiguration(const ObstacleMap& other) const {
    auto range = [](const JointRange& a, const JointRange& b) { return a.lower == b.lower && a.upper == b.upper; };
    const Robot &a = robot_, &b = other.robot_;
    if (!configured_ || !other.configured_ || a.link_length != b.link_length || a.link_radius != b.link_radius ||
        !range(a.limits[0], b.limits[0]) || !range(a.limits[1], b.limits[1]))
      return false;
    for (int j = 0; j < 2; ++j)
      if (grid_.lower(j) != other.grid_.lower(j) || grid_.step(j) != other.grid_.step(j)) return false;
    return grid_.cols() == other.grid_.cols() && grid_.rows() == other.grid_.rows() &&
           options_.mode == other.options_.mode && options_.clearance == other.options_.clearance &&
           options_.tolerance == other.options_.tolerance &&
           options_.link_underside_z == other.options_.link_underside_z;
  }

  /// Exchanges the whole contents (obstacles, cells, settings) with `other`, in O(1) for the
  /// growable map. Both revisions become larger than either was, so state derived from
  /// either map before (a search's copies, see revision()) is never taken for current.
  void swap(ObstacleMap& other) {
    const std::uint64_t r = (revision_ > other.revision_ ? revision_ : other.revision_) + 1;
    ObstacleMap held(std::move(other));
    other = std::move(*this);
    *this = std::move(held);
    revision_ = r;
    other.revision_ = r;
  }

  /// Exact: does configuration q collide with any obstacle (using the options' clearance)?
  bool configurationFree(const JointVector& q) const {
    if (active_count_ == 0) return true;
    const ArmPose pose = forwardKinematics(robot_, q);
    const double c = options_.clearance;
    bool free = true;
    // A subtree whose enclosing circle the arm clears holds only shapes it clears.
    forEachNear([&](const CircleObstacle& bound) { return configurationMargin(robot_, pose, bound, c) < 0.0; },
                [&](const Slot& s) {
                  if (s.n_ranges > 0 && !scara_planner::configurationFree(robot_, pose, s.shape, c)) free = false;
                  return free;
                },
                /*far=*/false);  // as minimumMargin
    return free;
  }

  /// Smallest margin over the obstacles that can block the links (metres, +inf without any),
  /// with the options' clearance; those out of reach or under the links do not count. Many obstacles are searched through the bounding-circle hierarchy: only those
  /// whose enclosing circle is nearer than the best margin found are looked at.
  double minimumMargin(const JointVector& q) const {
    double m = std::numeric_limits<double>::infinity();
    if (active_count_ == 0) return m;
    const ArmPose pose = forwardKinematics(robot_, q);
    const double c = options_.clearance;
    forEachNear([&](const CircleObstacle& bound) { return configurationMargin(robot_, pose, bound, c) < m; },
                [&](const Slot& s) {
                  if (s.n_ranges > 0) m = std::min(m, configurationMargin(robot_, pose, s.shape, c));
                  return true;
                },
                /*far=*/false);  // obstacles that block nothing do not count here
    return m;
  }

  /// Certified: is the straight joint-space motion a -> b collision-free?
  bool motionFree(const JointVector& a, const JointVector& b) const {
    return motionFree(a, b, options_.clearance, 1e-10);
  }
  /// The same, keeping `clearance` metres (>= the options' clearance) from every obstacle;
  /// see scara_planner::motionFree for `tol`. Obstacles whose enclosing circle (or a subtree's
  /// circle) the motion provably keeps clear of are not looked at.
  bool motionFree(const JointVector& a, const JointVector& b, double clearance, double tol) const {
    const double lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
    // The footprints hold for the options' clearance only.
    const bool own = !(clearance > options_.clearance);
    bool free = true;
    forEachNear([&](const CircleObstacle& bound) { return scara_planner::motionFree(robot_, bound, clearance, a, b, tol) == false; },
                [&](const Slot& s) {
                  if (!blocksLinks(s.shape) || (own && s.n_ranges == 0)) return true;
                  if (own && hi - lo < kTwoPi && !s.shape.keepIn() &&
                      !detail::arcMeetsInterval(s.geometry.footprint, lo, hi))
                    return true;
                  free = scara_planner::motionFree(robot_, s.shape, clearance, a, b, tol);
                  return free;
                },
                !own, clearance);
    return free;
  }

  /// The actual clearance of a pose (no options' clearance: link surface to obstacle, metres,
  /// +inf without obstacles; negative = overlap) and where it is attained: *id the obstacle,
  /// *link 0 upper arm or 1 forearm. Obstacles that pass under the links are ignored.
  double clearanceAt(const ArmPose& pose, ObstacleId* id = nullptr, int* link = nullptr) const {
    double best = std::numeric_limits<double>::infinity();
    const double r0 = robot_.link_radius[0], r1 = robot_.link_radius[1];
    forEachNear(
        [&](const CircleObstacle& bound) {
          const Point2 c(bound.x, bound.y);
          return std::min(pointSegmentDistance(c, Point2::Zero(), pose.elbow) - r0,
                          pointSegmentDistance(c, pose.elbow, pose.tip) - r1) - bound.radius < best;
        },
        [&](const Slot& s) {
          if (!blocksLinks(s.shape)) return true;
          const double m0 = linkMargin(s.shape, pose, 0, r0), m1 = linkMargin(s.shape, pose, 1, r1);
          const ObstacleId sid = static_cast<ObstacleId>(&s - slots_.data());
          if (m0 < best) { best = m0; if (id) *id = sid; if (link) *link = 0; }
          if (m1 < best) { best = m1; if (id) *id = sid; if (link) *link = 1; }
          return true;
        });
    return best;
  }

  /// Blocked rows of one column for one obstacle and a subset of links, as disjoint inclusive
  /// row runs in ascending order passed to f(first_row, last_row) (runs may be adjacent). For
  /// attribution (pictures); does not touch the map.
  template <typename F>
  void columnRuns(const CircleObstacle& c, int col, unsigned links, F&& f) const {
    columnRuns(ShapeType::makeCircle(c), col, links, static_cast<F&&>(f));
  }
  /// The blocked row runs of one obstacle over columns [first_col, last_col] (clamped to the
  /// grid), as f(col, first_row, last_row), columns ascending: columnRuns() of each column with
  /// the obstacle's geometry computed once. For attribution (pictures); does not touch the map.
  template <typename F>
  void obstacleRuns(const ShapeType& shape, int first_col, int last_col, unsigned links, F&& f) const {
    if (!blocksLinks(shape)) return;
    first_col = first_col > 0 ? first_col : 0;
    last_col = last_col < grid_.cols() - 1 ? last_col : grid_.cols() - 1;
    if (first_col > last_col) return;
    const detail::CircleGeometry g =
        detail::makeCircleGeometry(robot_, boundingCircle(shape), options_.clearance, options_.tolerance);
    shapeRuns(shape, &g, first_col, last_col, links, f);
  }
  /// The same for any shape.
  template <typename F>
  void columnRuns(const ShapeType& shape, int col, unsigned links, F&& f) const {
    obstacleRuns(shape, col, col, links, [&](int, int first, int last) { f(first, last); });
  }

 private:
  struct ColumnRange {
    int first;
    int last;
  };
  struct Slot {
    ShapeType shape;
    detail::CircleGeometry geometry;  ///< a circle's, or a polygon's enclosing circle's
    ColumnRange ranges[3];
    int n_ranges = 0;
    bool active = false;
    /// Inside the union of other circles (assign()'s cull): never rasterised, not in the
    /// broad phase; every cell and query is the same without it.
    bool covered = false;
  };

  static constexpr std::size_t kTreeThreshold = detail::kBroadPhaseThreshold;

  /// Visits the active slots whose enclosing circle may matter: descend(circle) says whether
  /// a subtree under that circle may; visit(slot) returns false to stop. Fences and other
  /// unbounded shapes are always visited; obstacles that can block nothing (an empty
  /// footprint: out of reach, or under the links) only when `far` is true.
  template <typename Descend, typename Visit>
  void forEachNear(Descend&& descend, Visit&& visit, bool far = true,
                   double far_clearance = std::numeric_limits<double>::infinity()) const {
    if (MaxObstacles != 0 && MaxObstacles <= kTreeThreshold) {  // never enough for the tree
      for (const Slot& s : slots_)
        if (s.active && !visit(s)) return;
      return;
    }
    if constexpr (MaxObstacles == 0 || MaxObstacles > kTreeThreshold) {
      if (active_count_ <= kTreeThreshold) {
        for (const Slot& s : slots_)
          if (s.active && !visit(s)) return;
        return;
      }
      if (!tree_valid_) buildTree();
      for (std::uint32_t id : unbounded_)
        if (!visit(slots_[id])) return;
      bool go = true;
      auto leaf = [&](std::uint32_t id) { return go = visit(slots_[id]); };
      if (near_count_ <= kTreeThreshold) {
        // Few obstacles in reach (the rest far): visited as a plain scan, as a small map is;
        // their common enclosing circle would cost a test and prune nothing.
        for (std::size_t k = 0; k < near_count_ && go; ++k) leaf(tree_items_[k]);
      } else {
        detail::visitBoundingTree(tree_nodes_.data(), tree_size_, tree_items_.data(), descend, leaf);
      }
      if (far && go && far_count_ != 0 && farMayMatter(far_clearance)) {
        if (!far_tree_valid_) buildFarTree();
        detail::visitBoundingTree(far_nodes_.data(), far_size_, far_.data(), descend, leaf);
      }
    }
  }

  void buildTree() const {
    tree_size_ = far_size_ = near_count_ = 0;
    unbounded_.clear();
    bool ok = bounds_.resize(slots_.size()) && tree_items_.resize(slots_.size()) && far_.resize(slots_.size());
    std::size_t n = 0, n_far = 0;
    for (std::size_t i = 0; ok && i < slots_.size(); ++i) {
      if (!slots_[i].active || slots_[i].covered) continue;
      bool bounded = true;
      bounds_[i] = boundingCircle(slots_[i].shape, &bounded);
      if (!bounded) ok = unbounded_.pushBack(static_cast<std::uint32_t>(i));
      else if (slots_[i].n_ranges == 0) far_[n_far++] = static_cast<std::uint32_t>(i);
      else tree_items_[n++] = static_cast<std::uint32_t>(i);
    }
    if (ok) ok = tree_nodes_.resize(2 * n + 1) && far_nodes_.resize(2 * n_far + 1);
    SCARA_PLANNER_ASSERT(ok);  // every buffer holds at least as many entries as slots_
    tree_size_ = detail::buildBoundingTree(bounds_.data(), tree_items_.data(), n, tree_nodes_.data());
    near_count_ = n;
    // The far obstacles' own hierarchy waits for a query that needs it (buildFarTree()); the
    // nearest point of any of them that can meet a link tells which queries may.
    far_count_ = n_far;
    far_tree_valid_ = false;
    far_gap_ = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n_far; ++k) {
      const CircleObstacle& b = bounds_[far_[k]];
      if (blocksLinks(slots_[far_[k]].shape)) far_gap_ = std::min(far_gap_, std::hypot(b.x, b.y) - b.radius);
    }
    tree_valid_ = true;
  }
  void buildFarTree() const {
    far_size_ = detail::buildBoundingTree(bounds_.data(), far_.data(), far_count_, far_nodes_.data());
    far_tree_valid_ = true;
  }
  /// May a query keeping `clearance` metres (the options' or more) from obstacles that meet
  /// the links find one of the far ones nearer? Not when every arm point (within L1 + L2 of
  /// the base on the axes) plus the link's radius and the clearance stays short of the
  /// nearest far obstacle.
  bool farMayMatter(double clearance) const {
    const double reach = robot_.link_length[0] + robot_.link_length[1] +
                         std::max(robot_.link_radius[0], robot_.link_radius[1]) + clearance;
    return !(far_gap_ > reach * (1.0 + 1e-9) + 1e-9);
  }

  static bool testColumn(const Buffer<std::uint64_t, kColumnWords>& set, int col) {
    return (set.data()[static_cast<std::size_t>(col) >> 6] >> (static_cast<unsigned>(col) & 63u)) & 1u;
  }
  static void zero(Buffer<std::uint64_t, kColumnWords>* set) {
    std::memset(set->data(), 0, set->size() * sizeof(std::uint64_t));
  }

  /// Frees every cell of both bitmaps and the band summary; no column is pending after it.
  /// `whole`: every word, and the bordered copy's border set (a new layout); otherwise only
  /// the columns written since the last time (none when empty_).
  void clearBitmaps(bool whole = false) {
    if (pending_count_ != 0) {
      zero(&pending_);
      zero(&fenced_);
      pending_count_ = unfenced_count_ = 0;
    }
    if (whole) {
      std::memset(bits_.data(), 0, bits_.size() * sizeof(std::uint64_t));
      std::memset(bordered_.data(), 0, bordered_.size() * sizeof(std::uint64_t));
      detail::setBorder(bordered_.data(), bordered_.size(), grid_.cols(), grid_.rows());
    } else {
      if (empty_) return;
      for (std::size_t k = 0; k < dirty_.size(); ++k) {
        for (std::uint64_t todo = dirty_[k]; todo != 0;) {
          // One run of adjacent written columns, cleared as one range in each bitmap.
          unsigned lo = 0, len = 0;
          detail::popBitRun(&todo, &lo, &len);
          clearColumnBits(static_cast<int>(k * 64 + lo), static_cast<int>(k * 64 + lo + len - 1));
        }
      }
    }
    std::memset(bands_.data(), 0, bands_.size() * sizeof(std::uint64_t));
    zero(&dirty_);
    empty_ = true;
  }

  /// The shape fits (vertex_count <= MaxVertices). Only its vertices are copied; a polygon's
  /// enclosing circle needs no breakpoints.
  template <std::size_t V>
  void place(std::size_t slot, const BasicShape<V>& shape) {
    Slot& sl = slots_[slot];
    const bool fits = sl.shape.assign(shape);
    SCARA_PLANNER_ASSERT(fits);
    (void)fits;
    const ShapeType& c = sl.shape;
    sl.covered = false;
    sl.n_ranges = 0;
    detail::makeCircleGeometry(robot_, boundingCircle(c), options_.clearance, options_.tolerance, &sl.geometry,
                               c.kind == ShapeKind::kCircle);
    sl.active = true;
    tree_valid_ = false;
    computeFootprint(&sl);
    ++active_count_;
    ++revision_;
    for (int r = 0; r < sl.n_ranges; ++r) {
      if (deferred_) markPending(sl.ranges[r].first, sl.ranges[r].last);
      else rasterizeColumns(sl, sl.ranges[r].first, sl.ranges[r].last);
    }
  }

  /// Marks columns [first, last] pending. Their cells are blocked in the bitmaps only when
  /// somebody reads them (fence()): a column rasterised before that is never written twice.
  void markPending(int first, int last) {
    std::size_t added = 0;
    forColumnWords(first, last, [&](std::size_t w, std::uint64_t m) {
      added += static_cast<std::size_t>(__builtin_popcountll(m & ~pending_.data()[w]));
      pending_.data()[w] |= m;
    });
    pending_count_ += added;
    unfenced_count_ += added;
  }

  /// Blocks every cell of the pending columns not blocked yet, in all three bitmaps, so that
  /// every reader sees a pending column as blocked. Not a change of the map's contents (a
  /// pending column means blocked), so the revision stays.
  void fence() const {
    if (unfenced_count_ != 0) fenceNow();
  }
  void fenceNow() const {
    const std::size_t n2 = static_cast<std::size_t>(grid_.rows());
    const detail::BorderedBits b{bordered_.data(), static_cast<std::int64_t>(n2) + 2};
    const std::size_t block_cols = detail::blockColumns(static_cast<std::size_t>(grid_.cols()));
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      std::uint64_t todo = pending_[k] & ~fenced_[k];
      fenced_[k] |= todo;
      dirty_[k] |= todo;
      const std::uint64_t mask = todo;
      for (std::size_t w = k; mask != 0 && w < bands_.size(); w += block_cols) bands_[w] |= mask;
      while (todo != 0) {
        // One run of adjacent columns: contiguous in both column-major layouts (in the
        // bordered one with the border bits between them, which are set anyway).
        unsigned lo = 0, len = 0;
        detail::popBitRun(&todo, &lo, &len);
        const std::size_t f = k * 64 + lo, l = f + len - 1;
        detail::setBitRange(bits_.data(), f * n2, (l + 1) * n2 - 1);
        detail::setBitRange(bordered_.data(), static_cast<std::size_t>(b.at(static_cast<int>(f), 0)),
                            static_cast<std::size_t>(b.at(static_cast<int>(l), static_cast<int>(n2) - 1)));
      }
    }
    unfenced_count_ = 0;
    empty_ = false;
  }

  /// assign()'s cull (the growable map only): marks the circles in reach that lie inside the
  /// union of other circles at least as tall (detail/circle_cover.hpp).
  void cullCoveredCircles() {
    if constexpr (MaxObstacles == 0) {
      std::vector<std::uint32_t> ids;
      std::vector<detail::CoverDisc> discs;
      for (std::size_t i = 0; i < slots_.size(); ++i) {
        const Slot& sl = slots_[i];
        if (!sl.active || sl.shape.kind != ShapeKind::kCircle || sl.n_ranges == 0) continue;
        ids.push_back(static_cast<std::uint32_t>(i));
        discs.push_back(detail::CoverDisc{sl.shape.circle.x, sl.shape.circle.y, sl.shape.circle.radius, sl.shape.height});
      }
      if (ids.size() < kCullThreshold) return;
      std::vector<char> culled(ids.size(), 0);
      if (detail::cullCoveredDiscs(discs, &culled) == 0) return;
      for (std::size_t k = 0; k < ids.size(); ++k) {
        if (!culled[k]) continue;
        slots_[ids[k]].covered = true;
        ++covered_count_;
      }
      tree_valid_ = false;
    }
  }

  /// Before `gone` (a circle that counts) leaves: every covered circle it meets counts again.
  /// It lies inside the union of the circles that count, gone included, so the cells stay
  /// right; the columns gone leaves are then rasterised with it. Covered circles gone does not
  /// meet lie inside the union of the others.
  void uncoverAround(const Slot& gone) {
    const CircleObstacle& g = gone.shape.circle;
    for (Slot& sl : slots_) {
      if (!sl.active || !sl.covered) continue;
      const CircleObstacle& c = sl.shape.circle;
      if (!(std::hypot(c.x - g.x, c.y - g.y) <= (c.radius + g.radius) * (1.0 + 1e-9) + 1e-9)) continue;
      sl.covered = false;
      --covered_count_;
    }
  }

  void computeFootprint(Slot* s) const {
    s->n_ranges = 0;
    if (!blocksLinks(s->shape)) return;
    const detail::Arc& fp = s->geometry.footprint;
    const int n1 = grid_.cols();
    if (!s->shape.keepIn() && fp.empty()) return;
    if (s->shape.keepIn() || fp.full() || 2.0 * fp.half + 2.0 * grid_.step(0) >= kTwoPi) {
      s->ranges[s->n_ranges++] = ColumnRange{0, n1 - 1};
      return;
    }
    // Columns [a, b] meeting the open arc, over every 2*pi shift that lands in the range.
    const double lo = grid_.lower(0), step = grid_.step(0);
    const double k0 = std::ceil((lo - (fp.centre + fp.half)) / kTwoPi);
    for (double k = k0;; k += 1.0) {
      const double a = fp.centre - fp.half + k * kTwoPi;
      const double b = fp.centre + fp.half + k * kTwoPi;
      if (a >= grid_.upper(0)) break;
      int first = static_cast<int>(std::floor((a - lo) / step)) - 1;
      int last = static_cast<int>(std::floor((b - lo) / step)) + 1;
      first = first < 0 ? 0 : first;
      last = last > n1 - 1 ? n1 - 1 : last;
      if (first <= last && s->n_ranges < 3) s->ranges[s->n_ranges++] = ColumnRange{first, last};
    }
  }

  /// Calls f(col, first_row, last_row) for every blocked run of rows of one obstacle in
  /// columns [first, last]; g: the geometry of the circle (or of the polygon's enclosing circle).
  template <typename F>
  void shapeRuns(const ShapeType& shape, const detail::CircleGeometry* g, int first_col, int last_col,
                 unsigned links, F&& f, detail::KnownRows known = detail::KnownRows{}) const {
    if (shape.kind == ShapeKind::kCircle) {
      // The circle's own geometry (a slot's): nothing else on this frame, which plan() reaches
      // through deferral (firmware stack).
      SCARA_PLANNER_ASSERT(g != nullptr);
      detail::ColumnRasterizer raster(robot_, *g, grid_, options_.mode, links);
      runsOf<detail::SpanList>(raster, first_col, last_col, f);
      return;
    }
    if constexpr (MaxVertices > 0) polygonRuns(shape, first_col, last_col, links, f, known);
  }

  /// A polygon's runs, apart so that its geometry's stack lives only while it runs.
  template <typename F>
  void polygonRuns(const ShapeType& shape, int first_col, int last_col, unsigned links, F& f,
                   detail::KnownRows known) const {
    detail::PolygonGeometry<MaxVertices> pg;
    detail::makePolygonGeometry(robot_, shape, options_.clearance, options_.tolerance, &pg);
    detail::PolygonRasterizer<MaxVertices> raster(pg, grid_, options_.mode, links, known);
    runsOf<typename detail::PolygonRasterizer<MaxVertices>::Spans>(raster, first_col, last_col, f);
  }

  /// Calls f(col, first_row, last_row) for every blocked run of rows in columns [first, last],
  /// from a rasteriser's spans (Raster::spans(col, bool* all, Spans*)).
  template <typename Spans, typename Raster, typename F>
  void runsOf(Raster& raster, int first_col, int last_col, F&& f) const {
    const int n2 = grid_.rows();
    const double lo = grid_.lower(1), step = grid_.step(1), inv_step = 1.0 / step;
    // (x - lo) / step by the reciprocal, which is within a few ulps of the quotient; where
    // that is too near an integer or half-integer for floor and ceil to be sure of it (a row
    // edge or centre), by the division itself, so that the rows are the division's.
    auto rowCoordinate = [&](double x) {
      const double t = (x - lo) * inv_step;
      return std::fabs(2.0 * t - detail::roundNearest(2.0 * t)) < 1e-6 ? (x - lo) / step : t;
    };
    Spans spans;
    for (int col = first_col; col <= last_col; ++col) {
      bool all = false;
      raster.spans(col, &all, &spans);
      if (all) {
        f(col, 0, n2 - 1);
        continue;
      }
      spans.normalize();
      for (int i = 0; i < spans.n; ++i) {
        const double u = rowCoordinate(spans.v[i].lo);
        const double v = rowCoordinate(spans.v[i].hi);
        int first, last;
        if (options_.mode == CellMode::kConservative) {
          // Closed rows [j, j+1] meeting the open span (u, v).
          first = static_cast<int>(detail::floorValue(u));
          last = static_cast<int>(detail::ceilValue(v)) - 1;
        } else {
          // Rows whose centre j + 0.5 lies in (u, v).
          first = static_cast<int>(detail::floorValue(u - 0.5)) + 1;
          last = static_cast<int>(detail::ceilValue(v - 0.5)) - 1;
        }
        first = first < 0 ? 0 : first;
        last = last > n2 - 1 ? n2 - 1 : last;
        if (first <= last) f(col, first, last);
      }
    }
  }

  /// Adds the cells of obstacle s in columns [first, last], none of them pending (their bits
  /// hold only cells blocked for certain, which a polygon then need not prove again).
  void rasterizeColumns(const Slot& s, int first_col, int last_col) {
    columns_rasterized_ += static_cast<std::size_t>(last_col - first_col + 1);
    const std::size_t n2 = static_cast<std::size_t>(grid_.rows());
    const detail::KnownRows known{bits_.data(), n2};
    const detail::BorderedBits b{bordered_.data(), static_cast<std::int64_t>(n2) + 2};
    const std::size_t block_cols = detail::blockColumns(static_cast<std::size_t>(grid_.cols()));
    shapeRuns(s.shape, &s.geometry, first_col, last_col, kBothLinks, [&](int col, int first, int last) {
      const std::size_t base = static_cast<std::size_t>(col) * n2;
      detail::setBitRange(bits_.data(), base + static_cast<std::size_t>(first), base + static_cast<std::size_t>(last));
      const std::int64_t at = b.at(col, first);
      detail::setBitRange(bordered_.data(), static_cast<std::size_t>(at), static_cast<std::size_t>(at + (last - first)));
      const std::uint64_t bit = 1ull << (col & 63);
      std::uint64_t* word = bands_.data() + static_cast<std::size_t>(col >> 6);
      for (int band = first >> 6; band <= (last >> 6); ++band) word[static_cast<std::size_t>(band) * block_cols] |= bit;
      dirty_[static_cast<std::size_t>(col >> 6)] |= bit;
      empty_ = false;
    }, known);
  }

  /// Frees the cells of columns [first, last] in both bitmaps: one range each, and in the
  /// bordered one the border bits between the columns set again (not in the band summary;
  /// dirty_ as it was).
  void clearColumnBits(int first, int last) {
    const std::size_t n2 = static_cast<std::size_t>(grid_.rows());
    detail::clearBitRange(bits_.data(), static_cast<std::size_t>(first) * n2, (static_cast<std::size_t>(last) + 1) * n2 - 1);
    const detail::BorderedBits b{bordered_.data(), static_cast<std::int64_t>(n2) + 2};
    const int rows = static_cast<int>(n2);
    detail::clearBitRange(bordered_.data(), static_cast<std::size_t>(b.at(first, 0)),
                          static_cast<std::size_t>(b.at(last, rows - 1)));
    for (int col = first; col < last; ++col) {
      const std::size_t end = static_cast<std::size_t>(b.at(col, rows));  // and the next column's first
      detail::setBitRange(bordered_.data(), end, end + 1);
    }
  }

  /// The last column of the run of pending columns that starts at pending column a.
  int pendingRunEnd(int a) const {
    std::size_t w = static_cast<std::size_t>(a) >> 6;
    std::uint64_t v = ~pending_.data()[w] & (~0ull << (static_cast<unsigned>(a) & 63u));
    while (v == 0) {
      if (++w >= pending_.size()) return grid_.cols() - 1;
      v = ~pending_.data()[w];
    }
    return static_cast<int>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(v))) - 1;
  }

  /// Columns [a, b], all pending, are about to be rasterised: they are no longer pending nor
  /// fenced, and the cells written in them before are freed.
  void takePending(int a, int b) {
    forColumnWords(a, b, [&](std::size_t w, std::uint64_t m) {
      pending_.data()[w] &= ~m;
      unfenced_count_ -= static_cast<std::size_t>(__builtin_popcountll(m & ~fenced_.data()[w]));
      fenced_.data()[w] &= ~m;
    });
    pending_count_ -= static_cast<std::size_t>(b - a + 1);
    clearColumns(a, b);
  }

  /// Frees every cell of columns [first, last] (those written since the last time: one run of
  /// adjacent dirty columns at a time) and their bits in the band summary.
  void clearColumns(int first, int last) {
    const std::size_t block_cols = detail::blockColumns(static_cast<std::size_t>(grid_.cols()));
    forColumnWords(first, last, [&](std::size_t w, std::uint64_t m) {
      std::uint64_t d = dirty_.data()[w] & m;
      if (d == 0) return;
      dirty_.data()[w] &= ~d;
      for (std::size_t k = w; k < bands_.size(); k += block_cols) bands_.data()[k] &= ~d;
      while (d != 0) {
        unsigned lo, len;
        detail::popBitRun(&d, &lo, &len);
        const int col = static_cast<int>(64 * w + lo);
        clearColumnBits(col, col + static_cast<int>(len) - 1);
      }
    });
  }

  /// Calls f(w, mask) for each word w of a column set holding columns of [first, last], mask
  /// their bits in it.
  template <typename F>
  static void forColumnWords(int first, int last, F&& f) {
    const std::size_t wa = static_cast<std::size_t>(first) >> 6, wb = static_cast<std::size_t>(last) >> 6;
    for (std::size_t w = wa; w <= wb; ++w) {
      const unsigned lo = w == wa ? static_cast<unsigned>(first) & 63u : 0u;
      const unsigned hi = w == wb ? static_cast<unsigned>(last) & 63u : 63u;
      f(w, (~0ull << lo) & (~0ull >> (63u - hi)));
    }
  }

  Robot robot_{};
  GridGeometry grid_{};
  CSpaceOptions options_{};
  // The bitmaps are mutable for fence(), which a const reader may have to run first.
  mutable Buffer<std::uint64_t, kWords> bits_;
  mutable Buffer<std::uint64_t, kBorderedWords> bordered_;
  mutable Buffer<std::uint64_t, kBandWords> bands_;  // columnBands()
  Buffer<Slot, MaxObstacles> slots_;
  // The broad phase (forEachNear), rebuilt on first use after the obstacles change.
  // A fixed-size map too small for the hierarchy keeps one-entry placeholders.
  static constexpr std::size_t kTreeCap =
      MaxObstacles == 0 ? 0 : (MaxObstacles <= detail::kBroadPhaseThreshold ? 1 : MaxObstacles);
  static constexpr std::size_t kTreeNodes = kTreeCap == 0 ? 0 : 2 * kTreeCap + 1;
  mutable Buffer<CircleObstacle, kTreeCap> bounds_;  // enclosing circle, by slot
  mutable Buffer<std::uint32_t, kTreeCap> tree_items_, unbounded_, far_;
  mutable Buffer<detail::BoundingNode, kTreeNodes> tree_nodes_;
  mutable std::size_t tree_size_ = 0;
  mutable std::size_t near_count_ = 0;  // bounded obstacles in the near hierarchy, tree_items_[0, near_count_)
  // The same over the obstacles that block nothing at the options' clearance (far_: their
  // slots), looked at only by queries with a larger clearance.
  mutable Buffer<detail::BoundingNode, kTreeNodes> far_nodes_;
  mutable std::size_t far_size_ = 0;
  mutable std::size_t far_count_ = 0;  // far obstacles, in far_[0, far_count_)
  mutable double far_gap_ = std::numeric_limits<double>::infinity();  // see farMayMatter()
  mutable bool far_tree_valid_ = false;
  mutable bool tree_valid_ = false;
  Buffer<std::uint32_t, MaxObstacles> free_slots_;  // inactive slots, reused last-in first-out
  // One bit per column each. pending_: see setDeferred(); fenced_: pending and already blocked
  // in the bitmaps; dirty_: may hold a blocked cell (a clear column need not be cleared).
  Buffer<std::uint64_t, kColumnWords> pending_;
  mutable Buffer<std::uint64_t, kColumnWords> fenced_, dirty_;
  std::size_t pending_count_ = 0;
  mutable std::size_t unfenced_count_ = 0;
  std::size_t active_count_ = 0;
  std::size_t covered_count_ = 0;  // active slots with covered set
  std::size_t columns_rasterized_ = 0;
  std::uint64_t revision_ = 0;
  bool layout_valid_ = false;  // the bitmaps are in grid_'s layout, clear but for dirty_ columns
  mutable bool empty_ = false;  // both bitmaps (and the band summary) known to hold no blocked cell
  bool deferred_ = false;
  bool configured_ = false;
};

}  // namespace scara_planner
