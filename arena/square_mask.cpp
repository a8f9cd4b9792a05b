// Highway compiles this file once per SIMD level (foreach_target.h re-includes it); HWY_ONCE
// marks the part compiled once: the dispatch.
#include "common/hwy_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "arena/square_mask.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "arena/square_mask.hpp"

HWY_BEFORE_NAMESPACE();
namespace forage::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

HWY_INLINE uint64_t Row(const double* xs, const double* ys, std::size_t padded, double x, double y,
                        double half_width) {
  const hn::ScalableTag<double> d;
  const auto px = hn::Set(d, x), py = hn::Set(d, y), half = hn::Set(d, half_width);
  uint64_t mask = 0;
  for (std::size_t j = 0; j < padded; j += hn::Lanes(d)) {
    const auto in = hn::And(hn::Le(hn::Abs(hn::LoadU(d, xs + j) - px), half),
                            hn::Le(hn::Abs(hn::LoadU(d, ys + j) - py), half));
    uint8_t bits[8] = {};  // at most 8 lanes of doubles: one byte
    hn::StoreMaskBits(d, in, bits);
    mask |= uint64_t{bits[0]} << j;
  }
  return mask;
}

void SquareMasks(const double* xs, const double* ys, std::size_t count, std::size_t padded,
                 double half_width, uint64_t* masks) {
  for (std::size_t i = 0; i < count; ++i) masks[i] = Row(xs, ys, padded, xs[i], ys[i], half_width);
}

}  // namespace forage::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "common/simd.hpp"

namespace forage {
HWY_EXPORT(SquareMasks);

void square_masks(const double* xs, const double* ys, std::size_t count, std::size_t padded,
                  double half_width, uint64_t* masks) {
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(SquareMasks)(xs, ys, count, padded, half_width, masks);
}

}  // namespace forage
#endif  // HWY_ONCE
