// The pheromone field as NeatFA uses it, per robot-tick: a robot refreshes the markers around
// it and lays one where none lies within the clearance (reinforcement on), then senses whether
// a marker lies within reach of its new position. BM_PheromonesOnLoops: in each trial six
// robots drive circles of 0.5-1.5 m at 0.16 m/s, so trails are laid over and over as a trained
// controller's are (the committed champion's robots loop); the fields are warmed for one marker
// lifetime first, so the counts of live markers are steady. The SPEC's radii, decay and tick
// rate.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "arena/pheromones.hpp"

namespace forage {
namespace {

constexpr double kSenseRadius = 0.09, kRefreshRadius = 0.09, kClearance = 0.05;

// A robot's positions over one lap of its circle (precomputed: the benchmark times the field).
struct Looper {
  std::vector<Vec2> lap;
  Looper(Vec2 centre, double radius, double phase) {
    const double step = 0.16 / 16.0 / radius;  // radians a tick
    for (double a = 0; a < 2 * M_PI; a += step) {
      lap.push_back(
          {centre.x + radius * std::cos(phase + a), centre.y + radius * std::sin(phase + a)});
    }
  }
  Vec2 at(int64_t tick) const { return lap[static_cast<std::size_t>(tick) % lap.size()]; }
};

// One trial's field and robots.
struct LoopTrial {
  PheromoneField field{5.0, 0.0382, 0.001, 16};
  std::vector<Looper> robots;
  std::vector<int64_t> hints;
  explicit LoopTrial(int trial) {
    for (int i = 0; i < 6; ++i) {
      robots.emplace_back(Vec2{-3.0 + 1.2 * i, 0.5 * std::sin(i + trial)}, 0.5 + 0.2 * i,
                          0.7 * i + trial);
    }
    hints.assign(robots.size(), -1);
  }
  void tick(int64_t t) {
    field.expire(t);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Vec2 p = robots[i].at(t);
      if (!field.refresh_within(p, kRefreshRadius, t, kClearance).any_near) field.lay(p, t);
      benchmark::DoNotOptimize(field.any_within(robots[i].at(t + 1), kSenseRadius, &hints[i]));
    }
  }
};

// Ten trials in lockstep, as NeatFA's training batches run them: each tick visits ten fields,
// so a field's markers are not all in the first-level cache when its turn comes, as in a
// whole trial (a single field's fit, and times look-ups faster than the arena sees them).
void BM_PheromonesOnLoops(benchmark::State& state) {
  std::vector<LoopTrial> batch;
  for (int trial = 0; trial < 10; ++trial) batch.emplace_back(trial);
  int64_t tick = 0;
  const int64_t warm = batch[0].field.lifetime_ticks();
  for (; tick < warm; ++tick) {
    for (LoopTrial& t : batch) t.tick(tick);
  }
  for (auto _ : state) {
    for (LoopTrial& t : batch) t.tick(tick);
    ++tick;
  }
  state.SetItemsProcessed(state.iterations() * 10 * 6);  // robot-ticks
  state.counters["live_markers"] = static_cast<double>(batch[0].field.size());
}
BENCHMARK(BM_PheromonesOnLoops);

}  // namespace
}  // namespace forage
