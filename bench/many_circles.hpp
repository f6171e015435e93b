// Many small circles for the many-obstacles benchmarks and tests: N circles of one radius whose
// union approximates a few large discs (the way a depth sensor reports an obstacle), or lies
// outside the arm's reach. Deterministic for a seed; std only (no core, no ROS), so the core
// benchmark, the service benchmark and the rostest build the same sets.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace many_circles {

struct Circle {
  double x, y, radius;
};

/// A uniform double in [0, 1) from 53 bits of the engine (the same on every standard library,
/// unlike std::uniform_real_distribution).
inline double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// `count` circles of radius `r` inside the discs `discs` (x, y, R each), split by area: each
/// disc first gets a ring of touching circles along its edge (the union reaches R), the rest
/// are centred uniformly at random in the disc of radius R - r. Every circle lies inside its
/// disc, so the union is a subset of the discs.
inline std::vector<Circle> fillDiscs(const std::vector<Circle>& discs, std::size_t count, double r,
                                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  double area = 0.0;
  for (const Circle& d : discs) area += d.radius * d.radius;
  std::vector<Circle> out;
  out.reserve(count);
  for (std::size_t k = 0; k < discs.size(); ++k) {
    const Circle& d = discs[k];
    const std::size_t n = k + 1 == discs.size()
                              ? count - out.size()
                              : static_cast<std::size_t>(std::lround(count * d.radius * d.radius / area));
    const double inner = d.radius - r;
    const double kPi = 3.14159265358979323846;
    // Neighbours on the ring overlap (spacing r): the ring has no gaps wider than the circles.
    const std::size_t ring = std::min(n, static_cast<std::size_t>(std::ceil(2.0 * kPi * inner / r)));
    for (std::size_t i = 0; i < ring; ++i) {
      const double a = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(ring);
      out.push_back({d.x + inner * std::cos(a), d.y + inner * std::sin(a), r});
    }
    for (std::size_t i = ring; i < n; ++i) {
      const double rho = inner * std::sqrt(unit(rng)), a = 2.0 * kPi * unit(rng);
      out.push_back({d.x + rho * std::cos(a), d.y + rho * std::sin(a), r});
    }
  }
  return out;
}

/// `count` circles of radius `r` centred uniformly in the annulus [r_min, r_max] around the
/// base (e.g. beyond the arm's reach).
inline std::vector<Circle> annulus(double r_min, double r_max, std::size_t count, double r, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Circle> out;
  out.reserve(count);
  const double kPi = 3.14159265358979323846;
  for (std::size_t i = 0; i < count; ++i) {
    const double rho = std::sqrt(r_min * r_min + (r_max * r_max - r_min * r_min) * unit(rng));
    const double a = 2.0 * kPi * unit(rng);
    out.push_back({rho * std::cos(a), rho * std::sin(a), r});
  }
  return out;
}

/// The reference case's obstacles K1 and K2.
inline std::vector<Circle> referenceDiscs() { return {{0.35, 0.40, 0.08}, {0.20, -0.42, 0.06}}; }

}  // namespace many_circles
