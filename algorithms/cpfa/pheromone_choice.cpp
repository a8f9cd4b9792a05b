#include "algorithms/cpfa/pheromone_choice.hpp"

namespace forage {

std::optional<Vec2> choose_pheromone(const PheromoneField& field, int64_t tick,
                                     std::optional<Vec2> own_new_marker, Rng& rng) {
  const double own_weight = own_new_marker ? 1.0 : 0.0;
  double total = own_weight;
  for (std::size_t k = 0; k < field.size(); ++k) total += field.weight(k, tick);
  if (!(total > 0.0)) return std::nullopt;
  double u = rng.uniform() * total - own_weight;
  if (u < 0.0) return own_new_marker;
  // Rounding may leave u a hair above the last weight: the last marker then takes it.
  std::size_t k = 0;
  for (; k + 1 < field.size(); ++k) {
    u -= field.weight(k, tick);
    if (u < 0.0) break;
  }
  return field.position(k);
}

}  // namespace forage
