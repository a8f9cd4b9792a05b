#include "algorithms/training/tuning/ga.hpp"

#include <algorithm>
#include <numeric>

namespace forage {

std::size_t tournament_winner(std::span<const double> fitness, int size, Rng& rng) {
  std::size_t best = rng.below(fitness.size());
  for (int i = 1; i < size; ++i) {
    const std::size_t c = rng.below(fitness.size());
    if (fitness[c] > fitness[best]) best = c;
  }
  return best;
}

namespace {

Genes uniform_crossover(const Genes& a, const Genes& b, double rate, Rng& rng) {
  if (!rng.bernoulli(rate)) return a;
  Genes child(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) child[i] = rng.bernoulli(0.5) ? a[i] : b[i];
  return child;
}

Genes mutate(const ParameterSpace& space, Genes genes, double rate, double stddev, Rng& rng) {
  for (double& g : genes) {
    if (rng.bernoulli(rate)) g += rng.normal(0.0, stddev);
  }
  return clamp_to_bounds(space, std::move(genes));
}

}  // namespace

std::vector<Genes> breed_next_generation(const ParameterSpace& space,
                                         std::span<const Genes> population,
                                         std::span<const double> fitness, const GaSettings& ga,
                                         Rng& rng) {
  std::vector<std::size_t> order(population.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable: among equals the lower index is the elite, whatever the sort implementation.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
  std::vector<Genes> next;
  next.reserve(population.size());
  for (int e = 0; e < ga.elitism; ++e) next.push_back(population[order[e]]);
  while (next.size() < population.size()) {
    const Genes& a = population[tournament_winner(fitness, ga.tournament, rng)];
    const Genes& b = population[tournament_winner(fitness, ga.tournament, rng)];
    next.push_back(mutate(space, uniform_crossover(a, b, ga.crossover_rate, rng), ga.mutation_rate,
                          ga.mutation_stddev, rng));
  }
  return next;
}

}  // namespace forage
