#include "arena/world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "arena/errors.hpp"
#include "arena/seed_layout.hpp"
#include "common/error.hpp"

namespace forage {

namespace {

std::vector<RobotPose> place_on_grid(const WorldConfig& c, int robots) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(robots))));
  const int rows = (robots + columns - 1) / columns;
  const double g = c.start_grid_spacing_m;
  const double x0 = -0.5 * (columns - 1) * g, y0 = 0.5 * (rows - 1) * g;
  if (-x0 + c.robot_radius_m > c.arena_half_m || y0 + c.robot_radius_m > c.arena_half_m) {
    fail("{} robots on a {} m grid do not fit in the arena (arena_half_m = {})", robots, g,
         c.arena_half_m);
  }
  std::vector<RobotPose> poses;
  for (int i = 0; i < robots; ++i) {
    poses.push_back(RobotPose::at({x0 + (i % columns) * g, y0 - (i / columns) * g}, 0.0));
  }
  return poses;
}

}  // namespace

std::vector<RobotPose> place_robots(const WorldConfig& c, int robots, Rng& rng) {
  if (c.start == StartLayout::grid) return place_on_grid(c, robots);
  const double r = c.robot_radius_m;
  // Random sequential placement jams near half coverage; keep the swarm below a third.
  const double needed = 0.5 * std::sqrt(robots * kPi * r * r / (1.0 / 3.0));
  const double half = std::min(std::max(c.start_half_m, needed), c.arena_half_m - r);
  if (needed > c.arena_half_m - r) {
    fail("{} robots do not fit in the arena (arena_half_m = {})", robots, c.arena_half_m);
  }
  std::vector<RobotPose> poses;
  poses.reserve(robots);
  DynamicGrid grid(c.arena_half_m, 2 * r);
  std::vector<Vec2> placed;
  const double lo = -half + r, hi = half - r;
  for (int i = 0; i < robots; ++i) {
    bool ok = false;
    for (int attempt = 0; attempt < c.placement_attempts && !ok; ++attempt) {
      const Vec2 p{rng.uniform(lo, hi), rng.uniform(lo, hi)};
      ok = true;
      grid.for_each_near(p, 2 * r, [&](int j) {
        if (distance2(p, placed[j]) < 4 * r * r) ok = false;
      });
      if (ok) {
        placed.push_back(p);
        poses.push_back(RobotPose::at(p, rng.uniform(-kPi, kPi)));
        grid.rebuild(placed);
      }
    }
    if (!ok) fail("could not place robot {} of {} in the start square", i + 1, robots);
  }
  return poses;
}

World::World(const WorldSetup& s)
    : config_(s.config),
      distribution_(s.distribution),
      sensing_(s.sensing),
      trial_seed_(s.trial_seed),
      pheromones_(s.config->arena_half_m, s.pheromone_decay_per_s, s.config->pheromone_min_weight,
                  s.config->ticks_per_second),
      // Cells twice the widest query (range sensing, or contacts one step apart), so that a
      // look-up visits at most 2 x 2 cells.
      neighbours_(s.config->arena_half_m,
                  2 * std::max(s.config->range_sight_m(),
                               2 * s.config->robot_radius_m +
                                   2 * s.config->max_wheel_speed_mps * s.config->dt_s())),
      near_half_m_(std::max(s.config->range_sight_m(), contact_reach_m(*s.config))) {
  if (!(sensing_.radius_m > 0) || sensing_.period_ticks < 1) {
    fail("seed sensing needs a positive radius and period (got {} m, {} ticks)", sensing_.radius_m,
         sensing_.period_ticks);
  }
  if (s.seeds) {
    seeds_ = *s.seeds;
  } else {
    Rng layout_rng(derive_seed(s.trial_seed, {kTagLayout}));
    seeds_ = place_seeds(*config_, *distribution_, layout_rng);
  }
  seed_state_.assign(seeds_.size(), SeedState::ground);
  seed_grid_ = StaticGrid(config_->arena_half_m, 0.25, seeds_);
  if (s.poses) {
    poses_ = *s.poses;
  } else {
    if (s.robots < 1) fail("the swarm needs at least one robot, got {}", s.robots);
    Rng start_rng(derive_seed(s.trial_seed, {kTagStart}));
    poses_ = place_robots(*config_, s.robots, start_rng);
  }
  const std::size_t n = poses_.size();
  carrying_.assign(n, -1);
  picked_up_.assign(n, 0);
  delivered_.assign(n, 0);
  wheels_.resize(n);
  failure_tick_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    failure_tick_[i] = forage::failure_tick(config_->errors, trial_seed_, static_cast<int>(i),
                                            config_->ticks_per_second);
  }
  odometry_error_.assign(n, Vec2{0.0, 0.0});
  physics_ = make_physics_engine(s.physics, *config_, poses_);
  index_robots();
}

