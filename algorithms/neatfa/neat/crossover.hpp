#pragma once
// Crossover aligned on innovation numbers (Stanley & Miikkulainen 2002, section 3.2).
#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/genome.hpp"
#include "common/rng.hpp"

namespace forage::neat {

// The child has exactly the genes of `fitter` (its disjoint and excess genes, and the matching
// ones), so it inherits fitter's node set and can never gain a cycle. Matching genes take the
// weight of a random parent or, with mate_average_prob (drawn once per crossover), the mean.
// Every gene disabled in a parent that has it is disabled in the child with probability
// exactly disable_inherited, and enabled otherwise (the paper's rule; applied once, not on top
// of inheriting the disabled flag). The child's id is 0: the caller numbers it.
Genome crossover(const Genome& fitter, const Genome& other, const Config& c, Rng& rng);

// Which parent counts as fitter: the higher fitness; on a tie, the one with fewer connections
// (as the original NEAT code, to keep networks small); then `a`.
bool first_is_fitter(const Genome& a, double fitness_a, const Genome& b, double fitness_b);

}  // namespace forage::neat
