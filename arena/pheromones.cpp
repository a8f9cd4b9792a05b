#include "arena/pheromones.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include "common/portable_math.hpp"

namespace forage {

PheromoneField::PheromoneField(double arena_half_m, double decay_per_s, double min_weight,
                               int ticks_per_second)
    // Cells of 0.2 m: a look-up of radius 0.09 m (sensing, refresh) spans at most 2 x 2 of
    // them. Measured against 0.05, 0.1, 0.3 and 0.45 m (NeatFA, 10 robots): 0.2-0.3 m fastest,
    // 10 % ahead of 0.1 m; a look-up's cost is the cells' entries it must load.
    : grid_(arena_half_m, 0.2, 512),
      cells_(grid_.cell_count()),
      live_cells_(grid_.dim()),
      decay_per_tick_(decay_per_s / ticks_per_second) {
  if (decay_per_s > 0) {
    // Expired once exp(-decay * age) <= min_weight, i.e. age >= ln(1 / min_weight) / decay.
    const double ticks = pmath::log(1.0 / min_weight) / decay_per_tick_;
    lifetime_ticks_ = ticks >= 9e18 ? INT64_MAX : static_cast<int64_t>(std::ceil(ticks));
  }
}

void PheromoneField::lay(Vec2 position, int64_t tick) {
  const int cx = grid_.coord(position.x), cy = grid_.coord(position.y);
  const int cell = cy * grid_.dim() + cx;
  cells_[cell].push_back({position, tick, laid_total()});
  markers_.push_back({position, tick, tick, cell});
  live_cells_.set(cx, cy);
}

PheromoneField::CellEntry& PheromoneField::entry_of(const Marker& m, int64_t serial) {
  for (CellEntry& e : cells_[m.cell]) {
    if (e.serial == serial) return e;
  }
  throw std::logic_error("PheromoneField: a queued marker is missing from its cell");
}

void PheromoneField::expire(int64_t tick) {
  // The front's queued life ends first (markers are queued in tick order): once it has not
  // ended, none has.
  now_ = tick;
  requeue_.clear();
  while (first_live_ < markers_.size() &&
         tick - markers_[first_live_].queued_tick >= lifetime_ticks_) {
    const Marker& m = markers_[first_live_];
    CellEntry& e = entry_of(m, base_serial_ + static_cast<int64_t>(first_live_));
    if (tick - m.birth_tick < lifetime_ticks_) {
      // Refreshed since: queued again below, under the serial it gets there.
      e.serial = laid_total() + static_cast<int64_t>(requeue_.size());
      requeue_.push_back(m);
    } else {
      std::vector<CellEntry>& run = cells_[m.cell];
      e = run.back();
      run.pop_back();
      if (run.empty()) live_cells_.clear(m.cell % grid_.dim(), m.cell / grid_.dim());
    }
    ++first_live_;
  }
  for (const Marker& m : requeue_) {
    markers_.push_back({m.position, m.birth_tick, tick, m.cell});
  }
  if (first_live_ >= 1024 && 2 * first_live_ >= markers_.size()) {
    markers_.erase(markers_.begin(), markers_.begin() + static_cast<std::ptrdiff_t>(first_live_));
    base_serial_ += static_cast<int64_t>(first_live_);
    first_live_ = 0;
  }
}

PheromoneField::Refresh PheromoneField::refresh_within(Vec2 p, double radius, int64_t tick,
                                                       double near) {
  if (near > radius) throw std::logic_error("PheromoneField::refresh_within: near beyond radius");
  Refresh result;
  if (size() == 0) return result;
  const double r2 = radius * radius, near2 = near * near;
  live_cells_.for_each_set(grid_.cells_near(p, radius), [&](int cell) {
    for (CellEntry& e : cells_[cell]) {
      if (!alive(e)) continue;
      const double d2 = distance2(e.position, p);
      if (d2 > r2) continue;
      result.any_near = result.any_near || d2 <= near2;
      if (e.birth_tick != tick) {
        ++result.renewed;
        e.birth_tick = tick;
        at_serial(e.serial).birth_tick = tick;
      }
    }
  });
  return result;
}

double PheromoneField::weight(std::size_t k, int64_t tick) const {
  return pmath::exp(-decay_per_tick_ * static_cast<double>(tick - birth_tick(k)));
}

bool PheromoneField::any_within(Vec2 p, double radius, int64_t* hint) const {
  if (size() == 0) return false;
  const double r2 = radius * radius;
  const int64_t oldest_live = base_serial_ + static_cast<int64_t>(first_live_);
  if (hint && *hint >= oldest_live && *hint < laid_total()) {
    const Marker& m = at_serial(*hint);
    if (distance2(m.position, p) <= r2 && alive(m)) return true;
  }
  return live_cells_.find_set(grid_.cells_near(p, radius), [&](int cell) {
    for (const CellEntry& e : cells_[cell]) {
      if (distance2(e.position, p) <= r2 && alive(e)) {
        if (hint) *hint = e.serial;
        return true;
      }
    }
    return false;
  });
}

}  // namespace forage
