// Highway compiles this file once per SIMD level (foreach_target.h re-includes it); HWY_ONCE
// marks the part compiled once: the dispatch.
#include "common/hwy_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "arena/drive_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "arena/drive_lanes.hpp"
#include "common/portable_math.hpp"

HWY_BEFORE_NAMESPACE();
namespace forage::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D, std::size_t N>
HWY_INLINE hn::Vec<D> HornerLanes(D d, hn::Vec<D> z, const double (&c)[N]) {
  hn::Vec<D> p = hn::Set(d, c[0]);
  for (std::size_t i = 1; i < N; ++i) p = p * z + hn::Set(d, c[i]);
  return p;
}

// drive() lane by lane, both of its paths computed and one chosen; `by_drive` marks the lanes
// whose pose drive() must compute itself (their outputs here are left as they fall).
void DriveArcs(std::size_t padded, double separation, double dt, const double* x, const double* y,
               const double* heading, const double* fx, const double* fy, const double* left,
               const double* right, double* out_x, double* out_y, double* out_heading,
               double* out_fx, double* out_fy, unsigned char* by_drive) {
  using D = hn::ScalableTag<double>;
  using V = hn::Vec<D>;
  const D d;
  const V half = hn::Set(d, 0.5), sep = hn::Set(d, separation), step = hn::Set(d, dt);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const V tiny_turn = hn::Set(d, 1e-9), small_turn = hn::Set(d, 0.5);
  const V pi = hn::Set(d, kPi), minus_pi = hn::Set(d, -kPi);
  for (std::size_t i = 0; i < padded; i += hn::Lanes(d)) {
    const V l = hn::LoadU(d, left + i), r = hn::LoadU(d, right + i);
    const V px = hn::LoadU(d, x + i), py = hn::LoadU(d, y + i);
    const V ux = hn::LoadU(d, fx + i), uy = hn::LoadU(d, fy + i);
    const V v = half * (l + r);
    const V omega = (r - l) / sep;
    const V turn = omega * step;
    const auto straight = hn::Or(hn::Eq(l, r), hn::Lt(hn::Abs(turn), tiny_turn));
    // Straight: along the facing.
    const V along = v * step;
    const V straight_x = px + along * ux, straight_y = py + along * uy;
    // An arc: the facing turned, the chord from the two facings (none when v is 0).
    const V z = turn * turn;
    const V s = turn - turn * z * HornerLanes(d, z, pmath::detail::kSinTaylor);
    const V c = one - (half * z - z * z * HornerLanes(d, z, pmath::detail::kCosTaylor));
    const V gx = ux * c - uy * s, gy = ux * s + uy * c;
    const V radius = v / omega;
    const auto moves = hn::Ne(v, zero);
    const V arc_x = hn::IfThenElse(moves, px + radius * (gy - uy), px);
    const V arc_y = hn::IfThenElse(moves, py - radius * (gx - ux), py);
    const V new_heading = hn::LoadU(d, heading + i) + turn;
    hn::StoreU(hn::IfThenElse(straight, straight_x, arc_x), d, out_x + i);
    hn::StoreU(hn::IfThenElse(straight, straight_y, arc_y), d, out_y + i);
    hn::StoreU(new_heading, d, out_heading + i);
    hn::StoreU(hn::IfThenElse(straight, ux, gx), d, out_fx + i);
    hn::StoreU(hn::IfThenElse(straight, uy, gy), d, out_fy + i);
    // wrap_angle's own work, or a turn that pmath's sincos would reduce first.
    const auto wraps = hn::Not(hn::And(hn::Ge(new_heading, minus_pi), hn::Lt(new_heading, pi)));
    const auto reduces = hn::AndNot(straight, hn::Not(hn::Lt(hn::Abs(turn), small_turn)));
    const auto scalar = hn::Or(wraps, reduces);
    const bool none = hn::AllFalse(d, scalar);  // most vectors: a heading wraps now and then
    const V marks = hn::VecFromMask(d, scalar);
    for (std::size_t k = 0; k < hn::Lanes(d); ++k) {
      by_drive[i + k] = !none && hn::ExtractLane(marks, k) != 0.0;
    }
  }
}

}  // namespace forage::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <initializer_list>

#include "common/simd.hpp"

namespace forage {
HWY_EXPORT(DriveArcs);

void DriveLanes::resize(std::size_t robots) {
  if (robots == count_ && padded_ > 0) return;  // the lanes' padding stays zero
  count_ = robots;
  padded_ = (robots + kWidest - 1) / kWidest * kWidest;
  for (std::vector<double>* v : {&x_, &y_, &heading_, &fx_, &fy_, &left_, &right_, &out_x_, &out_y_,
                                 &out_heading_, &out_fx_, &out_fy_}) {
    v->assign(padded_, 0.0);
  }
  by_drive_.assign(padded_, 0);
}

void DriveLanes::drive_all(double wheel_separation_m, double dt_s) {
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(DriveArcs)
  (padded_, wheel_separation_m, dt_s, x_.data(), y_.data(), heading_.data(), fx_.data(), fy_.data(),
   left_.data(), right_.data(), out_x_.data(), out_y_.data(), out_heading_.data(), out_fx_.data(),
   out_fy_.data(), by_drive_.data());
  for (std::size_t i = 0; i < count_; ++i) {
    if (!by_drive_[i]) continue;
    const RobotPose p = drive({{x_[i], y_[i]}, heading_[i], {fx_[i], fy_[i]}},
                              {left_[i], right_[i]}, wheel_separation_m, dt_s);
    out_x_[i] = p.position.x;
    out_y_[i] = p.position.y;
    out_heading_[i] = p.heading_rad;
    out_fx_[i] = p.facing.x;
    out_fy_[i] = p.facing.y;
  }
}

}  // namespace forage
#endif  // HWY_ONCE
