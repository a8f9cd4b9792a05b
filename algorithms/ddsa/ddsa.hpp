#pragma once
// DDSA, the Distributed Deterministic Spiral Algorithm (Fricke et al. 2016; SPEC 4): every
// robot searches its own square spiral around the nest, the N spirals interleaving g apart.
// Settings: gap_m, area_half_m, circuits (0: until the rings leave the area), resume_radius_m.
#include <memory>

#include "arena/config.hpp"
#include "arena/controller.hpp"
#include "common/settings.hpp"

namespace forage {

std::shared_ptr<const Algorithm> make_ddsa(Settings& settings, const WorldConfig& world);

}  // namespace forage
