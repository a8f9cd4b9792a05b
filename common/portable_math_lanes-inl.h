// exp and atan2 over Highway vectors of floats, for the kernels whose results are float32
// readings (arena/sensor_lanes.cpp): polynomials sized for float, from +, -, x and / alone (no
// fused multiply-add: the build turns contraction off) with branches as selects, so that every
// lane rounds alike at every SIMD level. tests/arena/test_portable_math_lanes.cpp holds the
// levels to each other bit for bit and measures the errors against libm. A Highway per-target
// header: include it after hwy/highway.h inside a file that foreach_target.h compiles once per
// level; the guard below toggles with each level.
#if defined(FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_
#undef FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_
#else
#define FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include <initializer_list>

HWY_BEFORE_NAMESPACE();
namespace forage::pmath::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D>
HWY_INLINE hn::Mask<D> SignBitSet(D d, hn::Vec<D> x) {
  const hn::RebindToSigned<D> di;
  return hn::RebindMask(d, hn::Lt(hn::BitCast(di, x), hn::Zero(di)));
}

// exp(x) for x in [-87, 88] (a lane outside is clamped to it): x = k ln 2 + r, |r| <= ln 2 / 2,
// with ln 2 split so that k ln2_hi is exact; exp(r) by its Taylor polynomial to degree 7 (the
// remainder below 6e-9 of the result).
template <class D>
HWY_INLINE hn::Vec<D> ExpFloatLanes(D d, hn::Vec<D> x) {
  using V = hn::Vec<D>;
  const hn::RebindToSigned<D> di;
  x = hn::Min(hn::Max(x, hn::Set(d, -87.0f)), hn::Set(d, 88.0f));
  const V shift = hn::Set(d, 12582912.0f);  // 1.5 * 2^23: adding it rounds to an integer
  const V k = (x * hn::Set(d, 1.44269504f) + shift) - shift;
  const V r = (x - k * hn::Set(d, 0.693359375f)) - k * hn::Set(d, -2.12194440e-4f);
  V p = hn::Set(d, 1.0f / 5040);
  for (const float c : {1.0f / 720, 1.0f / 120, 1.0f / 24, 1.0f / 6, 0.5f, 1.0f, 1.0f}) {
    p = p * r + hn::Set(d, c);
  }
  return p * hn::BitCast(d, hn::ShiftLeft<23>(hn::ConvertTo(di, k) + hn::Set(di, 127)));
}

// atan2(y, x) for finite y and x (0 where both are zero). In the octant, with lo <= hi the
// smaller and larger of |y| and |x|: atan(lo / hi), or above tan(pi / 8) pi / 4 + atan((lo - hi)
// / (lo + hi)); either way one division, and the series runs for |t| <= tan(pi / 8): Taylor to
// degree 17 (the remainder below 3e-9 rad). The multiples of pi / 4 are added in two parts (the
// float nearest and the rest), as the double functions do.
template <class D>
HWY_INLINE hn::Vec<D> Atan2FloatLanes(D d, hn::Vec<D> y, hn::Vec<D> x) {
  using V = hn::Vec<D>;
  const V ax = hn::Abs(x), ay = hn::Abs(y);
  const V hi = hn::Max(ax, ay), lo = hn::Min(ax, ay);
  const auto big = hn::Gt(lo, hi * hn::Set(d, 0.414213562f));
  const V t = hn::IfThenElseZero(
      hn::Gt(hi, hn::Zero(d)), hn::IfThenElse(big, lo - hi, lo) / hn::IfThenElse(big, lo + hi, hi));
  const V z = t * t;
  V q = hn::Set(d, 1.0f / 17);
  for (const float c :
       {-1.0f / 15, 1.0f / 13, -1.0f / 11, 1.0f / 9, -1.0f / 7, 1.0f / 5, -1.0f / 3}) {
    q = q * z + hn::Set(d, c);
  }
  V a = t + t * z * q;
  const V quarter_hi = hn::Set(d, 0.785398185f), quarter_lo = hn::Set(d, -2.18556941e-8f);
  const V half_hi = hn::Set(d, 1.57079637f), half_lo = hn::Set(d, -4.37113883e-8f);
  const V pi_hi = hn::Set(d, 3.14159274f), pi_lo = hn::Set(d, -8.74227766e-8f);
  a = hn::IfThenElse(big, quarter_hi + (a + quarter_lo), a);
  a = hn::IfThenElse(hn::Gt(ay, ax), half_hi - (a - half_lo), a);
  a = hn::IfThenElse(SignBitSet(d, x), pi_hi - (a - pi_lo), a);
  return hn::CopySign(a, y);
}

}  // namespace forage::pmath::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // FORAGE_COMMON_PORTABLE_MATH_LANES_INL_H_
