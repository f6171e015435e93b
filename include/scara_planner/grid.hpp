// Geometry of the joint-space grid: per-joint range and step, cell <-> configuration <-> id.
// Numbering follows the reference method: id 1 is the bottom-left cell, q1 grows along a row
// (column index), q2 up the rows; id = row * cols + col + 1; a cell's coordinate is its centre.
// Internally cells are addressed by a column-major flat index (col * rows + row) so that one
// joint-1 column of the C-space is contiguous; ids are the user-facing numbering.
#pragma once

#include <cmath>
#include <cstdint>

#include "scara_planner/types.hpp"

namespace scara_planner {

using CellIndex = std::uint32_t;            ///< internal flat index, column-major
using CellId = std::uint32_t;               ///< user-facing id, 1-based, row-major
/// No cell: what searches and paths report where a cell index is undefined.
constexpr CellIndex kNoCell = 0xFFFFFFFFu;

/// A grid cell by column (along q1) and row (along q2), both 0-based.
struct Cell {
  int col = 0;  ///< along q1
  int row = 0;  ///< along q2
};

/// What a grid is made from: the joint ranges (radians) and the step of each joint (radians).
struct GridSpec {
  /// Closed range of q1 [0] and q2 [1], radians.
  std::array<JointRange, 2> range{JointRange{degToRad(-120.0), degToRad(120.0)},
                                  JointRange{degToRad(-120.0), degToRad(120.0)}};
  /// Step of q1 [0] and q2 [1], radians; must divide its range.
  std::array<double, 2> step{degToRad(6.0), degToRad(6.0)};

  /// Same range as the robot's joint limits, one step for both joints.
  static GridSpec fromRobot(const Robot& robot, double step) {
    GridSpec g;
    g.range = robot.limits;
    g.step = {step, step};
    return g;
  }
};

namespace detail {

/// ceil(2^64 / d) for divideBy(), d >= 2 (0 for d < 2: divideBy() then divides).
constexpr std::uint64_t divisionInverse(std::uint32_t d) { return d < 2 ? 0 : ~std::uint64_t{0} / d + 1; }

/// n / d for every 32-bit n without a division instruction (tens of cycles of latency on
/// x86-64), given inverse = divisionInverse(d): the high 64 bits of inverse * n, which equal
/// the quotient for every 32-bit n and d >= 2 (Lemire, Kaser and Kurz, "Faster remainder by
/// direct computation", 2019). Without 128-bit integers, and for d < 2, the division itself.
inline std::uint32_t divideBy(std::uint32_t n, std::uint32_t d, std::uint64_t inverse) {
#if defined(__SIZEOF_INT128__)
  __extension__ typedef unsigned __int128 Wide;
  if (inverse != 0) return static_cast<std::uint32_t>((static_cast<Wide>(inverse) * n) >> 64);
#else
  (void)inverse;
#endif
  return n / d;
}

}  // namespace detail

/// The joint-space grid built from a GridSpec: cols x rows cells, the conversions between
/// cells, flat indices (column-major, internal) and ids (1-based, row-major, what users see),
/// and cell centres and edges. Layout and numbering: doc/conventions.md.
class GridGeometry {
 public:
  /// Builds the geometry. Fails with kInvalidGrid when a step is non-finite or non-positive,
  /// when it does not divide its range (relative tolerance 1e-9 of a cell), or when the grid
  /// would exceed kMaxGridCells.
  [[nodiscard]] static Status make(const GridSpec& spec, GridGeometry* out) {
    GridGeometry g;
    for (int k = 0; k < 2; ++k) {
      const JointRange& r = spec.range[k];
      const double s = spec.step[k];
      if (!isFinite(r.lower) || !isFinite(r.upper) || !(r.upper > r.lower)) return Status::kInvalidGrid;
      if (!isFinite(s) || !(s > 0.0)) return Status::kInvalidGrid;
      const double cells = r.width() / s;
      if (!(cells < 1e8)) return Status::kInvalidGrid;
      const double n = std::round(cells);
      if (n < 1.0 || std::fabs(cells - n) > 1e-9 * n + 1e-9) return Status::kInvalidGrid;
      g.n_[k] = static_cast<int>(n);
      if (k == 1) g.rows_inverse_ = detail::divisionInverse(static_cast<std::uint32_t>(n));
      g.lower_[k] = r.lower;
      g.step_[k] = r.width() / n;  // exact division of the range, whatever rounding the user's step had
    }
    if (static_cast<double>(g.n_[0]) * static_cast<double>(g.n_[1]) > static_cast<double>(kMaxGridCells))
      return Status::kInvalidGrid;
    *out = g;
    return Status::kOk;
  }

