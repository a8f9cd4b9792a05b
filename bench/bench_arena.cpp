// The arena's cost per robot-tick against swarm size, every sensor group computed, no
// controller. BM_WorldTick: robots wander the 10 x 10 m arena with random forward wheel speeds
// (no crowd at the nest, but the density grows with the swarm and robots gather at the walls).
// BM_WorldTickFixedDensity: the arena grows with the swarm (30 robots per 100 m^2) and wheel
// speeds are random in both directions, so robots stay spread: the per-item time then stays
// flat, since neighbours come from all-pairs bit masks or a uniform grid and work per robot
// depends only on how many robots are near it.
#include <benchmark/benchmark.h>

#include <cmath>

#include "arena/world.hpp"
#include "common/rng.hpp"

namespace forage {
namespace {

void run_ticks(benchmark::State& state, const WorldConfig& config, double min_wheel_mps) {
  const int robots = static_cast<int>(state.range(0));
  WorldSetup setup{&config,
                   &config.distribution("semi-clustered"),
                   robots,
                   1,
                   PhysicsKind::kinematic,
                   config.pheromone_decay_per_s,
                   {config.pickup_radius_m, 1}};
  World world(setup);
  StepContext context(world);
  std::vector<RobotObservation> obs(robots);
  std::vector<RobotCommand> cmd(robots);
  Rng rng(1);
  for (auto _ : state) {
    world.observe(kSenseAll, obs, context);
    for (auto& c : cmd) {
      c = {
          rng.uniform(min_wheel_mps, 0.16), rng.uniform(min_wheel_mps, 0.16), LayPheromone::no, {}};
    }
    world.step(cmd, context);
  }
  state.SetItemsProcessed(state.iterations() * robots);  // robot-ticks
}

void BM_WorldTick(benchmark::State& state) {
  WorldConfig config;
  config.start_half_m = 4.5;  // spread over the arena, as a swarm is once it has left the nest
  run_ticks(state, config, 0.05);
}
BENCHMARK(BM_WorldTick)->Arg(6)->Arg(30)->Arg(100)->Arg(300);

void BM_WorldTickFixedDensity(benchmark::State& state) {
  WorldConfig config;
  config.arena_half_m = 5.0 * std::sqrt(static_cast<double>(state.range(0)) / 30.0);
  config.start_half_m = config.arena_half_m - 0.5;
  config.seed_bound_m = config.arena_half_m - 0.5;
  run_ticks(state, config, -0.16);
}
BENCHMARK(BM_WorldTickFixedDensity)->Arg(6)->Arg(30)->Arg(100)->Arg(300);

}  // namespace
}  // namespace forage
