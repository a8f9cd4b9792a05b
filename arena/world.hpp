#pragma once
// The mutable state of one trial: robots, seeds, pheromones, scores and the clock. The world
// configuration is the immutable model that many worlds share; a World is created per trial
// from (config, distribution, swarm size, trial seed) and advanced one tick at a time.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "arena/config.hpp"
#include "arena/contact_lanes.hpp"
#include "arena/drive_lanes.hpp"
#include "arena/observation.hpp"
#include "arena/pheromones.hpp"
#include "arena/physics.hpp"
#include "arena/spatial_grid.hpp"
#include "arena/step_context.hpp"
#include "common/rng.hpp"

namespace forage {

enum class SeedState : uint8_t { ground, carried, delivered };

struct SeedEvent {
  int robot;
  int seed;
  bool delivery;  // false: pickup
};

// How robots sense seeds to pick up (SPEC 1): a seed whose centre lies within radius_m of the
// robot's centre, checked on ticks that are multiples of period_ticks, and only while the robot's
// command says it is looking.
struct SeedSensing {
  double radius_m = 0.09;
  int period_ticks = 1;
};

struct WorldSetup {
  const WorldConfig* config = nullptr;
  const Distribution* distribution = nullptr;
  int robots = 1;
  uint64_t trial_seed = 0;  // the environment: seed layout and start poses
  PhysicsKind physics = PhysicsKind::kinematic;
  double pheromone_decay_per_s = 0.0382;
  SeedSensing sensing;  // see seed_sensing_for() in controller.hpp
  // Scripted worlds (tests, hand-made scenes): given seeds and start poses replace the drawn
  // ones. The robot count is then poses->size().
  const std::vector<Vec2>* seeds = nullptr;
  const std::vector<RobotPose>* poses = nullptr;
};

// step_batch's scratch, kept from tick to tick.
struct BatchStepScratch {
  DriveLanes arcs;
  std::vector<SettleJob> settling;
  SettleBatchScratch settle;
  std::vector<std::size_t> first;  // where each world's commands start
};

class World {
 public:
  explicit World(const WorldSetup& setup);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Fills one observation per robot with the requested sensor groups (SensorGroup flags).
  // `context` (made for this world) carries the look-up caches from call to call.
  void observe(unsigned sensors, std::span<RobotObservation> out, StepContext& context) const;
  friend void observe_batch(std::span<const World* const> worlds, std::span<const uint8_t> active,
                            unsigned sensors, std::span<RobotObservation> out,
                            std::span<StepContext> contexts, SensorLanes& lanes);
  // Advances one tick: lays pheromones, moves robots, then pickups, deliveries and decay.
  void step(std::span<const RobotCommand> commands, StepContext& context);
  // step() of every active world of a lockstep batch (commands: robot_count() a world, in the
  // worlds' order, as observe_batch's observations; contexts: one a world), with the same
  // results. With `arcs_in_lanes`, the kinematic robots' arcs of the whole batch are computed in
  // one pass of lanes (DriveLanes), and their motor-held contacts cut in lanes across the worlds
  // (settle_batch).
  friend void step_batch(std::span<World* const> worlds, std::span<const uint8_t> active,
                         std::span<const RobotCommand> commands, std::span<StepContext> contexts,
                         bool arcs_in_lanes, BatchStepScratch& scratch);

  // Every seed delivered (the trial may end early).
  bool all_delivered() const { return deliveries_ == seed_count(); }

  // Queries a localised controller may make of the world.
  int count_seeds_on_ground_within(Vec2 p, double radius) const;
  // A robot's own seed sensor: the seeds on the ground within `radius` of where it really is
  // (whatever it believes, ErrorModels).
  int count_seeds_on_ground_around(int robot, double radius) const {
    return count_seeds_on_ground_within(poses_[robot].position, radius);
  }
  bool any_seed_on_ground_within(Vec2 p, double radius) const;
  const PheromoneField& pheromones() const { return pheromones_; }

  const WorldConfig& config() const { return *config_; }
  const SeedSensing& seed_sensing() const { return sensing_; }
  const Distribution& distribution() const { return *distribution_; }
  int64_t tick() const { return tick_; }
  int robot_count() const { return static_cast<int>(poses_.size()); }
  int seed_count() const { return static_cast<int>(seeds_.size()); }
  const std::vector<RobotPose>& poses() const { return poses_; }
  const std::vector<Vec2>& seed_positions() const { return seeds_; }
  SeedState seed_state(int s) const { return seed_state_[s]; }
  int carried_seed(int robot) const { return carrying_[robot]; }  // -1 if none
  std::span<const SeedEvent> events_this_tick() const { return events_; }
  int pickups() const { return pickups_; }
  int deliveries() const { return deliveries_; }
  int carried_count() const { return pickups_ - deliveries_; }
  int64_t last_delivery_tick() const { return last_delivery_tick_; }
  // Robot failure (ErrorModels::failure_mean_s): the tick from which the robot is stopped for
  // good (kNeverFails: never), and whether a completed tick has stopped it.
  int64_t failure_tick(int robot) const { return failure_tick_[robot]; }
  bool failed(int robot) const { return failure_tick_[robot] < tick_; }
  // Seeds dropped by failing robots (back on the ground where each robot stopped).
  int drops() const { return drops_; }
  // Where the robot believes it is this tick: its position with the localisation errors of
  // ErrorModels (the position itself without them). Only observations carry it.
  Vec2 believed_position(int robot) const;
  // Fitness of SPEC 1: 1 per pickup + 2 per delivery.
  double fitness() const { return pickups_ + 2.0 * deliveries_; }
  // seeds on the ground + carried + delivered == all seeds (checked each tick in debug builds).
  bool conservation_holds() const;

