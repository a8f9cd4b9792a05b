#pragma once
// From one evaluated generation to the next (Stanley & Miikkulainen 2002, section 3.3).
#include <span>
#include <vector>

#include "algorithms/neatfa/neat/evolution_state.hpp"

namespace forage::neat {

// Offspring per species in proportion to `scores` (the shared fitness), summing to exactly
// `total`: floors first, then one more to the largest remainders (ties: the earlier species).
// All-zero scores share equally.
std::vector<int> allot_offspring(std::span<const double> scores, int total);

// The species' breeding scores: mean member fitness (explicit fitness sharing: the sum of
// fitness / species size), shifted so that the lowest fitness of the generation counts as 0
// when some fitness is negative. A stagnant species' score is multiplied by
// stagnation_penalty or zeroed (stagnation_mode), except the species holding `best_index`.
std::vector<double> species_scores(const EvolutionState& s, int best_index);

// Replaces the evaluated generation by its offspring and speciates them: champions of species
// larger than champion_copy_above copied unchanged (keeping their ids), the rest bred from the
// best survival_fraction of each species. Species allotted no offspring disappear.
// Precondition: s.evaluated.
void reproduce(EvolutionState& s);

// Index of the best genome (the first on ties).
int best_genome_index(std::span<const double> fitness);

}  // namespace forage::neat
