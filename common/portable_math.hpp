#pragma once
// exp, log, sin, cos, atan2 and pow in double precision from +, -, x, / and bit operations
// only. libm's versions differ between CPUs (glibc picks FMA variants at run time) and between
// library versions; these round the same on every IEEE-754 machine, so a trajectory is the same
// bits wherever it runs (docs/reproducibility.md). The project compiles with
// -ffp-contract=off, so no multiply-add is fused behind our back. Accuracy: within 2.5 ulps of
// the true value over the domains the tests sweep (tests/arena/test_portable_math.cpp); sin
// and cos reduce their argument with a three-part pi / 2, exact for |x| < 2^19 pi / 2.
#include <bit>
#include <cmath>  // std::abs and std::signbit only
#include <cstddef>
#include <cstdint>
#include <limits>

namespace forage::pmath {
namespace detail {

// Nearest integer (ties to even) of |x| < 2^51, as a double: adding and removing 1.5 * 2^52
// rounds away the fraction in the default rounding mode.
inline constexpr double kRoundShift = 0x1.8p52;
inline double round_to_integer(double x) {
  return (x + kRoundShift) - kRoundShift;
}

// 2^k for an integer k in [-1022, 1023], built from its bits.
inline double power_of_two(int64_t k) {
  return std::bit_cast<double>(static_cast<uint64_t>(k + 1023) << 52);
}

// c[0] z^(N-1) + c[1] z^(N-2) + ... + c[N-1] by Horner's rule: one rounding per step.
template <std::size_t N>
inline double horner(double z, const double (&c)[N]) {
  double p = c[0];
  for (std::size_t i = 1; i < N; ++i) p = p * z + c[i];
  return p;
}

// exp: x = k ln 2 + r, k the nearest integer of x log2(e); ln 2 in two parts, the first with 32
// significant bits, so k * its first part is exact. Beyond [kExpMin, kExpMax]: 0 and infinity.
inline constexpr double kLog2E = 1.4426950408889634;
inline constexpr double kLn2Hi = 0.6931471803691238, kLn2Lo = 1.9082149292705877e-10;
inline constexpr double kExpMax = 709.782712893384, kExpMin = -745.1332191019412;
// exp(r) for |r| <= ln 2 / 2: Taylor to degree 13 (the remainder is below 2^-60), as
// 1 + r (1 + r p(r)) with p's coefficients here.
inline constexpr double kExpTaylor[12] = {1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0,
                                          1.0 / 3628800.0,    1.0 / 362880.0,    1.0 / 40320.0,
                                          1.0 / 5040.0,       1.0 / 720.0,       1.0 / 120.0,
                                          1.0 / 24.0,         1.0 / 6.0,         0.5};
inline double exp_reduced(double r) {
  const double p = horner(r, kExpTaylor);
  return 1.0 + r * (1.0 + r * p);
}

// sin(r) and cos(r) for |r| <= pi / 4: Taylor to degree 17 and 18, as r - r z p(z) and
// 1 - (z / 2 - z^2 q(z)), z = r^2, with p's and q's coefficients here (the lanes' version,
// arena/drive_lanes.cpp, evaluates the same).
inline constexpr double kSinTaylor[8] = {
    -1.0 / 355687428096000.0, 1.0 / 1307674368000.0, -1.0 / 6227020800.0, 1.0 / 39916800.0,
    -1.0 / 362880.0,          1.0 / 5040.0,          -1.0 / 120.0,        1.0 / 6.0};
inline constexpr double kCosTaylor[8] = {
    -1.0 / 6402373705728000.0, 1.0 / 20922789888000.0, -1.0 / 87178291200.0, 1.0 / 479001600.0,
    -1.0 / 3628800.0,          1.0 / 40320.0,          -1.0 / 720.0,         1.0 / 24.0};
inline double sin_reduced(double r) {
  const double z = r * r;
  return r - r * z * horner(z, kSinTaylor);
}
inline double cos_reduced(double r) {
  const double z = r * r;
  return 1.0 - (0.5 * z - z * z * horner(z, kCosTaylor));
}

// atan(t) for |t| <= 1 / 16: Taylor to degree 17 (the remainder is below 2^-70 t), as
// t + t z q(z), z = t^2, with q's coefficients here.
inline constexpr double kAtanTaylor[8] = {1.0 / 17, -1.0 / 15, 1.0 / 13, -1.0 / 11,
                                          1.0 / 9,  -1.0 / 7,  1.0 / 5,  -1.0 / 3};
inline double atan_reduced(double t) {
  const double z = t * t;
  const double q = horner(z, kAtanTaylor);
  return t + t * z * q;
}

// atan(k / 8), k = 0..8, as a double and the double nearest the rest.
struct DoubleDouble {
  double hi, lo;
};
inline constexpr DoubleDouble kAtanEighths[9] = {
    {0.0, 0.0},
    {0.12435499454676144, -3.1253241424539383e-18},
    {0.24497866312686414, 1.0698755618734451e-17},
    {0.35877067027057225, -2.4623815582638635e-17},
    {0.4636476090008061, 2.2698777452961687e-17},
    {0.5585993153435624, -5.4556305485916264e-18},
    {0.6435011087932844, 1.5834785051444286e-17},
    {0.7188299996216245, -2.1478388444456983e-17},
    {0.7853981633974483, 3.061616997868383e-17},
};
inline constexpr DoubleDouble kPi = {3.141592653589793, 1.2246467991473532e-16};
inline constexpr DoubleDouble kHalfPi = {1.5707963267948966, 6.123233995736766e-17};

// atan(t) for t in [0, 1]: atan(c) + atan((t - c) / (1 + t c)) with c the nearest eighth
// (t - c is exact: t lies within a factor 2 of c).
inline double atan_unit(double t) {
  const int k = static_cast<int>(t * 8.0 + 0.5);
  const double c = k * 0.125;
  const double u = (t - c) / (1.0 + t * c);
  return kAtanEighths[k].hi + (kAtanEighths[k].lo + atan_reduced(u));
}

}  // namespace detail

inline double exp(double x) {
  if (!(x == x)) return x;
  if (x > detail::kExpMax) return std::numeric_limits<double>::infinity();
  if (x < detail::kExpMin) return 0.0;
  const double k = detail::round_to_integer(x * detail::kLog2E);
  const double r = (x - k * detail::kLn2Hi) - k * detail::kLn2Lo;
  // 2^k in two factors, each a normal number: exact unless the result is subnormal.
  const auto ki = static_cast<int64_t>(k);
  const int64_t half = ki / 2;
  return detail::exp_reduced(r) * detail::power_of_two(half) * detail::power_of_two(ki - half);
}

inline double log(double x) {
  if (!(x > 0.0))
    return x == 0.0 ? -std::numeric_limits<double>::infinity()
                    : std::numeric_limits<double>::quiet_NaN();
  if (x == std::numeric_limits<double>::infinity()) return x;
  int64_t e = 0;
  if (x < std::numeric_limits<double>::min()) {  // subnormal: make it normal first
    x *= 0x1p54;
    e = -54;
  }
  // x = 2^e m with m in [sqrt(1/2), sqrt(2)).
  uint64_t bits = std::bit_cast<uint64_t>(x);
  e += static_cast<int64_t>(bits >> 52) - 1023;
  bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
  double m = std::bit_cast<double>(bits);
  if (m > 1.4142135623730951) {
    m *= 0.5;
    ++e;
  }
  // log(1 + g) = g - (g^2 / 2 - f (g^2 / 2 + R)), f = g / (2 + g), R = sum_n 2 f^2n / (2n + 1).
  const double g = m - 1.0;
  const double f = g / (2.0 + g);
  const double s = f * f;
  double r = 2.0 / 25;
  for (int n = 11; n >= 1; --n) r = r * s + 2.0 / (2 * n + 1);
  r *= s;
  const double half_g2 = 0.5 * g * g;
  const double ed = static_cast<double>(e);
  return ed * detail::kLn2Hi + (g - (half_g2 - (f * (half_g2 + r) + ed * detail::kLn2Lo)));
}

// sin x and cos x together, as std::sin and std::cos would give them.
struct SinCos {
  double sin, cos;
};
inline SinCos sincos(double x) {
  if (!(x - x == 0.0)) {  // infinite or NaN
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  // x = q pi / 2 + r, pi / 2 in three parts of 33 bits each (q * part is exact).
  constexpr double kP1 = 1.5707963267341256, kP2 = 6.077100506303966e-11,
                   kP3 = 2.0222662487959506e-21;
  const double q = detail::round_to_integer(x * 0.6366197723675814);
  const double r = ((x - q * kP1) - q * kP2) - q * kP3;
  const double s = detail::sin_reduced(r), c = detail::cos_reduced(r);
  switch (static_cast<int64_t>(q) & 3) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}
// sincos(x) bit for bit, without the reduction where |x| < 0.5: there it leaves x as it is (q
// is +0, and x - (+0) is x, a zero too), so skipping it saves only its chain of seven roundings.
// For a caller whose angles are mostly small (a robot's turn in a tick, at most 0.15 rad):
// inside sincos, for every caller, the extra branch cost CPFA, DDSA and the Levy walk 4-5 %
// (measured).
inline SinCos sincos_for_small_angles(double x) {
  if (std::abs(x) < 0.5) return {detail::sin_reduced(x), detail::cos_reduced(x)};
  return sincos(x);
}
inline double sin(double x) {
  return sincos(x).sin;
}
inline double cos(double x) {
  return sincos(x).cos;
}
inline double tan(double x) {
  const SinCos sc = sincos(x);
  return sc.sin / sc.cos;
}

// atan2 with std::atan2's results at the signed zeros and infinities.
inline double atan2(double y, double x) {
  if (!(x == x) || !(y == y)) return x + y;
  const bool y_negative = std::signbit(y), x_negative = std::signbit(x);
  const double ax = x_negative ? -x : x, ay = y_negative ? -y : y;
  double a;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (ay == 0.0) {
    a = x_negative ? detail::kPi.hi : 0.0;
  } else if (ax == 0.0 || (ay == kInf && ax != kInf)) {
    a = detail::kHalfPi.hi;
  } else if (ax == kInf) {
    a = ay == kInf ? 0.5 * detail::kHalfPi.hi : 0.0;
    if (x_negative) a = detail::kPi.hi - a;
  } else if (ay <= ax) {
    const double t = detail::atan_unit(ay / ax);
    a = x_negative ? detail::kPi.hi - (t - detail::kPi.lo) : t;
  } else {
    const double t = detail::atan_unit(ax / ay);
    a = x_negative ? detail::kHalfPi.hi + (t + detail::kHalfPi.lo)
                   : detail::kHalfPi.hi - (t - detail::kHalfPi.lo);
  }
  return y_negative ? -a : a;
}

// x^y for x > 0 (all that the project needs: Levy step lengths), as exp(y log x); about
// |y log x| ulps less accurate than exp and log.
inline double pow(double x, double y) {
  return exp(y * log(x));
}

}  // namespace forage::pmath
