#pragma once
// The trial runner: (world config, algorithm, swarm size, trial seeds) -> results. Trials of a
// batch advance in lockstep through one controller (see controller.hpp).
#include <cstdint>
#include <span>
#include <vector>

#include "arena/config.hpp"
#include "arena/controller.hpp"
#include "arena/physics.hpp"

namespace forage {

struct TrialSpec {
  uint64_t seed = 0;  // the environment: layout, start poses, the robots' random streams
  const Distribution* distribution = nullptr;
};

struct BatchSetup {
  const WorldConfig* config = nullptr;
  int robots = 6;
  PhysicsKind physics = PhysicsKind::kinematic;
  int64_t max_ticks = 0;  // 0: the configured duration
};

struct TrialResult {
  uint64_t seed = 0;
  int robots = 0;
  int seeds_total = 0;
  int pickups = 0;
  int deliveries = 0;
  int carried_at_end = 0;
  double fitness = 0.0;            // pickups + 2 x deliveries
  double percent_collected = 0.0;  // deliveries / seeds x 100
  double fitness_percent = 0.0;    // fitness / 3 / seeds x 100 (the paper's NeatFA figures)
  int64_t ticks = 0;               // ticks simulated (fewer than the maximum if all delivered)
  int64_t last_delivery_tick = -1;
};

// Watches a batch as it runs (traces, the viewer); every call is optional.
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  virtual void on_start(int /*trial*/, const World&, const SwarmController&) {}
  virtual void on_tick(int /*trial*/, const World&, const SwarmController&) {}
  virtual void on_end(int /*trial*/, const World&, const TrialResult&) {}
};

std::vector<TrialResult> run_batch(const Algorithm& algorithm, const BatchSetup& setup,
                                   std::span<const TrialSpec> trials,
                                   TrialObserver* observer = nullptr);

// Runs the trials on `threads` threads, in lockstep batches of at most `batch_size` trials
// (0: as few batches as threads, but at most kDefaultBatchTrials each, so that memory does not
// grow with the number of trials: a world costs up to ~70 MB in a 1 km arena, where its grids
// reach their caps). Results come in trial order and do not depend on either.
inline constexpr std::size_t kDefaultBatchTrials = 16;
std::vector<TrialResult> run_trials(const Algorithm& algorithm, const BatchSetup& setup,
                                    std::span<const TrialSpec> trials, int threads,
                                    int batch_size = 0);

TrialResult result_of(const World& world);

// Seed of trial k of a run with master seed `seed`.
uint64_t trial_seed(uint64_t master_seed, uint64_t k);

}  // namespace forage
