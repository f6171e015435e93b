// Bit-packed grids with a blocked one-cell border, the layout jump point search scans (see
// jump_point.hpp), and the bit-range helpers that fill them. ObstacleMap keeps its C-space in
// this layout too (besides the plain one), so that a search needs no column-major copy.
#pragma once

#include <cstddef>
#include <cstdint>

namespace scara_planner {
namespace detail {

/// Words of one bordered copy of the blocked bits that jump point search scans (see
/// BorderedBits): (cols + 2) x (rows + 2) bits behind a 64-bit margin, plus a word either
/// side for unaligned loads. For a capacity of M cells, (cols + 2)(rows + 2) <= 3M + 6.
constexpr std::size_t borderedWords(std::size_t cols, std::size_t rows) {
  return (64 + (cols + 2) * (rows + 2) + 63) / 64 + 2;
}
/// 64 x 64 blocks of a cols x rows grid, numbered band * blockColumns(cols) + col / 64 with
/// band = row / 64: how the search's row-major block bits and the ObstacleMap's band summary
/// are both indexed.
constexpr std::size_t blockColumns(std::size_t cols) { return (cols + 63) / 64; }
constexpr std::size_t blockCount(std::size_t cols, std::size_t rows) { return blockColumns(cols) * ((rows + 63) / 64); }

/// A bit-packed grid with a blocked one-cell border: bit kOrigin + (major + 1) * stride +
/// minor + 1 is cell (major, minor), stride = minor extent + 2. Cells along the minor axis
/// are contiguous, so a run along it is scanned 64 cells per load. kOrigin leaves room for the
/// unaligned loads just below the first line.
struct BorderedBits {
  static constexpr std::int64_t kOrigin = 64;
  const std::uint64_t* w = nullptr;
  std::int64_t stride = 0;

