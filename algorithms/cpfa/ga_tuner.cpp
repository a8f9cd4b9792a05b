// The GA of SPEC 3 as a tuner: every individual of every generation, the elite included, is
// evaluated on fresh environments of its own, so that no set survives on a lucky draw.
#include <fmt/format.h>
#include <algorithm>

#include "algorithms/cpfa/fitness.hpp"
#include "algorithms/cpfa/ga.hpp"
#include "algorithms/cpfa/tuner.hpp"
#include "algorithms/cpfa/tuning_row.hpp"

namespace forage {

TuningResult run_cpfa_ga(const TuningConfig& config, EvaluationBackend& backend,
                         TuningObserver* observer) {
  const GaSettings& ga = config.ga;
  const auto start = std::chrono::steady_clock::now();
  CpfaFitness fitness(backend, config);
  std::vector<CpfaGenes> population;
  for (int i = 0; i < ga.population; ++i) {
    Rng rng(derive_seed(config.seed, {kTagGenome, static_cast<uint64_t>(i)}));
    population.push_back(draw_initial_genes(rng));
  }
  TuningResult result;
  for (int g = 0; g < ga.generations; ++g) {
    std::vector<Candidate> candidates;
    for (int i = 0; i < ga.population; ++i) {
      const uint64_t env = derive_seed(
          config.seed, {kTagEnvironment, static_cast<uint64_t>(g), static_cast<uint64_t>(i)});
      candidates.push_back({population[i], environment_seeds(env, config.evaluation.trials)});
    }
    const std::vector<double> f = fitness.evaluate(candidates);
    const auto best = std::max_element(f.begin(), f.end()) - f.begin();
    result.best = {population[best], f[best],
                   fmt::format("best of generation {} of {}, on its own {} fresh trials", g,
                               ga.generations, config.evaluation.trials)};
    result.rows.push_back(summarize_row(g, f, fitness.evaluations(), start));
    if (observer) observer->on_row(result.rows.back(), result.best);
    if (g + 1 < ga.generations) {
      Rng rng(derive_seed(config.seed, {kTagGeneration, static_cast<uint64_t>(g)}));
      population = breed_next_generation(population, f, ga, rng);
    }
  }
  result.evaluations = fitness.evaluations();
  result.stop_reason = fmt::format("{} generations done", ga.generations);
  return result;
}

}  // namespace forage
