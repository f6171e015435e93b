// Jump point search (Harabor and Grastien, AAAI 2011) on the 8-connected joint-space grid: A*
// that puts only jump points on the open list and jumps over the cells between them. Same open
// list, move costs, octile heuristic and optimal cost as aStar(), far fewer expansions.
// It applies where every move between free neighbours is allowed (conservative cells with
// corner cutting) and the move costs satisfy max(along_q1, along_q2) <= diagonal <=
// along_q1 + along_q2, which the pruning rules rely on. Straight runs are scanned 64 cells per
// step on two bordered copies of the bit-packed C-space, one per axis, and jump unread over
// the 64 x 64 blocks that hold no blocked cell (two block summaries, one per axis).
#pragma once

#include <cstdint>
#include <cstring>

#include "scara_planner/astar.hpp"

namespace scara_planner {

/// True when jump point search returns the optimal cost for these move costs (see above).
inline bool jumpPointApplies(const MoveCosts& c, bool corner_cutting) {
  const double straight = c.along_q1 > c.along_q2 ? c.along_q1 : c.along_q2;
  return corner_cutting && c.along_q1 > 0.0 && c.along_q2 > 0.0 && straight <= c.diagonal &&
         c.diagonal <= c.along_q1 + c.along_q2;
}

namespace detail {

/// Transposes a 64 x 64 bit matrix in place: afterwards bit c of a[r] is what bit r of a[c]
/// was. Six rounds of the recursive block swap (round j exchanges the off-diagonal j x j
/// blocks); with GCC or Clang the five rounds j >= 2 run on pairs of words in 128-bit vectors
/// (SSE2 on x86-64, NEON on AArch64; other targets get the same code lowered to scalars).
inline void transpose64(std::uint64_t a[64]) {
#if defined(__GNUC__)
  typedef std::uint64_t Pair __attribute__((vector_size(16), aligned(8), may_alias));
  Pair* v = reinterpret_cast<Pair*>(a);
  std::uint64_t m = 0x00000000FFFFFFFFull;
  for (int j = 32; j >= 2; j >>= 1, m ^= m << j) {
    const Pair mm = {m, m};
    const int h = j / 2;  // the block size in pairs
    for (int base = 0; base < 32; base += 2 * h) {
      for (int k = base; k < base + h; ++k) {
        const Pair t = ((v[k] >> j) ^ v[k + h]) & mm;
        v[k] ^= t << j;
        v[k + h] ^= t;
      }
    }
  }
  for (int k = 0; k < 64; k += 2) {  // j = 1: the two words of each pair
    const std::uint64_t t = ((a[k] >> 1) ^ a[k + 1]) & 0x5555555555555555ull;
    a[k] ^= t << 1;
    a[k + 1] ^= t;
  }
#else
  std::uint64_t m = 0x00000000FFFFFFFFull;
  for (int j = 32; j != 0; j >>= 1, m ^= m << j) {
    for (int k = 0; k < 64; k = ((k | j) + 1) & ~j) {
      const std::uint64_t t = ((a[k] >> j) ^ a[k | j]) & m;
      a[k] ^= t << j;
      a[k | j] ^= t;
    }
  }
#endif
}

/// The two bordered copies of the C-space that the search scans: column-major (runs along q2
/// contiguous) and row-major (runs along q1 contiguous), each (cols + 2) x (rows + 2) bits
/// (BorderedBits). They live in borderedCopiesWords(cols, rows) words: the row-major copy, one
/// bit per 64 x 64 row-major block, the column-major copy. The column-major copy may instead
/// be the caller's (ObstacleMap::borderedBits()), which saves copying it; then only the first
/// borderedRowWords(cols, rows) words are used. build() fills the
/// column-major copy (unless it is the caller's) and the row-major border; the row-major
/// cells are filled block by block, by bit-matrix transposition, when a scan first needs
/// them, so a search pays only for the part of the grid its runs along q1 cross.
class BorderedCopies {
 public:
  /// Over `words` for the C-space `src` (bit col * rows + row set = blocked) and, when not
  /// null, its bordered column-major form `by_col`; both must stay unchanged while the copies
  /// are used. A BorderedCopies over words that build() filled from the same C-space may take
  /// them up again.
  /// `bands` (optional, only with by_col): ObstacleMap::columnBands() of the same C-space,
  /// which tells the blocks without a blocked cell without reading them.
  BorderedCopies(std::uint64_t* words, int cols, int rows, const std::uint64_t* src, const std::uint64_t* by_col,
              const std::uint64_t* bands = nullptr)
      : src_(src), bands_(by_col ? bands : nullptr), own_col_(by_col == nullptr), cols_(cols), rows_(rows),
        block_cols_(static_cast<int>(blockColumns(static_cast<std::size_t>(cols)))) {
    per_ = borderedWords(static_cast<std::size_t>(cols), static_cast<std::size_t>(rows));
    row_w_ = words;
    block_words_ = filledBlockWords(static_cast<std::size_t>(cols), static_cast<std::size_t>(rows));
    filled_ = words + per_;
    dirty_ = filled_ + block_words_;
    ones_ = dirty_ + block_words_;
    bands_n_ = (rows + 63) / 64;
    unfilled_ = static_cast<std::int64_t>(bands_n_) * block_cols_;
    band_skip_words_ = (block_cols_ + 63) / 64;
    col_skip_words_ = (bands_n_ + 63) / 64;
    band_skip_ = ones_ + block_words_;
    col_skip_ = band_skip_ + static_cast<std::size_t>(bands_n_) * static_cast<std::size_t>(band_skip_words_);
    col_w_ = words + borderedRowWords(static_cast<std::size_t>(cols), static_cast<std::size_t>(rows));
    by_col_ = BorderedBits{own_col_ ? col_w_ : by_col, static_cast<std::int64_t>(rows) + 2};
    by_row_ = BorderedBits{row_w_, static_cast<std::int64_t>(cols) + 2};
  }

