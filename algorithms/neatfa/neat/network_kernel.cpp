// Highway compiles this file once per SIMD level (foreach_target.h re-includes it); HWY_ONCE
// marks the part compiled once: the dispatch.
#include "common/hwy_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "algorithms/neatfa/neat/network_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <numeric>

#include "algorithms/neatfa/neat/network_kernel.hpp"

HWY_BEFORE_NAMESPACE();
namespace forage::neat::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using FloatTag = hn::ScalableTag<float>;
using Floats = hn::Vec<FloatTag>;

// exp(x) for float lanes, x clamped to [-87, 88] (the results stay normal and finite):
// x = k ln 2 + r with |r| <= ln 2 / 2, Taylor to degree 7 (remainder below 2^-27), times 2^k
// built from its bits.
HWY_INLINE Floats Exp(FloatTag d, Floats x) {
  const hn::RebindToSigned<FloatTag> di;
  x = hn::Min(hn::Max(x, hn::Set(d, -87.0f)), hn::Set(d, 88.0f));
  const Floats k = hn::Round(x * hn::Set(d, 1.44269504f));
  // ln 2 in two parts, the first with 9 significant bits: k times it is exact.
  const Floats r = (x - k * hn::Set(d, 0.693359375f)) - k * hn::Set(d, -2.12194440e-4f);
  Floats p = hn::Set(d, 1.0f / 5040);
  p = p * r + hn::Set(d, 1.0f / 720);
  p = p * r + hn::Set(d, 1.0f / 120);
  p = p * r + hn::Set(d, 1.0f / 24);
  p = p * r + hn::Set(d, 1.0f / 6);
  p = p * r + hn::Set(d, 0.5f);
  p = p * r + hn::Set(d, 1.0f);
  p = p * r + hn::Set(d, 1.0f);
  const auto exponent = hn::ShiftLeft<23>(hn::ConvertTo(di, k) + hn::Set(di, 127));
  return p * hn::BitCast(d, exponent);
}

// Every activation is c / (1 + exp(-a x)) - b (tanh x = 2 / (1 + exp(-2x)) - 1).
struct Logistic {
  float a, c, b;
};
HWY_INLINE Logistic logistic_of(Activation activation) {
  switch (activation) {
    case Activation::kSteepenedSigmoid:
      return {4.9f, 1.0f, 0.0f};
    case Activation::kSigmoid:
      return {1.0f, 1.0f, 0.0f};
    case Activation::kBipolarSigmoid:
      return {1.0f, 2.0f, 1.0f};
    case Activation::kTanh:
      return {2.0f, 2.0f, 1.0f};
  }
  return {1.0f, 1.0f, 0.0f};
}

HWY_INLINE Floats Activate(FloatTag d, const Logistic& f, Floats x) {
  const Floats e = Exp(d, hn::Set(d, -f.a) * x);
  return hn::Set(d, f.c) / (hn::Set(d, 1.0f) + e) - hn::Set(d, f.b);
}

// Every computed node over `kVectors` vectors of lanes from `base` on, their sums kept in
// registers (the vector count is a constant, so the loops over vectors unroll).
template <int kVectors>
HWY_INLINE void RunPass(const NetworkKernelArgs& a, const Logistic& f, int base) {
  const FloatTag d;
  const int width = static_cast<int>(hn::Lanes(d));
  for (int k = 0; k < a.computed; ++k) {
    Floats acc[kVectors];
    for (int v = 0; v < kVectors; ++v) acc[v] = hn::Zero(d);
    for (int c = a.begin[k]; c < a.begin[k + 1]; ++c) {
      const Floats w = hn::Set(d, a.weight[c]);
      const float* src = a.values + static_cast<std::size_t>(a.source[c]) * a.stride + base;
      for (int v = 0; v < kVectors; ++v) acc[v] = acc[v] + w * hn::LoadU(d, src + v * width);
    }
    float* dst = a.out + static_cast<std::size_t>(a.recurrent ? k : a.column[k]) * a.stride + base;
    for (int v = 0; v < kVectors; ++v) hn::StoreU(Activate(d, f, acc[v]), d, dst + v * width);
  }
}

// Lanes in passes of up to 8 vectors (a 64-lane batch in one pass of 4 AVX-512 vectors; 8 SSE
// vectors take 32 lanes, plain C++ 8): the more independent sums a node has, the better they
// hide the latency of the additions. A lane's sum is the same in any pass.
void RunNetworkKernel(const NetworkKernelArgs& a) {
  const int width = static_cast<int>(hn::Lanes(FloatTag()));
  const int pass = std::gcd(a.stride, 8 * width);  // whole vectors dividing the stride
  const Logistic f = logistic_of(a.activation);
  for (int base = 0; base < a.stride; base += pass) {
    switch (pass / width) {  // a power of two: the stride is 16 or a multiple of 32
      case 1:
        RunPass<1>(a, f, base);
        break;
      case 2:
        RunPass<2>(a, f, base);
        break;
      case 4:
        RunPass<4>(a, f, base);
        break;
      default:
        RunPass<8>(a, f, base);
    }
  }
}

void ActivateFloats(Activation activation, float* x, int n) {
  const FloatTag d;
  const int width = static_cast<int>(hn::Lanes(d));
  const Logistic f = logistic_of(activation);
  int i = 0;
  for (; i + width <= n; i += width) hn::StoreU(Activate(d, f, hn::LoadU(d, x + i)), d, x + i);
  if (i < n) {  // the tail through a full vector's buffer
    HWY_ALIGN float tail[hn::MaxLanes(d)] = {};
    std::copy(x + i, x + n, tail);
    hn::Store(Activate(d, f, hn::Load(d, tail)), d, tail);
    std::copy(tail, tail + (n - i), x + i);
  }
}

}  // namespace forage::neat::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "common/simd.hpp"

namespace forage::neat {
HWY_EXPORT(RunNetworkKernel);
HWY_EXPORT(ActivateFloats);

void run_network_kernel(const NetworkKernelArgs& args) {
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(RunNetworkKernel)(args);
}

void activate_floats(Activation a, float* x, int n) {
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(ActivateFloats)(a, x, n);
}

}  // namespace forage::neat
#endif  // HWY_ONCE
