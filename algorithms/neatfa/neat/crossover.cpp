#include "algorithms/neatfa/neat/crossover.hpp"

namespace forage::neat {

bool first_is_fitter(const Genome& a, double fitness_a, const Genome& b, double fitness_b) {
  if (fitness_a != fitness_b) return fitness_a > fitness_b;
  return a.connections.size() <= b.connections.size();
}

Genome crossover(const Genome& fitter, const Genome& other, const Config& c, Rng& rng) {
  Genome child;
  child.nodes = fitter.nodes;
  child.connections.reserve(fitter.connections.size());
  const bool average = rng.bernoulli(c.mate_average_prob);
  auto o = other.connections.begin();
  for (const ConnectionGene& f : fitter.connections) {
    while (o != other.connections.end() && o->innovation < f.innovation) ++o;
    ConnectionGene gene = f;
    bool disabled_in_a_parent = !f.enabled;
    if (o != other.connections.end() && o->innovation == f.innovation) {
      if (average) {
        gene.weight = 0.5 * (f.weight + o->weight);
      } else if (rng.bernoulli(0.5)) {
        gene.weight = o->weight;
      }
      disabled_in_a_parent = disabled_in_a_parent || !o->enabled;
    }
    gene.enabled = !(disabled_in_a_parent && rng.bernoulli(c.disable_inherited));
    child.connections.push_back(gene);
  }
  return child;
}

}  // namespace forage::neat
