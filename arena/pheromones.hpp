#pragma once
// The pheromone field (SPEC 1): point markers whose weight decays as exp(-lambda * age) and
// which vanish once the weight falls to the minimum. All markers of a field share one decay
// rate, so they expire in the order they were laid: the field is a queue (serials, traces,
// expiry). Look-ups read a second copy of each live marker kept with its grid cell's others
// (position, birth, serial): a query touches a few short contiguous runs instead of chasing a
// linked list through the queue, whose markers are scattered over megabytes (the look-ups were
// half of a NeatFA step, waiting on memory). Reinforcement keeps the queue order cheaply: a
// refresh only resets the marker's birth tick; when the marker reaches the front of the queue
// at the end of the life it was queued with, it is queued again (under a new serial, queued at
// that tick) with the birth of its last refresh instead of expiring. A marker refreshed every
// tick so costs one requeue per lifetime. A requeued marker can die (by its birth) before it
// reaches the front again: look-ups and refreshes skip markers past their life by age.
#include <cstdint>
#include <vector>

#include "arena/geometry.hpp"
#include "arena/spatial_grid.hpp"

namespace forage {

class PheromoneField {
 public:
  PheromoneField() = default;
  PheromoneField(double arena_half_m, double decay_per_s, double min_weight, int ticks_per_second);

  void lay(Vec2 position, int64_t tick);
  // Resets every live marker within `radius` of p to weight 1 at `tick`. Returns how many it
  // renewed and whether a live marker lies within `near` (at most `radius`) of p: the laying
  // rule's question, answered by the same pass (any_within(p, near) would give the same).
  struct Refresh {
    int renewed = 0;
    bool any_near = false;
  };
  Refresh refresh_within(Vec2 p, double radius, int64_t tick, double near = 0.0);
  // Drops the markers whose weight at `tick` is at most the minimum weight (and requeues the
  // refreshed ones whose queued life ended).
  void expire(int64_t tick);
  // Whether a live marker lies within `radius` of p. `hint`, if given, holds the serial of a
  // marker a similar query found before (or -1), tried first: a robot near a marker one tick is
  // usually still near it the next. It is set to the marker found, if any. The answer is the
  // same with or without it.
  bool any_within(Vec2 p, double radius, int64_t* hint = nullptr) const;

  // The markers in the queue: index k in [0, size()). All are alive (alive(k)) unless a requeued
  // one died before reaching the front again (only reinforced markers are ever requeued).
  std::size_t size() const { return markers_.size() - first_live_; }
  bool alive(std::size_t k) const { return alive(markers_[first_live_ + k]); }
  Vec2 position(std::size_t k) const { return markers_[first_live_ + k].position; }
  // The tick of its laying or last refresh (its weight is 1 then).
  int64_t birth_tick(std::size_t k) const { return markers_[first_live_ + k].birth_tick; }
  double weight(std::size_t k, int64_t tick) const;
  // Serial number of marker k: unique for the trial, in laying order (for traces).
  int64_t serial(std::size_t k) const {
    return base_serial_ + static_cast<int64_t>(first_live_ + k);
  }
  int64_t laid_total() const { return base_serial_ + static_cast<int64_t>(markers_.size()); }
  int64_t lifetime_ticks() const { return lifetime_ticks_; }

 private:
  struct Marker {
    Vec2 position;
    int64_t birth_tick;
    int64_t queued_tick;  // its birth when it was queued: queue order is by this
    int cell;
  };
  // A live marker's copy in its cell's run, for look-ups.
  struct CellEntry {
    Vec2 position;
    int64_t birth_tick;
    int64_t serial;
  };
  bool alive(const Marker& m) const { return now_ - m.birth_tick < lifetime_ticks_; }
  bool alive(const CellEntry& e) const { return now_ - e.birth_tick < lifetime_ticks_; }
  Marker& at_serial(int64_t s) { return markers_[static_cast<std::size_t>(s - base_serial_)]; }
  const Marker& at_serial(int64_t s) const {
    return markers_[static_cast<std::size_t>(s - base_serial_)];
  }
  CellEntry& entry_of(const Marker& m, int64_t serial);
  GridGeometry grid_;
  std::vector<std::vector<CellEntry>> cells_;  // the live markers of each cell, in no order
  CellBits live_cells_;  // cells holding a live marker: look-ups skip the others
  // A queue in a vector (a deque's indexing is slow on the look-up path): expired markers
  // before first_live_ are dropped in bulk once they are half the vector.
  std::vector<Marker> markers_;
  std::size_t first_live_ = 0;
  int64_t base_serial_ = 0;      // serial of markers_[0]
  std::vector<Marker> requeue_;  // expire()'s scratch
  int64_t now_ = 0;              // the tick of the last expire()
  double decay_per_tick_ = 0.0;
  int64_t lifetime_ticks_ = INT64_MAX;
};

}  // namespace forage