 private:
  void check_context(const StepContext& context) const;
  // observe() in two parts: this world's robots into the sensor kernels' lanes from `first` on;
  // then everything, the light eyes and the range sectors' walls read from those lanes (after
  // SensorLanes::sense_light and sense_walls).
  void stage_lanes(SensorLanes& lanes, std::size_t first) const;
  void observe_staged(unsigned sensors, std::span<RobotObservation> out, StepContext& context,
                      const SensorLanes& lanes, std::size_t first) const;
  // step() in two parts, before and after the physics (which leaves the clock alone).
  void begin_step(std::span<const RobotCommand> commands, StepContext& context);
  void end_step(std::span<const RobotCommand> commands, StepContext& context);
  bool stopped(int robot, int64_t tick) const { return failure_tick_[robot] <= tick; }
  // The error models' parts of a tick (each called only when its model is on).
  void add_wheel_noise();
  void stop_failed_robots(StepContext& context);
  void drop_seed(int robot, StepContext& context);
  void drift_odometry(int64_t tick);
  void add_sensor_noise(unsigned sensors, int robot, RobotObservation& o) const;
  void pick_up_and_deliver(std::span<const RobotCommand> commands, bool pickup_tick,
                           StepContext& context);
  void lay_pheromones(std::span<const RobotCommand> commands, StepContext& context);
  // Whether no ground seed lies within pickup reach of the robot, as far as its seed-free zone
  // in `context` tells: inline while it stays in the zone, which is most ticks.
  bool known_no_seed_within_reach(int robot, StepContext& context) const {
    return (context.seed_free_state_[robot] > 0 &&
            distance2(poses_[robot].position, context.seed_free_centre_[robot]) <=
                kSeedFreeMargin * kSeedFreeMargin) ||
           found_seed_free_zone(robot, context);
  }
  bool found_seed_free_zone(int robot, StepContext& context) const;
  void index_robots();
  // With `sectors` the four range readings (the walls' gaps from lane `lane` of `lanes`, after
  // sense_walls), with `nearest` the nearest obstacle; each combination compiled on its own, so
  // that neither carries the other's work.
  template <bool sectors, bool nearest>
  void sense_range(int robot, RobotObservation& o, const SensorLanes& lanes,
                   std::size_t lane) const;

  void sense_proximity(int robot, RobotObservation& o) const;
  bool sense_wall_rays(const RobotPose& pose, double (&wall_gap)[kProximityRays]) const;

  static constexpr double kSeedFreeMargin = 0.15;  // how far a robot may move in its zone

  const WorldConfig* config_;
  const Distribution* distribution_;
  SeedSensing sensing_;
  uint64_t trial_seed_;
  std::vector<Vec2> seeds_;
  std::vector<SeedState> seed_state_;
  StaticGrid seed_grid_;
  std::vector<RobotPose> poses_;
  std::vector<int> carrying_;
  std::vector<uint8_t> picked_up_;
  std::vector<uint8_t> delivered_;
  std::vector<WheelSpeeds> wheels_;
  std::vector<int64_t> failure_tick_;
  std::vector<Vec2> odometry_error_;  // believed minus true position, from the drift
  std::vector<Vec2> odometry_from_;   // positions before the tick's motion (with a drift)
  std::vector<SeedEvent> events_;
  PheromoneField pheromones_;
  std::unique_ptr<PhysicsEngine> physics_;
  // The robots' positions at the start of the tick, and each robot's neighbours in it: the
  // range sensors' look-up and the kinematic engine's broad phase. Rebuilt once per tick, after
  // the robots move.
  DynamicGrid neighbours_;       // used for large swarms only, and its geometry for all
  std::vector<Vec2> positions_;  // small swarms: the robots' positions, for the pair test
  NeighbourLists near_;
  double near_half_m_;
  int64_t tick_ = 0;
  int pickups_ = 0;
  int deliveries_ = 0;
  int64_t last_delivery_tick_ = -1;
  int drops_ = 0;
};

// observe() of every active world of a lockstep batch (out and contexts: robot_count() a world,
// in the worlds' order; an inactive world's part is left alone): the same observations, with the
// light eyes and the range sectors' walls of the whole batch's robots in one pass of each
// kernel. `lanes` is scratch.
void observe_batch(std::span<const World* const> worlds, std::span<const uint8_t> active,
                   unsigned sensors, std::span<RobotObservation> out,
                   std::span<StepContext> contexts, SensorLanes& lanes);

void step_batch(std::span<World* const> worlds, std::span<const uint8_t> active,
                std::span<const RobotCommand> commands, std::span<StepContext> contexts,
                bool arcs_in_lanes, BatchStepScratch& scratch);

// Start poses (SPEC 1). `square`: uniform in the start square, not overlapping, random headings;
// the square grows when the swarm would cover more than a third of it (a large swarm). `grid`:
// rows of ceil(sqrt(robots)) robots start_grid_spacing_m apart, centred on the nest, facing east.
std::vector<RobotPose> place_robots(const WorldConfig& config, int robots, Rng& rng);

}  // namespace forage
