#pragma once
// The Central Place Foraging Algorithm (Hecker & Moses 2015; SPEC 3) as a forage Algorithm.
#include <memory>

#include "algorithms/cpfa/brain.hpp"
#include "algorithms/cpfa/parameters.hpp"
#include "arena/config.hpp"
#include "arena/controller.hpp"
#include "common/settings.hpp"

namespace forage {

std::shared_ptr<const Algorithm> make_cpfa_algorithm(const CpfaParams& params,
                                                     const WorldConfig& world,
                                                     const CpfaConstants& constants = {});

// The registry's factory. Settings: params (a file or preset name; default "published"), any
// of the seven parameters by name over it, and the constants search_step_m, site_radius_m,
// decisions_per_second.
std::shared_ptr<const Algorithm> make_cpfa(Settings& settings, const WorldConfig& world);

}  // namespace forage
