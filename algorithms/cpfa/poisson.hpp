#pragma once
// The Poisson cumulative distribution P(k; lambda) = exp(-lambda) sum_{i<=k} lambda^i / i!, with
// which CPFA turns the seed count of a site into the probability of laying a pheromone or
// returning to it (SPEC 3).
#include <cmath>
#include "common/portable_math.hpp"

namespace forage {

inline double poisson_cdf(int k, double lambda) {
  if (k < 0) return 0.0;
  double term = 1.0;  // lambda^i / i!
  double sum = 1.0;
  for (int i = 1; i <= k; ++i) {
    term *= lambda / i;
    sum += term;
  }
  return pmath::exp(-lambda) * sum;
}

}  // namespace forage
