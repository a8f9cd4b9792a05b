// Angles: wrap_angle's fast path must give std::fmod's answer bit for bit, since trajectories
// (and so every committed result) depend on it.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "arena/geometry.hpp"
#include "common/rng.hpp"

namespace forage {
namespace {

double wrap_by_fmod(double a) {
  if (a >= -kPi && a < kPi) return a;
  a = std::fmod(a + kPi, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a - kPi;
}

void expect_same_bits(double a) {
  const double got = wrap_angle(a), want = wrap_by_fmod(a);
  if (std::isnan(want)) {
    EXPECT_TRUE(std::isnan(got)) << a;
  } else {
    EXPECT_EQ(std::bit_cast<uint64_t>(got), std::bit_cast<uint64_t>(want)) << std::hexfloat << a;
  }
}

TEST(Geometry, WrapAngleIsFmodsBitForBit) {
  std::vector<double> edges;
  for (double k : {-5.0, -4.0, -3.0, -2.0, -1.0, 1.0, 2.0, 3.0, 4.0, 5.0}) {
    for (double base : {k * kPi, k * kPi - kPi, k * kTwoPi, k * kTwoPi - kPi}) {
      double x = base;
      for (int i = 0; i < 4; ++i) x = std::nextafter(x, -INFINITY);
      for (int i = 0; i < 9; ++i, x = std::nextafter(x, INFINITY)) edges.push_back(x);
    }
  }
  for (double a : edges) expect_same_bits(a);
  const double inf = std::numeric_limits<double>::infinity();
  for (double a :
       {0.0, -0.0, 1e300, -1e300, inf, -inf, std::numeric_limits<double>::quiet_NaN(), 1e-320}) {
    expect_same_bits(a);
  }
  Rng rng(5);
  for (int i = 0; i < 200000; ++i) {
    const double scale = i % 3 == 0 ? 4 * kPi : (i % 3 == 1 ? 13.0 : 1e4);
    expect_same_bits(rng.uniform(-scale, scale));
  }
  EXPECT_EQ(wrap_angle(3 * kPi), -kPi);
  EXPECT_NEAR(wrap_angle(2.5 * kPi), 0.5 * kPi, 1e-12);
}

}  // namespace
}  // namespace forage
