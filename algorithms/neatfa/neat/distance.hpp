#pragma once
// The compatibility distance between genomes (Stanley & Miikkulainen 2002, eq. 1):
//   delta = c1 E / N + c2 D / N + c3 W
// E: excess genes (innovations beyond the other genome's last), D: disjoint genes, W: mean
// absolute weight difference of matching genes (0 when none match), N: the larger genome's
// gene count when normalize_distance is set and it reaches normalize_min_genes, else 1.
#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/genome.hpp"

namespace forage::neat {

struct GeneAlignment {
  int matching = 0;
  int disjoint = 0;
  int excess = 0;
  double weight_difference = 0;  // summed over matching genes
};

GeneAlignment align_genes(const Genome& a, const Genome& b);
double compatibility_distance(const Genome& a, const Genome& b, const Config& c);

}  // namespace forage::neat
