#include "algorithms/neatfa/neat/evolution.hpp"

#include <cmath>
#include <stdexcept>

#include "algorithms/neatfa/neat/checkpoint.hpp"
#include "algorithms/neatfa/neat/mutation.hpp"
#include "algorithms/neatfa/neat/reproduction.hpp"
#include "common/error.hpp"

namespace forage::neat {

Evolution::Evolution(const Config& config, uint64_t seed) {
  config.validate();
  s_.config = config;
  s_.seed = seed;
  s_.rng.reseed(derive_seed(seed, {kTagEvolution}));
  s_.threshold = config.compatibility_threshold;
  InnovationTracker tracker = initial_tracker(config);
  for (int i = 0; i < config.population_size; ++i) {
    s_.genomes.push_back(initial_genome(config, s_.rng, tracker));
    s_.genomes.back().id = s_.next_genome_id++;
  }
  s_.next_innovation = tracker.next_innovation();
  s_.next_node_id = tracker.next_node_id();
  speciate(s_.genomes, config, s_.threshold, s_.species, s_.next_species_id);
  s_.threshold = adapt_threshold(s_.threshold, s_.species.size(), config);
}

Evolution::Evolution(EvolutionState state) : s_(std::move(state)) {
  if (s_.evaluated) compute_stats();
}

uint64_t Evolution::genome_seed(int index) const {
  return derive_seed(
      s_.seed, {kTagGenome, static_cast<uint64_t>(s_.generation), static_cast<uint64_t>(index)});
}

const GenerationStats& Evolution::evaluate(Evaluator& evaluator) {
  if (s_.evaluated) throw std::logic_error("evaluate: the generation is already evaluated");
  const std::size_t n = s_.genomes.size();
  std::vector<uint64_t> seeds(n);
  for (std::size_t i = 0; i < n; ++i) seeds[i] = genome_seed(static_cast<int>(i));
  s_.fitness.assign(n, std::nan(""));
  evaluator.evaluate(s_.genomes, seeds, s_.fitness);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s_.fitness[i])) {
      fail("generation {}: genome {} (index {}) got a non-finite fitness", s_.generation,
           s_.genomes[i].id, i);
    }
  }
  for (Species& sp : s_.species) {
    double best = -INFINITY;
    for (int m : sp.members) best = std::max(best, s_.fitness[m]);
    if (best > sp.best_fitness) {
      sp.best_fitness = best;
      sp.stagnant_generations = 0;
    } else {
      ++sp.stagnant_generations;
    }
  }
  s_.evaluations += static_cast<int64_t>(n);
  s_.evaluated = true;
  compute_stats();
  return stats_;
}

void Evolution::reproduce() {
  neat::reproduce(s_);
}

const GenerationStats& Evolution::advance(Evaluator& evaluator) {
  if (s_.evaluated) reproduce();
  return evaluate(evaluator);
}

nlohmann::json Evolution::checkpoint() const {
  return checkpoint_to_json(s_);
}

void Evolution::save_checkpoint(const std::filesystem::path& path) const {
  neat::save_checkpoint(s_, path);
}

Evolution Evolution::load_checkpoint(const std::filesystem::path& path) {
  return Evolution(neat::load_checkpoint(path));
}

void Evolution::compute_stats() {
  GenerationStats st;
  st.generation = s_.generation;
  st.species = static_cast<int>(s_.species.size());
  st.evaluations = s_.evaluations;
  st.threshold = s_.threshold;
  const double n = static_cast<double>(s_.genomes.size());
  for (std::size_t i = 0; i < s_.genomes.size(); ++i) {
    const Genome& g = s_.genomes[i];
    st.mean_fitness += s_.fitness[i] / n;
    st.mean_nodes += static_cast<double>(g.nodes.size()) / n;
    st.mean_hidden_nodes += g.count(NodeType::kHidden) / n;
    st.mean_connections += g.enabled_connections() / n;
  }
  st.champion_index = best_genome_index(s_.fitness);
  st.best_fitness = s_.fitness[st.champion_index];
  st.champion = s_.genomes[st.champion_index];
  stats_ = std::move(st);
}

}  // namespace forage::neat