StepContext::StepContext(const World& world) : world_(&world) {
  const std::size_t n = static_cast<std::size_t>(world.robot_count());
  sense_hint_.assign(n, -1);
  lay_hint_.assign(n, -1);
  seed_free_centre_.resize(n);
  seed_free_state_.assign(n, 0);
}

void World::check_context(const StepContext& context) const {
  // Another world's seed-free zones would be wrong here (a World never moves: it cannot be
  // copied or moved, so its address names it).
  if (context.world_ != this) throw std::logic_error("a StepContext made for another world");
}

void World::step(std::span<const RobotCommand> commands, StepContext& context) {
  begin_step(commands, context);
  physics_->step(poses_, wheels_, near_);
  end_step(commands, context);
}

void step_batch(std::span<World* const> worlds, std::span<const uint8_t> active,
                std::span<const RobotCommand> commands, std::span<StepContext> contexts,
                bool arcs_in_lanes, BatchStepScratch& scratch) {
  std::vector<std::size_t>& first = scratch.first;
  first.assign(worlds.size() + 1, 0);
  const World* any = nullptr;
  std::size_t robots = 0;
  for (std::size_t t = 0; t < worlds.size(); ++t) {
    const World& w = *worlds[t];
    first[t + 1] = first[t] + w.poses_.size();
    if (!active[t]) continue;
    robots += w.poses_.size();
    if (!any) any = &w;
    // One arc for every lane: the same wheel separation and tick.
    arcs_in_lanes = arcs_in_lanes && w.physics_->drives_then_settles() &&
                    w.config_->wheel_separation_m == any->config_->wheel_separation_m &&
                    w.config_->ticks_per_second == any->config_->ticks_per_second;
  }
  auto commands_of = [&](std::size_t t) {
    return commands.subspan(first[t], first[t + 1] - first[t]);
  };
  if (!any || !arcs_in_lanes) {  // world by world, as step() alone
    for (std::size_t t = 0; t < worlds.size(); ++t) {
      if (active[t]) worlds[t]->step(commands_of(t), contexts[t]);
    }
    return;
  }
  DriveLanes& lanes = scratch.arcs;
  lanes.resize(robots);
  std::size_t k = 0;
  for (std::size_t t = 0; t < worlds.size(); ++t) {
    if (!active[t]) continue;
    World& w = *worlds[t];
    w.begin_step(commands_of(t), contexts[t]);
    w.physics_->remember_starts(w.poses_);
    for (std::size_t i = 0; i < w.poses_.size(); ++i) lanes.set(k++, w.poses_[i], w.wheels_[i]);
  }
  lanes.drive_all(any->config_->wheel_separation_m, any->config_->dt_s());
  k = 0;
  std::vector<SettleJob>& settling = scratch.settling;
  settling.clear();
  for (std::size_t t = 0; t < worlds.size(); ++t) {
    if (!active[t]) continue;
    World& w = *worlds[t];
    for (RobotPose& p : w.poses_) p = lanes.driven(k++);
    settling.push_back({w.physics_.get(), &w.poses_, &w.near_});
  }
  settle_batch(settling, scratch.settle);
  for (std::size_t t = 0; t < worlds.size(); ++t) {
    if (active[t]) worlds[t]->end_step(commands_of(t), contexts[t]);
  }
}

void World::begin_step(std::span<const RobotCommand> commands, StepContext& context) {
  check_context(context);
  const ErrorModels& errors = config_->errors;
  const double vmax = config_->max_wheel_speed_mps;
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    const RobotCommand& c = commands[i];
    // NaN from a controller must not poison the physics: treat it as "stop".
    auto clamp = [vmax](double v) { return std::isfinite(v) ? std::clamp(v, -vmax, vmax) : 0.0; };
    wheels_[i] = {clamp(c.left_mps), clamp(c.right_mps)};
  }
  if (errors.wheel_noise > 0) add_wheel_noise();
  if (errors.failure_mean_s > 0) stop_failed_robots(context);
  lay_pheromones(commands, context);
  if (errors.odometry_drift > 0) {
    odometry_from_.resize(poses_.size());
    for (std::size_t i = 0; i < poses_.size(); ++i) odometry_from_[i] = poses_[i].position;
  }
}

void World::end_step(std::span<const RobotCommand> commands, StepContext& context) {
  // Pickup is checked on the ticks of the sensing period, counted on the tick the controllers saw.
  const bool pickup_tick = tick_ % sensing_.period_ticks == 0;
  if (config_->errors.odometry_drift > 0) drift_odometry(tick_);
  index_robots();
  ++tick_;
  pick_up_and_deliver(commands, pickup_tick, context);
  pheromones_.expire(tick_);
#if !defined(NDEBUG) || defined(FORAGE_CHECK_INVARIANTS)
  if (!conservation_holds()) throw std::logic_error("seed conservation violated");
#endif
}

