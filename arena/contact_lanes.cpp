// Highway compiles this file once per SIMD level (foreach_target.h re-includes it); HWY_ONCE
// marks the part compiled once: the dispatch.
#include "common/hwy_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "arena/contact_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "arena/contact_lanes.hpp"

HWY_BEFORE_NAMESPACE();
namespace forage::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// KinematicEngine::cut_contacts lane by lane (see it for the rule): a lane's checks in its slots'
// order, each a gather of the two robots, the cut as selects, and a scatter back. Lanes are
// distinct worlds, so a vector's lanes never share a robot; an unused slot points at the dummy
// robot and writes back what it read. The scalar passes skip a pair whose robots have not moved
// since its last check, which would find no cut again; the lanes check it (the same answer
// without the bookkeeping, which cost more in lanes than it saved), and go on to the next pass
// while any lane cut, since a lane whose pass cut nothing finds nothing to cut in the next.
void HoldContactLanes(std::size_t lanes, std::size_t slots, double contact, double limit,
                      double wall, int passes, double* x, double* y, const int64_t* robot_i,
                      const int64_t* robot_j, const double* start_xi, const double* start_yi,
                      const double* start_xj, const double* start_yj, const double* used,
                      double* cuts) {
  using D = hn::ScalableTag<double>;
  using V = hn::Vec<D>;
  const D d;
  const hn::RebindToSigned<D> di;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const V touch = hn::Set(d, contact), cut_below = hn::Set(d, limit);
  const V tiny = hn::Set(d, 1e-12), lo = hn::Set(d, -wall), hi = hn::Set(d, wall);
  auto clamp = [&](V v) {  // std::clamp's own comparisons
    return hn::IfThenElse(hn::Lt(v, lo), lo, hn::IfThenElse(hn::Lt(hi, v), hi, v));
  };
  auto positive_or_zero = [&](V v) { return hn::IfThenElse(hn::Lt(zero, v), v, zero); };
  for (int pass = 0; pass < passes; ++pass) {
    bool cut_any = false;
    for (std::size_t s = 0; s < slots; ++s) {
      // The vectors of a slot are independent chains, side by side for the out-of-order core.
      for (std::size_t lane = 0; lane < lanes; lane += hn::Lanes(d)) {
        const std::size_t at = s * lanes + lane;
        const auto check = hn::Gt(hn::LoadU(d, used + at), zero);
        if (hn::AllFalse(d, check)) continue;
        const auto i = hn::LoadU(di, robot_i + at), j = hn::LoadU(di, robot_j + at);
        const V xi = hn::GatherIndex(d, x, i), yi = hn::GatherIndex(d, y, i);
        const V xj = hn::GatherIndex(d, x, j), yj = hn::GatherIndex(d, y, j);
        const V sxi = hn::LoadU(d, start_xi + at), syi = hn::LoadU(d, start_yi + at);
        const V sxj = hn::LoadU(d, start_xj + at), syj = hn::LoadU(d, start_yj + at);
        const V dx = xj - xi, dy = yj - yi;
        const V dist = hn::Sqrt(dx * dx + dy * dy);
        const auto overlaps = hn::AndNot(hn::Ge(dist, cut_below), check);
        // The line of centres; for coincident centres the line the two started on.
        const V inv = one / dist;
        V nx = inv * dx, ny = inv * dy;
        const auto coincident = hn::AndNot(hn::Gt(dist, tiny), overlaps);
        if (!hn::AllFalse(d, coincident)) {
          const V ex = sxj - sxi, ey = syj - syi;
          const V e = hn::Sqrt(ex * ex + ey * ey);
          const auto apart = hn::Gt(e, tiny);
          const V inv_e = one / e;
          nx = hn::IfThenElse(coincident, hn::IfThenElse(apart, inv_e * ex, one), nx);
          ny = hn::IfThenElse(coincident, hn::IfThenElse(apart, inv_e * ey, zero), ny);
        }
        const V toward_i = positive_or_zero((xi - sxi) * nx + (yi - syi) * ny);
        const V toward_j = positive_or_zero(hn::Neg((xj - sxj) * nx + (yj - syj) * ny));
        const V toward = toward_i + toward_j;
        const auto cut = hn::And(overlaps, hn::Gt(toward, zero));
        if (hn::AllFalse(d, cut)) continue;
        const V depth = touch - dist;
        const V cut_i = depth * (toward_i / toward), cut_j = depth - cut_i;
        hn::ScatterIndex(hn::IfThenElse(cut, clamp(xi - cut_i * nx), xi), d, x, i);
        hn::ScatterIndex(hn::IfThenElse(cut, clamp(yi - cut_i * ny), yi), d, y, i);
        hn::ScatterIndex(hn::IfThenElse(cut, clamp(xj + cut_j * nx), xj), d, x, j);
        hn::ScatterIndex(hn::IfThenElse(cut, clamp(yj + cut_j * ny), yj), d, y, j);
        const V before = hn::LoadU(d, cuts + lane);
        hn::StoreU(hn::IfThenElse(cut, before + one, before), d, cuts + lane);
        cut_any = true;
      }
    }
    if (!cut_any) break;
  }
}

