// Highway compiles this file once per SIMD level (foreach_target.h re-includes it); HWY_ONCE
// marks the part compiled once: the dispatch.
#include "common/hwy_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "arena/light_eyes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "arena/light_eyes.hpp"
#include "common/portable_math_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace forage::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;

// wrap_angle, lane by lane: its branches as selects, and the lanes far enough out to need its
// fmod (none, for a bearing minus a heading minus an eye's offset) through wrap_angle itself.
HWY_INLINE V WrapAngleLanes(D d, V a) {
  const V pi = hn::Set(d, kPi), two_pi = hn::Set(d, kTwoPi), four_pi = hn::Set(d, 2 * kTwoPi);
  const auto inside = hn::And(hn::Ge(a, hn::Neg(pi)), hn::Lt(a, pi));
  V b = a + pi;
  const auto up = hn::And(hn::Ge(b, two_pi), hn::Lt(b, four_pi));
  const auto down =
      hn::AndNot(up, hn::And(hn::Le(b, hn::Neg(two_pi)), hn::Gt(b, hn::Neg(four_pi))));
  const auto within = hn::And(hn::Gt(b, hn::Neg(two_pi)), hn::Lt(b, two_pi));
  const auto far = hn::AndNot(inside, hn::AndNot(hn::Or(up, down), hn::Not(within)));
  if (HWY_UNLIKELY(!hn::AllFalse(d, far))) {
    HWY_ALIGN double lanes[hn::MaxLanes(d)];
    hn::Store(a, d, lanes);
    for (std::size_t k = 0; k < hn::Lanes(d); ++k) lanes[k] = wrap_angle(lanes[k]);
    return hn::Load(d, lanes);
  }
  b = hn::IfThenElse(up, b - two_pi, hn::IfThenElse(down, b + two_pi, b));
  b = hn::IfThenElse(hn::Lt(b, hn::Zero(d)), b + two_pi, b);
  return hn::IfThenElse(inside, a, b - pi);
}

void SenseLightEyes(std::size_t padded, const double* x, const double* y, const double* heading,
                    double light_height_m, float* readings) {
  const D d;
  const hn::Rebind<float, D> df;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const V height2 = hn::Set(d, light_height_m * light_height_m);
  for (std::size_t i = 0; i < padded; i += hn::Lanes(d)) {
    const V px = hn::LoadU(d, x + i), py = hn::LoadU(d, y + i);
    const V exponent = hn::Set(d, -2.0) * hn::Sqrt(px * px + py * py + height2) / hn::Set(d, 3.0);
    const V strength = pmath::HWY_NAMESPACE::ExpLanes(d, exponent);
    const V to_nest =
        pmath::HWY_NAMESPACE::Atan2Lanes(d, hn::Neg(py), hn::Neg(px)) - hn::LoadU(d, heading + i);
    V delta[4];
    for (int e = 0; e < 4; ++e) {
      delta[e] = hn::Abs(WrapAngleLanes(d, to_nest - hn::Set(d, kEyeOffsets[e])));
    }
    auto reading = [&](V delta) {
      const V facing = one - hn::Set(d, 2.0) * delta / hn::Set(d, kPi);
      // std::max(0.0, facing), then std::clamp(., 0.0, 1.0), with their NaN and zero rules.
      const V r = strength * hn::IfThenElse(hn::Lt(zero, facing), facing, zero);
      return hn::IfThenElse(hn::Lt(r, zero), zero, hn::IfThenElse(hn::Lt(one, r), one, r));
    };
    // Opposite eyes' deltas sum to pi up to roundings, so of front and back (and of left and
    // right) only the nearer to the bearing can face the light: an eye whose delta is at least
    // pi / 2 reads exactly 0 (2 delta / pi rounds to at least 1). Where that holds for the
    // farther of both pairs in every lane, two divisions serve the four eyes (the divisions
    // were the kernel's hottest instructions). A NaN delta (every one is, or none) fails the
    // test and takes the general path.
    const V half_pi = hn::Set(d, 0.5 * kPi);
    const auto front_nearer = hn::Le(delta[0], delta[2]), left_nearer = hn::Le(delta[1], delta[3]);
    const auto farther_blind =
        hn::And(hn::Ge(hn::IfThenElse(front_nearer, delta[2], delta[0]), half_pi),
                hn::Ge(hn::IfThenElse(left_nearer, delta[3], delta[1]), half_pi));
    V eye[4];
    if (HWY_LIKELY(hn::AllTrue(d, farther_blind))) {
      const V front_back = reading(hn::IfThenElse(front_nearer, delta[0], delta[2]));
      const V left_right = reading(hn::IfThenElse(left_nearer, delta[1], delta[3]));
      eye[0] = hn::IfThenElseZero(front_nearer, front_back);
      eye[2] = hn::IfThenZeroElse(front_nearer, front_back);
      eye[1] = hn::IfThenElseZero(left_nearer, left_right);
      eye[3] = hn::IfThenZeroElse(left_nearer, left_right);
    } else {
      for (int e = 0; e < 4; ++e) eye[e] = reading(delta[e]);
    }
    for (int e = 0; e < 4; ++e) {
      hn::StoreU(hn::DemoteTo(df, eye[e]), df, readings + e * padded + i);
    }
  }
}

}  // namespace forage::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <initializer_list>

#include "common/simd.hpp"

namespace forage {
HWY_EXPORT(SenseLightEyes);

void LightLanes::resize(std::size_t robots) {
  padded = light_padded(robots);
  for (std::vector<double>* v : {&x, &y, &heading}) v->assign(padded, 0.0);
  readings.resize(4 * padded);
}

void LightLanes::sense(double light_height_m) {
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(SenseLightEyes)
  (padded, x.data(), y.data(), heading.data(), light_height_m, readings.data());
}

}  // namespace forage
#endif  // HWY_ONCE
