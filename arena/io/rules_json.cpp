#include "arena/io/rules_json.hpp"

namespace forage {

nlohmann::ordered_json errors_json(const ErrorModels& e) {
  return {{"position_noise_m", e.position_noise_m}, {"odometry_drift", e.odometry_drift},
          {"detection_miss", e.detection_miss},     {"wheel_noise", e.wheel_noise},
          {"sensor_noise", e.sensor_noise},         {"failure_mean_s", e.failure_mean_s}};
}

nlohmann::ordered_json world_rules_json(const WorldConfig& c) {
  return {{"rules", pickup_rules_name(c.rules)},
          {"contacts", contact_rule_name(c.contacts)},
          {"contact_passes", c.contact_passes},
          {"start", start_layout_name(c.start)},
          {"pheromone_reinforcement", c.pheromone_reinforcement},
          {"pheromone_sense_radius_m", c.pheromone_sense_radius_m},
          {"pickup_radius_m", c.pickup_radius_m},
          {"errors", errors_json(c.errors)}};
}

}  // namespace forage
