// The GA of SPEC 3 as a tuner: every individual of every generation, the elite included, is
// evaluated on fresh environments of its own, so that no set survives on a lucky draw. Its
// checkpoint state is the population of the next generation: the draws of every generation come
// from seeds of their own, so a resumed run continues exactly.
#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "algorithms/training/tuning/fitness.hpp"
#include "algorithms/training/tuning/ga.hpp"
#include "algorithms/training/tuning/tuner.hpp"
#include "algorithms/training/tuning/tuning_row.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"

namespace forage {
namespace {

nlohmann::json ga_state(int next_generation, const std::vector<Genes>& population) {
  return {{"next_generation", next_generation}, {"population", population}};
}

}  // namespace

TuningResult run_ga(const ParameterSpace& space, const TuningConfig& config,
                    EvaluationBackend& backend, TuningObserver* observer,
                    const TuningProgress* resume) {
  const GaSettings& ga = config.ga;
  const auto start = std::chrono::steady_clock::now();
  ParameterFitness fitness(backend, space, config);
  TuningResult result;
  TuningProgress& p = result.progress;
  std::vector<Genes> population;
  int first = 0;
  if (resume) {
    p = *resume;
    try {
      first = p.state.at("next_generation").get<int>();
      population = p.state.at("population").get<std::vector<Genes>>();
    } catch (const nlohmann::json::exception&) {
      fail("tuning checkpoint: its state is not a GA's (next_generation, population)");
    }
    fitness.set_evaluations(p.evaluations);
    bool sizes_fit = true;
    for (const Genes& g : population) sizes_fit = sizes_fit && g.size() == space.parameters.size();
    if (first != static_cast<int>(p.rows.size()) || !sizes_fit ||
        static_cast<int>(population.size()) != ga.population) {
      fail("tuning checkpoint: its GA state does not match generation {}", p.rows.size());
    }
  } else {
    for (int i = 0; i < ga.population; ++i) {
      Rng rng(derive_seed(config.seed, {kTagGenome, static_cast<uint64_t>(i)}));
      population.push_back(draw_initial_genes(space, rng));
    }
  }
  const double wall_before = p.rows.empty() ? 0.0 : p.rows.back().wall_seconds;
  for (int g = first; g < ga.generations; ++g) {
    std::vector<Candidate> candidates;
    for (int i = 0; i < ga.population; ++i) {
      const uint64_t env = derive_seed(
          config.seed, {kTagEnvironment, static_cast<uint64_t>(g), static_cast<uint64_t>(i)});
      candidates.push_back({population[i], environment_seeds(env, config.evaluation.trials)});
    }
    const std::vector<double> f = fitness.evaluate(candidates);
    const auto best = std::max_element(f.begin(), f.end()) - f.begin();
    p.best = {population[best], f[best],
              fmt::format("best of generation {} of {}, on its own {} fresh trials", g,
                          ga.generations, config.evaluation.trials)};
    const double wall =
        wall_before +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.rows.push_back(summarize_row(g, f, fitness.evaluations(), wall));
    p.evaluations = fitness.evaluations();
    if (g + 1 < ga.generations) {
      Rng rng(derive_seed(config.seed, {kTagGeneration, static_cast<uint64_t>(g)}));
      population = breed_next_generation(space, population, f, ga, rng);
    }
    p.state = ga_state(g + 1, population);
    if (observer) observer->on_row(p);
    if (stop_requested() && g + 1 < ga.generations) {
      result.interrupted = true;
      return result;
    }
  }
  result.stop_reason = fmt::format("{} generations done", ga.generations);
  return result;
}

}  // namespace forage
