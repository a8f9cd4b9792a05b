#pragma once
// Species: genomes grouped by compatibility distance to a representative.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/genome.hpp"

namespace forage::neat {

struct Species {
  uint64_t id = 0;  // unique in a run
  Genome representative;
  std::vector<int> members;  // indices into the population, ascending
  // The best fitness any member ever had, and for how many evaluated generations it has not
  // risen (0 in the generation it rose).
  double best_fitness = -std::numeric_limits<double>::infinity();
  int stagnant_generations = 0;
};

// Assigns every genome, in order, to the first species whose representative is within
// `threshold`; a genome that fits none founds a new species (numbered from next_species_id)
// with itself as representative. Species that end up empty are removed; members are replaced.
void speciate(std::span<const Genome> genomes, const Config& c, double threshold,
              std::vector<Species>& species, uint64_t& next_species_id);

// The threshold after a speciation that produced `count` species (config.target_species).
double adapt_threshold(double threshold, std::size_t count, const Config& c);

}  // namespace forage::neat