  /// Cells along q1.
  int cols() const { return n_[0]; }
  /// Cells along q2.
  int rows() const { return n_[1]; }
  /// Cells along joint 0 (q1, cols()) or joint 1 (q2, rows()).
  int count(int joint) const { return n_[joint]; }
  /// cols() x rows().
  std::size_t cellCount() const { return static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]); }
  /// Cell width of a joint, radians (its range divided exactly by the cell count).
  double step(int joint) const { return step_[joint]; }
  /// Lower limit of a joint's range, radians.
  double lower(int joint) const { return lower_[joint]; }
  /// Upper limit of a joint's range, radians.
  double upper(int joint) const { return lower_[joint] + n_[joint] * step_[joint]; }

  /// Lower edge of column/row i of a joint (i in [0, n]).
  double edge(int joint, int i) const { return lower_[joint] + i * step_[joint]; }
  /// Centre of column/row i of a joint, radians.
  double centre(int joint, int i) const { return lower_[joint] + (i + 0.5) * step_[joint]; }

  /// True when c lies inside the grid.
  bool contains(const Cell& c) const { return c.col >= 0 && c.col < n_[0] && c.row >= 0 && c.row < n_[1]; }

  /// Flat index of c (column-major: col * rows() + row), the index of the C-space bits and the
  /// search arrays.
  CellIndex index(const Cell& c) const {
    return static_cast<CellIndex>(c.col) * static_cast<CellIndex>(n_[1]) + static_cast<CellIndex>(c.row);
  }
  /// The cell of flat index i (i < cellCount()).
  Cell cell(CellIndex i) const {
    Cell c;
    c.col = static_cast<int>(detail::divideBy(i, static_cast<std::uint32_t>(n_[1]), rows_inverse_));
    c.row = static_cast<int>(i - static_cast<CellIndex>(c.col) * static_cast<CellIndex>(n_[1]));
    return c;
  }
  /// User-facing id of c: row * cols() + col + 1.
  CellId id(const Cell& c) const {
    return static_cast<CellId>(c.row) * static_cast<CellId>(n_[0]) + static_cast<CellId>(c.col) + 1u;
  }
  /// User-facing id of flat index i.
  CellId idOfIndex(CellIndex i) const { return id(cell(i)); }
  /// kNoCell-safe: returns false for ids outside [1, cellCount()].
  bool cellOfId(CellId id, Cell* out) const {
    if (id < 1u || id > cellCount()) return false;
    const CellId z = id - 1u;
    out->row = static_cast<int>(z / static_cast<CellId>(n_[0]));
    out->col = static_cast<int>(z - static_cast<CellId>(out->row) * static_cast<CellId>(n_[0]));
    return true;
  }

  /// Joint angles of the centre of c, radians.
  JointVector centre(const Cell& c) const { return JointVector(centre(0, c.col), centre(1, c.row)); }

  /// Column (joint 0) or row (joint 1) holding q, with the upper limit in the last cell.
  /// Returns -1 outside [lower, upper].
  int binOf(int joint, double q) const {
    if (!(q >= lower_[joint]) || !(q <= upper(joint))) return -1;
    int i = static_cast<int>(std::floor((q - lower_[joint]) / step_[joint]));
    if (i >= n_[joint]) i = n_[joint] - 1;
    if (i < 0) i = 0;
    return i;
  }

  /// The cell holding q; false when q is outside the grid. On a boundary the lower-left is taken.
  bool cellOf(const JointVector& q, Cell* out) const {
    const int c = binOf(0, q.x());
    const int r = binOf(1, q.y());
    if (c < 0 || r < 0) return false;
    out->col = c;
    out->row = r;
    return true;
  }

  /// All cells whose closed box contains q (1, 2 or 4 on edges and corners); returns the count.
  int cellsContaining(const JointVector& q, Cell out[4]) const {
    int cs[2], rs[2];
    const int nc = binsContaining(0, q.x(), cs);
    const int nr = binsContaining(1, q.y(), rs);
    int n = 0;
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < nr; ++j) out[n++] = Cell{cs[i], rs[j]};
    return n;
  }

 private:
  int binsContaining(int joint, double q, int out[2]) const {
    const int b = binOf(joint, q);
    if (b < 0) return 0;
    int n = 0;
    out[n++] = b;
    // Within a rounding error of an interior edge, the neighbouring bin holds q too.
    const double rel = (q - lower_[joint]) / step_[joint];
    const double k = std::round(rel);
    if (std::fabs(rel - k) <= 1e-9 && k >= 1.0 && k <= n_[joint] - 1) {
      const int other = static_cast<int>(k) == b ? b - 1 : static_cast<int>(k);
      if (other != b && other >= 0 && other < n_[joint]) out[n++] = other;
    }
    return n;
  }

  int n_[2] = {0, 0};
  std::uint64_t rows_inverse_ = 0;  // detail::divisionInverse(rows)
  double lower_[2] = {0.0, 0.0};
  double step_[2] = {0.0, 0.0};
};

}  // namespace scara_planner