  /// Copies the C-space column-major (unless the caller's copy is used), sets the row-major
  /// border, marks every row-major block unfilled and builds the block summaries.
  /// row_words_known: the row-major words hold what the block bits say (zero since
  /// allocation, or left by an earlier BorderedCopies over the same words and grid size);
  /// otherwise every block is taken to hold anything.
  /// row_border_set: such an earlier BorderedCopies set the row-major border (nothing else
  /// writes it), so it is not set again.
  void build(bool row_words_known, bool row_border_set) {
    const std::int64_t n1 = cols_, n2 = rows_;
    if (own_col_) {
      const std::int64_t src_words = (n1 * n2 + 63) / 64;
      setBorder(col_w_, per_, n1, n2);
      for (std::int64_t col = 0; col < n1; ++col)
        copyBits(col_w_, by_col_.at(static_cast<int>(col), 0), src_, src_words, col * n2, n2);
    }
    if (!row_border_set) setBorder(row_w_, per_, n2, n1);
    std::memset(filled_, 0, block_words_ * sizeof(std::uint64_t));
    unfilled_ = static_cast<std::int64_t>(bands_n_) * block_cols_;
    if (!row_words_known) {
      std::memset(dirty_, 0xFF, block_words_ * sizeof(std::uint64_t));
      std::memset(ones_, 0, block_words_ * sizeof(std::uint64_t));
    }
    buildSummaries();
  }

  /// Fills the row-major blocks holding rows [row_lo, row_hi] x columns [col_lo, col_hi]
  /// (clamped to the grid; the border needs none).
  void ensureRows(int row_lo, int row_hi, int col_lo, int col_hi) {
    if (allFilled()) return;  // (a small grid's one block, after the first fill)
    row_lo = row_lo < 0 ? 0 : row_lo;
    row_hi = row_hi >= rows_ ? rows_ - 1 : row_hi;
    col_lo = col_lo < 0 ? 0 : col_lo;
    col_hi = col_hi >= cols_ ? cols_ - 1 : col_hi;
    for (int band = row_lo >> 6; band <= (row_hi >> 6); ++band) {
      for (int bc = col_lo >> 6; bc <= (col_hi >> 6); ++bc) {
        const std::int64_t id = static_cast<std::int64_t>(band) * block_cols_ + bc;
        if (!((filled_[id >> 6] >> (id & 63)) & 1u)) fillBlock(band, bc, id);
      }
    }
  }
  /// Fills every row-major block.
  void ensureAllRows() { ensureRows(0, rows_ - 1, 0, cols_ - 1); }
  /// Fills the blocks of bands [band_lo, band_hi] (groupsAround<true>() of the run's row) that
  /// hold column col (clamped to the grid): what a run along q1 needs when its window moves on
  /// by 64 columns.
  void ensureColumn(int band_lo, int band_hi, int col) {
    if (allFilled()) return;
    col = col < 0 ? 0 : (col >= cols_ ? cols_ - 1 : col);
    const int bc = col >> 6;
    for (int band = band_lo; band <= band_hi; ++band) {
      const std::int64_t id = static_cast<std::int64_t>(band) * block_cols_ + bc;
      if (!((filled_[id >> 6] >> (id & 63)) & 1u)) fillBlock(band, bc, id);
    }
  }

