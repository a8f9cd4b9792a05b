#include "algorithms/neatfa/neatfa_trainer.hpp"

#include <fmt/format.h>

#include "algorithms/neatfa/neatfa_evolution.hpp"
#include "arena/observation.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/limits.hpp"
#include "common/toml_reader.hpp"

namespace forage {
namespace fs = std::filesystem;

namespace {

constexpr BudgetKey kBudget[] = {
    {"population", 100, 2, kMaxPopulation, true, "NEAT population"},
    {"generations", 300, 1, kMaxGenerations, true, "NEAT generations"},
    {"trials", 10, 1, 10000, true, "trials per genome (per distribution with fixed environments)"},
    {"champion_candidates", 0, 0, 1000, true,
     "the best k genomes of each generation scored on held-out environments, the champion the "
     "best of those scores (0: the best training fitness)"},
    {"held_out_trials", 10, 1, 10000, true, "held-out environments per distribution"},
};

TrainOutcome outcome(RunOutcome o) {
  return o == RunOutcome::finished ? TrainOutcome::finished : TrainOutcome::interrupted;
}

class NeatfaTrainer final : public Trainer {
 public:
  std::string summary() const override { return "Evolve a NeatFA network with NEAT"; }
  std::span<const BudgetKey> budget_keys() const override { return kBudget; }
  bool trains_on_several_distributions() const override { return true; }
  std::string artifact() const override { return "champion.json"; }
  std::string artifact_setting() const override { return "genome"; }
  std::string settings_table() const override { return "neat"; }

  // Any [neat] setting of forage evolve (docs/neat.md) but the ones the experiment decides.
  void check_trainer_settings(const toml::table& settings,
                              const std::string& where) const override {
    for (const char* fixed : {"population_size", "inputs", "outputs"}) {
      if (settings.contains(fixed)) {
        fail(
            "{}: neat.{}: set by the experiment (the scale's neatfa_population; NeatFA's {} "
            "inputs and 3 outputs)",
            where, fixed, static_cast<int>(kNeatInputCount));
      }
    }
    TomlReader r = TomlReader::from_table(settings, where + ": neat");
    neat::Config c;
    c.inputs = static_cast<int>(kNeatInputCount);
    c.outputs = 3;
    neat::read_config(r, c);
  }

  TrainOutcome train(const TrainingPlan& plan, const fs::path& dir, EvaluationBackend& backend,
                     bool resume) const override {
    toml::array distributions;
    for (const auto& d : plan.distributions) distributions.push_back(d);
    toml::table evolution{{"seed", static_cast<int64_t>(plan.seed >> 1)},
                          {"generations", plan.budget_int("generations")},
                          {"robots", plan.robots},
                          {"distributions", distributions},
                          {"trials", plan.budget_int("trials")},
                          {"environments", plan.environments},
                          {"final_trials", 0}};
    // Only when on, so that a run without it keeps the configuration text its checkpoint holds.
    if (plan.budget_int("champion_candidates") > 0) {
      evolution.insert("champion_candidates", plan.budget_int("champion_candidates"));
      evolution.insert("held_out_trials", plan.budget_int("held_out_trials"));
    }
    toml::table neat{{"population_size", plan.budget_int("population")}};
    for (const auto& [key, value] : plan.trainer_settings) neat.insert(key, value);
    const toml::table config{{"evolution", evolution}, {"neat", neat}, {"world", plan.world}};
    const auto c = read_neatfa_evolution_config(toml_text(config), (dir / "config.toml").string());
    return outcome(run_neatfa_evolution(c, dir, backend, resume));
  }

  TrainOutcome evolve(const EvolveRequest& r, EvaluationBackend& backend) const override {
    auto config = read_neatfa_evolution_config(read_file(r.config_file), r.config_file);
    if (r.seed) {
      // The seed is part of what a checkpoint must match: it heads the text.
      config = read_neatfa_evolution_config(fmt::format("# --seed {}\n{}", *r.seed, config.text),
                                            r.config_file);
      config.seed = *r.seed;
    }
    return outcome(run_neatfa_evolution(config, r.out, backend, r.resume));
  }
};

}  // namespace

const Trainer* neatfa_trainer() {
  static const NeatfaTrainer trainer;
  return &trainer;
}

}  // namespace forage
