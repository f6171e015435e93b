// Circles inside the union of other circles: a sufficient, exact test (the growable map's
// culling of dense circle sets, see ObstacleMap::assign).
//
// A closed disc D_i that lies inside the union of open discs D_j (j != i, none of them culled)
// adds nothing to any link's collision set: a link capsule of radius R meets D_i within R
// exactly where it meets some D_j within R (the point of D_i nearest the axis lies in some D_j),
// whatever R (link radius, clearance, tolerance), so cells, motion checks and distances are
// unchanged without it. With heights, D_j must be at least as tall as D_i, so that every query
// that looks at heights (the tool over lower obstacles) is unchanged too.
//
// The test runs on square pixels (a third of the median radius): a pixel is held by a disc
// when its four corners lie strictly inside it (a disc is convex), with a relative margin far
// above rounding; each pixel counts the discs not culled that hold it. D_i is culled when every
// pixel that may meet it is held by some disc other than D_i. A disc for which a pixel fails is
// kept: the test may keep a covered disc, never culls one that is not. Discs are taken from the
// tallest down, each against the discs at least as tall not culled so far; a culled disc lies
// inside the union of the remaining ones, so that union never changes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace scara_planner {
namespace detail {

/// One disc of the cover test: centre, radius (metres) and height (top above the base).
struct CoverDisc {
  double x = 0.0, y = 0.0, r = 0.0, h = 0.0;
};

/// Sets culled[i] (culled: n entries, false on entry) for every disc i that lies inside the
/// union of the discs not culled that are at least as tall; returns how many. Discs wider than
/// 64 pixels are never culled nor counted as holders (large discs are few and rarely covered).
template <typename Alloc>
std::size_t cullCoveredDiscs(const std::vector<CoverDisc, Alloc>& discs, std::vector<char>* culled) {
  const std::size_t n = discs.size();
  if (n < 2) return 0;
  std::vector<double> radii(n);
  for (std::size_t i = 0; i < n; ++i) radii[i] = discs[i].r;
  std::nth_element(radii.begin(), radii.begin() + static_cast<std::ptrdiff_t>(n / 2), radii.end());
  double p = radii[n / 2] / 3.0;  // pixel side
  if (!(p > 0.0)) return 0;
  // A half-width a little above the radius, by more than the rounding of x +- w (relative to
  // the coordinates): the pixels within x +- w hold every point of the closed disc.
  auto widen = [](const CoverDisc& d) { return d.r * (1.0 + 1e-9) + 1e-12 + 1e-15 * (std::fabs(d.x) + std::fabs(d.y)); };
  double x0 = discs[0].x, x1 = x0, y0 = discs[0].y, y1 = y0;
  for (const CoverDisc& d : discs) {
    const double w = widen(d);
    x0 = std::min(x0, d.x - w);
    x1 = std::max(x1, d.x + w);
    y0 = std::min(y0, d.y - w);
    y1 = std::max(y1, d.y + w);
  }
  x0 -= p;
  y0 -= p;
  while ((x1 - x0) / p * ((y1 - y0) / p) > 16.0e6) p *= 2.0;  // at most about 16 M pixels
  const long nx = static_cast<long>((x1 - x0) / p) + 2, ny = static_cast<long>((y1 - y0) / p) + 2;
  // Pixel k spans [edge(k), edge(k + 1)]: neighbours share the same doubles.
  auto edgeX = [&](long k) { return x0 + static_cast<double>(k) * p; };
  auto edgeY = [&](long k) { return y0 + static_cast<double>(k) * p; };
  auto pixel = [&](double v, double lo, long count) {
    const double t = (v - lo) / p;  // >= 0 but for rounding: truncation is the floor
    return t < 0.0 ? 0L : std::min(count - 1, static_cast<long>(t));
  };
  constexpr long kMaxPixels = 64;
  auto tooWide = [&](const CoverDisc& d) { return 2.0 * widen(d) > kMaxPixels * p; };
  auto inside = [](const CoverDisc& d, double x, double y) {
    // x - d.x is rounded relative to itself: the test errs by far less than the margin.
    const double dx = x - d.x, dy = y - d.y;
    return dx * dx + dy * dy < d.r * d.r * (1.0 - 1e-9);
  };
  // The pixels of row ky that disc d holds, [*lo, *hi] (empty when lo > hi): first from the
  // chord, then each end checked corner by corner and moved in until it holds (the pixels
  // between two held ones in a row are held: the disc is convex).
  auto heldRow = [&](const CoverDisc& d, long ky, long* lo, long* hi) {
    const double ya = edgeY(ky) - d.y, yb = edgeY(ky + 1) - d.y;
    const double dy2 = std::max(ya * ya, yb * yb), s2 = d.r * d.r - dy2;
    *lo = 1;
    *hi = 0;
    if (!(s2 > 0.0)) return;
    const double s = std::sqrt(s2);
    *lo = pixel(d.x - s, x0, nx) + 1;
    *hi = pixel(d.x + s, x0, nx) - 1;
    auto holds = [&](long k) {
      const double xa = edgeX(k), xb = edgeX(k + 1), ya_abs = edgeY(ky), yb_abs = edgeY(ky + 1);
      return inside(d, xa, ya_abs) && inside(d, xb, ya_abs) && inside(d, xa, yb_abs) && inside(d, xb, yb_abs);
    };
    while (*lo <= *hi && !holds(*lo)) ++*lo;
    while (*hi >= *lo && !holds(*hi)) --*hi;
  };
  std::vector<std::uint16_t> count(static_cast<std::size_t>(nx * ny), 0);
  auto hold = [&](const CoverDisc& d, int delta) {
    const double w = widen(d);
    const long ky0 = pixel(d.y - w, y0, ny), ky1 = pixel(d.y + w, y0, ny);
    for (long ky = ky0; ky <= ky1; ++ky) {
      long lo, hi;
      heldRow(d, ky, &lo, &hi);
      std::uint16_t* row = count.data() + ky * nx;
      for (long kx = lo; kx <= hi; ++kx) row[kx] = static_cast<std::uint16_t>(row[kx] + delta);
    }
  };
  // Every pixel of d's box (all that may meet it) held by a disc other than d?
  auto covered = [&](const CoverDisc& d) {
    const double w = widen(d);
    const long ky0 = pixel(d.y - w, y0, ny), ky1 = pixel(d.y + w, y0, ny);
    const long kx0 = pixel(d.x - w, x0, nx), kx1 = pixel(d.x + w, x0, nx);
    for (long ky = ky0; ky <= ky1; ++ky) {
      // The pixels of the row that can meet the disc: within the widest chord of the row.
      const double ya = edgeY(ky) - d.y, yb = edgeY(ky + 1) - d.y;
      const double dy = (ya <= 0.0 && yb >= 0.0) ? 0.0 : std::min(std::fabs(ya), std::fabs(yb));
      const double s2 = w * w - dy * dy;
      if (s2 < 0.0) continue;  // the row misses the widened disc
      const double s = std::sqrt(s2) * (1.0 + 1e-9) + 1e-12;
      const long a = std::max(kx0, pixel(d.x - s, x0, nx)), b = std::min(kx1, pixel(d.x + s, x0, nx));
      long lo, hi;
      heldRow(d, ky, &lo, &hi);
      const std::uint16_t* row = count.data() + ky * nx;
      for (long kx = a; kx <= b; ++kx)
        if (row[kx] <= ((kx >= lo && kx <= hi) ? 1 : 0)) return false;
    }
    return true;
  };

  // From the tallest down: the pixels count every disc at least as tall as the ones tested.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return discs[a].h > discs[b].h; });
  std::vector<char>& out = *culled;
  std::size_t done = 0, total = 0;
  while (done < n) {
    std::size_t end = done;
    while (end < n && !(discs[order[end]].h < discs[order[done]].h)) ++end;  // one height
    for (std::size_t k = done; k < end; ++k)
      if (!tooWide(discs[order[k]])) hold(discs[order[k]], 1);
    for (std::size_t k = done; k < end; ++k) {
      const CoverDisc& d = discs[order[k]];
      if (tooWide(d) || !covered(d)) continue;
      hold(d, -1);
      out[order[k]] = 1;
      ++total;
    }
    done = end;
  }
  return total;
}

}  // namespace detail
}  // namespace scara_planner
