#include "arena/io/world_config.hpp"

#include "common/error.hpp"
#include "common/limits.hpp"
#include "common/toml_reader.hpp"

namespace forage {

namespace {

// Reads `key` as one of the names `name_of` gives the values of an enum with `count` members.
template <typename Enum>
void read_choice(TomlReader& t, std::string_view key, Enum& value, int count,
                 const char* (*name_of)(Enum)) {
  std::string text;
  if (!t.get(key, text)) return;
  std::vector<std::string> names;
  for (int k = 0; k < count; ++k) {
    names.emplace_back(name_of(static_cast<Enum>(k)));
    if (text == names.back()) {
      value = static_cast<Enum>(k);
      return;
    }
  }
  t.error(key,
          fmt::format("unknown value '{}' (expected one of: {})", text, fmt::join(names, ", ")));
}

// cluster_sides and cluster_counts: square clusters (SPEC 1).
void read_square_clusters(TomlReader& t, std::vector<ClusterGroup>& clusters) {
  std::vector<int> sides, counts;
  if (!t.get("cluster_sides", sides, 1, 1000)) t.error("cluster_sides", "missing");
  if (!t.get("cluster_counts", counts, 0, kMaxSeeds)) t.error("cluster_counts", "missing");
  if (sides.size() != counts.size() || sides.empty()) {
    t.error("cluster_counts", "must have one entry per cluster side");
  }
  int64_t seeds = 0;  // summed in 64 bits: sides^2 x counts overflows an int
  for (std::size_t i = 0; i < sides.size(); ++i) {
    clusters.push_back({sides[i], counts[i]});
    seeds += int64_t{sides[i]} * sides[i] * counts[i];
    if (seeds > kMaxSeeds) {
      t.error("cluster_counts", fmt::format("more than {} seeds in one distribution", kMaxSeeds));
    }
  }
}

// poisson_centres, poisson_seeds_per_centre and poisson_spread_m: a Poisson cluster process.
void read_poisson_clusters(TomlReader& t, PoissonClusters& p) {
  t.get("poisson_centres", p.centres, 1, kMaxSeeds);
  if (!t.get("poisson_seeds_per_centre", p.seeds_per_centre, 1, kMaxSeeds)) {
    t.error("poisson_seeds_per_centre", "missing");
  }
  t.get("poisson_spread_m", p.spread_m, 0.0, 100.0);
  if (int64_t{p.centres} * p.seeds_per_centre > kMaxSeeds) {
    t.error("poisson_seeds_per_centre",
            fmt::format("more than {} seeds in one distribution", kMaxSeeds));
  }
}

void read_distributions(TomlReader& world, WorldConfig& config) {
  for (TomlReader& t : world.tables("distributions")) {
    Distribution d;
    if (!t.get_name("name", d.name)) t.error("name", "a distribution needs a name");
    if (t.has("poisson_centres")) {
      read_poisson_clusters(t, d.poisson);
    } else {
      read_square_clusters(t, d.clusters);
    }
    t.finish();
    bool replaced = false;
    for (auto& existing : config.distributions) {
      if (existing.name == d.name) {
        existing = d;
        replaced = true;
      }
    }
    if (!replaced) config.distributions.push_back(d);
  }
}

}  // namespace

void read_world_config(TomlReader& w, WorldConfig& c) {
  read_choice(w, "rules", c.rules, 2, pickup_rules_name);
  read_choice(w, "contacts", c.contacts, 2, contact_rule_name);
  read_choice(w, "start", c.start, 2, start_layout_name);
  w.get("arena_half_m", c.arena_half_m, 0.5, kMaxArenaHalfM);
  w.get("nest_radius_m", c.nest_radius_m, 0.01, 100.0);
  w.get("light_height_m", c.light_height_m, 0.0, 100.0);
  w.get("ticks_per_second", c.ticks_per_second, 1, 1000);
  w.get("duration_s", c.duration_s, 1.0 / 16, kMaxDurationS);
  w.get("end_when_all_delivered", c.end_when_all_delivered);
  w.get("robot_radius_m", c.robot_radius_m, 0.005, 1.0);
  w.get("wheel_separation_m", c.wheel_separation_m, 0.01, 2.0);
  w.get("max_wheel_speed_mps", c.max_wheel_speed_mps, 0.001, 10.0);
  w.get("start_half_m", c.start_half_m, 0.05, kMaxArenaHalfM);
  w.get("start_grid_spacing_m", c.start_grid_spacing_m, 0.001, 10.0);
  w.get("seed_radius_m", c.seed_radius_m, 0.001, 1.0);
  w.get("pickup_radius_m", c.pickup_radius_m, 0.001, 2.0);
  w.get("cluster_spacing_m", c.cluster_spacing_m, 0.001, 10.0);
  w.get("seed_bound_m", c.seed_bound_m, 0.1, kMaxArenaHalfM);
  w.get("seed_separation_m", c.seed_separation_m, 0.0, 10.0);
  w.get("nest_clearance_m", c.nest_clearance_m, 0.0, 100.0);
  w.get("placement_attempts", c.placement_attempts, 1, 10'000'000);
  w.get("range_reach_m", c.range_reach_m, 0.001, 10.0);
  w.get("pheromone_sense_radius_m", c.pheromone_sense_radius_m, 0.0, 10.0);
  w.get("pheromone_lay_clearance_m", c.pheromone_lay_clearance_m, 0.0, 10.0);
  w.get("pheromone_reinforcement", c.pheromone_reinforcement);
  w.get("pheromone_refresh_radius_m", c.pheromone_refresh_radius_m, 0.0, 10.0);
  w.get("pheromone_decay_per_s", c.pheromone_decay_per_s, 0.0, 1000.0);
  w.get("pheromone_min_weight", c.pheromone_min_weight, 1e-12, 0.999);
  w.get("contact_passes", c.contact_passes, 1, 100);
  w.get("box2d_velocity_iterations", c.box2d_velocity_iterations, 1, 100);
  w.get("box2d_position_iterations", c.box2d_position_iterations, 1, 100);
  w.get("robot_mass_kg", c.robot_mass_kg, 0.001, 1000.0);
  w.get("box2d_max_force_n", c.box2d_max_force_n, 0.0, 1e6);
  w.get("box2d_max_torque_nm", c.box2d_max_torque_nm, 0.0, 1e6);
  w.get("box2d_friction", c.box2d_friction, 0.0, 10.0);
  w.get("box2d_damping_per_s", c.box2d_damping_per_s, 0.0, 1000.0);
  ErrorModels& e = c.errors;
  w.get("position_noise_m", e.position_noise_m, 0.0, 10.0);
  w.get("odometry_drift", e.odometry_drift, 0.0, 10.0);
  w.get("detection_miss", e.detection_miss, 0.0, 1.0);
  w.get("wheel_noise", e.wheel_noise, 0.0, 10.0);
  w.get("sensor_noise", e.sensor_noise, 0.0, 10.0);
  w.get("failure_mean_s", e.failure_mean_s, 0.0, 1e9);
  read_distributions(w, c);
  w.finish();
  validate_world_config(c, w.source());
}

void check_distribution_names(const TomlReader& table, std::string_view key,
                              const std::vector<std::string>& names, const WorldConfig& config) {
  for (const auto& name : names) {
    try {
      config.distribution(name);
    } catch (const UserError& e) {
      table.error(key, e.what());
    }
  }
}

WorldConfig load_world_config(const std::string& path) {
  TomlReader root = TomlReader::from_file(path);
  WorldConfig config;
  TomlReader world = root.table("world");
  read_world_config(world, config);
  root.finish();
  return config;
}

}  // namespace forage
