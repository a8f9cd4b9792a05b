// The Highway kernels' exp, atan2 and light eyes at every SIMD level this CPU runs, held to the
// scalar functions bit for bit: a vector must only be several scalar computations side by side,
// special values and all, or the same seed would give different trajectories on different CPUs.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "arena/light_eyes.hpp"
#include "common/portable_math.hpp"
#include "common/portable_math_lanes.hpp"
#include "common/rng.hpp"
#include "tests/simd_levels.hpp"

namespace forage {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The same bits, or both NaN (a NaN's payload is not a result).
bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) ||
         std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

std::vector<double> special_values() {
  return {0.0,     -0.0,    kInf,    -kInf, kNaN,   std::numeric_limits<double>::denorm_min(),
          -1e-300, 1e-300,  1.0,     -1.0,  0.5,    709.78,
          709.79,  -745.13, -745.14, 1e308, -1e308, 3.0,
          -3.0,    0.125,   -0.0625};
}

TEST(PortableMathLanes, ExpIsTheScalarExpAtEveryLevel) {
  std::vector<double> x = special_values();
  for (int i = 0; i <= 200000; ++i) x.push_back(-750.0 + 1465.0 * i / 200000);
  for (int i = 0; i <= 20000; ++i) x.push_back(-3.0 + 6.0 * i / 20000);  // the light's range
  at_every_simd_level([&] {
    std::vector<double> got(x.size());
    pmath::exp_lanes(x, got);
    int wrong = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!same(got[i], pmath::exp(x[i])) && ++wrong <= 5) {
        ADD_FAILURE() << "exp(" << x[i] << "): " << got[i] << " against " << pmath::exp(x[i]);
      }
    }
  });
}

TEST(PortableMathLanes, Atan2IsTheScalarAtan2AtEveryLevel) {
  std::vector<double> y, x;
  const std::vector<double> specials = special_values();
  for (const double a : specials) {
    for (const double b : specials) {
      y.push_back(a);
      x.push_back(b);
    }
  }
  Rng rng(7);
  for (int i = 0; i < 200000; ++i) {  // every octant, ratios across many magnitudes
    const double scale = std::ldexp(1.0, static_cast<int>(rng.uniform(-30.0, 30.0)));
    y.push_back(rng.uniform(-1.0, 1.0) * scale);
    x.push_back(rng.uniform(-1.0, 1.0));
  }
  for (int k = 0; k <= 64; ++k) {  // exact eighths and the ties between them
    y.push_back(k / 64.0);
    x.push_back(1.0);
  }
  at_every_simd_level([&] {
    std::vector<double> got(y.size());
    pmath::atan2_lanes(y, x, got);
    int wrong = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double want = pmath::atan2(y[i], x[i]);
      if (!same(got[i], want) && ++wrong <= 5) {
        ADD_FAILURE() << "atan2(" << y[i] << ", " << x[i] << "): " << got[i] << " against " << want;
      }
    }
  });
}

// The eyes as SPEC 2 defines them, one robot at a time with the scalar functions.
float scalar_eye(double x, double y, double heading, double height, int eye) {
  const double strength = pmath::exp(-2.0 * std::sqrt(x * x + y * y + height * height) / 3.0);
  const double delta = std::abs(wrap_angle(pmath::atan2(-y, -x) - heading - kEyeOffsets[eye]));
  return static_cast<float>(
      std::clamp(strength * std::max(0.0, 1.0 - 2.0 * delta / kPi), 0.0, 1.0));
}

TEST(PortableMathLanes, LightEyesAreTheScalarEyesAtEveryLevel) {
  // Robots anywhere in a 20 m arena, at the nest's centre, and with headings far outside
  // [-pi, pi) (which take wrap_angle's own path: a world never has them, the kernel must not care).
  Rng rng(11);
  std::vector<RobotPose> poses;
  for (int i = 0; i < 997; ++i) {
    const double far = i % 50 == 0 ? 40.0 : 1.0;
    poses.push_back(RobotPose::at({rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)},
                                  far * rng.uniform(-kPi, kPi)));
  }
  poses.push_back(RobotPose::at({0.0, 0.0}, 0.5));
  poses.push_back(RobotPose::at({-0.0, 1e-9}, -kPi));
  // Bearings to the nest at and a rounding either side of every eighth of a turn off the
  // heading: the eyes' boundaries, where an eye and its opposite can both be near pi / 2.
  for (int i = 0; i < 40; ++i) {
    const Vec2 p{rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)};
    for (int k = -8; k <= 8; ++k) {
      const double heading = pmath::atan2(-p.y, -p.x) - k * 0.25 * kPi;
      for (const double h :
           {std::nextafter(heading, -kInf), heading, std::nextafter(heading, kInf)}) {
        poses.push_back(RobotPose::at(p, h));
      }
    }
  }
  // Not a number, where the eyes' general path serves them (their readings are NaN).
  poses.push_back(RobotPose::at({kNaN, 1.0}, 0.5));
  poses.push_back(RobotPose::at({1.0, 1.0}, kNaN));
  const double height = 0.5;
  at_every_simd_level([&] {
    LightLanes light;
    light.resize(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) light.set(i, poses[i]);
    light.sense(height);
    int wrong = 0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const RobotPose& p = poses[i];
      for (int e = 0; e < 4; ++e) {
        const float want = scalar_eye(p.position.x, p.position.y, p.heading_rad, height, e);
        if (!same(light.reading(e, i), want) && ++wrong <= 5) {
          ADD_FAILURE() << "robot " << i << " eye " << e << ": " << light.reading(e, i)
                        << " against " << want;
        }
      }
    }
  });
}

}  // namespace
}  // namespace forage
