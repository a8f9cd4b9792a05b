#include "arena/config.hpp"

#include <cmath>
#include <string_view>

#include "common/error.hpp"
#include "common/limits.hpp"

namespace forage {

int Distribution::seed_count() const {
  if (poisson.centres > 0) return poisson.centres * poisson.seeds_per_centre;
  int n = 0;
  for (const auto& g : clusters) n += g.side * g.side * g.count;
  return n;
}

std::vector<Distribution> standard_distributions() {
  return {
      {"random", {{1, 256}}, {}},
      {"semi-clustered", {{8, 1}, {4, 4}, {2, 16}, {1, 64}}, {}},
      {"clustered", {{8, 4}}, {}},
  };
}

int64_t WorldConfig::max_ticks() const {
  return static_cast<int64_t>(std::llround(duration_s * ticks_per_second));
}

const Distribution& WorldConfig::distribution(const std::string& name) const {
  for (const auto& d : distributions) {
    if (d.name == name) return d;
  }
  fail("unknown distribution '{}' (expected one of: {})", name,
       fmt::join(distribution_names(), ", "));
}

std::vector<std::string> WorldConfig::distribution_names() const {
  std::vector<std::string> names;
  for (const auto& d : distributions) names.push_back(d.name);
  return names;
}

const char* contact_rule_name(ContactRule rule) {
  return rule == ContactRule::motor ? "motor" : "shove";
}
const char* pickup_rules_name(PickupRules rules) {
  return rules == PickupRules::equal ? "equal" : "originals";
}
const char* start_layout_name(StartLayout layout) {
  return layout == StartLayout::square ? "square" : "grid";
}

bool ErrorModels::any() const {
  return position_noise_m > 0 || odometry_drift > 0 || detection_miss > 0 || wheel_noise > 0 ||
         sensor_noise > 0 || failure_mean_s > 0;
}

void validate_world_config(const WorldConfig& c, const std::string& source) {
  auto bad = [&](std::string_view what) { fail("{}: world: {}", source, what); };
  if (c.nest_radius_m >= c.arena_half_m) bad("nest_radius_m must be smaller than arena_half_m");
  if (c.seed_bound_m > c.arena_half_m) bad("seed_bound_m must not exceed arena_half_m");
  if (c.start_half_m + c.robot_radius_m > c.arena_half_m) {
    bad("the start square (start_half_m + robot_radius_m) must lie inside the arena");
  }
  if (c.robot_radius_m * 4 > c.arena_half_m) bad("robot_radius_m is too large for the arena");
  if (c.start == StartLayout::grid && c.start_grid_spacing_m < 2 * c.robot_radius_m) {
    bad("start_grid_spacing_m must be at least the robot's diameter");
  }
  // The kinematic engine resolves contacts once per tick: a robot may not move more than its
  // radius in one tick, or it could pass through another.
  if (c.max_wheel_speed_mps / c.ticks_per_second > 0.5 * c.robot_radius_m) {
    bad("max_wheel_speed_mps / ticks_per_second must be at most half robot_radius_m");
  }
  if (c.duration_s * c.ticks_per_second > kMaxTicks) {
    bad(fmt::format("duration_s x ticks_per_second must be at most {:g} ticks", kMaxTicks));
  }
  for (const auto& d : c.distributions) {
    if (d.seed_count() > kMaxSeeds) bad("distribution '" + d.name + "' has too many seeds");
  }
}

}  // namespace forage
