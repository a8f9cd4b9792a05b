#include "arena/trial.hpp"

#include <algorithm>
#include <memory>

#include "common/error.hpp"
#include "common/parallel.hpp"
#include "common/rng.hpp"

namespace forage {

uint64_t trial_seed(uint64_t master_seed, uint64_t k) {
  return derive_seed(master_seed, {kTagTrial, k});
}

TrialResult result_of(const World& w) {
  TrialResult r;
  r.robots = w.robot_count();
  r.seeds_total = w.seed_count();
  r.pickups = w.pickups();
  r.deliveries = w.deliveries();
  r.carried_at_end = w.carried_count();
  r.fitness = w.fitness();
  const double total = r.seeds_total > 0 ? r.seeds_total : 1;
  r.percent_collected = 100.0 * r.deliveries / total;
  r.fitness_percent = 100.0 * r.fitness / 3.0 / total;
  r.ticks = w.tick();
  r.last_delivery_tick = w.last_delivery_tick();
  return r;
}

std::vector<TrialResult> run_batch(const Algorithm& algorithm, const BatchSetup& setup,
                                   std::span<const TrialSpec> trials, TrialObserver* observer) {
  const WorldConfig& config = *setup.config;
  const int robots = setup.robots;
  const int64_t max_ticks = setup.max_ticks > 0 ? setup.max_ticks : config.max_ticks();
  const std::size_t k_trials = trials.size();
  const unsigned sensors = algorithm.sensors();

  std::vector<std::unique_ptr<World>> worlds;
  std::vector<StepContext> steps;  // each world's look-up caches
  std::vector<const World*> views;
  std::vector<TrialContext> contexts;
  worlds.reserve(k_trials);
  steps.reserve(k_trials);
  for (const TrialSpec& t : trials) {
    WorldSetup ws;
    ws.config = &config;
    ws.distribution = t.distribution;
    ws.robots = robots;
    ws.trial_seed = t.seed;
    ws.physics = setup.physics;
    ws.pheromone_decay_per_s = algorithm.pheromone_decay_per_s(config);
    ws.sensing = seed_sensing_for(algorithm, config);
    worlds.push_back(std::make_unique<World>(ws));
    steps.emplace_back(*worlds.back());
    views.push_back(worlds.back().get());
    contexts.push_back({t.seed, robots, worlds.back().get()});
  }
  std::unique_ptr<SwarmController> controller = algorithm.make_controller();
  controller->begin(contexts);
  if (observer) {
    for (std::size_t t = 0; t < k_trials; ++t) {
      observer->on_start(static_cast<int>(t), *worlds[t], *controller);
    }
  }

  std::vector<uint8_t> active(k_trials, 1);
  std::vector<World*> stepped;  // step_batch's view of the worlds
  for (auto& w : worlds) stepped.push_back(w.get());
  // The arcs in lanes for the algorithms that advance trials in lockstep (NeatFA: its turns
  // rarely repeat); drive()'s memo of repeated turns serves the others better.
  const bool arcs_in_lanes = algorithm.lockstep_trials() > 1;
  SensorLanes lanes;  // observe_batch's scratch
  BatchStepScratch stepping;
  std::vector<RobotObservation> observations(k_trials * robots);
  std::vector<RobotCommand> commands(k_trials * robots);
  std::vector<TrialResult> results(k_trials);
  std::size_t running = k_trials;
  auto finish = [&](std::size_t t) {
    active[t] = 0;
    --running;
    results[t] = result_of(*worlds[t]);
    results[t].seed = trials[t].seed;
    if (observer) observer->on_end(static_cast<int>(t), *worlds[t], results[t]);
  };
  for (std::size_t t = 0; t < k_trials; ++t) {
    if (config.end_when_all_delivered && worlds[t]->all_delivered()) finish(t);
  }
  for (int64_t tick = 0; tick < max_ticks && running > 0; ++tick) {
    observe_batch(views, active, sensors, observations, steps, lanes);
    controller->act(views, active, observations, commands);
    step_batch(stepped, active, commands, steps, arcs_in_lanes, stepping);
    for (std::size_t t = 0; t < k_trials; ++t) {
      if (!active[t]) continue;
      if (observer) observer->on_tick(static_cast<int>(t), *worlds[t], *controller);
      if (config.end_when_all_delivered && worlds[t]->all_delivered()) finish(t);
    }
  }
  for (std::size_t t = 0; t < k_trials; ++t) {
    if (active[t]) finish(t);
  }
  return results;
}

}  // namespace forage

namespace forage {

std::vector<TrialResult> run_trials(const Algorithm& algorithm, const BatchSetup& setup,
                                    std::span<const TrialSpec> trials, int threads,
                                    int batch_size) {
  const std::size_t n = trials.size();
  if (n == 0) return {};
  std::size_t per_batch = batch_size > 0 ? static_cast<std::size_t>(batch_size)
                                         : (n + std::max(threads, 1) - 1) / std::max(threads, 1);
  if (batch_size <= 0) per_batch = std::min(per_batch, kDefaultBatchTrials);
  per_batch = std::max<std::size_t>(per_batch, 1);
  const std::size_t batches = (n + per_batch - 1) / per_batch;
  std::vector<TrialResult> results(n);
  parallel_for(batches, threads, [&](std::size_t b) {
    const std::size_t lo = b * per_batch, hi = std::min(n, lo + per_batch);
    auto part = run_batch(algorithm, setup, trials.subspan(lo, hi - lo));
    std::copy(part.begin(), part.end(), results.begin() + lo);
  });
  return results;
}

}  // namespace forage