  /// The block summaries' groups for a run along line `line` of the row-major copy (kRows:
  /// the bands holding rows line - 1 .. line + 1) or of the column-major copy (the block
  /// columns holding columns line - 1 .. line + 1), clamped to the grid.
  template <bool kRows>
  void groupsAround(int line, int* lo, int* hi) const {
    const int last = (kRows ? rows_ : cols_) - 1;
    *lo = (line - 1 < 0 ? 0 : line - 1) >> 6;
    *hi = (line + 1 > last ? last : line + 1) >> 6;
  }
  /// For a run towards higher minor coordinates over the lines of groups lo .. hi (from
  /// groupsAround<kRows>()): the least minor coordinate >= m in a block of those groups that
  /// holds a blocked cell, or the line's length when there is none. No cell of the run's line
  /// or the two beside it is blocked from m up to there, so the run has no forced neighbour
  /// and no blocked cell before it.
  template <bool kRows>
  int nextBusy(int lo, int hi, int m) const {
    const std::uint64_t* sum = kRows ? band_skip_ : col_skip_;
    const int per = kRows ? band_skip_words_ : col_skip_words_;
    const int b = m >> 6;
    std::uint64_t mask = ~0ull << (b & 63);
    for (int w = b >> 6; w < per; ++w, mask = ~0ull) {
      const std::uint64_t v = (sum[lo * per + w] | sum[hi * per + w]) & mask;
      if (v != 0) {
        const int at = 64 * (64 * w + __builtin_ctzll(v));
        return at > m ? at : m;
      }
    }
    return kRows ? cols_ : rows_;
  }
  /// The mirror image for a run towards lower minor coordinates: the greatest minor
  /// coordinate <= m in such a block, or -1.
  template <bool kRows>
  int prevBusy(int lo, int hi, int m) const {
    const std::uint64_t* sum = kRows ? band_skip_ : col_skip_;
    const int per = kRows ? band_skip_words_ : col_skip_words_;
    const int b = m >> 6;
    std::uint64_t mask = ~0ull >> (63 - (b & 63));
    for (int w = b >> 6; w >= 0; --w, mask = ~0ull) {
      const std::uint64_t v = (sum[lo * per + w] | sum[hi * per + w]) & mask;
      if (v != 0) {
        const int at = 64 * (64 * w + 63 - __builtin_clzll(v)) + 63;
        return at < m ? at : m;
      }
    }
    return -1;
  }

