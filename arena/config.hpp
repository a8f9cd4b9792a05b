#pragma once
// The world's constants (SPEC 1), one struct with the SPEC's values as defaults. Every number
// the simulation uses lives here, so that a TOML file can change any of them.
#include <cstdint>
#include <string>
#include <vector>

namespace forage {

// `count` square clusters of side x side seeds (side 1 = single seeds).
struct ClusterGroup {
  int side = 1;
  int count = 0;
};

// A Poisson cluster (Thomas) process, beyond the SPEC's layouts (experiment 5): `centres`
// cluster centres uniform in the seed bound, `seeds_per_centre` seeds around each, offset from
// it by N(0, spread_m^2) per axis (an offset that leaves the bound, falls near the nest or next
// to a seed already placed is drawn again).
struct PoissonClusters {
  int centres = 0;  // 0: the distribution is square clusters
  int seeds_per_centre = 0;
  double spread_m = 0.5;
};

struct Distribution {
  std::string name;
  std::vector<ClusterGroup> clusters;  // placed in the listed order (largest first)
  PoissonClusters poisson;             // used instead when poisson.centres > 0
  int seed_count() const;
};

// The three distributions of SPEC 1: random, semi-clustered (power law) and clustered.
std::vector<Distribution> standard_distributions();

// How robots in contact interact (SPEC 1). `motor`: each robot is held by its motors, so a move
// into contact is cut back by the robot(s) that moved toward the other; nobody is displaced.
// `shove`: every overlap is split equally (the first SPEC's rule, kept for the fidelity table).
enum class ContactRule : uint8_t { motor, shove };
// Which pickup sensing each algorithm gets (SPEC 1): `equal` for all, or each algorithm's
// `originals` (its own implementation's radius and check period).
enum class PickupRules : uint8_t { equal, originals };
// Start poses (SPEC 1): `square` random in the start square, `grid` 0.2 m apart facing east.
enum class StartLayout : uint8_t { square, grid };

const char* contact_rule_name(ContactRule rule);
const char* pickup_rules_name(PickupRules rules);
const char* start_layout_name(StartLayout layout);

// Error models (docs/arena.md, "Errors"): what real robots get wrong. Every one is off (0) by
// default, and off it draws nothing, so results without errors are those of the error-free
// arena bit for bit.
struct ErrorModels {
  // Localisation (what CPFA, DDSA and Levy read as their position; the world keeps the truth):
  // a Gaussian offset of this standard deviation per axis, redrawn at every reading, ...
  double position_noise_m = 0.0;
  // ... and an odometry drift: the estimate's error walks by N(0, drift^2 x d) per axis over
  // each distance d driven (m per square root of m), and is reset in the nest (the light).
  double odometry_drift = 0.0;
  // Detection: a seed within reach is missed with this probability at each check.
  double detection_miss = 0.0;
  // Actuators: each wheel's speed is multiplied by (1 + N(0, s^2)) every tick (then clamped).
  double wheel_noise = 0.0;
  // NeatFA's light and range inputs get N(0, s^2) added, clipped to [0, 1].
  double sensor_noise = 0.0;
  // Robot failure: each robot stops for good at a time drawn from an exponential distribution
  // of this mean (s; 0: never), where it stands, dropping any seed it holds.
  double failure_mean_s = 0.0;

  bool any() const;
};

struct WorldConfig {
  // Rule sets (SPEC 1), each one setting away from the first SPEC's behaviour.
  PickupRules rules = PickupRules::equal;
  ContactRule contacts = ContactRule::motor;
  StartLayout start = StartLayout::square;
  // Arena and nest.
  double arena_half_m = 5.0;  // walls at x, y = +/-arena_half_m
  double nest_radius_m = 0.25;
  double light_height_m = 0.5;
  // Clock.
  int ticks_per_second = 16;
  double duration_s = 1800.0;
  bool end_when_all_delivered = true;
  // Robots.
  double robot_radius_m = 0.085;
  double wheel_separation_m = 0.14;
  double max_wheel_speed_mps = 0.16;
  double start_half_m = 1.0;  // start square [-h, h]^2, enlarged only if the swarm cannot fit
  double start_grid_spacing_m = 0.2;  // the grid start's distance between neighbours
  // Seeds.
  double seed_radius_m = 0.05;
  double pickup_radius_m = 0.09;
  double cluster_spacing_m = 0.15;
  double seed_bound_m = 4.9;
  double seed_separation_m = 0.10;
  double nest_clearance_m = 0.30;
  int placement_attempts = 10000;  // per cluster, before the layout is declared impossible
  // Sensors.
  double range_reach_m = 0.10;
  double pheromone_sense_radius_m = 0.09;   // NeatFA input 15 (the original's sensing radius)
  double pheromone_lay_clearance_m = 0.05;  // NeatFA lays only if none within R
  // A robot laying "here" refreshes every marker within this radius to weight 1 (the original
  // NeatFA code; CPFA's markers, laid at a remembered point, are never reinforced).
  bool pheromone_reinforcement = true;
  double pheromone_refresh_radius_m = 0.09;
  // Pheromones.
  double pheromone_decay_per_s = 0.0382;
  double pheromone_min_weight = 0.001;
  // Physics (kinematic engine): how many passes a crowd's motor-held contacts get to agree
  // before the robots still overlapping keep their start-of-tick positions (SPEC 1). Like
  // Box2D's iteration counts, a solver setting: it decides when a wedge stalls.
  int contact_passes = 4;
  // Physics (box2d engine), modelled on ARGoS's dynamics2d foot-bot: each robot is driven toward
  // its wheels' velocity by a joint of limited force and torque against a control body, which
  // also holds a stopped robot in place; bodies rub with friction.
  int box2d_velocity_iterations = 6;
  int box2d_position_iterations = 2;
  double robot_mass_kg = 1.6;
  double box2d_max_force_n = 15.0;
  double box2d_max_torque_nm = 150.0;
  double box2d_friction = 0.7;
  // Rolling resistance (Box2D linear and angular damping, per second). Two equal motors pushing
  // against each other leave any common velocity a solution; with it the pair settles at rest
  // (a stall) instead of drifting. At full speed it costs a robot 10 x 1.6 x 0.16 = 2.6 N of
  // its 15.
  double box2d_damping_per_s = 10.0;

  ErrorModels errors;

  std::vector<Distribution> distributions = standard_distributions();

  double dt_s() const { return 1.0 / ticks_per_second; }
  // Centre distance within which the range sensors see another robot.
  double range_sight_m() const { return 2 * robot_radius_m + range_reach_m; }
  int64_t max_ticks() const;
  // The named distribution; an unknown name is a UserError listing the known ones.
  const Distribution& distribution(const std::string& name) const;
  std::vector<std::string> distribution_names() const;
};

// A UserError, naming `source`, if the settings contradict each other (a nest larger than the
// arena, say).
void validate_world_config(const WorldConfig& config, const std::string& source);

}  // namespace forage
