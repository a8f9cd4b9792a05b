#pragma once
// Plain 2D vectors and angles. Positions in metres, angles in radians, x east, y north.
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include "common/portable_math.hpp"

namespace forage {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  constexpr double norm2() const { return x * x + y * y; }
  double norm() const { return std::sqrt(norm2()); }
};

// Equal bit for bit: unlike ==, tells -0.0 from 0.0 (later arithmetic can see the sign).
inline bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}
inline bool same_bits(Vec2 a, Vec2 b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y);
}

inline double distance(Vec2 a, Vec2 b) {
  return (a - b).norm();
}
inline constexpr double distance2(Vec2 a, Vec2 b) {
  return (a - b).norm2();
}
inline Vec2 unit(double angle_rad) {
  const pmath::SinCos sc = pmath::sincos(angle_rad);
  return {sc.cos, sc.sin};
}

// Wraps an angle to [-pi, pi).
inline double wrap_angle(double a) {
  if (a >= -kPi && a < kPi) return a;
  double b = a + kPi;
  // b mod 2 pi as std::fmod gives it, without the call for the usual |b| < 4 pi: there one
  // subtraction of 2 pi is exact (Sterbenz), so the result is fmod's bit for bit, but for the
  // sign of a zero, which cannot reach the return value (a zero becomes -pi either way).
  if (b >= kTwoPi && b < 2 * kTwoPi) {
    b -= kTwoPi;
  } else if (b <= -kTwoPi && b > -2 * kTwoPi) {
    b += kTwoPi;
  } else if (!(b > -kTwoPi && b < kTwoPi)) {
    b = std::fmod(b, kTwoPi);  // far out, infinite or NaN
  }
  if (b < 0) b += kTwoPi;
  return b - kPi;
}

// Bearing of `to` seen from `from`, in [-pi, pi].
inline double bearing(Vec2 from, Vec2 to) {
  return pmath::atan2(to.y - from.y, to.x - from.x);
}

}  // namespace forage
