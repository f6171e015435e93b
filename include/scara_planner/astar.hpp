// A* over the implicit 8-connected joint-space grid. The caller owns the SearchWorkspace (the
// per-cell state and heap arrays, sized once), so a fixed-size workspace makes searching
// allocation-free.
// Moves cost one of three numbers (along q1, along q2, diagonal); the heuristic is the exact
// obstacle-free distance of that graph (octile form), hence admissible and consistent, and the
// result is optimal on the grid. Ties are broken deterministically: lower f, then higher g,
// then lower cell index. jump_point.hpp prunes the same search (same open list, same costs,
// same optimal cost) on grids where every move between free cells is allowed.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "scara_planner/detail/bordered_bits.hpp"
#include "scara_planner/grid.hpp"
#include "scara_planner/storage.hpp"

namespace scara_planner {

/// Costs of the three kinds of move. Requires max(along_q1, along_q2) <= diagonal <=
/// along_q1 + along_q2 (true for joint distance and for motion time).
struct MoveCosts {
  double along_q1 = 1.0;  ///< cost of one step along q1
  double along_q2 = 1.0;  ///< cost of one step along q2
  double diagonal = 1.4142135623730951;  ///< cost of one diagonal step
};

/// Which search expands the grid. Both return the optimal grid cost; they may return different
/// paths of that cost.
enum class SearchAlgorithm : std::uint8_t {
  kAuto,       ///< jump points where they apply (corner cutting, the move costs' rule), else A*
  kAStar,      ///< plain A*: every cell it reaches is an expansion (the reference method)
  kJumpPoint,  ///< A* over jump points only (centre cells: checked, A* where a move fails);
               ///< kInvalidArgument where it does not apply
};

/// "auto", "astar" or "jump_point", as the CLI, the scenario files and the ROS parameter spell it.
constexpr const char* toString(SearchAlgorithm a) {
  return a == SearchAlgorithm::kAuto ? "auto" : a == SearchAlgorithm::kAStar ? "astar" : "jump_point";
}

/// How a search runs: which algorithm, the corner rule, the budget and the stop polling.
struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::kAuto;  ///< which search (SearchAlgorithm)
  bool corner_cutting = true;        ///< false: a diagonal move needs both side cells free
  /// 0: unlimited; else the search ends with kBudgetExhausted after this many expansions (with
  /// jump points an expansion is a jump point, each of which may scan many cells).
  std::size_t max_expansions = 0;
  std::uint32_t stop_check_interval = 1024;  ///< expansions between stop-predicate polls
};

/// What a search returns besides the path it leaves in the workspace (extractPath reads it).
struct SearchResult {
  Status status = Status::kNoPath;  ///< kOk, kNoPath, kBudgetExhausted, kStopped, kInvalidArgument or kCapacityExceeded
  double cost = std::numeric_limits<double>::infinity();  ///< goal's g when found
  std::size_t expanded = 0;   ///< cells taken from the open list
  std::size_t reached = 0;    ///< cells closed; on kNoPath the size of the start's component
  std::size_t scanned = 0;    ///< jump point search: cells looked at while jumping (A*: 0)
  SearchAlgorithm algorithm = SearchAlgorithm::kAStar;  ///< the search that ran
};

/// No-op move check: in conservative mode every move between free cells is safe.
struct AnyMoveAllowed {
  /// Always true.
  bool operator()(CellIndex, CellIndex) const { return true; }
};

