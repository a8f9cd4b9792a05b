#pragma once
// The float32 exp and atan2 of the Highway kernels (common/portable_math_lanes-inl.h) over arrays,
// at the SIMD level in use (common/simd.hpp): for the tests that hold every level to the same
// bits and measure the errors.
#include <span>

namespace forage::pmath {

void expf_lanes(std::span<const float> x, std::span<float> out);
void atan2f_lanes(std::span<const float> y, std::span<const float> x, std::span<float> out);

}  // namespace forage::pmath
