// pmath's exp and atan2 (common/portable_math.hpp) over Highway vectors of doubles: every lane does
// the scalar function's IEEE operations in the scalar function's order, and its branches become
// selects, so each lane's result is the scalar result bit for bit at every SIMD level
// (tests/arena/test_portable_math_lanes.cpp). A Highway per-target header: include it after
// hwy/highway.h inside a file that foreach_target.h compiles once per level; the guard below
// toggles with each level.
#if defined(FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_
#undef FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_
#else
#define FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <limits>

#include "common/portable_math.hpp"

HWY_BEFORE_NAMESPACE();
namespace forage::pmath::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D, std::size_t N>
HWY_INLINE hn::Vec<D> HornerLanes(D d, hn::Vec<D> z, const double (&c)[N]) {
  hn::Vec<D> p = hn::Set(d, c[0]);
  for (std::size_t i = 1; i < N; ++i) p = p * z + hn::Set(d, c[i]);
  return p;
}

template <class D>
HWY_INLINE hn::Mask<D> SignBitSet(D d, hn::Vec<D> x) {
  const hn::RebindToSigned<D> di;
  return hn::RebindMask(d, hn::Lt(hn::BitCast(di, x), hn::Zero(di)));
}

// 2^n for integral n in [-1022, 1023], from its bits (detail::power_of_two).
template <class D>
HWY_INLINE hn::Vec<D> PowerOfTwoLanes(D d, hn::Vec<D> n) {
  const hn::RebindToSigned<D> di;
  return hn::BitCast(d, hn::ShiftLeft<52>(hn::ConvertTo(di, n) + hn::Set(di, 1023)));
}

template <class D>
HWY_INLINE hn::Vec<D> ExpLanes(D d, hn::Vec<D> x) {
  using V = hn::Vec<D>;
  const V shift = hn::Set(d, detail::kRoundShift);  // detail::round_to_integer
  const V k = (x * hn::Set(d, detail::kLog2E) + shift) - shift;
  const V r = (x - k * hn::Set(d, detail::kLn2Hi)) - k * hn::Set(d, detail::kLn2Lo);
  const V p = HornerLanes(d, r, detail::kExpTaylor);  // detail::exp_reduced
  const V one = hn::Set(d, 1.0);
  const V reduced = one + r * (one + r * p);
  // The lanes outside exp's range get their result below; clamping k keeps their bit
  // arithmetic harmless. Integral k / 2 rounded toward zero, as the scalar integer division.
  const V kk = hn::Min(hn::Max(k, hn::Set(d, -2044.0)), hn::Set(d, 2044.0));
  const V half = hn::Trunc(kk * hn::Set(d, 0.5));
  V e = reduced * PowerOfTwoLanes(d, half) * PowerOfTwoLanes(d, kk - half);
  e = hn::IfThenElse(hn::Lt(x, hn::Set(d, detail::kExpMin)), hn::Zero(d), e);
  e = hn::IfThenElse(hn::Gt(x, hn::Set(d, detail::kExpMax)),
                     hn::Set(d, std::numeric_limits<double>::infinity()), e);
  return hn::IfThenElse(hn::IsNaN(x), x, e);
}

// detail::atan_unit for t in [0, 1].
template <class D>
HWY_INLINE hn::Vec<D> AtanUnitLanes(D d, hn::Vec<D> t) {
  using V = hn::Vec<D>;
  const hn::RebindToSigned<D> di;
  const V kd = hn::Trunc(t * hn::Set(d, 8.0) + hn::Set(d, 0.5));
  const V c = kd * hn::Set(d, 0.125);
  const V u = (t - c) / (hn::Set(d, 1.0) + t * c);
  const V z = u * u;
  const V q = HornerLanes(d, z, detail::kAtanTaylor);
  const V reduced = u + u * z * q;                             // detail::atan_reduced
  const auto index = hn::ShiftLeft<1>(hn::ConvertTo(di, kd));  // {hi, lo} pairs
  const double* table = &detail::kAtanEighths[0].hi;
  const V hi = hn::GatherIndex(d, table, index);
  const V lo = hn::GatherIndex(d, table + 1, index);
  return hi + (lo + reduced);
}

template <class D>
HWY_INLINE hn::Vec<D> Atan2Lanes(D d, hn::Vec<D> y, hn::Vec<D> x) {
  using V = hn::Vec<D>;
  const V zero = hn::Zero(d), inf = hn::Set(d, std::numeric_limits<double>::infinity());
  const V pi_hi = hn::Set(d, detail::kPi.hi), pi_lo = hn::Set(d, detail::kPi.lo);
  const V half_hi = hn::Set(d, detail::kHalfPi.hi), half_lo = hn::Set(d, detail::kHalfPi.lo);
  const auto y_negative = SignBitSet(d, y), x_negative = SignBitSet(d, x);
  const V ax = hn::Abs(x), ay = hn::Abs(y);
  // The two finite cases, each through the quotient at most 1; a lane whose quotient is not in
  // [0, 1] (a zero, an infinity, a NaN) takes one of the special cases below.
  const auto below = hn::Le(ay, ax);
  const V ratio = hn::IfThenElse(below, ay, ax) / hn::IfThenElse(below, ax, ay);
  const auto in_unit = hn::And(hn::Ge(ratio, zero), hn::Le(ratio, hn::Set(d, 1.0)));
  const V t = AtanUnitLanes(d, hn::IfThenElseZero(in_unit, ratio));
  const V low = hn::IfThenElse(x_negative, pi_hi - (t - pi_lo), t);
  const V high = hn::IfThenElse(x_negative, half_hi + (t + half_lo), half_hi - (t - half_lo));
  V a = hn::IfThenElse(below, low, high);
  // The special cases, from the scalar function's last test to its first.
  const auto x_infinite = hn::Eq(ax, inf), y_infinite = hn::Eq(ay, inf);
  V at_infinity = hn::IfThenElse(y_infinite, hn::Set(d, 0.5 * detail::kHalfPi.hi), zero);
  at_infinity = hn::IfThenElse(x_negative, pi_hi - at_infinity, at_infinity);
  a = hn::IfThenElse(x_infinite, at_infinity, a);
  a = hn::IfThenElse(hn::Or(hn::Eq(ax, zero), hn::AndNot(x_infinite, y_infinite)), half_hi, a);
  a = hn::IfThenElse(hn::Eq(ay, zero), hn::IfThenElse(x_negative, pi_hi, zero), a);
  a = hn::IfThenElse(y_negative, hn::Neg(a), a);
  return hn::IfThenElse(hn::Or(hn::IsNaN(x), hn::IsNaN(y)), x + y, a);
}

}  // namespace forage::pmath::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_
