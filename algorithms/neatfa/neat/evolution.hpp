#pragma once
// A NEAT run, generation by generation:
//
//   neat::Evolution evo(config, seed);            // generation 0, speciated, not evaluated
//   neat::ParallelEvaluator eval(fitness_fn, threads);
//   for (int g = 0; g < 100; ++g) {
//     const neat::GenerationStats& st = evo.advance(eval);  // reproduce (if evaluated), evaluate
//     evo.save_checkpoint("run.ckpt");                       // after evaluation: resumable
//   }
//
// Resuming, `Evolution::load_checkpoint("run.ckpt")` followed by the same advance() calls
// gives exactly what the uninterrupted run gives.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algorithms/neatfa/neat/evaluator.hpp"
#include "algorithms/neatfa/neat/evolution_state.hpp"

namespace forage::neat {

struct GenerationStats {
  int generation = 0;
  double best_fitness = 0;
  double mean_fitness = 0;
  int species = 0;
  double mean_nodes = 0;  // all nodes, inputs and bias included
  double mean_hidden_nodes = 0;
  double mean_connections = 0;  // enabled connections
  int64_t evaluations = 0;      // genomes evaluated in the run so far, this generation included
  double threshold = 0;         // compatibility threshold in force
  int champion_index = 0;       // into the population (the first best)
  Genome champion;

  bool operator==(const GenerationStats&) const = default;
};

class Evolution {
 public:
  // Generation 0: population_size initial genomes, speciated. Validates the config.
  Evolution(const Config& config, uint64_t seed);
  explicit Evolution(EvolutionState state);  // e.g. from checkpoint_from_json

  // Evaluates the current generation and updates species stagnation. Precondition:
  // !evaluated(). A non-finite fitness is an error naming the genome.
  const GenerationStats& evaluate(Evaluator& evaluator);
  // Replaces the evaluated generation by the next one. Precondition: evaluated().
  void reproduce();
  // reproduce() when evaluated, then evaluate(): one step of a run.
  const GenerationStats& advance(Evaluator& evaluator);

  // Precondition: evaluated() (checkpoints are taken after evaluation only).
  nlohmann::json checkpoint() const;
  void save_checkpoint(const std::filesystem::path& path) const;
  static Evolution load_checkpoint(const std::filesystem::path& path);

  bool evaluated() const { return s_.evaluated; }
  int generation() const { return s_.generation; }
  const Config& config() const { return s_.config; }
  std::span<const Genome> genomes() const { return s_.genomes; }
  std::span<const double> fitness() const { return s_.fitness; }  // empty until evaluated
  std::span<const Species> species() const { return s_.species; }
  const EvolutionState& state() const { return s_; }
  // The statistics of the last evaluation. Precondition: evaluated().
  const GenerationStats& stats() const { return stats_; }
  // The seed genome `index` of the current generation is evaluated with.
  uint64_t genome_seed(int index) const;

 private:
  void compute_stats();

  EvolutionState s_;
  GenerationStats stats_;
};

}  // namespace forage::neat
