#pragma once
// The genetic operators of SPEC 3's GA over the genes of a parameter space: tournament selection,
// uniform crossover, per-gene Gaussian mutation clamped to the bounds, elitism.
#include <span>
#include <vector>

#include "algorithms/training/parameter_space.hpp"
#include "algorithms/training/tuning/tuning_config.hpp"
#include "common/rng.hpp"

namespace forage {

// Index of the winner of a tournament of `size` individuals drawn with replacement (the first
// drawn wins ties).
std::size_t tournament_winner(std::span<const double> fitness, int size, Rng& rng);

// The next population: the `elitism` best unchanged (best first), then children of two
// tournament winners, crossed over and mutated.
std::vector<Genes> breed_next_generation(const ParameterSpace& space,
                                         std::span<const Genes> population,
                                         std::span<const double> fitness, const GaSettings& ga,
                                         Rng& rng);

}  // namespace forage
