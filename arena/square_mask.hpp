#pragma once
// Which of up to 64 points lie in an axis-aligned square: one bit per point, computed a vector
// of points at a time by a Highway kernel (every SIMD level, chosen at run time: the same IEEE
// differences and comparisons as the scalar test, so the same bits everywhere). GCC does not
// vectorise the scalar loop (it cannot build a bit mask from vector comparisons), and for a
// swarm of 30 this test was a third of a random-walk tick.
#include <cstddef>
#include <cstdint>

namespace forage {

// Points are padded to a multiple of this many with NaN coordinates, which no square holds.
constexpr std::size_t kSquareMaskLanes = 8;
constexpr std::size_t square_mask_padded(std::size_t count) {
  return (count + kSquareMaskLanes - 1) / kSquareMaskLanes * kSquareMaskLanes;
}

// masks[i] for each of the first `count` points: bit j is set when |xs[j] - xs[i]| <= half_width
// and |ys[j] - ys[i]| <= half_width, for j below `padded` (a multiple of kSquareMaskLanes, at
// most 64). All of a swarm's pairs in one call.
void square_masks(const double* xs, const double* ys, std::size_t count, std::size_t padded,
                  double half_width, uint64_t* masks);

}  // namespace forage
