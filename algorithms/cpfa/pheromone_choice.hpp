#pragma once
// Recruitment (SPEC 3): a robot in the nest picks one pheromone with probability proportional
// to its current weight.
#include <cstdint>
#include <optional>

#include "arena/geometry.hpp"
#include "arena/pheromones.hpp"
#include "common/rng.hpp"

namespace forage {

// The chosen marker's position, or none when there is no marker. `own_new_marker` is one the
// robot lays this very tick: it is not in the field yet, and counts at weight 1.
std::optional<Vec2> choose_pheromone(const PheromoneField& field, int64_t tick,
                                     std::optional<Vec2> own_new_marker, Rng& rng);

}  // namespace forage
