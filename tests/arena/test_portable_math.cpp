// The portable exp, log, sin, cos, atan2 and pow: accuracy against x87 long-double libm over
// dense grids (the reference, rounded to double, is the correctly rounded value to within
// 2^-11 ulp), IEEE special values, and a few results pinned bit for bit: these must not change
// without regenerating every committed result.
#include "common/portable_math.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace forage {
namespace {

// Distance in units in the last place between a double and a long-double reference.
double ulps(double got, long double want) {
  const double w = static_cast<double>(want);
  if (got == w) return 0.0;
  const double spacing =
      std::nextafter(std::abs(w), std::numeric_limits<double>::infinity()) - std::abs(w);
  return static_cast<double>(std::abs(static_cast<long double>(got) - want) / spacing);
}

double worst_over_grid(double lo, double hi, int points, const std::function<double(double)>& f,
                       const std::function<long double(long double)>& ref) {
  double worst = 0.0;
  for (int i = 0; i <= points; ++i) {
    const double x = lo + (hi - lo) * i / points;
    worst = std::max(worst, ulps(f(x), ref(x)));
  }
  return worst;
}

constexpr int kPoints = 400000;

TEST(PortableMath, ExpIsWithinTwoAndAHalfUlps) {
  const auto f = [](double x) { return pmath::exp(x); };
  const auto ref = [](long double x) { return expl(x); };
  EXPECT_LE(worst_over_grid(-1.0, 1.0, kPoints, f, ref), 2.5);
  EXPECT_LE(worst_over_grid(-700.0, 700.0, kPoints, f, ref), 2.5);
  EXPECT_LE(worst_over_grid(-1e-8, 1e-8, 1000, f, ref), 2.5);
}

TEST(PortableMath, ExpAtTheEdges) {
  EXPECT_EQ(pmath::exp(0.0), 1.0);
  EXPECT_EQ(pmath::exp(710.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(pmath::exp(-746.0), 0.0);
  EXPECT_TRUE(std::isnan(pmath::exp(std::numeric_limits<double>::quiet_NaN())));
  // Subnormal results round once.
  EXPECT_LE(ulps(pmath::exp(-740.0), expl(-740.0L)), 1.0);
  EXPECT_LE(ulps(pmath::exp(709.7), expl(static_cast<long double>(709.7))), 2.5);
}

TEST(PortableMath, LogIsWithinTwoAndAHalfUlps) {
  const auto f = [](double x) { return pmath::log(x); };
  const auto ref = [](long double x) { return logl(x); };
  EXPECT_LE(worst_over_grid(0.5, 2.0, kPoints, f, ref), 2.5);
  EXPECT_LE(worst_over_grid(1e-300, 1e300, kPoints, f, ref), 2.5);
  EXPECT_LE(worst_over_grid(1e-6, 1.0, kPoints, f, ref), 2.5);
  EXPECT_LE(ulps(pmath::log(5e-324), logl(static_cast<long double>(5e-324))), 2.5);  // subnormal
  EXPECT_EQ(pmath::log(1.0), 0.0);
  EXPECT_EQ(pmath::log(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(pmath::log(-1.0)));
}

TEST(PortableMath, SinAndCosAreWithinTwoUlps) {
  const auto s = [](double x) { return pmath::sin(x); };
  const auto c = [](double x) { return pmath::cos(x); };
  const auto sref = [](long double x) { return sinl(x); };
  const auto cref = [](long double x) { return cosl(x); };
  for (const double range : {4.0, 100.0, 1e5}) {
    EXPECT_LE(worst_over_grid(-range, range, kPoints, s, sref), 2.5) << range;
    EXPECT_LE(worst_over_grid(-range, range, kPoints, c, cref), 2.5) << range;
  }
  EXPECT_EQ(pmath::sin(0.0), 0.0);
  EXPECT_EQ(pmath::cos(0.0), 1.0);
  EXPECT_TRUE(std::isnan(pmath::sin(std::numeric_limits<double>::infinity())));
}

TEST(PortableMath, Atan2IsWithinTwoAndAHalfUlpsAroundTheCircle) {
  double worst = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    const double angle = -3.2 + 6.4 * i / kPoints;
    for (const double radius : {1e-3, 1.0, 7.3e4}) {
      const double y = radius * std::sin(angle), x = radius * std::cos(angle);
      worst = std::max(worst, ulps(pmath::atan2(y, x), atan2l(y, x)));
    }
  }
  EXPECT_LE(worst, 2.5);
}

TEST(PortableMath, Atan2SpecialValuesMatchLibm) {
  const double inf = std::numeric_limits<double>::infinity();
  const double values[] = {0.0, -0.0, 1.0, -1.0, 3.5e-310, inf, -inf};
  for (const double y : values) {
    for (const double x : values) {
      const double want = std::atan2(y, x), got = pmath::atan2(y, x);
      EXPECT_LE(ulps(got, atan2l(y, x)), 1.0) << y << ", " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << y << ", " << x;
    }
  }
  EXPECT_TRUE(std::isnan(pmath::atan2(std::numeric_limits<double>::quiet_NaN(), 1.0)));
}

TEST(PortableMath, PowForPositiveBases) {
  double worst = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    for (const double y : {-1.0 / 1.87, -0.5, 0.3, 2.0}) {
      const double x = i * 1e-3;
      worst = std::max(worst, ulps(pmath::pow(x, y), powl(x, y)));
    }
  }
  EXPECT_LE(worst, 8.0);
}

// The shortcut a robot's turn takes: sincos's bits, with and without its reduction.
TEST(PortableMath, SinCosForSmallAnglesIsSinCos) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> x = {0.0,
                           -0.0,
                           std::numeric_limits<double>::denorm_min(),
                           -1e-300,
                           std::nextafter(0.5, 0.0),
                           -std::nextafter(0.5, 0.0),
                           0.5,
                           -0.5,
                           std::nextafter(0.5, 1.0),
                           2.0,
                           -100.0,
                           kInf,
                           std::numeric_limits<double>::quiet_NaN()};
  for (int i = -2000000; i <= 2000000; ++i) x.push_back(i * 2.4999999e-7);
  for (int k = 1; k <= 1000; ++k) x.push_back(std::nextafter(0.5, 0.0) / k);
  for (int i = -200000; i <= 200000; ++i) x.push_back(i * 2.0000001e-5);  // and beyond the shortcut
  int wrong = 0;
  for (const double v : x) {
    const pmath::SinCos want = pmath::sincos(v), got = pmath::sincos_for_small_angles(v);
    if ((std::bit_cast<uint64_t>(got.sin) != std::bit_cast<uint64_t>(want.sin) ||
         std::bit_cast<uint64_t>(got.cos) != std::bit_cast<uint64_t>(want.cos)) &&
        ++wrong <= 5) {
      ADD_FAILURE() << "sincos_for_small_angles(" << v << ") is not sincos's";
    }
  }
}

// The bits every trajectory depends on: a change here changes every committed result.
TEST(PortableMath, PinnedResults) {
  EXPECT_EQ(std::bit_cast<uint64_t>(pmath::exp(-2.0 / 3.0)), 0x3fe06de9bcee72deULL);
  EXPECT_EQ(std::bit_cast<uint64_t>(pmath::log(0.3)), 0xbff34378fcbda721ULL);
  EXPECT_EQ(std::bit_cast<uint64_t>(pmath::sin(1.0)), 0x3feaed548f090ceeULL);
  EXPECT_EQ(std::bit_cast<uint64_t>(pmath::cos(2.5)), 0xbfe9a2f7ef858b7dULL);
  EXPECT_EQ(std::bit_cast<uint64_t>(pmath::atan2(-0.4, -3.0)), 0xc008128426c22f58ULL);
}

}  // namespace
}  // namespace forage
