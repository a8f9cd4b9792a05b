#pragma once
// The configuration of a parameter tuning run (`forage evolve cpfa --config FILE`, `forage evolve
// levy ...`): which tuner, its budget, and the evaluation (swarm, distribution, trials, world) that
// defines the fitness.
//
//   [tuner]       kind = "ga" | "nlopt", seed
//   [evaluation]  robots, distribution, trials (per evaluation), physics
//   [ga]          population, generations, tournament, crossover_rate, mutation_rate,
//                 mutation_stddev, elitism            (only with kind = "ga")
//   [nlopt]       algorithm, evaluations, population, evaluations_per_row (only with "nlopt")
//   [world]       any world setting (arena/config.hpp)
// Defaults are the SPEC's GA; every value is validated, and unknown keys are errors.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "arena/config.hpp"
#include "arena/physics.hpp"

namespace forage {

struct GaSettings {
  int population = 100;
  int generations = 100;
  int tournament = 2;
  double crossover_rate = 1.0;    // probability that a child mixes its parents (uniformly)
  double mutation_rate = 0.1;     // probability that a gene is mutated
  double mutation_stddev = 0.05;  // absolute, in the gene's own units
  int elitism = 1;                // the best individuals copied unchanged
};

struct NloptSettings {
  std::string algorithm = "GN_ESCH";
  int evaluations = 1000;        // the budget: NLopt's maxeval
  int population = 0;            // 0: the algorithm's own default
  int evaluations_per_row = 50;  // one row of generations.csv per this many evaluations
};

// The NLopt algorithms a config may name (global, derivative-free, bounded).
std::vector<std::string> nlopt_algorithm_names();

struct EvaluationSettings {
  int robots = 6;
  std::string distribution = "semi-clustered";
  int trials = 8;
  PhysicsKind physics = PhysicsKind::kinematic;
};

struct TuningConfig {
  std::string kind = "ga";
  uint64_t seed = 1;
  EvaluationSettings evaluation;
  GaSettings ga;
  NloptSettings nlopt;
  WorldConfig world;
  std::string text;  // the configuration as written: the evaluation jobs' context

  long evaluation_budget() const;
};

TuningConfig parse_tuning_config(std::string_view text, const std::string& source_name);
TuningConfig load_tuning_config(const std::filesystem::path& path);

}  // namespace forage