std::size_t DoublesAVector() {
  return hn::Lanes(hn::ScalableTag<double>());
}

}  // namespace forage::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <initializer_list>

#include "common/simd.hpp"

namespace forage {
HWY_EXPORT(HoldContactLanes);
HWY_EXPORT(DoublesAVector);

std::size_t ContactLanes::width() {
  apply_simd_environment();
  return HWY_DYNAMIC_DISPATCH(DoublesAVector)();
}

void ContactLanes::reset(std::size_t worlds, std::size_t robots) {
  lanes_ = (worlds + kWidest - 1) / kWidest * kWidest;
  slots_ = 0;
  dummy_ = robots;
  for (std::vector<double>* v : {&x_, &y_}) v->assign(robots + 1, 0.0);
  i_.clear();
  j_.clear();
  for (std::vector<double>* v : {&start_xi_, &start_yi_, &start_xj_, &start_yj_, &used_}) {
    v->clear();
  }
  cuts_.assign(lanes_, 0.0);
}

void ContactLanes::set_contacts(std::size_t world, std::span<const std::pair<int, int>> contacts,
                                std::span<const Vec2> starts, std::size_t first) {
  if (contacts.size() > slots_) {  // new slots, unused in every lane until set
    slots_ = contacts.size();
    const std::size_t n = slots_ * lanes_;
    i_.resize(n, static_cast<int64_t>(dummy_));
    j_.resize(n, static_cast<int64_t>(dummy_));
    for (std::vector<double>* v : {&start_xi_, &start_yi_, &start_xj_, &start_yj_, &used_}) {
      v->resize(n, 0.0);
    }
  }
  for (std::size_t s = 0; s < contacts.size(); ++s) {
    const std::size_t at = s * lanes_ + world;
    const auto [i, j] = contacts[s];
    i_[at] = static_cast<int64_t>(first) + i;
    j_[at] = static_cast<int64_t>(first) + j;
    start_xi_[at] = starts[i].x;
    start_yi_[at] = starts[i].y;
    start_xj_[at] = starts[j].x;
    start_yj_[at] = starts[j].y;
    used_[at] = 1.0;
  }
}

void ContactLanes::hold(const ContactRules& rules) {
  apply_simd_environment();
  HWY_DYNAMIC_DISPATCH(HoldContactLanes)
  (lanes_, slots_, rules.contact_m, rules.contact_m - rules.slop_m, rules.wall_m, rules.passes,
   x_.data(), y_.data(), i_.data(), j_.data(), start_xi_.data(), start_yi_.data(), start_xj_.data(),
   start_yj_.data(), used_.data(), cuts_.data());
}

}  // namespace forage
#endif  // HWY_ONCE
