// Highway compiles this file once per SIMD level (foreach_target.h re-includes it); HWY_ONCE
// marks the part compiled once: the dispatch.
#include "common/hwy_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "arena/sensor_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cmath>

#include "arena/sensor_lanes.hpp"
#include "common/portable_math_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace forage::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The eyes from the bearing of the nest in the robot's own frame (atan2 of its left and ahead
// components), in quarter turns: t in [-2, 2], 0 straight ahead. An eye at offset k quarter
// turns faces the light by 1 - |t - k| (the angle between its axis and the bearing, in quarter
// turns, taken over the short way round: for the back eye |t| - 1); where that is below 0 it
// reads 0. No heading and no wrapping of angles is needed.
void SenseLightEyes(std::size_t padded, const float* nest_ahead, const float* nest_left,
                    float light_height_m, float* light) {
  using V = hn::Vec<hn::ScalableTag<float>>;
  const hn::ScalableTag<float> d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const V height2 = hn::Set(d, light_height_m * light_height_m);
  for (std::size_t i = 0; i < padded; i += hn::Lanes(d)) {
    const V ahead = hn::LoadU(d, nest_ahead + i), left = hn::LoadU(d, nest_left + i);
    const V strength = pmath::HWY_NAMESPACE::ExpFloatLanes(
        d, hn::Set(d, -2.0f / 3.0f) * hn::Sqrt(ahead * ahead + left * left + height2));
    const V t = pmath::HWY_NAMESPACE::Atan2FloatLanes(d, left, ahead) * hn::Set(d, 0.636619772f);
    const V at = hn::Abs(t);
    const V facing[4] = {one - at, one - hn::Abs(t - one), at - one, one - hn::Abs(t + one)};
    // strength <= 1 and a facing <= 1, so the product needs no clamp to 1.
    for (int e = 0; e < 4; ++e) {
      hn::StoreU(strength * hn::Max(zero, facing[e]), d, light + e * padded + i);
    }
  }
}

// A sector spans a quarter turn between two of the four diagonal rays e_k, the facing turned
// by 45 + 90 k degrees (sector s, front, left, back, right, between e_(s-1) and e_s; e_0 is the
// staged diagonal). A wall's
// outward normal n lies within the sector when both n . e_(s-1) and n . e_s are >= 0, and the
// wall is seen along the normal at its distance; otherwise along the nearer edge ray, the one
// of larger n . e = cos phi, at distance / cos phi, if that ray meets the wall at all (cos phi >
// 0). For the east wall n . e_k is (u, -v, -u, v) with e_0 = (u, v); each further wall (north,
// west, south) turns the normal a quarter, which takes the same values one ray later.
void SenseWalls(std::size_t padded, const double* diagonal_x, const double* diagonal_y,
                const double* wall_distance, double robot_radius_m, double reach_m,
                double* wall_gap) {
  using V = hn::Vec<hn::ScalableTag<double>>;
  const hn::ScalableTag<double> d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), r = hn::Set(d, robot_radius_m);
  const V inf = hn::Set(d, HUGE_VAL);
  for (std::size_t i = 0; i < padded; i += hn::Lanes(d)) {
    const V u = hn::LoadU(d, diagonal_x + i), v = hn::LoadU(d, diagonal_y + i);
    const V east[4] = {u, hn::Neg(v), hn::Neg(u), v};
    V gap[4];
    for (int s = 0; s < 4; ++s) gap[s] = hn::Set(d, reach_m);
    for (int w = 0; w < 4; ++w) {
      const V distance = hn::LoadU(d, wall_distance + w * padded + i);
      for (int s = 0; s < 4; ++s) {
        const V a = east[(s + 3 - w) & 3], b = east[(s + 4 - w) & 3];
        const auto within = hn::And(hn::Ge(a, zero), hn::Ge(b, zero));
        // cos phi <= 1, so that a wall beyond reach stays beyond it after the roundings.
        const V cos_phi = hn::Min(hn::Max(a, b), one);
        const V along = hn::IfThenElse(
            within, distance, hn::IfThenElse(hn::Gt(cos_phi, zero), distance / cos_phi, inf));
        gap[s] = hn::Min(gap[s], hn::Max(zero, along - r));
      }
    }
    for (int s = 0; s < 4; ++s) hn::StoreU(gap[s], d, wall_gap + s * padded + i);
  }
}

}  // namespace forage::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <initializer_list>

#include "common/simd.hpp"

namespace forage {
HWY_EXPORT(SenseLightEyes);
HWY_EXPORT(SenseWalls);

void SensorLanes::resize(std::size_t robots) {
  padded = sensor_padded(robots);
  for (std::vector<float>* v : {&nest_ahead, &nest_left}) v->assign(padded, 0.0f);
  for (std::vector<double>* v : {&diagonal_x, &diagonal_y}) v->assign(padded, 0.0);
  wall_distance.assign(4 * padded, 0.0);
  light.resize(4 * padded);
  wall_gap.resize(4 * padded);
}

void SensorLanes::sense_light(double light_height_m) {
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(SenseLightEyes)
  (padded, nest_ahead.data(), nest_left.data(), static_cast<float>(light_height_m), light.data());
}

void SensorLanes::sense_walls(double robot_radius_m, double reach_m) {
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(SenseWalls)
  (padded, diagonal_x.data(), diagonal_y.data(), wall_distance.data(), robot_radius_m, reach_m,
   wall_gap.data());
}

}  // namespace forage
#endif  // HWY_ONCE