  /// Every row-major block is filled (ensureRows() and ensureColumn() have nothing to do).
  bool allFilled() const { return unfilled_ == 0; }
  /// Every block holds a blocked cell (so nextBusy() and prevBusy() return m itself).
  bool everyBlockBusy() const { return every_block_busy_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  const BorderedBits& byCol() const { return by_col_; }
  const BorderedBits& byRow() const { return by_row_; }
  std::int64_t at(int col, int row) const { return by_col_.at(col, row); }
  std::int64_t atByRow(int col, int row) const { return by_row_.at(row, col); }
  std::int64_t stride() const { return by_col_.stride; }
  bool bit(std::int64_t i) const { return by_col_.bit(i); }

 private:
  void fillBlock(int band, int bc, std::int64_t id) {
    const int r0 = 64 * band, c0 = 64 * bc;
    const int nr = rows_ - r0 < 64 ? rows_ - r0 : 64;
    const int nc = cols_ - c0 < 64 ? cols_ - c0 : 64;
    const std::uint64_t row_mask = lowBits(nr);
    std::uint64_t block[64];
    std::uint64_t any = 0, every = row_mask;
    if (bands_ == nullptr || bands_[id] != 0) {  // a block the summary does not show free
      std::int64_t at = by_col_.at(c0, r0);
      for (int c = 0; c < nc; ++c, at += by_col_.stride) {
        block[c] = by_col_.load(at) & row_mask;
        any |= block[c];
        every &= block[c];
      }
      for (int c = nc; c < 64; ++c) block[c] = 0;
    }
    const std::int64_t w = id >> 6;
    const std::uint64_t bit = 1ull << (id & 63);
    if (any == 0 || every == row_mask) {
      // All free or all blocked (most blocks a search reaches): every row is the same, and
      // nothing needs writing when the block already holds it (from a search before).
      const bool blocked = any != 0;
      const bool holds = blocked ? (ones_[w] & bit) != 0 : (dirty_[w] & bit) == 0;
      if (!holds) {
        const std::uint64_t v = blocked ? ~0ull : 0;
        for (int r = 0; r < nr; ++r) storeBits(row_w_, by_row_.at(r0 + r, c0), v, nc);
        dirty_[w] = blocked ? dirty_[w] | bit : dirty_[w] & ~bit;
        ones_[w] = blocked ? ones_[w] | bit : ones_[w] & ~bit;
      }
    } else {
      transpose64(block);
      std::int64_t at = by_row_.at(r0, c0);
      for (int r = 0; r < nr; ++r, at += by_row_.stride) storeBits(row_w_, at, block[r], nc);
      dirty_[w] |= bit;
      ones_[w] &= ~bit;
    }
    filled_[w] |= bit;
    --unfilled_;
  }

  /// Sets the block summaries: a block holds a blocked cell when the caller's band summary
  /// says so or, without one, when its column-major words say so.
  void buildSummaries() {
    std::memset(band_skip_, 0,
                (static_cast<std::size_t>(bands_n_) * static_cast<std::size_t>(band_skip_words_) +
                 static_cast<std::size_t>(block_cols_) * static_cast<std::size_t>(col_skip_words_)) *
                    sizeof(std::uint64_t));
    std::int64_t busy_blocks = 0;
    for (int band = 0; band < bands_n_; ++band) {
      const int r0 = 64 * band;
      const std::uint64_t row_mask = lowBits(rows_ - r0 < 64 ? rows_ - r0 : 64);
      for (int bc = 0; bc < block_cols_; ++bc) {
        bool busy;
        if (bands_ != nullptr) {
          busy = bands_[static_cast<std::int64_t>(band) * block_cols_ + bc] != 0;
        } else {
          std::uint64_t any = 0;
          const int c_end = 64 * bc + 64 < cols_ ? 64 * bc + 64 : cols_;
          for (int c = 64 * bc; c < c_end; ++c) any |= by_col_.load(by_col_.at(c, r0)) & row_mask;
          busy = any != 0;
        }
        if (!busy) continue;
        ++busy_blocks;
        band_skip_[band * band_skip_words_ + (bc >> 6)] |= 1ull << (bc & 63);
        col_skip_[bc * col_skip_words_ + (band >> 6)] |= 1ull << (band & 63);
      }
    }
    every_block_busy_ = busy_blocks == static_cast<std::int64_t>(bands_n_) * block_cols_;
  }

  BorderedBits by_col_, by_row_;
  std::uint64_t* col_w_ = nullptr;   // the own column-major copy (unused with the caller's)
  std::uint64_t* row_w_ = nullptr;   // the row-major copy
  // One bit per row-major block each: filled for this search; its cells may not all be free
  // (clear: they are, whether filled or not); its cells are all blocked.
  std::uint64_t* filled_ = nullptr;
  std::uint64_t* dirty_ = nullptr;
  std::uint64_t* ones_ = nullptr;
  std::size_t block_words_ = 0;  // words of each of the three
  std::int64_t unfilled_ = 0;    // blocks not filled for this search
  bool every_block_busy_ = false;  // the summaries show no free block: nothing to skip
  // The block summaries (see buildSummaries()): per band band_skip_words_ words over the block
  // columns, then per block column col_skip_words_ words over the bands.
  std::uint64_t* band_skip_ = nullptr;
  std::uint64_t* col_skip_ = nullptr;
  int bands_n_ = 0, band_skip_words_ = 0, col_skip_words_ = 0;
  const std::uint64_t* src_;
  const std::uint64_t* bands_;  // the caller's block summary (indexed like the block bits), or null
  std::size_t per_ = 0;  // words of one copy
  bool own_col_;
  int cols_, rows_;
  int block_cols_;
};

/// A cell's bit index in both copies.
struct BorderedPos {
  std::int64_t col_major, row_major;
  int col, row;
};

/// Bits s .. s + 63 of the 128-bit value hi:lo, for s in 0 .. 63, with plain 64-bit shifts
/// (no shift reaches 64, so no count needs a test: a 128-bit shift would need one).
inline std::uint64_t funnel(std::uint64_t lo, std::uint64_t hi, int s) {
  return (lo >> s) | ((hi << 1) << (63 - s));
}
/// Bits s + 1 .. s + 64 of hi:lo, for s in 0 .. 63.
inline std::uint64_t funnelNext(std::uint64_t lo, std::uint64_t hi, int s) {
  return ((lo >> 1) >> s) | (hi << (63 - s));
}

/// A 64-bit window of a bit array and the one a bit above it, from the two words holding
/// both; up() and down() move both 64 bits with one new word.
/// Left uninitialised until set() (the scans set every window before they read it).
struct LineWords {
  const std::uint64_t* w;
  std::int64_t k;  // the lower word
  int s;           // the window's offset in it
  std::uint64_t lo, hi;
  void set(const std::uint64_t* words, std::int64_t bit) {
    w = words;
    k = bit >> 6;
    s = static_cast<int>(bit & 63);
    lo = w[k];
    hi = w[k + 1];
  }
  /// Bits bit + extra .. bit + extra + 63 (extra 0 or 1).
  std::uint64_t bits(int extra) const { return extra == 0 ? funnel(lo, hi, s) : funnelNext(lo, hi, s); }
  void up() {
    lo = hi;
    hi = w[++k + 1];
  }
  void down() {
    hi = lo;
    lo = w[--k];
  }
};

/// The jumps from one cell in one direction. Each returns the number of steps k >= 1 to the
/// next jump point, or 0 when the run ends at a blocked cell (or the border) without one.
/// `scanned` accumulates the cells looked at. Runs along q1 fill the row-major blocks they
/// are about to read.
class Jumper {
 public:
  Jumper(BorderedCopies* b, BorderedPos goal) : b_(b), goal_(goal) {}