void World::add_wheel_noise() {
  const double vmax = config_->max_wheel_speed_mps, s = config_->errors.wheel_noise;
  for (std::size_t i = 0; i < wheels_.size(); ++i) {
    Rng rng = error_stream(trial_seed_, ErrorKind::wheels, static_cast<int>(i), tick_);
    const double left = 1.0 + rng.normal(0.0, s);
    const double right = 1.0 + rng.normal(0.0, s);
    wheels_[i].left_mps = std::clamp(wheels_[i].left_mps * left, -vmax, vmax);
    wheels_[i].right_mps = std::clamp(wheels_[i].right_mps * right, -vmax, vmax);
  }
}

void World::stop_failed_robots(StepContext& context) {
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    if (!stopped(static_cast<int>(i), tick_)) continue;
    wheels_[i] = {0.0, 0.0};
    if (failure_tick_[i] == tick_ && carrying_[i] >= 0) drop_seed(static_cast<int>(i), context);
  }
}

// The seed goes back on the ground where the robot stopped. Seeds then no longer only ever
// disappear, which the seed-free zones rely on: every zone is dropped, to be found anew.
void World::drop_seed(int robot, StepContext& context) {
  const int s = carrying_[robot];
  seeds_[s] = poses_[robot].position;
  seed_state_[s] = SeedState::ground;
  carrying_[robot] = -1;
  ++drops_;
  seed_grid_ = StaticGrid(config_->arena_half_m, 0.25, seeds_);
  for (int k = 0; k < seed_count(); ++k) {
    if (seed_state_[k] != SeedState::ground) seed_grid_.retire(k);
  }
  std::fill(context.seed_free_state_.begin(), context.seed_free_state_.end(), 0);
}

void World::drift_odometry(int64_t tick) {
  const double drift = config_->errors.odometry_drift;
  const double nest2 = config_->nest_radius_m * config_->nest_radius_m;
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    const Vec2 p = poses_[i].position;
    if (p.norm2() <= nest2) {
      odometry_error_[i] = {0.0, 0.0};  // the light above the nest resets the estimate
      continue;
    }
    const double d = std::sqrt(distance2(p, odometry_from_[i]));
    if (d == 0.0) continue;
    Rng rng = error_stream(trial_seed_, ErrorKind::odometry, static_cast<int>(i), tick);
    odometry_error_[i] = odometry_error_[i] + gaussian_offset(rng, drift * std::sqrt(d));
  }
}

Vec2 World::believed_position(int robot) const {
  const ErrorModels& errors = config_->errors;
  Vec2 p = poses_[robot].position + odometry_error_[robot];
  if (errors.position_noise_m > 0) {
    Rng rng = error_stream(trial_seed_, ErrorKind::position, robot, tick_);
    p = p + gaussian_offset(rng, errors.position_noise_m);
  }
  return p;
}

void World::index_robots() {
  // Up to this many robots, testing every pair beats maintaining the grid (forage bench, random
  // walk: 1.25x at 16 robots, 1.3x at 30, 1.7x at 64).
  constexpr std::size_t kPairsUpTo = NeighbourLists::kMaxPairPoints;
  if (poses_.size() <= kPairsUpTo) {
    positions_.resize(poses_.size());
    for (std::size_t i = 0; i < poses_.size(); ++i) positions_[i] = poses_[i].position;
    near_.build_by_pairs(neighbours_.geometry(), positions_, near_half_m_);
    return;
  }
  neighbours_.rebuild(poses_, [](const RobotPose& p) { return p.position; });
  near_.build(neighbours_, poses_.size(), near_half_m_);
}

void World::lay_pheromones(std::span<const RobotCommand> commands, StepContext& context) {
  const WorldConfig& c = *config_;
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    const RobotCommand& command = commands[i];
    if (stopped(static_cast<int>(i), tick_)) continue;
    if (command.lay == LayPheromone::here) {
      const Vec2 p = poses_[i].position;
      const double clearance = c.pheromone_lay_clearance_m;
      bool occupied;
      if (c.pheromone_reinforcement && clearance <= c.pheromone_refresh_radius_m) {
        // The refresh's pass over the markers around p sees those within the clearance too.
        occupied =
            pheromones_.refresh_within(p, c.pheromone_refresh_radius_m, tick_, clearance).any_near;
      } else {
        if (c.pheromone_reinforcement) {
          pheromones_.refresh_within(p, c.pheromone_refresh_radius_m, tick_);
        }
        occupied = pheromones_.any_within(p, clearance, &context.lay_hint_[i]);
      }
      if (!occupied) {
        pheromones_.lay(p, tick_);
        // The robot sits on its new marker: the best hint for its next look-ups.
        context.lay_hint_[i] = context.sense_hint_[i] = pheromones_.laid_total() - 1;
      }
    } else if (command.lay == LayPheromone::at_point && std::isfinite(command.pheromone_point.x) &&
               std::isfinite(command.pheromone_point.y)) {
      pheromones_.lay(command.pheromone_point, tick_);
    }
  }
}

