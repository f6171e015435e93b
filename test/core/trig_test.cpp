// detail::sinCos and detail::arcTan2 against long double references: the error bounds that
// detail/trig.hpp states, over seeded random arguments of every magnitude the C-space uses,
// the quadrant boundaries, and the arguments handed to the library.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "scara_planner/detail/trig.hpp"

namespace sp = scara_planner;

namespace {

/// |got - exact| in units of the spacing of doubles at `scale` (at least the smallest normal).
double ulps(double got, long double exact, double scale) {
  const double s = std::max(std::fabs(scale), std::numeric_limits<double>::min());
  const double ulp = std::nextafter(s, std::numeric_limits<double>::infinity()) - s;
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

TEST(Trig, SinCosWithinTwoAndAHalfUlpOfTheResultOrOfOne) {
  ASSERT_GT(std::numeric_limits<long double>::digits, 60) << "needs an extended long double";
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double scales[] = {1e-300, 1e-8, 1e-3, 0.7853981633974483, 3.3, 20.0, 1000.0, sp::detail::kReducedRange};
  double worst = 0.0;
  for (double scale : scales) {
    for (int i = 0; i < 200000; ++i) {
      const double x = scale * unit(rng);
      double s = 0.0, c = 0.0;
      sp::detail::sinCos(x, &s, &c);
      const long double es = std::sin(static_cast<long double>(x)), ec = std::cos(static_cast<long double>(x));
      // Relative to the value where it is not tiny; near a zero of sin or cos, relative to 1
      // (the absolute error the C-space's distances see).
      const double es_d = static_cast<double>(es), ec_d = static_cast<double>(ec);
      const double es_scale = std::fabs(es_d) > 1e-3 ? es_d : 1.0;
      const double ec_scale = std::fabs(ec_d) > 1e-3 ? ec_d : 1.0;
      const double e = std::max(ulps(s, es, es_scale), ulps(c, ec, ec_scale));
      worst = std::max(worst, e);
      ASSERT_LE(e, 2.5) << "x = " << x << " sin " << s << " cos " << c;
      ASSERT_LE(s * s + c * c, 1.0 + 8e-16);
    }
  }
  EXPECT_GT(worst, 0.0);  // the references are not the same functions
}

TEST(Trig, SinCosAtMultiplesOfAQuarterTurnAndOutsideTheReducedRange) {
  for (int k = -40; k <= 40; ++k) {
    const double x = k * 1.5707963267948966;  // the double nearest pi / 2
    double s = 0.0, c = 0.0;
    sp::detail::sinCos(x, &s, &c);
    EXPECT_NEAR(s, static_cast<double>(std::sin(static_cast<long double>(x))), 1e-15) << k;
    EXPECT_NEAR(c, static_cast<double>(std::cos(static_cast<long double>(x))), 1e-15) << k;
  }
  // Beyond kReducedRange, and for infinity and NaN: the library's answers, bit for bit.
  for (double x : {2e5, -7.5e12, 1e300}) {
    double s = 0.0, c = 0.0;
    sp::detail::sinCos(x, &s, &c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  double s = 0.0, c = 0.0;
  sp::detail::sinCos(std::numeric_limits<double>::infinity(), &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sp::detail::sinCos(std::numeric_limits<double>::quiet_NaN(), &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sp::detail::sinCos(-0.0, &s, &c);
  EXPECT_EQ(c, 1.0);
  EXPECT_EQ(s, 0.0);
}

TEST(Trig, ArcTan2WithinTwoUlpInEveryQuadrantAndRatio) {
  std::mt19937_64 rng(17122026);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double mags[] = {1e-300, 1e-9, 1e-3, 1.0, 1e3, 1e300};
  for (double my : mags) {
    for (double mx : mags) {
      for (int i = 0; i < 20000; ++i) {
        const double y = my * unit(rng), x = mx * unit(rng);
        const double got = sp::detail::arcTan2(y, x);
        const long double exact = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
        ASSERT_LE(ulps(got, exact, static_cast<double>(exact)), 2.0) << "y = " << y << " x = " << x;
      }
    }
  }
  // Ratios near the reduction points (0.66, 1) and the axes.
  for (double t : {0.0, 1e-17, 0.65999999999, 0.66, 0.66000000001, 0.9999999999999, 1.0, 1.0000000000001}) {
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        const double y = sy * t, x = sx * 1.0;
        const long double exact = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
        EXPECT_LE(ulps(sp::detail::arcTan2(y, x), exact, static_cast<double>(exact)), 2.0) << y << " " << x;
        const long double swapped = std::atan2(static_cast<long double>(x), static_cast<long double>(y));
        EXPECT_LE(ulps(sp::detail::arcTan2(x, y), swapped, static_cast<double>(swapped)), 2.0) << x << " " << y;
      }
    }
  }
}

TEST(Trig, ArcTan2SignsZerosAndNonFiniteArgumentsAreTheLibrarys) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double cases[][2] = {{0.0, 0.0},  {-0.0, 0.0}, {0.0, -0.0}, {-0.0, -0.0}, {inf, 1.0},
                             {1.0, -inf}, {-inf, inf}, {nan, 1.0},  {1.0, nan},   {1.0, 0.0},
                             {-1.0, 0.0}, {0.0, -2.0}, {-0.0, -2.0}, {1e-310, -1.0}, {1e308, 1.7e308}, {-1.5e308, 1e-300}};
  for (const auto& yx : cases) {
    const double got = sp::detail::arcTan2(yx[0], yx[1]);
    const double want = std::atan2(yx[0], yx[1]);
    if (std::isnan(want)) {
      EXPECT_TRUE(std::isnan(got)) << yx[0] << " " << yx[1];
    } else {
      EXPECT_NEAR(got, want, 4.5e-16) << yx[0] << " " << yx[1];
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << yx[0] << " " << yx[1];
    }
  }
}

TEST(Trig, RoundNearestTiesToEven) {
  EXPECT_EQ(sp::detail::roundNearest(0.5), 0.0);
  EXPECT_EQ(sp::detail::roundNearest(1.5), 2.0);
  EXPECT_EQ(sp::detail::roundNearest(-2.5), -2.0);
  EXPECT_EQ(sp::detail::roundNearest(2.4999999999999996), 2.0);
  EXPECT_EQ(sp::detail::roundNearest(-63661.97723675814), -63662.0);
}

TEST(Trig, FloorAndCeilValueAreTheLibrarysForEveryMagnitude) {
  // Integers, their neighbours, halves, the truncation's limit 2^52 either side, seeded values
  // of every magnitude; then huge, infinite and NaN arguments (the library's answer).
  std::vector<double> xs = {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.5, -2.5, 1e-300, -1e-300};
  for (double v : {1.0, 7.0, 4503599627370495.0, 4503599627370496.0, 4503599627370497.0, 9.2e18, 1e300}) {
    for (double x : {v, std::nextafter(v, 0.0), std::nextafter(v, 2.0 * v + 1.0)}) {
      xs.push_back(x);
      xs.push_back(-x);
    }
  }
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double scale : {1e-3, 1.0, 40.0, 2400.0, 1e9, 1e17})
    for (int i = 0; i < 20000; ++i) xs.push_back(scale * unit(rng));
  for (double x : xs) {
    EXPECT_EQ(sp::detail::floorValue(x), std::floor(x)) << x;
    EXPECT_EQ(sp::detail::ceilValue(x), std::ceil(x)) << x;
  }
  for (double x : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(sp::detail::floorValue(x), x);
    EXPECT_EQ(sp::detail::ceilValue(x), x);
  }
  EXPECT_TRUE(std::isnan(sp::detail::floorValue(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(sp::detail::ceilValue(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