namespace detail {
// Direction k: (dcol, drow). Orthogonal moves first so that equal-cost ties prefer them.
constexpr int kDirCol[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDirRow[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace detail

namespace detail {
template <typename Ws>
class OpenList;
template <typename Ws>
class SlotHeap;

/// One bit per 64 x 64 block of the row-major copy (filled by this search or not).
constexpr std::size_t filledBlockWords(std::size_t cols, std::size_t rows) {
  return (blockCount(cols, rows) + 63) / 64;
}
/// The two block summaries that let runs skip free blocks unread: per 64-row band one bit per
/// block column, per block column one bit per band (set: the block holds a blocked cell).
constexpr std::size_t skipWords(std::size_t cols, std::size_t rows) {
  return ((rows + 63) / 64) * ((blockColumns(cols) + 63) / 64) + blockColumns(cols) * (((rows + 63) / 64 + 63) / 64);
}
/// What BorderedCopies needs when the caller has the column-major copy: the row-major copy,
/// three bits per block (filled; cells possibly not all free; cells all blocked) and the
/// block summaries.
constexpr std::size_t borderedRowWords(std::size_t cols, std::size_t rows) {
  return borderedWords(cols, rows) + 3 * filledBlockWords(cols, rows) + skipWords(cols, rows);
}
/// Everything BorderedCopies needs with its own column-major copy (after the above).
constexpr std::size_t borderedCopiesWords(std::size_t cols, std::size_t rows) {
  return borderedRowWords(cols, rows) + borderedWords(cols, rows);
}
/// borderedCopiesWords() of any grid of at most max_cells cells: the copies as above; the blocks
/// B = (cols / 64 + 1)(rows / 64 + 1) <= max_cells / 4096 + 2 max_cells / 64 + 1, three bits
/// each; the summaries at most 2 (B / 64 + 1) + bands + block columns words, and bands +
/// block columns <= (cols + rows) / 64 + 2 <= (max_cells + 1) / 64 + 2.
constexpr std::size_t borderedCapacity(std::size_t max_cells) {
  return max_cells == 0 ? 0
                        : 2 * ((64 + 3 * max_cells + 6 + 63) / 64 + 2) +
                              5 * ((max_cells / 4096 + max_cells / 32 + 64) / 64 + 1) + (max_cells + 1) / 64 + 2;
}
}  // namespace detail

/// Open cells a fixed-size workspace holds at once by default: 64 plus one per 8 cells (or
/// every cell, whichever is fewer); 0 for growable storage. A search that needs more ends
/// with kCapacityExceeded.
constexpr std::size_t defaultOpenCapacity(std::size_t max_cells) {
  return max_cells == 0 ? 0 : (64 + max_cells / 8 < max_cells ? 64 + max_cells / 8 : max_cells);
}

namespace detail {
/// What both workspace layouts share: one state byte per cell (0 = unseen, else open or
/// closed plus the parent direction), the jump point copies of the C-space and the move costs
/// of the last search.
template <std::size_t MaxCells>
class SearchWorkspaceCommon {
 public:
  static constexpr std::uint8_t kNoParent = 8;

  /// Parent direction of a closed or open cell (0..7), or kNoParent for the start. After jump
  /// point search the parent lies one or more cells away in that direction.
  std::uint8_t parent(CellIndex c) const { return static_cast<std::uint8_t>(state_.data()[c] & kParentMask); }
  /// True when c was closed (expanded) by the last search.
  bool closed(CellIndex c) const { return (state_.data()[c] & kClosedBit) != 0; }
  /// The search that filled this workspace last.
  SearchAlgorithm lastAlgorithm() const { return last_; }
  /// Row-major 64 x 64 blocks that jump point searches have filled since the copies were last
  /// rebuilt (for benchmarks: how much of the grid runs along q1 reached); 0 before any.
  std::size_t rowBlocksFilled() const {
    if (bordered_from_ == nullptr) return 0;
    const std::size_t cols = static_cast<std::size_t>(bordered_cols_), rows = static_cast<std::size_t>(bordered_rows_);
    const std::uint64_t* filled = bordered_.data() + borderedWords(cols, rows);
    std::size_t n = 0;
    for (std::size_t k = 0; k < filledBlockWords(cols, rows); ++k)
      n += static_cast<std::size_t>(__builtin_popcountll(filled[k]));
    return n;
  }
  /// Cost of k moves in direction d of the last search, computed exactly as the search did.
  double segmentCost(std::uint8_t d, std::uint32_t k) const {
    return k == 1 ? move_cost_[d] : static_cast<double>(k) * move_cost_[d];
  }

  // Used by the searches (aStar, jumpPointSearch) only.
  static constexpr std::uint8_t kParentMask = 0x0F;
  static constexpr std::uint8_t kOpenBit = 0x40;
  static constexpr std::uint8_t kClosedBit = 0x80;
  /// Makes room for the state bytes of n cells and the jump point copies of `words` words;
  /// false when a fixed capacity is too small.
  [[nodiscard]] bool reserveCommon(std::size_t n, std::size_t words) {
    if (!state_.reserve(n) || (words != 0 && !bordered_.reserve(words))) return false;
    if (words > bordered_reserved_) {  // possibly new memory: nothing in it is defined
      bordered_reserved_ = words;
      bordered_defined_ = 0;
      bordered_from_ = nullptr;
      row_words_zero_ = true;  // defineBordered() zeroes it before the search uses it
    }
    return true;
  }
  /// Gives the first `words` words of bordered_ defined values (zero) where they have none yet.
  /// The copies are filled piecewise, with masked writes beside bits not filled yet, so every
  /// word they use must be defined from the start; each word is zeroed once per allocation.
  void defineBordered(std::size_t words) {
    if (words <= bordered_defined_) return;
    std::memset(bordered_.data() + bordered_defined_, 0, (words - bordered_defined_) * sizeof(std::uint64_t));
    bordered_defined_ = words;
  }
  void begin(SearchAlgorithm a, const MoveCosts& c) {
    last_ = a;
    const double m[8] = {c.along_q1, c.along_q1, c.along_q2, c.along_q2, c.diagonal, c.diagonal, c.diagonal, c.diagonal};
    for (int k = 0; k < 8; ++k) move_cost_[k] = m[k];
  }

  ScratchArray<std::uint8_t, MaxCells> state_;
  ScratchArray<std::uint64_t, borderedCapacity(MaxCells)> bordered_;
  // What bordered_ was built from (jump point search skips the copy while it is unchanged).
  const std::uint64_t* bordered_from_ = nullptr;
  std::size_t bordered_reserved_ = 0, bordered_defined_ = 0;  // bordered_: words asked for, words defined
  const std::uint64_t* bordered_by_col_ = nullptr;  // the caller's column-major copy, if any
  std::uint64_t bordered_revision_ = 0;
  int bordered_cols_ = 0, bordered_rows_ = 0;
  // What the row-major words hold, whatever was built since: all zero (fresh), or blocks of a
  // row_cols_ x row_rows_ grid as its block bits describe them.
  bool row_words_zero_ = true;
  int row_cols_ = 0, row_rows_ = 0;
  double move_cost_[8] = {};
  SearchAlgorithm last_ = SearchAlgorithm::kAStar;
};
}  // namespace detail

/// The caller-owned memory of aStar() and jumpPointSearch(), sized once by reserve(). Two
/// layouts with the same expansion order and results:
/// - MaxCells == 0 (growable, for hosts): per cell g, a parent jump length and a touched
///   list, and an open list of lazily deleted entries (a radix heap, detail::OpenList) with
///   room for one entry per cell, so that a search never runs out of room.
/// - MaxCells > 0 (fixed, for firmware): per cell the state byte and one index (the open
///   slot of an open cell, the jump length of a closed one), and MaxOpen open slots, each
///   holding g, f and a place in an exact binary heap with decrease-key (detail::SlotHeap).
///   A search that has more than MaxOpen cells open at once ends with kCapacityExceeded.
///   Only open cells keep their g.
template <std::size_t MaxCells = 0, std::size_t MaxOpen = defaultOpenCapacity(MaxCells)>
class SearchWorkspace : public detail::SearchWorkspaceCommon<MaxCells> {
  static_assert(MaxOpen > 0 && MaxOpen <= MaxCells, "a fixed workspace holds 1 .. MaxCells open cells");
  using Base = detail::SearchWorkspaceCommon<MaxCells>;

 public:
  static constexpr bool kCompact = true;  ///< the fixed-size layout (open slots, 16-bit indices)
  static constexpr std::size_t kMaxOpen = MaxOpen;  ///< most cells open at once
  /// The per-cell index: 16 bits where every cell index and jump length fits.
  using Index = typename std::conditional<(MaxCells < 0xFFFFu), std::uint16_t, std::uint32_t>::type;
  /// One open-list entry: a cell with its f = g + h and g.
  struct HeapEntry {
    double f;        ///< g + heuristic
    double g;        ///< cost from the start
    CellIndex cell;  ///< the cell's flat index
  };
  /// One open cell of the fixed-size layout.
  struct Slot {
    double f;    ///< g + heuristic
    double g;    ///< cost from the start
    Index cell;  ///< the cell's flat index
    Index jump;  ///< jump point search: cells back to the parent
    Index pos;   ///< place in the heap
  };

  /// Makes room for a grid of n cells. kCapacityExceeded when n exceeds MaxCells.
  [[nodiscard]] Status reserve(std::size_t n) {
    return n <= MaxCells && this->reserveCommon(n, 0) ? Status::kOk : Status::kCapacityExceeded;
  }
  /// Makes room for jump point search on a cols x rows grid (its bordered bit copy).
  [[nodiscard]] Status reserveJumpPoint(std::size_t cols, std::size_t rows) {
    return cols * rows <= MaxCells && this->reserveCommon(cols * rows, detail::borderedCopiesWords(cols, rows))
               ? Status::kOk
               : Status::kCapacityExceeded;
  }
  /// After jump point search: how many cells back, in the parent direction, the parent of an
  /// open or closed cell with a parent lies.
  std::uint32_t jumpLength(CellIndex c) const {
    return this->closed(c) ? cell_index_[c] : slots_[cell_index_[c]].jump;
  }
  /// Cost from the start of an open cell of the last search; +inf for an unseen or closed one
  /// (this layout keeps g only while a cell is open).
  double g(CellIndex c) const {
    return (this->state_.data()[c] & (Base::kOpenBit | Base::kClosedBit)) == Base::kOpenBit
               ? slots_[cell_index_[c]].g
               : std::numeric_limits<double>::infinity();
  }

  /// Fills the workspace (friend: reads and writes its private state).
  template <std::size_t M, std::size_t K, typename Blocked, typename MoveCheck>
  friend SearchResult aStar(const GridGeometry&, const Blocked&, const MoveCheck&, CellIndex, CellIndex,
                            const MoveCosts&, const SearchOptions&, const StopPredicate&, SearchWorkspace<M, K>*);
  /// Fills the workspace (friend: reads and writes its private state).
  template <std::size_t M, std::size_t K>
  friend SearchResult jumpPointSearch(const GridGeometry&, const std::uint64_t*, const std::uint64_t*,
                                      const std::uint64_t*, std::uint64_t, CellIndex, CellIndex, const MoveCosts&,
                                      const SearchOptions&, const StopPredicate&, SearchWorkspace<M, K>*);
  template <typename Ws>
  friend class detail::SlotHeap;

 private:
  // Jump point search: nothing to remember between searches (a search clears every state).
  void clearForJumpPoint(std::size_t n) { std::memset(this->state_.data(), 0, n); }
  void clearForAStar(std::size_t n) { std::memset(this->state_.data(), 0, n); }
  void touch(CellIndex) {}
  void untouchAll() {}
  /// The flood fill's queue (see floodFill in jump_point.hpp): the heap's index array.
  Index* floodQueue() { return heap_; }
  static constexpr std::size_t floodQueueCapacity(std::size_t) { return MaxOpen; }

  Index cell_index_[MaxCells];
  Slot slots_[MaxOpen];
  Index heap_[MaxOpen];  // [0, size): the heap of open slots; [size, MaxOpen): free slots
};

/// The growable layout (MaxCells = 0): g per cell and a radix-heap open list, sized by
/// reserve() to any grid.
template <>
class SearchWorkspace<0, 0> : public detail::SearchWorkspaceCommon<0> {
  using Base = detail::SearchWorkspaceCommon<0>;

 public:
  static constexpr bool kCompact = false;  ///< the growable layout (g per cell)
  /// One open-list entry: a cell with its f = g + h and g.
  struct HeapEntry {
    double f;        ///< g + heuristic
    double g;        ///< cost from the start
    CellIndex cell;  ///< the cell's flat index
  };

  /// Makes room for a grid of n cells (no-op if already large enough).
  [[nodiscard]] Status reserve(std::size_t n) {
    if (!g_.reserve(n) || !reserveCommon(n, 0) || !nodes_.reserve(n) || !low_.reserve(n))
      return Status::kCapacityExceeded;
    if (n > reserved_) {  // possibly new, uninitialised state
      reserved_ = n;
      zero_upto_ = 0;
    }
    return Status::kOk;
  }
  /// Makes room for jump point search on a cols x rows grid (its bordered bit copy).
  [[nodiscard]] Status reserveJumpPoint(std::size_t cols, std::size_t rows) {
    if (reserve(cols * rows) != Status::kOk || !reserveCommon(cols * rows, detail::borderedCopiesWords(cols, rows)) ||
        !touched_.reserve(cols * rows) || !jump_len_.reserve(cols * rows))
      return Status::kCapacityExceeded;
    return Status::kOk;
  }
  /// After jump point search: how many cells back, in the parent direction, the parent of an
  /// open or closed cell with a parent lies.
  std::uint32_t jumpLength(CellIndex c) const { return jump_len_.data()[c]; }
  /// Cost from the start of an open or closed cell of the last search; +inf for an unseen one.
  double g(CellIndex c) const {
    return (state_.data()[c] & (kOpenBit | kClosedBit)) ? g_.data()[c] : std::numeric_limits<double>::infinity();
  }

  /// Fills the workspace (friend: reads and writes its private state).
  template <std::size_t M, std::size_t K, typename Blocked, typename MoveCheck>
  friend SearchResult aStar(const GridGeometry&, const Blocked&, const MoveCheck&, CellIndex, CellIndex,
                            const MoveCosts&, const SearchOptions&, const StopPredicate&, SearchWorkspace<M, K>*);
  /// Fills the workspace (friend: reads and writes its private state).
  template <std::size_t M, std::size_t K>
  friend SearchResult jumpPointSearch(const GridGeometry&, const std::uint64_t*, const std::uint64_t*,
                                      const std::uint64_t*, std::uint64_t, CellIndex, CellIndex, const MoveCosts&,
                                      const SearchOptions&, const StopPredicate&, SearchWorkspace<M, K>*);
  template <typename Ws>
  friend class detail::OpenList;

 private:
  // The open list (detail::OpenList) lives in nodes_ (radix buckets, singly linked) and low_
  // (the exact heap); both are touched only as far as used.
  static constexpr std::uint32_t kNil = 0xFFFFFFFFu;
  struct Node {  // a HeapEntry plus its bucket link, packed into 24 bytes
    double f;
    double g;
    CellIndex cell;
    std::uint32_t next;
  };
  // Jump point search clears only the cells it touched: state_ is zero on [0, zero_upto_)
  // except at touched_[0 .. touched_count_). A* and the no-path flood fill dirty everything.
  void clearForJumpPoint(std::size_t n) {
    if (zero_upto_ >= n) {
      for (std::size_t i = 0; i < touched_count_; ++i) state_.data()[touched_.data()[i]] = 0;
    } else {
      std::memset(state_.data(), 0, n);
      zero_upto_ = n;
    }
    touched_count_ = 0;
  }
  void clearForAStar(std::size_t n) {
    std::memset(state_.data(), 0, n);
    zero_upto_ = 0;  // every reached cell is left marked
  }
  void touch(CellIndex c) { touched_.data()[touched_count_++] = c; }
  void untouchAll() {
    zero_upto_ = 0;
    touched_count_ = 0;
  }
  CellIndex* floodQueue() { return touched_.data(); }
  static constexpr std::size_t floodQueueCapacity(std::size_t n) { return n; }

  ScratchArray<double, 0> g_;
  ScratchArray<Node, 0> nodes_;
  ScratchArray<HeapEntry, 0> low_;
  // Jump point search: cells from each open or closed jump point back to its parent (valid
  // where the state has a parent direction).
  ScratchArray<std::uint32_t, 0> jump_len_;
  ScratchArray<CellIndex, 0> touched_;
  std::size_t touched_count_ = 0, zero_upto_ = 0, reserved_ = 0;
  std::uint32_t head_[65];  // bucket b's first node, valid where its bit is set
};

namespace detail {
/// The open list's order: lower f, then higher g, then lower cell index.
template <typename Entry>
inline bool entryLess(const Entry& a, const Entry& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.g != b.g) return a.g > b.g;
  return a.cell < b.cell;
}
/// The radix key of f: for f >= 0 the IEEE bit pattern orders like the value.
inline std::uint64_t keyBits(double f) {
  std::uint64_t b;
  std::memcpy(&b, &f, sizeof b);
  return f >= 0.0 ? b : 0u;  // f >= 0 always; anything else sorts first and is ordered exactly
}

/// The open list of both searches, in a workspace's arrays: a radix heap on the bit pattern of
/// f (a monotone key: popped f never decrease, up to rounding) in front of a small exact heap.
/// An entry whose key is <= `last_` (the key last moved into the exact heap: ties, and the rare
/// rounding dip below it) goes into the exact heap, ordered by the full (f, -g, cell) key; any
/// other goes, in O(1), to bucket b = the highest bit in which its key differs from `last_`.
/// Every bucketed key is above every key of the exact heap, so its top is the exact minimum of
/// the whole open list and the expansion order is the documented one. When the exact heap runs
/// dry, the lowest bucket's smallest key becomes `last_` and its entries move into the exact
/// heap (key == last_) or into lower buckets. An improved cell is pushed again and its old entry
/// dropped when met (lazy deletion: no positions to maintain). The n nodes reserved hold every
/// live entry (fewer than n); if stale ones ever fill them they are reclaimed in place.
template <typename Ws>
class OpenList {
 public:
  using Entry = typename Ws::HeapEntry;
  using Node = typename Ws::Node;
  static constexpr std::uint32_t kNil = Ws::kNil;
  static_assert(sizeof(Node) == 24, "Node packs a HeapEntry and a link");

  OpenList(Ws* ws, std::size_t n, double f_first)
      : g_(ws->g_.data()), state_(ws->state_.data()), nodes_(ws->nodes_.data()), low_(ws->low_.data()),
        head_(ws->head_), jump_len_(ws->jump_len_.data()), n_(n), last_(keyBits(f_first)) {}

  /// g of an open cell.
  double g(CellIndex q) const { return g_[q]; }
  /// Gives q (unseen or open, whose state the caller has just set open) cost g and key f.
  /// False when no node was left for the entry (only possible if n live entries exist).
  bool put(CellIndex q, bool /*was_open*/, double g, double f) {
    g_[q] = g;
    return push(Entry{f, g, q});
  }
  /// Jump point search: the open cell q's parent lies k cells back.
  void setJump(CellIndex q, std::uint32_t k) { jump_len_[q] = k; }

  /// An entry is live while its cell is open with exactly this g.
  bool live(const Entry& e) const { return (state_[e.cell] & Ws::kClosedBit) == 0 && g_[e.cell] == e.g; }
  /// False when no node was left for the entry (only possible if n live entries exist).
  bool push(const Entry& e) {
    const std::uint64_t k = keyBits(e.f);
    if (k <= last_) {
      lowPush(e);
      return true;
    }
    std::uint32_t i;
    if (free_list_ != kNil) {
      i = free_list_;
      free_list_ = nodes_[i].next;
    } else if (node_top_ < n_) {
      i = node_top_++;
    } else if (compact()) {
      i = free_list_;
      free_list_ = nodes_[i].next;
    } else {
      return false;
    }
    nodes_[i].f = e.f;
    nodes_[i].g = e.g;
    nodes_[i].cell = e.cell;
    link(i, k);
    return true;
  }
  /// The least live entry, removed; false when the open list is empty.
  bool pop(Entry* out) {
    for (;;) {
      if (low_size_ == 0 && !refill()) return false;
      *out = lowPop();
      if (live(*out)) return true;
    }
  }

 private:
  void lowSiftUp(std::size_t i, const Entry e) {
    while (i > 0) {
      const std::size_t p = (i - 1) >> 1;
      if (!entryLess(e, low_[p])) break;
      low_[i] = low_[p];
      i = p;
    }
    low_[i] = e;
  }
  void lowCompact() {
    std::size_t w = 0;
    for (std::size_t i = 0; i < low_size_; ++i)
      if (live(low_[i])) low_[w++] = low_[i];
    low_size_ = 0;
    for (std::size_t i = 0; i < w; ++i) lowSiftUp(low_size_++, low_[i]);
  }
  void lowPush(const Entry& e) {
    if (low_size_ == n_) lowCompact();
    lowSiftUp(low_size_++, e);
  }
  Entry lowPop() {
    const Entry top = low_[0];
    const std::size_t size = --low_size_;
    if (size > 0) {
      const Entry x = low_[size];
      std::size_t i = 0;
      for (;;) {
        std::size_t c = 2 * i + 1;
        if (c >= size) break;
        if (c + 1 < size && entryLess(low_[c + 1], low_[c])) ++c;
        low_[i] = low_[c];
        i = c;
      }
      lowSiftUp(i, x);
    }
    return top;
  }
  void release(std::uint32_t i) {
    nodes_[i].next = free_list_;
    free_list_ = i;
  }
  bool liveNode(std::uint32_t i) const { return live(Entry{nodes_[i].f, nodes_[i].g, nodes_[i].cell}); }
  void link(std::uint32_t i, std::uint64_t k) {
    const int b = 64 - __builtin_clzll(k ^ last_);
    const std::uint64_t bit = 1ull << (b - 1);
    nodes_[i].next = (used_ & bit) ? head_[b] : kNil;
    head_[b] = i;
    used_ |= bit;
  }
  // Drops stale nodes from every bucket; false when none was freed.
  bool compact() {
    for (std::uint64_t m = used_; m != 0; m &= m - 1) {
      const int b = __builtin_ctzll(m) + 1;
      std::uint32_t keep = kNil;
      for (std::uint32_t i = head_[b]; i != kNil;) {
        const std::uint32_t next = nodes_[i].next;
        if (liveNode(i)) {
          nodes_[i].next = keep;
          keep = i;
        } else {
          release(i);
        }
        i = next;
      }
      head_[b] = keep;
      if (keep == kNil) used_ &= ~(1ull << (b - 1));
    }
    return free_list_ != kNil;
  }
  // Refills the exact heap from the lowest non-empty bucket. False when the open list is empty.
  bool refill() {
    while (low_size_ == 0) {
      if (used_ == 0) return false;
      const int b = __builtin_ctzll(used_) + 1;
      used_ &= ~(1ull << (b - 1));
      std::uint64_t mn = ~0ull;
      std::uint32_t keep = kNil;
      for (std::uint32_t i = head_[b]; i != kNil;) {
        const std::uint32_t next = nodes_[i].next;
        if (liveNode(i)) {
          const std::uint64_t k = keyBits(nodes_[i].f);
          mn = k < mn ? k : mn;
          nodes_[i].next = keep;
          keep = i;
        } else {
          release(i);
        }
        i = next;
      }
      if (keep == kNil) continue;
      last_ = mn;
      for (std::uint32_t i = keep; i != kNil;) {
        const std::uint32_t next = nodes_[i].next;
        const std::uint64_t k = keyBits(nodes_[i].f);
        if (k == last_) {
          lowPush(Entry{nodes_[i].f, nodes_[i].g, nodes_[i].cell});
          release(i);
        } else {
          link(i, k);
        }
        i = next;
      }
    }
    return true;
  }

  double* g_;
  const std::uint8_t* state_;
  Node* nodes_;
  Entry* low_;
  std::uint32_t* head_;
  std::uint32_t* jump_len_;
  std::size_t n_;
  std::size_t low_size_ = 0;
  std::uint64_t last_;
  std::uint64_t used_ = 0;  // bit b-1: bucket b non-empty
  std::uint32_t node_top_ = 0, free_list_ = kNil;
};

/// The open list of a fixed-size workspace: at most Ws::kMaxOpen open cells, each in one slot
/// (g, f, cell) of an exact binary heap ordered by entryLess, whose place the slot remembers so
/// that an improved cell moves in place (decrease-key). Each open cell has exactly one entry,
/// so the order of expansion is the documented one, the same as detail::OpenList's. A popped
/// cell's slot is freed and its jump length moved into the per-cell index.
template <typename Ws>
class SlotHeap {
 public:
  using Entry = typename Ws::HeapEntry;
  using Index = typename Ws::Index;
  static constexpr std::size_t kCapacity = Ws::kMaxOpen;

  SlotHeap(Ws* ws, std::size_t /*n*/, double /*f_first*/)
      : slots_(ws->slots_), heap_(ws->heap_), cell_index_(ws->cell_index_) {
    for (std::size_t i = 0; i < kCapacity; ++i) heap_[i] = static_cast<Index>(i);
  }

  /// g of an open cell.
  double g(CellIndex q) const { return slots_[cell_index_[q]].g; }
  /// Gives q (unseen or open, whose state the caller has just set open) cost g and key f.
  /// False when q is new and every slot is taken.
  bool put(CellIndex q, bool was_open, double g, double f) {
    std::size_t at;
    if (was_open) {
      at = slots_[cell_index_[q]].pos;
    } else {
      if (size_ == kCapacity) return false;
      at = size_++;
      const Index s = heap_[at];
      cell_index_[q] = s;
      slots_[s].cell = static_cast<Index>(q);
      slots_[s].pos = static_cast<Index>(at);
    }
    Slot& slot = slots_[heap_[at]];
    slot.f = f;
    slot.g = g;
    // A lower g lowers f or keeps it and loses the tie on g: the entry may move either way.
    siftDown(siftUp(at));
    return true;
  }
  /// Jump point search: the open cell q's parent lies k cells back.
  void setJump(CellIndex q, std::uint32_t k) { slots_[cell_index_[q]].jump = static_cast<Index>(k); }
  /// The least entry, removed (its cell's index then holds its jump length); false when empty.
  bool pop(Entry* out) {
    if (size_ == 0) return false;
    const Index top = heap_[0];
    const Slot& s = slots_[top];
    *out = Entry{s.f, s.g, s.cell};
    cell_index_[s.cell] = s.jump;
    --size_;
    if (size_ > 0) {
      place(0, heap_[size_]);
      siftDown(0);
    }
    heap_[size_] = top;  // free again
    return true;
  }

 private:
  using Slot = typename Ws::Slot;
  bool less(Index a, Index b) const {
    const Slot& x = slots_[a];
    const Slot& y = slots_[b];
    return entryLess(Entry{x.f, x.g, x.cell}, Entry{y.f, y.g, y.cell});
  }
  void place(std::size_t at, Index s) {
    heap_[at] = s;
    slots_[s].pos = static_cast<Index>(at);
  }
  std::size_t siftUp(std::size_t at) {
    const Index s = heap_[at];
    while (at > 0) {
      const std::size_t p = (at - 1) >> 1;
      if (!less(s, heap_[p])) break;
      place(at, heap_[p]);
      at = p;
    }
    place(at, s);
    return at;
  }
  void siftDown(std::size_t at) {
    const Index s = heap_[at];
    for (;;) {
      std::size_t c = 2 * at + 1;
      if (c >= size_) break;
      if (c + 1 < size_ && less(heap_[c + 1], heap_[c])) ++c;
      if (!less(heap_[c], s)) break;
      place(at, heap_[c]);
      at = c;
    }
    place(at, s);
  }

  Slot* slots_;
  Index* heap_;
  Index* cell_index_;
  std::size_t size_ = 0;
};

/// The open list a workspace layout uses.
template <typename Ws>
struct OpenListOf {
  using type = typename std::conditional<Ws::kCompact, SlotHeap<Ws>, OpenList<Ws>>::type;
};

/// The octile heuristic: the exact obstacle-free cost to the goal cell.
struct OctileHeuristic {
  int goal_col, goal_row;
  double c1, c2, cd;
  double operator()(int col, int row) const {
    const int dc = col > goal_col ? col - goal_col : goal_col - col;
    const int dr = row > goal_row ? row - goal_row : goal_row - row;
    const int m = dc < dr ? dc : dr;
    return m * cd + (dc - m) * c1 + (dr - m) * c2;
  }
};

/// Counts one expansion of `top` and says whether the search ends with it: at the goal (kOk,
/// with its cost) or at the expansion budget (kBudgetExhausted).
template <typename Entry>
inline bool endsSearch(const Entry& top, CellIndex goal, const SearchOptions& options, SearchResult* r) {
  ++r->reached;
  ++r->expanded;
  if (top.cell == goal) {
    r->status = Status::kOk;
    r->cost = top.g;
    return true;
  }
  if (options.max_expansions != 0 && r->expanded >= options.max_expansions) {
    r->status = Status::kBudgetExhausted;
    return true;
  }
  return false;
}

/// Counts down expansions between polls of a StopPredicate.
class StopPoller {
 public:
  StopPoller(const StopPredicate& stop, std::uint32_t interval)
      : stop_(stop), interval_(interval == 0 ? 1 : interval), left_(interval_) {}
  /// Called once per expansion (and once per `work` chunk of extra work); true when stopped.
  bool tick() {
    if (--left_ != 0) return false;
    left_ = interval_;
    return stop_();
  }

 private:
  const StopPredicate& stop_;
  std::uint32_t interval_, left_;
};
}  // namespace detail

/// Plain A* from start to goal (internal cell indices). `blocked(CellIndex)` says whether a
/// cell is blocked; `move_ok(from, to)` vets each move (AnyMoveAllowed in conservative mode).
/// On success the path is read back with extractPath(). Statuses: kOk, kNoPath,
/// kBudgetExhausted, kStopped, kCapacityExceeded. `options.algorithm` is not consulted here
/// (the Planner dispatches).
template <std::size_t MaxCells, std::size_t MaxOpen, typename Blocked, typename MoveCheck>
SearchResult aStar(const GridGeometry& grid, const Blocked& blocked, const MoveCheck& move_ok, CellIndex start,
                   CellIndex goal, const MoveCosts& costs, const SearchOptions& options, const StopPredicate& stop,
                   SearchWorkspace<MaxCells, MaxOpen>* ws) {
  using Ws = SearchWorkspace<MaxCells, MaxOpen>;
  using Entry = typename Ws::HeapEntry;
  SearchResult result;
  result.algorithm = SearchAlgorithm::kAStar;
  const std::size_t n = grid.cellCount();
  if (ws->reserve(n) != Status::kOk) {
    result.status = Status::kCapacityExceeded;
    return result;
  }
  SCARA_PLANNER_ASSERT(start < n && goal < n);
  ws->begin(SearchAlgorithm::kAStar, costs);
  std::uint8_t* state = ws->state_.data();
  ws->clearForAStar(n);

  const int n1 = grid.cols();
  const int n2 = grid.rows();
  const Cell goal_cell = grid.cell(goal);
  const double c1 = costs.along_q1, c2 = costs.along_q2, cd = costs.diagonal;
  const detail::OctileHeuristic heuristic{goal_cell.col, goal_cell.row, c1, c2, cd};
  const double move_cost[8] = {c1, c1, c2, c2, cd, cd, cd, cd};
  const std::int64_t offset[8] = {
      static_cast<std::int64_t>(n2), -static_cast<std::int64_t>(n2), 1, -1,
      static_cast<std::int64_t>(n2) + 1, static_cast<std::int64_t>(n2) - 1,
      -static_cast<std::int64_t>(n2) + 1, -static_cast<std::int64_t>(n2) - 1};
  const Cell sc = grid.cell(start);
  const double f_start = heuristic(sc.col, sc.row);
  typename detail::OpenListOf<Ws>::type open(ws, n, f_start);

  const bool corner_cutting = options.corner_cutting;
  bool out_of_nodes = false;
  // kChecked: the cell is on the grid's border, so neighbours need bounds checks.
  auto expand = [&](auto checked, CellIndex p, int col, int row, double gp) {
    constexpr bool kChecked = decltype(checked)::value;
    for (int k = 0; k < 8; ++k) {
      const int nc = col + detail::kDirCol[k];
      const int nr = row + detail::kDirRow[k];
      if (kChecked && (nc < 0 || nc >= n1 || nr < 0 || nr >= n2)) continue;
      const CellIndex q = static_cast<CellIndex>(static_cast<std::int64_t>(p) + offset[k]);
      const std::uint8_t st = state[q];
      if ((st & Ws::kClosedBit) || blocked(q)) continue;
      if (k >= 4 && !corner_cutting &&
          (blocked(static_cast<CellIndex>(static_cast<std::int64_t>(p) + offset[k < 6 ? 0 : 1])) ||
           blocked(static_cast<CellIndex>(static_cast<std::int64_t>(p) + (detail::kDirRow[k] > 0 ? 1 : -1)))))
        continue;
      const double ng = gp + move_cost[k];
      if ((st & Ws::kOpenBit) && !(ng < open.g(q))) continue;
      if (!move_ok(p, q)) continue;
      state[q] = static_cast<std::uint8_t>(Ws::kOpenBit | k);
      out_of_nodes |= !open.put(q, (st & Ws::kOpenBit) != 0, ng, ng + heuristic(nc, nr));
    }
  };

  state[start] = static_cast<std::uint8_t>(Ws::kOpenBit | Ws::kNoParent);
  (void)open.put(start, false, 0.0, f_start);

  detail::StopPoller poller(stop, options.stop_check_interval);
  Entry top;
  while (open.pop(&top)) {
    state[top.cell] = static_cast<std::uint8_t>((state[top.cell] & Ws::kParentMask) | Ws::kClosedBit);
    if (detail::endsSearch(top, goal, options, &result)) return result;
    if (poller.tick()) {
      result.status = Status::kStopped;
      return result;
    }
    const CellIndex p = top.cell;
    const Cell pc = grid.cell(p);
    const int col = pc.col, row = pc.row;
    if (col > 0 && col < n1 - 1 && row > 0 && row < n2 - 1)
      expand(std::false_type{}, p, col, row, top.g);
    else
      expand(std::true_type{}, p, col, row, top.g);
    if (out_of_nodes) {
      result.status = Status::kCapacityExceeded;
      return result;
    }
  }
  result.status = Status::kNoPath;
  return result;
}

/// Walks the parents from goal back to the start; calls out(CellIndex) from start to goal.
/// `cells` is scratch of at least (path length) entries; returns the number of cells, every
/// two consecutive ones adjacent (0 when `capacity` is too small or the workspace holds no
/// path to `goal`). After jump point search a parent lies k >= 1 cells away along its
/// direction: the walk steps back cell by cell to the first closed cell whose g plus the
/// segment's cost equals the cell's g exactly (the parent itself, or an equally good cell on
/// the way), so the cells returned always form a path of the search's cost.
template <std::size_t MaxCells, std::size_t MaxOpen>
std::size_t extractPath(const GridGeometry& grid, const SearchWorkspace<MaxCells, MaxOpen>& ws, CellIndex goal,
                        CellIndex* cells, std::size_t capacity) {
  using Ws = SearchWorkspace<MaxCells, MaxOpen>;
  const std::int64_t n2 = grid.rows();
  const std::int64_t n = static_cast<std::int64_t>(grid.cellCount());
  const bool multi = ws.lastAlgorithm() == SearchAlgorithm::kJumpPoint;
  std::size_t len = 0;
  CellIndex c = goal;
  if (!ws.closed(c)) return 0;
  for (;;) {
    if (len >= capacity) return 0;
    cells[len++] = c;
    const std::uint8_t k = ws.parent(c);
    if (k == Ws::kNoParent) break;
    const std::int64_t step = detail::kDirCol[k] * n2 + detail::kDirRow[k];
    if (!multi) {
      c = static_cast<CellIndex>(static_cast<std::int64_t>(c) - step);
      continue;
    }
    // After jump point search the parent jump point lies jump_len_ cells back; the cells
    // between are the straight run the search jumped over.
    const std::uint32_t k_len = ws.jumpLength(c);
    const Cell at = grid.cell(c);
    const int back_col = at.col - static_cast<int>(k_len) * detail::kDirCol[k];
    const int back_row = at.row - static_cast<int>(k_len) * detail::kDirRow[k];
    if (k_len == 0 || back_col < 0 || back_col >= grid.cols() || back_row < 0 || back_row >= grid.rows()) return 0;
    if (len + k_len - 1 > capacity) return 0;
    std::int64_t q = c;
    for (std::uint32_t j = 1; j < k_len; ++j) {
      q -= step;
      cells[len++] = static_cast<CellIndex>(q);
    }
    q -= step;
    if (q < 0 || q >= n || !ws.closed(static_cast<CellIndex>(q))) return 0;
    c = static_cast<CellIndex>(q);
  }
  for (std::size_t i = 0; i < len / 2; ++i) {
    const CellIndex t = cells[i];
    cells[i] = cells[len - 1 - i];
    cells[len - 1 - i] = t;
  }
  return len;
}

}  // namespace scara_planner