  std::int64_t at(int major, int minor) const { return kOrigin + (major + 1) * stride + minor + 1; }
  bool bit(std::int64_t i) const { return (w[i >> 6] >> (i & 63)) & 1u; }
  /// Bits i .. i + 63 (bit 0 = cell i).
  std::uint64_t load(std::int64_t i) const {
    const std::int64_t k = i >> 6;
    const int s = static_cast<int>(i & 63);
    return s == 0 ? w[k] : (w[k] >> s) | (w[k + 1] << (64 - s));
  }
};

/// The n lowest bits set (n in 0 .. 64).
inline std::uint64_t lowBits(int n) { return n >= 64 ? ~0ull : (1ull << n) - 1; }

/// Writes the low `len` bits of v at bit i of w, leaving the other bits as they were.
inline void storeBits(std::uint64_t* w, std::int64_t i, std::uint64_t v, int len) {
  const std::uint64_t m = lowBits(len);
  v &= m;
  const std::int64_t k = i >> 6;
  const int s = static_cast<int>(i & 63);
  w[k] = (w[k] & ~(m << s)) | (v << s);
  if (s != 0 && s + len > 64) w[k + 1] = (w[k + 1] & ~(m >> (64 - s))) | (v >> (64 - s));
}

/// Bits [from, from + 63] of a bit array of `words` words (bits past its end read as 0).
inline std::uint64_t loadBits(const std::uint64_t* src, std::int64_t words, std::int64_t from) {
  const std::int64_t w = from >> 6;
  const int s = static_cast<int>(from & 63);
  std::uint64_t v = src[w] >> s;
  if (s != 0 && w + 1 < words) v |= src[w + 1] << (64 - s);
  return v;
}

/// Copies `len` bits of `src` (`src_words` words) from bit `from` to bit `to` of `dst`,
/// leaving every other bit of dst as it was: masked writes at both ends, whole words between.
inline void copyBits(std::uint64_t* dst, std::int64_t to, const std::uint64_t* src, std::int64_t src_words,
                     std::int64_t from, std::int64_t len) {
  std::int64_t k = to >> 6;
  const int s = static_cast<int>(to & 63);
  if (s != 0 && len > 0) {
    const int n = len < 64 - s ? static_cast<int>(len) : 64 - s;
    const std::uint64_t m = lowBits(n) << s;
    dst[k] = (dst[k] & ~m) | ((loadBits(src, src_words, from) << s) & m);
    ++k;
    from += n;
    len -= n;
  }
  // Whole words: the source offset within a word stays the same along the way.
  std::int64_t w = from >> 6;
  const int sh = static_cast<int>(from & 63);
  if (sh == 0) {
    for (; len >= 64; len -= 64, from += 64) dst[k++] = src[w++];
  } else {
    for (; len >= 64 && w + 1 < src_words; len -= 64, from += 64, ++w) dst[k++] = (src[w] >> sh) | (src[w + 1] << (64 - sh));
    for (; len >= 64; len -= 64, from += 64) dst[k++] = loadBits(src, src_words, from);
  }
  if (len > 0) {
    const std::uint64_t m = lowBits(static_cast<int>(len));
    dst[k] = (dst[k] & ~m) | (loadBits(src, src_words, from) & m);
  }
}

/// Sets bits [first, last] (inclusive) of w.
inline void setBitRange(std::uint64_t* w, std::size_t first, std::size_t last) {
  const std::size_t fw = first >> 6, lw = last >> 6;
  const std::uint64_t fmask = ~0ull << (first & 63u);
  const std::uint64_t lmask = ~0ull >> (63u - (last & 63u));
  if (fw == lw) {
    w[fw] |= fmask & lmask;
    return;
  }
  w[fw] |= fmask;
  for (std::size_t i = fw + 1; i < lw; ++i) w[i] = ~0ull;
  w[lw] |= lmask;
}

/// True when every bit [first, last] (inclusive) of w is set.
inline bool allBitsSet(const std::uint64_t* w, std::size_t first, std::size_t last) {
  const std::size_t fw = first >> 6, lw = last >> 6;
  const std::uint64_t fmask = ~0ull << (first & 63u);
  const std::uint64_t lmask = ~0ull >> (63u - (last & 63u));
  if (fw == lw) return (w[fw] & (fmask & lmask)) == (fmask & lmask);
  if ((w[fw] & fmask) != fmask || (w[lw] & lmask) != lmask) return false;
  for (std::size_t i = fw + 1; i < lw; ++i)
    if (w[i] != ~0ull) return false;
  return true;
}

/// Takes the lowest run of adjacent set bits off *todo (not 0): its first bit *lo and its
/// length *len.
inline void popBitRun(std::uint64_t* todo, unsigned* lo, unsigned* len) {
  *lo = static_cast<unsigned>(__builtin_ctzll(*todo));
  const std::uint64_t from_lo = *todo >> *lo;
  *len = ~from_lo == 0 ? 64u - *lo : static_cast<unsigned>(__builtin_ctzll(~from_lo));
  *todo &= *len + *lo >= 64 ? 0 : ~0ull << (*lo + *len);
}

/// Clears bits [first, last] (inclusive) of w.
inline void clearBitRange(std::uint64_t* w, std::size_t first, std::size_t last) {
  const std::size_t fw = first >> 6, lw = last >> 6;
  const std::uint64_t fmask = ~0ull << (first & 63u);
  const std::uint64_t lmask = ~0ull >> (63u - (last & 63u));
  if (fw == lw) {
    w[fw] &= ~(fmask & lmask);
    return;
  }
  w[fw] &= ~fmask;
  for (std::size_t i = fw + 1; i < lw; ++i) w[i] = 0;
  w[lw] &= ~lmask;
}

/// Sets the bits of a bordered copy (`words` words, major x minor cells) that no cell owns:
/// the margins, the border lines before the first and after the last line, and each line's
/// two border bits. The cells' bits are left as they were.
inline void setBorder(std::uint64_t* w, std::size_t words, std::int64_t major, std::int64_t minor) {
  const BorderedBits b{w, minor + 2};
  auto set = [w](std::int64_t first, std::int64_t last) {
    setBitRange(w, static_cast<std::size_t>(first), static_cast<std::size_t>(last));
  };
  const std::int64_t first = b.at(-1, -1), last = b.at(static_cast<int>(major), static_cast<int>(minor));
  for (std::int64_t k = 0; k < (first >> 6); ++k) w[k] = ~0ull;
  set(first, b.at(0, -1));  // the line before the first, and the first line's own border bit
  for (std::int64_t m = 0; m < major; ++m) {
    const std::int64_t end = b.at(static_cast<int>(m), static_cast<int>(minor));
    set(end, end + 1);  // this line's last border bit and the next line's first
  }
  set(b.at(static_cast<int>(major), -1), last);  // the line after the last
  for (std::int64_t k = (last >> 6) + 1; k < static_cast<std::int64_t>(words); ++k) w[k] = ~0ull;
}
}  // namespace detail
}  // namespace scara_planner