  std::uint32_t jump(BorderedPos p, int d, std::size_t* scanned) const {
    switch (d) {
      case 0: return forward<true>(b_->byRow(), p.row_major, goal_.row_major, scanned, p.row, p.col);
      case 1: return backward<true>(b_->byRow(), p.row_major, goal_.row_major, scanned, p.row, p.col);
      case 2: return forward<false>(b_->byCol(), p.col_major, goal_.col_major, scanned, p.col, p.row);
      case 3: return backward<false>(b_->byCol(), p.col_major, goal_.col_major, scanned, p.col, p.row);
      default: return diagonal(p, kDirCol[d], kDirRow[d], scanned);
    }
  }

 private:
  /// A straight run towards higher indices of a copy, 64 cells per step, from bit i (cell
  /// (line, minor) of that copy). A cell is a jump point when it is the goal or has a forced
  /// neighbour: a blocked cell beside it (in the adjacent line) whose next cell along the run
  /// is free. Where the block summaries show the three lines free the run jumps to the next
  /// block that is not, unread. kRows: the row-major copy, whose blocks are filled on the way
  /// (so its words are read afresh after each fill); the column-major copy is complete, and
  /// each window reads one new word per line.
  template <bool kRows>
  std::uint32_t forward(const BorderedBits& b, std::int64_t i, std::int64_t goal, std::size_t* scanned, int line,
                        int minor) const {
    const std::int64_t s = b.stride;
    std::int64_t j = i + 1;  // the cell one step ahead, bit 0 of each window
    int m = minor + 1;       // its minor coordinate
    LineWords c, l, r;       // the run's line and the two beside it, windows at j, j - s, j + s
    // The summaries' groups, for the skips and (kRows) the bands ensureColumn() fills; neither
    // needs them when every block is busy and (kRows) filled.
    const bool skips = !b_->everyBlockBusy();
    int group_lo = 0, group_hi = 0;
    if (skips || (kRows && !b_->allFilled())) b_->groupsAround<kRows>(line, &group_lo, &group_hi);
    const int length = kRows ? b_->cols() : b_->rows();
    bool fresh = true;  // the windows must be loaded (first, or after a skip)
    for (std::uint32_t k0 = 1;; j += 64, k0 += 64, m += 64) {
      if (skips && m < length) {
        const int busy = b_->nextBusy<kRows>(group_lo, group_hi, m);
        if (busy > m) {  // cells m .. busy - 1 hold no event but perhaps the goal
          const std::int64_t dg = goal - j;
          if (dg >= 0 && dg < busy - m) {
            *scanned += static_cast<std::size_t>(k0) + static_cast<std::size_t>(dg);
            return k0 + static_cast<std::uint32_t>(dg);
          }
          const std::uint32_t skip = static_cast<std::uint32_t>(busy - m);
          if (busy >= length) {  // on to the border
            *scanned += static_cast<std::size_t>(k0) + skip;
            return 0;
          }
          j += skip;
          k0 += skip;
          m = busy;
          fresh = true;
        }
      }
      if (kRows || fresh) {
        // A window reads columns m .. m + 64; the one before read up to m, so after a fresh
        // window (the first, or the first after a skip) only the blocks holding column m + 64
        // can be new.
        if (kRows) {
          if (fresh)
            b_->ensureRows(line - 1, line + 1, m, m + 64);
          else
            b_->ensureColumn(group_lo, group_hi, m + 64);
        }
        c.set(b.w, j);
        l.set(b.w, j - s);
        r.set(b.w, j + s);
        fresh = false;
      } else {
        c.up();
        l.up();
        r.up();
      }
      const std::uint64_t cv = c.bits(0);
      std::uint64_t ev = cv | (l.bits(0) & ~l.bits(1)) | (r.bits(0) & ~r.bits(1));
      const std::int64_t dg = goal - j;
      if (dg >= 0 && dg < 64) ev |= 1ull << dg;
      if (ev != 0) {
        const int t = __builtin_ctzll(ev);
        *scanned += static_cast<std::size_t>(k0) + static_cast<std::size_t>(t);
        return ((cv >> t) & 1u) ? 0 : k0 + static_cast<std::uint32_t>(t);
      }
    }
  }
  /// The mirror image of forward() (bit 63 of each window is the nearest cell).
  template <bool kRows>
  std::uint32_t backward(const BorderedBits& b, std::int64_t i, std::int64_t goal, std::size_t* scanned, int line,
                         int minor) const {
    const std::int64_t s = b.stride;
    std::int64_t j = i - 1;
    int m = minor - 1;
    // Windows at lo = j - 63: the run's line at lo, the lines beside it one bit lower
    // (lo - s - 1, lo + s - 1), so that bits(1) is the cell beside and bits(0) the one before it.
    LineWords c, l, r;
    const bool skips = !b_->everyBlockBusy();  // the groups as in forward()
    int group_lo = 0, group_hi = 0;
    if (skips || (kRows && !b_->allFilled())) b_->groupsAround<kRows>(line, &group_lo, &group_hi);
    bool fresh = true;
    for (std::uint32_t k0 = 1;; j -= 64, k0 += 64, m -= 64) {
      if (skips && m >= 0) {
        const int busy = b_->prevBusy<kRows>(group_lo, group_hi, m);
        if (busy < m) {  // cells busy + 1 .. m hold no event but perhaps the goal
          const std::int64_t dg = j - goal;
          if (dg >= 0 && dg < m - busy) {
            *scanned += static_cast<std::size_t>(k0) + static_cast<std::size_t>(dg);
            return k0 + static_cast<std::uint32_t>(dg);
          }
          const std::uint32_t skip = static_cast<std::uint32_t>(m - busy);
          if (busy < 0) {  // on to the border
            *scanned += static_cast<std::size_t>(k0) + skip;
            return 0;
          }
          j -= skip;
          k0 += skip;
          m = busy;
          fresh = true;
        }
      }
      const std::int64_t lo = j - 63;
      if (kRows || fresh) {
        if (kRows) {  // columns m - 64 .. m; after a fresh window only m - 64 can be new
          if (fresh)
            b_->ensureRows(line - 1, line + 1, m - 64, m);
          else
            b_->ensureColumn(group_lo, group_hi, m - 64);
        }
        c.set(b.w, lo);
        l.set(b.w, lo - s - 1);
        r.set(b.w, lo + s - 1);
        fresh = false;
      } else {
        c.down();
        l.down();
        r.down();
      }
      const std::uint64_t cv = c.bits(0);
      std::uint64_t ev = cv | (l.bits(1) & ~l.bits(0)) | (r.bits(1) & ~r.bits(0));
      const std::int64_t dg = j - goal;
      if (dg >= 0 && dg < 64) ev |= 1ull << (63 - dg);
      if (ev != 0) {
        const int t = 63 - __builtin_clzll(ev);
        const std::uint32_t k = k0 + static_cast<std::uint32_t>(63 - t);
        *scanned += k;
        return ((cv >> t) & 1u) ? 0 : k;
      }
    }
  }
  /// Diagonal: a cell is a jump point when it is the goal, has a forced neighbour, or starts a
  /// straight run (along q1 or q2, same signs) that reaches a jump point.
  std::uint32_t diagonal(BorderedPos p, int dc, int dr, std::size_t* scanned) const {
    const BorderedBits& bc = b_->byCol();
    const BorderedBits& br = b_->byRow();
    const std::int64_t sc = dc * bc.stride;
    const std::int64_t step_c = sc + dr, step_r = dr * br.stride + dc;
    std::int64_t i = p.col_major, ir = p.row_major;
    int col = p.col, row = p.row;
    for (std::uint32_t k = 1;; ++k) {
      i += step_c;
      ir += step_r;
      col += dc;
      row += dr;
      ++*scanned;
      if (bc.bit(i)) return 0;
      if (i == goal_.col_major) return k;
      if ((bc.bit(i - sc) && !bc.bit(i - sc + dr)) || (bc.bit(i - dr) && !bc.bit(i + sc - dr))) return k;
      if ((dc > 0 ? forward<true>(br, ir, goal_.row_major, scanned, row, col)
                  : backward<true>(br, ir, goal_.row_major, scanned, row, col)) != 0)
        return k;
      if ((dr > 0 ? forward<false>(bc, i, goal_.col_major, scanned, col, row)
                  : backward<false>(bc, i, goal_.col_major, scanned, col, row)) != 0)
        return k;
    }
  }

