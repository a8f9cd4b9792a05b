#pragma once
// Everything an evolution is, as plain data: what a checkpoint holds. Evolution (evolution.hpp)
// is the interface; reproduction.hpp and checkpoint.hpp operate on this state.
#include <cstdint>
#include <vector>

#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/genome.hpp"
#include "algorithms/neatfa/neat/speciation.hpp"
#include "common/rng.hpp"

namespace forage::neat {

struct EvolutionState {
  Config config;
  uint64_t seed = 0;        // the master seed; genome i of generation g is evaluated with
                            // derive_seed(seed, {kTagGenome, g, i})
  int generation = 0;       // of `genomes`
  bool evaluated = false;   // `fitness` holds the fitness of `genomes`
  int64_t evaluations = 0;  // genomes evaluated so far, this generation included once evaluated
  std::vector<Genome> genomes;
  std::vector<double> fitness;
  std::vector<Species> species;
  double threshold = 0;  // the compatibility threshold in force
  // Counters, so that ids are never reused across a run (or a resume).
  int64_t next_innovation = 0;
  int next_node_id = 0;
  uint64_t next_genome_id = 0;
  uint64_t next_species_id = 0;
  Rng rng;  // the reproduction stream (evaluation uses per-genome seeds)
};

}  // namespace forage::neat
