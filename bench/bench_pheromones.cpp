// The pheromone field as NeatFA uses it, per robot-tick: a robot refreshes the markers around
// it and lays one where none lies within the clearance (reinforcement on), then senses whether
// a marker lies within reach of its new position. BM_PheromonesOnLoops: six robots drive
// circles of 0.5-1.5 m at 0.16 m/s, so trails are laid over and over as a trained controller's
// are (the committed champion's robots loop); the field is warmed for one marker lifetime
// first, so the counts of live markers are steady. The SPEC's radii, decay and tick rate.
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

void BM_PheromonesOnLoops(benchmark::State& state) {
  PheromoneField field(5.0, 0.0382, 0.001, 16);
  std::vector<Looper> robots;
  for (int i = 0; i < 6; ++i) {
    robots.emplace_back(Vec2{-3.0 + 1.2 * i, 0.5 * std::sin(i)}, 0.5 + 0.2 * i, 0.7 * i);
  }
  std::vector<int64_t> hints(robots.size(), -1);
  int64_t tick = 0;
  auto tick_once = [&] {
    field.expire(tick);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Vec2 p = robots[i].at(tick);
      if (!field.refresh_within(p, kRefreshRadius, tick, kClearance).any_near) field.lay(p, tick);
      benchmark::DoNotOptimize(field.any_within(robots[i].at(tick + 1), kSenseRadius, &hints[i]));
    }
    ++tick;
  };
  while (tick < field.lifetime_ticks()) tick_once();
  for (auto _ : state) tick_once();
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(robots.size()));
  state.counters["live_markers"] = static_cast<double>(field.size());
}
BENCHMARK(BM_PheromonesOnLoops);

}  // namespace
}  // namespace forage
