// The float32 exp and atan2 over arrays in the kernels' lanes (common/portable_math_lanes-inl.h),
// for the tests that compare every SIMD level and measure the errors. Highway compiles
// this file once per level (foreach_target.h re-includes it); HWY_ONCE marks the dispatch.
#include "common/hwy_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "common/portable_math_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "common/portable_math_lanes-inl.h"
#include "common/portable_math_lanes.hpp"

HWY_BEFORE_NAMESPACE();
namespace forage::pmath::HWY_NAMESPACE {

// Whole vectors through a buffer, so that any n works.
template <class F>
void OverArrays(std::size_t n, const float* a, const float* b, float* out, F f) {
  const hn::ScalableTag<float> d;
  const std::size_t width = hn::Lanes(d);
  HWY_ALIGN float va[hn::MaxLanes(d)], vb[hn::MaxLanes(d)], vo[hn::MaxLanes(d)];
  for (std::size_t i = 0; i < n; i += width) {
    const std::size_t k = std::min(width, n - i);
    std::fill(va, va + width, 0.0f);
    std::fill(vb, vb + width, 1.0f);
    std::copy(a + i, a + i + k, va);
    if (b) std::copy(b + i, b + i + k, vb);
    hn::Store(f(d, hn::Load(d, va), hn::Load(d, vb)), d, vo);
    std::copy(vo, vo + k, out + i);
  }
}

void ExpOverArray(std::size_t n, const float* x, float* out) {
  OverArrays(n, x, nullptr, out, [](auto d, auto a, auto) { return ExpFloatLanes(d, a); });
}

void Atan2OverArrays(std::size_t n, const float* y, const float* x, float* out) {
  OverArrays(n, y, x, out, [](auto d, auto a, auto b) { return Atan2FloatLanes(d, a, b); });
}

}  // namespace forage::pmath::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <stdexcept>

#include "common/simd.hpp"

namespace forage::pmath {
HWY_EXPORT(ExpOverArray);
HWY_EXPORT(Atan2OverArrays);

void expf_lanes(std::span<const float> x, std::span<float> out) {
  if (out.size() != x.size()) throw std::invalid_argument("expf_lanes: sizes differ");
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(ExpOverArray)(x.size(), x.data(), out.data());
}

void atan2f_lanes(std::span<const float> y, std::span<const float> x, std::span<float> out) {
  if (out.size() != y.size() || x.size() != y.size()) {
    throw std::invalid_argument("atan2f_lanes: sizes differ");
  }
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(Atan2OverArrays)(y.size(), y.data(), x.data(), out.data());
}

}  // namespace forage::pmath
#endif  // HWY_ONCE
