// The arena's cost per robot-tick against swarm size: robots wander the whole arena with
// random wheel speeds (no controller, no crowd at the nest), every sensor group computed. The
// per-item time should stay flat from 6 to 300 robots: neighbours come from a uniform grid.
#include <benchmark/benchmark.h>

#include "arena/world.hpp"
#include "common/rng.hpp"

namespace forage {
namespace {

void BM_WorldTick(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  WorldConfig config;
  config.start_half_m = 4.5;  // spread over the arena, as a swarm is once it has left the nest
  WorldSetup setup{&config, &config.distribution("semi-clustered"), robots, 1, PhysicsKind::kinematic,
                   config.pheromone_decay_per_s};
  World world(setup);
  std::vector<RobotObservation> obs(robots);
  std::vector<RobotCommand> cmd(robots);
  Rng rng(1);
  for (auto _ : state) {
    world.observe(kSenseAll, obs);
    for (auto& c : cmd) c = {rng.uniform(0.05, 0.16), rng.uniform(0.05, 0.16), LayPheromone::no, {}};
    world.step(cmd);
  }
  state.SetItemsProcessed(state.iterations() * robots);  // robot-ticks
}
BENCHMARK(BM_WorldTick)->Arg(6)->Arg(30)->Arg(100)->Arg(300);

}  // namespace
}  // namespace forage
