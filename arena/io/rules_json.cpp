#include "arena/io/rules_json.hpp"

namespace forage {

nlohmann::ordered_json world_rules_json(const WorldConfig& c) {
  return {{"rules", pickup_rules_name(c.rules)},
          {"contacts", contact_rule_name(c.contacts)},
          {"start", start_layout_name(c.start)},
          {"pheromone_reinforcement", c.pheromone_reinforcement},
          {"pheromone_sense_radius_m", c.pheromone_sense_radius_m},
          {"pickup_radius_m", c.pickup_radius_m}};
}

}  // namespace forage
