// The sensors' Highway kernels (float32 exp, atan2 and light eyes; the range sectors' walls) at
// every SIMD level this CPU runs: the same bits at every level (a vector must only be several
// scalar computations side by side, or the same seed would give different trajectories on different
// CPUs), a few values pinned bit for bit, and each within a measured error of libm's double
// functions or of the SPEC's formula.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "arena/config.hpp"
#include "arena/sensor_lanes.hpp"
#include "common/portable_math_lanes.hpp"
#include "common/rng.hpp"
#include "tests/simd_levels.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

template <class T>
auto bits(T x) {
  return std::bit_cast<std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>(x);
}

// Runs `compute` at every SIMD level; each level's values must be the first level's bits.
template <class Compute>
auto same_at_every_level(Compute compute) {
  decltype(compute()) first;
  at_every_simd_level([&] {
    const auto got = compute();
    if (first.empty()) {
      first = got;
      return;
    }
    ASSERT_EQ(got.size(), first.size());
    int wrong = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (bits(got[i]) != bits(first[i]) && ++wrong <= 5) {
        ADD_FAILURE() << "value " << i << ": " << got[i] << " against " << first[i];
      }
    }
  });
  return first;
}

// The distance in float32 steps between a result and the exact value (libm's double).
double ulps(float got, double want) {
  const double step = std::nextafter(static_cast<float>(std::abs(want)), INFINITY) -
                      static_cast<float>(std::abs(want));
  return std::abs(got - want) / step;
}

TEST(PortableMathLanes, ExpFloatIsOneFunctionAtEveryLevelWithinTwoSteps) {
  std::vector<float> x;
  for (int i = 0; i <= 400000; ++i) x.push_back(-87.0f + 175.0f * static_cast<float>(i) / 400000);
  for (int i = 0; i <= 100000; ++i) x.push_back(-20.0f * static_cast<float>(i) / 100000);  // light
  const std::vector<float> got = same_at_every_level([&] {
    std::vector<float> out(x.size());
    pmath::expf_lanes(x, out);
    return out;
  });
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max(worst, ulps(got[i], std::exp(double{x[i]})));
  EXPECT_LE(worst, 2.0);
}

TEST(PortableMathLanes, Atan2FloatIsOneFunctionAtEveryLevelWithinTwoAndAHalfSteps) {
  std::vector<float> y, x;
  Rng rng(7);
  for (int i = 0; i < 400000; ++i) {  // every octant, ratios across many magnitudes
    const double scale = std::ldexp(1.0, static_cast<int>(rng.uniform(-20.0, 20.0)));
    y.push_back(static_cast<float>(rng.uniform(-1.0, 1.0) * scale));
    x.push_back(static_cast<float>(rng.uniform(-1.0, 1.0)));
  }
  for (int k = -64; k <= 64; ++k) {  // around the octants' boundaries and tan(pi / 8)
    const double a = k * kPi / 32;
    for (const double e : {-1e-6, 0.0, 1e-6}) {
      y.push_back(static_cast<float>(std::sin(a + e)));
      x.push_back(static_cast<float>(std::cos(a + e)));
    }
  }
  const std::vector<float> got = same_at_every_level([&] {
    std::vector<float> out(y.size());
    pmath::atan2f_lanes(y, x, out);
    return out;
  });
  double worst = 0.0, worst_rad = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double want = std::atan2(double{y[i]}, double{x[i]});
    worst = std::max(worst, ulps(got[i], want));
    worst_rad = std::max(worst_rad, std::abs(got[i] - want));
  }
  EXPECT_LE(worst, 2.5);  // 2.03 measured, just below 0.5 rad, through (lo - hi) / (lo + hi)
  EXPECT_LE(worst_rad, 3e-7);
}

TEST(PortableMathLanes, FloatFunctionsPinnedBitForBit) {
  const std::vector<float> x = {-1.0f, -0.25f, -13.5f, 0.0f, 3.0f};
  std::vector<float> e(x.size());
  pmath::expf_lanes(x, e);
  const std::vector<uint32_t> want_exp = {0x3ebc5ab2u, 0x3f475f7du, 0x35b801ccu, 0x3f800000u,
                                          0x41a0af2eu};
  const std::vector<float> y = {1.0f, 1.0f, -0.3f, 0.0f, -2.0f},
                           xs = {1.0f, -1.0f, 0.9f, -1.0f, 0.0f};
  std::vector<float> a(y.size());
  pmath::atan2f_lanes(y, xs, a);
  const std::vector<uint32_t> want_atan2 = {0x3f490fdbu, 0x4016cbe4u, 0xbea4bc7du, 0x40490fdbu,
                                            0xbfc90fdbu};
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(std::bit_cast<uint32_t>(e[i]), want_exp[i]) << "exp(" << x[i] << ") = " << e[i];
    EXPECT_EQ(std::bit_cast<uint32_t>(a[i]), want_atan2[i])
        << "atan2(" << y[i] << ", " << xs[i] << ") = " << a[i];
  }
}

