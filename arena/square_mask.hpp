#pragma once
// Which of up to 64 points lie in an axis-aligned square: one bit per point, computed a vector
// of points at a time. GCC does not vectorise the scalar loop (it cannot build a bit mask from
// vector comparisons), and for a swarm of 30 this test was a third of a random-walk tick.
#include <cmath>
#include <cstddef>
#include <cstdint>
#if defined(__AVX512F__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace forage {

// Points are padded to a multiple of this many with NaN coordinates, which no square holds.
constexpr std::size_t kSquareMaskLanes = 8;
constexpr std::size_t square_mask_padded(std::size_t count) {
  return (count + kSquareMaskLanes - 1) / kSquareMaskLanes * kSquareMaskLanes;
}

// Bit j is set when |xs[j] - x| <= half_width and |ys[j] - y| <= half_width, for j below
// `padded` (a multiple of kSquareMaskLanes, at most 64). Every path computes the same IEEE
// differences and comparisons as the scalar one, so the bits are the same on every machine.
inline uint64_t square_mask(const double* xs, const double* ys, std::size_t padded, double x,
                            double y, double half_width) {
  uint64_t mask = 0;
#if defined(__AVX512F__)
  const __m512d px = _mm512_set1_pd(x), py = _mm512_set1_pd(y), hw = _mm512_set1_pd(half_width);
  for (std::size_t j = 0; j < padded; j += 8) {
    const __m512d dx = _mm512_abs_pd(_mm512_sub_pd(_mm512_loadu_pd(xs + j), px));
    const __m512d dy = _mm512_abs_pd(_mm512_sub_pd(_mm512_loadu_pd(ys + j), py));
    const __mmask8 in =
        _mm512_cmp_pd_mask(dx, hw, _CMP_LE_OQ) & _mm512_cmp_pd_mask(dy, hw, _CMP_LE_OQ);
    mask |= uint64_t{in} << j;
  }
#elif defined(__SSE2__)
  const __m128d px = _mm_set1_pd(x), py = _mm_set1_pd(y), hw = _mm_set1_pd(half_width);
  const __m128d sign = _mm_set1_pd(-0.0);
  for (std::size_t j = 0; j < padded; j += 2) {
    const __m128d dx = _mm_andnot_pd(sign, _mm_sub_pd(_mm_loadu_pd(xs + j), px));
    const __m128d dy = _mm_andnot_pd(sign, _mm_sub_pd(_mm_loadu_pd(ys + j), py));
    const int in = _mm_movemask_pd(_mm_and_pd(_mm_cmple_pd(dx, hw), _mm_cmple_pd(dy, hw)));
    mask |= uint64_t(in) << j;
  }
#else
  for (std::size_t j = 0; j < padded; ++j) {
    const uint64_t in = (std::abs(xs[j] - x) <= half_width) & (std::abs(ys[j] - y) <= half_width);
    mask |= in << j;
  }
#endif
  return mask;
}

}  // namespace forage
