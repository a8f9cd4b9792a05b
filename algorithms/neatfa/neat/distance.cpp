#include "algorithms/neatfa/neat/distance.hpp"

#include <algorithm>
#include <cmath>

namespace forage::neat {

GeneAlignment align_genes(const Genome& a, const Genome& b) {
  GeneAlignment r;
  const auto& x = a.connections;
  const auto& y = b.connections;
  std::size_t i = 0, j = 0;
  while (i < x.size() && j < y.size()) {
    if (x[i].innovation == y[j].innovation) {
      ++r.matching;
      r.weight_difference += std::abs(x[i].weight - y[j].weight);
      ++i;
      ++j;
    } else if (x[i].innovation < y[j].innovation) {
      ++r.disjoint;
      ++i;
    } else {
      ++r.disjoint;
      ++j;
    }
  }
  r.excess = static_cast<int>((x.size() - i) + (y.size() - j));
  return r;
}

double compatibility_distance(const Genome& a, const Genome& b, const Config& c) {
  const GeneAlignment r = align_genes(a, b);
  const std::size_t larger = std::max(a.connections.size(), b.connections.size());
  const double n =
      c.normalize_distance && larger >= std::size_t(c.normalize_min_genes) && larger > 0
          ? static_cast<double>(larger)
          : 1.0;
  const double w = r.matching > 0 ? r.weight_difference / r.matching : 0.0;
  return c.excess_coefficient * r.excess / n + c.disjoint_coefficient * r.disjoint / n +
         c.weight_coefficient * w;
}

}  // namespace forage::neat
