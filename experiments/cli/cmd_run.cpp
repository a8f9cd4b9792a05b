// forage run: K trials of one algorithm, a table or one JSON object.
#include <chrono>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arena/io/rules_json.hpp"

#include "arena/io/trace.hpp"
#include "common/error.hpp"
#include "common/limits.hpp"
#include "common/stats.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/options.hpp"
#include "experiments/cli/scenario.hpp"

namespace forage::cli {
namespace {

struct RunOptions {
  ScenarioOptions scenario;
  int trials = 1;
  std::optional<int> threads;
  bool json = false;
  std::string trace_file;
  std::optional<int> trace_every;  // needs --trace; default 1
};

// A traced run is one trial (the trace records a single world), run on this thread.
std::vector<TrialResult> run_traced(const RunOptions& o, const Scenario& sc,
                                    std::span<const TrialSpec> specs) {
  TraceInfo info;
  info.algorithm = sc.algorithm->name();
  info.physics = sc.physics_name;
  info.trial_seed = specs[0].seed;
  info.pheromone_decay_per_s = sc.algorithm->pheromone_decay_per_s(sc.world);
  info.sample_every = o.trace_every.value_or(1);
  TraceWriter writer(o.trace_file, info);
  return run_batch(*sc.algorithm, sc.setup, specs, &writer);
}

void run(const RunOptions& o) {
  if (o.trials < 1 || o.trials > kMaxTrials) {
    fail("--trials: must be between 1 and {}, got {}", kMaxTrials, o.trials);
  }
  const int threads = thread_count(o.threads);
  if (o.trace_file.empty() && o.trace_every) fail("--trace-every: needs --trace FILE");
  if (!o.trace_file.empty() && o.trials != 1) {
    fail("--trace: records one trial; use --trials 1 (got {})", o.trials);
  }
  if (o.trace_every && (*o.trace_every < 1 || *o.trace_every > 1'000'000)) {
    fail("--trace-every: must be between 1 and 1000000 ticks, got {}", *o.trace_every);
  }
  auto sc = resolve_scenario(o.scenario);
  std::vector<TrialSpec> specs;
  for (int k = 0; k < o.trials; ++k) specs.push_back({trial_seed(sc->seed, k), sc->distribution});
  const auto start = std::chrono::steady_clock::now();
  const auto results = o.trace_file.empty() ? run_trials(*sc->algorithm, sc->setup, specs, threads)
                                            : run_traced(o, *sc, specs);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<double> collected, percent, fitness, fitness_percent;
  int64_t ticks = 0;
  for (const auto& r : results) {
    collected.push_back(r.deliveries);
    percent.push_back(r.percent_collected);
    fitness.push_back(r.fitness);
    fitness_percent.push_back(r.fitness_percent);
    ticks += r.ticks;
  }
  const Summary pc = summarize(percent), col = summarize(collected), fit = summarize(fitness),
                fp = summarize(fitness_percent);
  if (o.json) {
    nlohmann::ordered_json j;
    j["algorithm"] = o.scenario.algorithm;
    j["distribution"] = sc->distribution->name;
    j["robots"] = sc->setup.robots;
    j["seed"] = sc->seed;
    j["trials"] = o.trials;
    j["physics"] = sc->physics_name;
    j["duration_s"] = sc->world.duration_s;
    j["world_rules"] = world_rules_json(sc->world);
    j["seeds_total"] = sc->distribution->seed_count();
    j["seeds_collected_mean"] = col.mean;
    j["percent_collected_mean"] = pc.mean;
    j["percent_collected_std"] = pc.stddev;
    j["fitness_mean"] = fit.mean;
    j["fitness_percent_mean"] = fp.mean;
    j["ticks"] = ticks;
    j["wall_seconds"] = wall;
    auto& rows = j["per_trial"] = nlohmann::ordered_json::array();
    for (const auto& r : results) {
      rows.push_back({{"seed", r.seed},
                      {"pickups", r.pickups},
                      {"deliveries", r.deliveries},
                      {"fitness", r.fitness},
                      {"percent_collected", r.percent_collected},
                      {"ticks", r.ticks},
                      {"last_delivery_tick", r.last_delivery_tick}});
    }
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("%s on %s, %d robots, %s physics, master seed %llu\n", o.scenario.algorithm.c_str(),
              sc->distribution->name.c_str(), sc->setup.robots, sc->physics_name.c_str(),
              static_cast<unsigned long long>(sc->seed));
  std::printf("%6s  %20s  %8s  %10s  %8s  %9s  %8s\n", "trial", "seed", "pickups", "delivered",
              "percent", "fitness", "ticks");
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    std::printf("%6zu  %20llu  %8d  %10d  %7.2f%%  %9.0f  %8lld\n", k,
                static_cast<unsigned long long>(r.seed), r.pickups, r.deliveries,
                r.percent_collected, r.fitness, static_cast<long long>(r.ticks));
  }
  std::printf(
      "percent collected %.2f +/- %.2f (mean +/- sd over %d trials), fitness %.1f, "
      "fitness percent %.2f, %.2f s\n",
      pc.mean, pc.stddev, o.trials, fit.mean, fp.mean, wall);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* c = app.add_subcommand("run", "Run trials of one algorithm and print the results");
  opts->scenario.add_to(*c);
  c->add_option("--trials,-k", opts->trials, "Number of trials")->capture_default_str();
  add_threads_option(*c, opts->threads);
  c->add_flag("--json", opts->json, "Print one JSON object instead of a table");
  c->add_option("--trace", opts->trace_file,
                "Record the trial to FILE (JSON lines, gzip if it ends in .gz; needs --trials 1)")
      ->check(non_empty());
  c->add_option("--trace-every", opts->trace_every,
                "Trace: robot poses every K ticks (default: 1)");
  c->callback([opts] { run(*opts); });
}

}  // namespace forage::cli
