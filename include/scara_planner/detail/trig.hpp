// The sine, cosine and two-argument arc tangent of the C-space's per-column arithmetic, written
// out so that they cost less than a general libm call (the C-space makes a few per column edge
// and circle): the angles here are joint angles and directions, a few turns at
// most, and no call needs errno, a rounding mode other than the default, or the handling of huge
// arguments (those go to the library). A side effect: the cells do not depend on which C
// library (glibc, newlib, a vendor's) rounds the last bit, only on the compiler's arithmetic.
//
// Accuracy (test/core/trig_test.cpp checks it against long double on seeded random arguments
// of every magnitude up to kReducedRange): sin and cos within 2.5 ulp of the exact value, or of
// 1 where the value is below 1e-3; atan2 within 2 ulp. The C-space inflates every collision
// distance by CSpaceOptions::tolerance (1e-10 m by default), orders of magnitude above what
// such errors move a boundary, so its cells stay conservative; `bench/cspace_hash` gave the
// same cells with these functions as with glibc's on its 600 seeded maps.
#pragma once

#include <cmath>
#include <cstdint>

namespace scara_planner {
namespace detail {

/// Arguments up to this magnitude are reduced here; larger ones go to std::sin / std::cos.
constexpr double kReducedRange = 1.0e5;

/// Rounds to the nearest integer (ties to even) in the default rounding mode, without the libm
/// call std::nearbyint is on x86-64 targets without SSE4.1. |x| < 2^51.
inline double roundNearest(double x) {
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: x + kShift rounds x's fraction off
  return (x + kShift) - kShift;
}

/// floor(x) and ceil(x), without the libm-style bit manipulation they compile to on x86-64
/// targets without SSE4.1: below 2^52 in magnitude by truncation to an integer and a step back
/// (exact there; only the sign of a zero result may differ), else (large, infinite, NaN) the
/// library's.
inline double floorValue(double x) {
  if (!(std::fabs(x) < 4503599627370496.0)) return std::floor(x);
  const double t = static_cast<double>(static_cast<std::int64_t>(x));
  return t > x ? t - 1.0 : t;
}
inline double ceilValue(double x) {
  if (!(std::fabs(x) < 4503599627370496.0)) return std::ceil(x);
  const double t = static_cast<double>(static_cast<std::int64_t>(x));
  return t < x ? t + 1.0 : t;
}

/// sin(r) and cos(r) for |r| <= pi / 4 (+ a little): the odd and even minimax polynomials of
/// fdlibm's kernels (their published coefficients).
inline void sinCosKernel(double r, double* s, double* c) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = r * r;
  const double ps = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  *s = r + r * z * (S1 + z * ps);
  const double pc = z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  // 1 - z/2 + pc, with 1 - z/2 split so that its rounding error is not lost (fdlibm's trick).
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  *c = w + (((1.0 - w) - hz) + pc);
}

/// *s = sin(x), *c = cos(x).
inline void sinCos(double x, double* s, double* c) {
  if (!(std::fabs(x) <= kReducedRange)) {  // huge, infinite or NaN: the library's answer
    *s = std::sin(x);
    *c = std::cos(x);
    return;
  }
  // x = k pi/2 + r, by Cody and Waite: pi/2 in three parts, the first two with few enough
  // significant bits that k times them is exact for |k| < 2^20.
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double kPio2Mid = 6.07710050630396597660e-11;  // next 33 bits
  constexpr double kPio2Lo = 2.02226624879595063154e-21;   // the rest
  const double k = roundNearest(x * kTwoOverPi);
  const double r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  double sr, cr;
  sinCosKernel(r, &sr, &cr);
  const long q = static_cast<long>(k) & 3;
  const double s_sel = (q & 1) ? cr : sr;
  const double c_sel = (q & 1) ? sr : cr;
  *s = (q & 2) ? -s_sel : s_sel;
  *c = ((q + 1) & 2) ? -c_sel : c_sel;
}

/// atan(num / den) for 0 <= num <= den, den > 0: Cephes' rational approximation of atan on
/// |t| <= 0.66 (its published coefficients); a ratio above 0.66 is taken as pi / 4 plus the
/// atan of (num - den) / (num + den), which is one division, not two.
inline double atanRatio(double num, double den) {
  constexpr double P0 = -8.750608600031904122785e-01, P1 = -1.615753718733365076637e+01,
                   P2 = -7.500855792314704667340e+01, P3 = -1.228866684490136173410e+02,
                   P4 = -6.485021904942025371773e+01;
  constexpr double Q0 = 2.485846490142306297962e+01, Q1 = 1.650270098316988542046e+02,
                   Q2 = 4.328810604912902668951e+02, Q3 = 4.853903996359136964868e+02,
                   Q4 = 1.945506571482613964425e+02;
  constexpr double kPio4 = 7.85398163397448278999e-01;
  constexpr double kPio4Lo = 3.061616997868382943065e-17;  // pi/4 - kPio4
  double t, base = 0.0, base_lo = 0.0;
  if (num > 0.66 * den) {
    t = (num - den) / (num + den);
    base = kPio4;
    base_lo = kPio4Lo;
  } else {
    t = num / den;
  }
  const double z = t * t;
  const double p = (((P0 * z + P1) * z + P2) * z + P3) * z + P4;
  const double q = ((((z + Q0) * z + Q1) * z + Q2) * z + Q3) * z + Q4;
  return base + (t + (t * (z * p / q) + base_lo));
}

/// atan2(y, x) in [-pi, pi], as std::atan2 for finite arguments not both zero (those, and
/// infinite or NaN ones, go to std::atan2).
inline double arcTan2(double y, double x) {
  constexpr double kPio2 = 1.57079632679489655800e+00, kPio2Lo = 6.12323399573676603587e-17;
  constexpr double kPi = 3.14159265358979311600e+00, kPiLo = 1.22464679914735317720e-16;
  const double ax = std::fabs(x), ay = std::fabs(y);
  // Beyond 1e300 the sum num + den could overflow: the library's answer.
  if (!(ax + ay > 0.0) || !(ax <= 1e300 && ay <= 1e300)) return std::atan2(y, x);
  double a;
  if (ay <= ax) {
    a = atanRatio(ay, ax);
  } else {
    a = kPio2 - (atanRatio(ax, ay) - kPio2Lo);
  }
  if (x < 0.0) a = kPi - (a - kPiLo);
  return std::signbit(y) ? -a : a;
}

}  // namespace detail
}  // namespace scara_planner
