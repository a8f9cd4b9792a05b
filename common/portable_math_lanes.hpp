#pragma once
// pmath::exp and pmath::atan2 as the Highway kernels compute them, lane by lane
// (common/portable_math_lanes-inl.h), over arrays at the SIMD level in use (common/simd.hpp):
// for the tests that hold every level to the scalar functions' bits.
#include <span>

namespace forage::pmath {

void exp_lanes(std::span<const double> x, std::span<double> out);
void atan2_lanes(std::span<const double> y, std::span<const double> x, std::span<double> out);

}  // namespace forage::pmath
