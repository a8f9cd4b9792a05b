#include "arena/pheromones.hpp"

#include <cmath>
#include <limits>

namespace forage {

PheromoneField::PheromoneField(double arena_half_m, double decay_per_s, double min_weight,
                               int ticks_per_second)
    : grid_(arena_half_m, 0.1, 512),
      newest_in_cell_(grid_.cell_count(), -1),
      live_cells_(grid_.dim()),
      decay_per_tick_(decay_per_s / ticks_per_second) {
  if (decay_per_s > 0) {
    // Expired once exp(-decay * age) <= min_weight, i.e. age >= ln(1 / min_weight) / decay.
    const double ticks = std::log(1.0 / min_weight) / decay_per_tick_;
    lifetime_ticks_ = ticks >= 9e18 ? INT64_MAX : static_cast<int64_t>(std::ceil(ticks));
  }
}

void PheromoneField::lay(Vec2 position, int64_t tick) {
  enqueue(position, tick, tick);
}

void PheromoneField::enqueue(Vec2 position, int64_t birth_tick, int64_t queued_tick) {
  const int cx = grid_.coord(position.x), cy = grid_.coord(position.y);
  const int cell = cy * grid_.dim() + cx;
  const int64_t serial = laid_total();
  markers_.push_back({position, birth_tick, queued_tick, newest_in_cell_[cell], cell});
  newest_in_cell_[cell] = serial;
  live_cells_.set(cx, cy);
}

void PheromoneField::expire(int64_t tick) {
  // The front's queued life ends first (markers are queued in tick order): once it has not
  // ended, none has.
  now_ = tick;
  requeue_.clear();
  while (first_live_ < markers_.size() &&
         tick - markers_[first_live_].queued_tick >= lifetime_ticks_) {
    const Marker& m = markers_[first_live_];
    if (tick - m.birth_tick < lifetime_ticks_) requeue_.push_back(m);  // refreshed since
    if (newest_in_cell_[m.cell] == base_serial_ + static_cast<int64_t>(first_live_)) {
      live_cells_.clear(m.cell % grid_.dim(), m.cell / grid_.dim());  // its newest marker is gone
    }
    ++first_live_;
  }
  for (const Marker& m : requeue_) enqueue(m.position, m.birth_tick, tick);
  if (first_live_ >= 1024 && 2 * first_live_ >= markers_.size()) {
    markers_.erase(markers_.begin(), markers_.begin() + static_cast<std::ptrdiff_t>(first_live_));
    base_serial_ += static_cast<int64_t>(first_live_);
    first_live_ = 0;
  }
}

int PheromoneField::refresh_within(Vec2 p, double radius, int64_t tick) {
  if (size() == 0) return 0;
  const double r2 = radius * radius;
  const int64_t oldest_live = base_serial_ + static_cast<int64_t>(first_live_);
  int refreshed = 0;
  live_cells_.find_set(grid_.cells_near(p, radius), [&](int cell) {
    for (int64_t s = newest_in_cell_[cell]; s >= oldest_live;) {
      Marker& m = at_serial(s);
      if (alive(m) && distance2(m.position, p) <= r2) {
        refreshed += m.birth_tick != tick;
        m.birth_tick = tick;
      }
      s = m.older_in_cell;
    }
    return false;  // visit every cell
  });
  return refreshed;
}

double PheromoneField::weight(std::size_t k, int64_t tick) const {
  return std::exp(-decay_per_tick_ * static_cast<double>(tick - birth_tick(k)));
}

bool PheromoneField::any_within(Vec2 p, double radius, int64_t* hint) const {
  if (size() == 0) return false;
  const double r2 = radius * radius;
  const int64_t oldest_live = base_serial_ + static_cast<int64_t>(first_live_);
  auto near = [&](int64_t s) {
    const Marker& m = at_serial(s);
    return distance2(m.position, p) <= r2 && alive(m);
  };
  if (hint && *hint >= oldest_live && near(*hint)) return true;
  return live_cells_.find_set(grid_.cells_near(p, radius), [&](int cell) {
    for (int64_t s = newest_in_cell_[cell]; s >= oldest_live;) {
      if (near(s)) {
        if (hint) *hint = s;
        return true;
      }
      s = at_serial(s).older_in_cell;
    }
    return false;
  });
}

}  // namespace forage
