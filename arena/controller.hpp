#pragma once
// The extension point. An Algorithm is an algorithm configured with its parameters (a CPFA
// parameter set, a NeatFA genome): immutable, shared by every thread and trial. For each batch
// of trials it makes a SwarmController, the mutable per-trial brain state of every robot.
//
// A batch is K trials of the same swarm size advancing in lockstep: each tick the controller
// sees every robot of every trial at once (trial-major: robot r of trial t is index
// t * robots + r), so a neural controller can step one network over robots x trials lanes.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "arena/observation.hpp"
#include "arena/world.hpp"

namespace forage {

struct TrialContext {
  uint64_t trial_seed = 0;  // controllers derive their robots' random streams from it
  int robots = 0;
  const World* world = nullptr;
};

class SwarmController {
 public:
  virtual ~SwarmController() = default;
  // Called once, before the first tick, with the batch's trials.
  virtual void begin(std::span<const TrialContext> trials) = 0;
  // One tick for the whole batch. `active[t]` is false for trials that already ended (their
  // commands are ignored); `worlds[t]` can be queried by localised controllers.
  virtual void act(std::span<const World* const> worlds, std::span<const uint8_t> active,
                   std::span<const RobotObservation> observations,
                   std::span<RobotCommand> commands) = 0;
  // A short label of a robot's current behaviour, for traces and the viewer ("" if none).
  virtual std::string_view robot_state(int /*trial*/, int /*robot*/) const { return {}; }
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual std::string name() const = 0;
  // The sensor groups its robots use (SensorGroup flags): the arena computes only these.
  virtual unsigned sensors() const = 0;
  virtual std::unique_ptr<SwarmController> make_controller() const = 0;
  // The decay rate of this algorithm's pheromones (CPFA evolves its own).
  virtual double pheromone_decay_per_s(const WorldConfig& config) const {
    return config.pheromone_decay_per_s;
  }
  // The pickup sensing of the algorithm's original implementation (SPEC 1, rules =
  // "originals"); by default the world's.
  virtual SeedSensing original_seed_sensing(const WorldConfig& config) const {
    return {config.pickup_radius_m, 1};
  }
  // How many trials its training advances in lockstep (one batch of run_batch): `forage bench`
  // measures at this batch by default, so that it shows the speed training gets. Above 1, its
  // batches' arcs also run in lanes (step_batch, world.hpp), which pays where turns rarely
  // repeat; one at a time, drive() remembers repeated turns. Either way, the same bits.
  virtual int lockstep_trials() const { return 1; }
};

// The seed sensing a world running `algorithm` gets under the configured rule set.
inline SeedSensing seed_sensing_for(const Algorithm& algorithm, const WorldConfig& config) {
  return config.rules == PickupRules::originals ? algorithm.original_seed_sensing(config)
                                                : SeedSensing{config.pickup_radius_m, 1};
}

}  // namespace forage