void World::pick_up_and_deliver(std::span<const RobotCommand> commands, bool pickup_tick,
                                StepContext& context) {
  events_.clear();
  const double pick2 = sensing_.radius_m * sensing_.radius_m;
  const double nest2 = config_->nest_radius_m * config_->nest_radius_m;
  const double miss = config_->errors.detection_miss;
  const int64_t tick = tick_ - 1;  // the tick being completed
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    picked_up_[i] = 0;
    delivered_[i] = 0;
    if (stopped(static_cast<int>(i), tick)) continue;
    const Vec2 p = poses_[i].position;
    if (carrying_[i] < 0) {
      if (!pickup_tick || !commands[i].looking) continue;
      if (known_no_seed_within_reach(static_cast<int>(i), context)) continue;
      // The nearest seed on the ground within reach (lowest index on a tie).
      int best = -1;
      double best_d2 = 0.0;
      seed_grid_.for_each_near(p, sensing_.radius_m, [&](int s) {
        if (seed_state_[s] != SeedState::ground) return;
        const double d2 = distance2(p, seeds_[s]);
        if (d2 > pick2) return;
        if (best < 0 || d2 < best_d2 || (d2 == best_d2 && s < best)) {
          best = s;
          best_d2 = d2;
        }
      });
      if (best >= 0 && miss > 0 &&
          error_stream(trial_seed_, ErrorKind::detection, static_cast<int>(i), tick)
              .bernoulli(miss)) {
        continue;  // the robot fails to detect the seed at this check
      }
      if (best >= 0) {
        seed_state_[best] = SeedState::carried;
        seed_grid_.retire(best);
        carrying_[i] = best;
        picked_up_[i] = 1;
        ++pickups_;
        events_.push_back({static_cast<int>(i), best, false});
      }
    } else if (p.norm2() <= nest2) {
      seed_state_[carrying_[i]] = SeedState::delivered;
      events_.push_back({static_cast<int>(i), carrying_[i], true});
      carrying_[i] = -1;
      delivered_[i] = 1;
      ++deliveries_;
      last_delivery_tick_ = tick_;
    }
  }
}

int World::count_seeds_on_ground_within(Vec2 p, double radius) const {
  int n = 0;
  const double r2 = radius * radius;
  seed_grid_.for_each_near(p, radius, [&](int s) {
    if (seed_state_[s] == SeedState::ground && distance2(p, seeds_[s]) <= r2) ++n;
  });
  return n;
}

// Seeds on the ground only ever disappear, so a robot that found none within pickup radius plus
// a margin of some point knows there is none within pickup radius of wherever it is while it
// stays within the margin of that point (the 1e-6 m spare covers the rounding of the distance
// tests): most ticks then need no look-up (the inline known_no_seed_within_reach). Here the
// robot has left its zone, or has none: it looks for a new one around it, unless it is still
// waiting after a failed look (near seeds, where the wider look-up keeps failing, it is retried
// only every few ticks).
bool World::found_seed_free_zone(int i, StepContext& context) const {
  constexpr double kSpare = 1e-6;
  constexpr int kRetryTicks = 8;
  const Vec2 p = poses_[i].position;
  int& state = context.seed_free_state_[i];
  if (state > 0 || ++state > 0) {  // invalid now, or its wait is over: try a new point
    if (!any_seed_on_ground_within(p, sensing_.radius_m + kSeedFreeMargin + kSpare)) {
      context.seed_free_centre_[i] = p;
      state = 1;
      return true;
    }
    state = -kRetryTicks;
  }
  return false;
}

bool World::any_seed_on_ground_within(Vec2 p, double radius) const {
  const double r2 = radius * radius;
  return seed_grid_.find_near(p, radius, [&](int s) {
    return seed_state_[s] == SeedState::ground && distance2(p, seeds_[s]) <= r2;
  });
}

bool World::conservation_holds() const {
  int ground = 0, carried = 0, delivered = 0;
  for (SeedState s : seed_state_) {
    ground += s == SeedState::ground;
    carried += s == SeedState::carried;
    delivered += s == SeedState::delivered;
  }
  const int held = static_cast<int>(
      std::count_if(carrying_.begin(), carrying_.end(), [](int s) { return s >= 0; }));
  return ground + carried + delivered == seed_count() && carried == held &&
         delivered == deliveries_ && carried + delivered + drops_ == pickups_;
}

}  // namespace forage