  BorderedCopies* b_;
  BorderedPos goal_;
};

inline int dirIndex(int dc, int dr) {
  if (dr == 0) return dc > 0 ? 0 : 1;
  if (dc == 0) return dr > 0 ? 2 : 3;
  return dc > 0 ? (dr > 0 ? 4 : 5) : (dr > 0 ? 6 : 7);
}

/// The directions worth jumping to from cell i reached in direction d (kNoParent: all eight):
/// the natural ones plus those made necessary by a blocked neighbour (forced neighbours).
inline unsigned successorDirections(const BorderedCopies& b, std::int64_t i, int d) {
  if (d >= 8) return 0xFFu;
  const std::int64_t s = b.stride();
  const int dc = kDirCol[d], dr = kDirRow[d];
  unsigned m = 1u << d;
  if (dr == 0) {
    const std::int64_t ahead = i + dc * s;
    if (b.bit(i + 1) && !b.bit(ahead + 1)) m |= 1u << dirIndex(dc, 1);
    if (b.bit(i - 1) && !b.bit(ahead - 1)) m |= 1u << dirIndex(dc, -1);
  } else if (dc == 0) {
    if (b.bit(i + s) && !b.bit(i + s + dr)) m |= 1u << dirIndex(1, dr);
    if (b.bit(i - s) && !b.bit(i - s + dr)) m |= 1u << dirIndex(-1, dr);
  } else {
    m |= (1u << dirIndex(dc, 0)) | (1u << dirIndex(0, dr));
    if (b.bit(i - dc * s) && !b.bit(i - dc * s + dr)) m |= 1u << dirIndex(-dc, dr);
    if (b.bit(i - dr) && !b.bit(i + dc * s - dr)) m |= 1u << dirIndex(dc, -dr);
  }
  return m;
}

}  // namespace detail

/// Jump point search from start to goal (internal cell indices) on the C-space `blocked_bits`
/// (bit col * rows + row set = blocked, ObstacleMap::bits()) and, when not null, its bordered
/// column-major form `bordered_by_col` (BorderedBits layout, stride rows + 2,
/// ObstacleMap::borderedBits()), which is then scanned in place instead of being copied into
/// the workspace, and optionally its block summary `column_bands` (ObstacleMap::columnBands():
/// a 64 x 64 block it shows free is not read). Every move between free
/// neighbours is taken as allowed, diagonal ones included: call it only where
/// jumpPointApplies(costs, true) (the Planner checks). `bits_revision` != 0 says the bits are
/// the same as in the last call with this workspace, pointers and revision (see
/// ObstacleMap::revision()), so the bordered copies in the workspace are reused; 0 always
/// rebuilds them. The path is
/// read back with extractPath(). SearchResult::expanded counts jump points taken from the open
/// list, `scanned` the cells jumped over; on kNoPath `reached` is the size of the start's
/// component (counted by a flood fill). Statuses: kOk, kNoPath, kBudgetExhausted, kStopped,
/// kCapacityExceeded.
template <std::size_t MaxCells>
SearchResult jumpPointSearch(const GridGeometry& grid, const std::uint64_t* blocked_bits,
                             const std::uint64_t* bordered_by_col, const std::uint64_t* column_bands,
                             std::uint64_t bits_revision, CellIndex start, CellIndex goal, const MoveCosts& costs,
                             const SearchOptions& options, const StopPredicate& stop, SearchWorkspace<MaxCells>* ws) {
  using Ws = SearchWorkspace<MaxCells>;
  using Entry = typename Ws::HeapEntry;
  SearchResult result;
  result.algorithm = SearchAlgorithm::kJumpPoint;
  const int n1 = grid.cols(), n2 = grid.rows();
  const std::size_t n = grid.cellCount();
  if (ws->reserveJumpPoint(static_cast<std::size_t>(n1), static_cast<std::size_t>(n2)) != Status::kOk) {
    result.status = Status::kCapacityExceeded;
    return result;
  }
  SCARA_PLANNER_ASSERT(start < n && goal < n);
  ws->begin(SearchAlgorithm::kJumpPoint, costs);
  double* g = ws->g_.data();
  std::uint8_t* state = ws->state_.data();
  CellIndex* touched = ws->touched_.data();
  std::uint32_t* jump_len = ws->jump_len_.data();
  if (ws->zero_upto_ >= n) {
    for (std::size_t i = 0; i < ws->touched_count_; ++i) state[touched[i]] = 0;
  } else {
    std::memset(state, 0, n);
    ws->zero_upto_ = n;
  }
  std::size_t& touched_count = ws->touched_count_;  // this search's touched cells, for the next one
  touched_count = 0;
  const std::size_t cols = static_cast<std::size_t>(n1), rows = static_cast<std::size_t>(n2);
  ws->defineBordered(bordered_by_col ? detail::borderedRowWords(cols, rows) : detail::borderedCopiesWords(cols, rows));
  detail::BorderedCopies bits(ws->bordered_.data(), n1, n2, blocked_bits, bordered_by_col, column_bands);
  if (bits_revision == 0 || bits_revision != ws->bordered_revision_ || blocked_bits != ws->bordered_from_ ||
      bordered_by_col != ws->bordered_by_col_ || n1 != ws->bordered_cols_ || n2 != ws->bordered_rows_) {
    const bool same_grid = !ws->row_words_zero_ && ws->row_cols_ == n1 && ws->row_rows_ == n2;
    bits.build(ws->row_words_zero_ || same_grid, same_grid);
    ws->row_words_zero_ = false;
    ws->row_cols_ = n1;
    ws->row_rows_ = n2;
    ws->bordered_from_ = blocked_bits;
    ws->bordered_by_col_ = bordered_by_col;
    ws->bordered_revision_ = bits_revision;
    ws->bordered_cols_ = n1;
    ws->bordered_rows_ = n2;
  }
  const Cell goal_cell = grid.cell(goal);
  const detail::OctileHeuristic heuristic{goal_cell.col, goal_cell.row, costs.along_q1, costs.along_q2,
                                          costs.diagonal};
  const detail::Jumper jumper(&bits, detail::BorderedPos{bits.at(goal_cell.col, goal_cell.row),
                                                        bits.atByRow(goal_cell.col, goal_cell.row), goal_cell.col,
                                                        goal_cell.row});
  const std::int64_t offset[8] = {n2, -n2, 1, -1, n2 + 1, n2 - 1, -n2 + 1, -n2 - 1};
  const Cell sc = grid.cell(start);
  const double f_start = heuristic(sc.col, sc.row);
  detail::OpenList<Ws> open(ws, n, f_start);
  g[start] = 0.0;
  state[start] = static_cast<std::uint8_t>(Ws::kOpenBit | Ws::kNoParent);
  touched[touched_count++] = start;
  open.push(Entry{f_start, 0.0, start});

  // Besides every stop_check_interval expansions, poll after each million cells scanned: one
  // expansion may scan a long way on a large open grid.
  constexpr std::size_t kScanPoll = std::size_t{1} << 20;
  detail::StopPoller poller(stop, options.stop_check_interval);
  std::size_t next_scan_poll = kScanPoll;
  Entry top;
  while (open.pop(&top)) {
    const CellIndex p = top.cell;
    const int d_in = state[p] & Ws::kParentMask;
    state[p] = static_cast<std::uint8_t>(d_in | Ws::kClosedBit);
    if (detail::endsSearch(top, goal, options, &result)) return result;
    bool poll = poller.tick();
    if (!poll && result.scanned >= next_scan_poll) {
      next_scan_poll = result.scanned + kScanPoll;
      poll = stop();
    }
    if (poll) {
      result.status = Status::kStopped;
      return result;
    }
    const Cell pc = grid.cell(p);
    const int col = pc.col, row = pc.row;
    const std::int64_t gi = bits.at(col, row);
    const detail::BorderedPos pos{gi, bits.atByRow(col, row), col, row};
    for (unsigned m = detail::successorDirections(bits, gi, d_in); m != 0; m &= m - 1) {
      const int d = __builtin_ctz(m);
      const std::uint32_t k = jumper.jump(pos, d, &result.scanned);
      if (k == 0) continue;
      const CellIndex q = static_cast<CellIndex>(static_cast<std::int64_t>(p) + offset[d] * k);
      const std::uint8_t st = state[q];
      if (st & Ws::kClosedBit) continue;
      const double ng = top.g + ws->segmentCost(static_cast<std::uint8_t>(d), k);
      if ((st & Ws::kOpenBit) && !(ng < g[q])) continue;
      g[q] = ng;
      if (st == 0) touched[touched_count++] = q;
      state[q] = static_cast<std::uint8_t>(Ws::kOpenBit | d);
      jump_len[q] = k;
      const int qc = col + detail::kDirCol[d] * static_cast<int>(k);
      const int qr = row + detail::kDirRow[d] * static_cast<int>(k);
      if (!open.push(Entry{ng + heuristic(qc, qr), ng, q})) {
        result.status = Status::kCapacityExceeded;
        return result;
      }
    }
  }
  // No path: the start's component, flood-filled 8-connected with the node array as queue.
  std::memset(state, 0, n);
  ws->zero_upto_ = 0;
  touched_count = 0;
  typename Ws::Node* queue = ws->nodes_.data();
  std::size_t head = 0, tail = 0;
  queue[tail++].cell = start;
  state[start] = Ws::kClosedBit;
  while (head < tail) {
    const CellIndex p = queue[head++].cell;
    const Cell pc = grid.cell(p);
    const int col = pc.col, row = pc.row;
    const std::int64_t gi = bits.at(col, row);
    for (int d = 0; d < 8; ++d) {
      if (bits.bit(gi + detail::kDirCol[d] * bits.stride() + detail::kDirRow[d])) continue;
      const CellIndex q = static_cast<CellIndex>(static_cast<std::int64_t>(p) + offset[d]);
      if (state[q] != 0) continue;
      state[q] = Ws::kClosedBit;
      queue[tail++].cell = q;
    }
  }
  result.reached = tail;
  result.status = Status::kNoPath;
  return result;
}

/// jumpPointSearch() with the bordered column-major form but no block summary.
template <std::size_t MaxCells>
SearchResult jumpPointSearch(const GridGeometry& grid, const std::uint64_t* blocked_bits,
                             const std::uint64_t* bordered_by_col, std::uint64_t bits_revision, CellIndex start,
                             CellIndex goal, const MoveCosts& costs, const SearchOptions& options,
                             const StopPredicate& stop, SearchWorkspace<MaxCells>* ws) {
  return jumpPointSearch(grid, blocked_bits, bordered_by_col, nullptr, bits_revision, start, goal, costs, options, stop,
                         ws);
}

/// jumpPointSearch() without the bordered column-major form: the search copies the C-space
/// into that layout itself (into the workspace, kept while `bits_revision` is unchanged).
template <std::size_t MaxCells>
SearchResult jumpPointSearch(const GridGeometry& grid, const std::uint64_t* blocked_bits, std::uint64_t bits_revision,
                             CellIndex start, CellIndex goal, const MoveCosts& costs, const SearchOptions& options,
                             const StopPredicate& stop, SearchWorkspace<MaxCells>* ws) {
  return jumpPointSearch(grid, blocked_bits, nullptr, nullptr, bits_revision, start, goal, costs, options, stop, ws);
}

}  // namespace scara_planner
