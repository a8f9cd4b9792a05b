#pragma once
// Seed layouts (SPEC 1): clusters of side x side seeds on a square grid, each placed uniformly
// at random where every seed lies inside the seed bound, clear of the nest and of every seed
// already placed; a rejected cluster is re-drawn. A layout that cannot be completed within
// the configured number of attempts is a UserError, never an endless loop. A Poisson cluster
// distribution (PoissonClusters, config.hpp) scatters its seeds around random centres instead,
// under the same bound, nest clearance and separation.
#include <vector>

#include "arena/config.hpp"
#include "arena/geometry.hpp"
#include "common/rng.hpp"

namespace forage {

std::vector<Vec2> place_seeds(const WorldConfig& config, const Distribution& distribution,
                              Rng& rng);

}  // namespace forage