// Robots anywhere in a 20 m arena, at the nest's centre, and facing each eighth of a turn off
// the bearing to the nest (the eyes' boundaries), near the walls at every heading.
std::vector<RobotPose> sensed_poses(double arena_half_m) {
  Rng rng(11);
  std::vector<RobotPose> poses;
  for (int i = 0; i < 997; ++i) {
    poses.push_back(RobotPose::at({rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)},
                                  rng.uniform(-kPi, kPi)));
  }
  poses.push_back(RobotPose::at({0.0, 0.0}, 0.5));
  for (int i = 0; i < 40; ++i) {
    const Vec2 p{rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)};
    for (int k = -8; k <= 8; ++k) {
      const double heading = std::atan2(-p.y, -p.x) - k * 0.25 * kPi;
      for (const double h : {heading - 1e-7, heading, heading + 1e-7}) {
        poses.push_back(RobotPose::at(p, wrap_angle(h)));
      }
    }
  }
  for (int i = 0; i < 2000; ++i) {  // within 0.2 m of a wall, a third of them in a corner
    const double edge = arena_half_m - 0.085;
    const double along = i % 3 == 0 ? edge - rng.uniform(0.0, 0.2) : rng.uniform(-4.0, 4.0);
    const double off = edge - rng.uniform(0.0, 0.2);
    const Vec2 p = i % 2 ? Vec2{off, along} : Vec2{-along, -off};
    poses.push_back(RobotPose::at(p, rng.uniform(-kPi, kPi)));
  }
  return poses;
}

// Per robot its four eyes, then its four sectors' wall gaps.
std::vector<double> lanes_readings(const WorldConfig& c, const std::vector<RobotPose>& poses) {
  SensorLanes lanes;
  lanes.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) lanes.set(i, poses[i], c.arena_half_m);
  lanes.sense_light(c.light_height_m);
  lanes.sense_walls(c.robot_radius_m, c.range_reach_m);
  std::vector<double> out;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (int k = 0; k < 4; ++k) out.push_back(lanes.light_reading(k, i));
    for (int k = 0; k < 4; ++k) out.push_back(lanes.wall_gap_in(k, i));
  }
  return out;
}

// The eyes as SPEC 2 defines them, in double with libm.
double spec_eye(const RobotPose& p, double height, int eye) {
  const double x = p.position.x, y = p.position.y;
  const double strength = std::exp(-2.0 * std::sqrt(x * x + y * y + height * height) / 3.0);
  const double delta = std::abs(wrap_angle(std::atan2(-y, -x) - p.heading_rad - kEyeOffsets[eye]));
  return std::clamp(strength * std::max(0.0, 1.0 - 2.0 * delta / kPi), 0.0, 1.0);
}

TEST(SensorLanes, OneResultAtEveryLevelWithinRoundingOfTheSpec) {
  const WorldConfig c;
  const std::vector<RobotPose> poses = sensed_poses(c.arena_half_m);
  const std::vector<double> got = same_at_every_level([&] { return lanes_readings(c, poses); });
  double worst_eye = 0.0, worst_gap = 0.0;
  int walls_seen = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (int k = 0; k < 4; ++k) {
      // At the nest's very centre the bearing is a convention (the lanes' 0, the SPEC's pi).
      if (poses[i].position.x != 0.0 || poses[i].position.y != 0.0)
        worst_eye =
            std::max(worst_eye, std::abs(got[8 * i + k] - spec_eye(poses[i], c.light_height_m, k)));
      const double want = testing::spec_wall_gap(c, poses[i], k);
      worst_gap = std::max(worst_gap, std::abs(got[8 * i + 4 + k] - want));
      walls_seen += want < c.range_reach_m;
    }
  }
  EXPECT_LE(worst_eye, 1e-7);   // readings in [0, 1]: 4.9e-8 measured, a float32 step or two
  EXPECT_LE(worst_gap, 1e-14);  // metres: 3.1e-15 measured (double lanes, no cosine)
  EXPECT_GT(walls_seen, 2000);  // the poses near the walls see them
}

}  // namespace
}  // namespace forage
