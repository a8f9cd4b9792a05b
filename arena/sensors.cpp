// The robots' sensors (SPEC 2): light eyes, range detectors, compass, holding, seed here,
// pheromone here and the bias, plus the localisation CPFA and DDSA assume.
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "arena/errors.hpp"
#include "arena/sensor_lanes.hpp"
#include "arena/world.hpp"
#include "common/multiversion.hpp"

namespace forage {
namespace {

// The proximity rays' directions in the robot's frame: ray k at 15 k degrees, counterclockwise.
// Stored by coordinate, so that a loop over the rays loads them as vectors.
struct Rays {
  double x[kProximityRays], y[kProximityRays];
  Rays() {
    for (int k = 0; k < kProximityRays; ++k) {
      const Vec2 u = unit(2 * kPi * k / kProximityRays);
      x[k] = u.x;
      y[k] = u.y;
    }
  }
  Vec2 dir(int k) const { return {x[k], y[k]}; }
};
const Rays kRays;

float pm1(bool b) {
  return b ? 1.0f : -1.0f;
}

// A range detector's or proximity ray's reading of the nearest thing at `gap` from the body.
double reading_at(double gap, double reach) {
  return gap < reach ? 1.0 - gap / reach : 0.0;
}

// Whether a robot at p may see a wall (range reach beyond its body); most robots cannot.
bool near_a_wall(const WorldConfig& c, Vec2 p) {
  const double far = c.arena_half_m - c.robot_radius_m - c.range_reach_m;
  return std::abs(p.x) > far || std::abs(p.y) > far;
}

// The sensors whose kernels run over lanes of robots (arena/sensor_lanes.hpp), and those kernels
// for the sensors asked for, over the robots staged.
constexpr unsigned kLaneSensors = kSenseLight | kSenseRange;
void sense_lanes(unsigned sensors, const WorldConfig& c, SensorLanes& lanes) {
  if (sensors & kSenseLight) lanes.sense_light(c.light_height_m);
  if (sensors & kSenseRange) lanes.sense_walls(c.robot_radius_m, c.range_reach_m);
}

}  // namespace

void World::stage_lanes(SensorLanes& lanes, std::size_t first) const {
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    lanes.set(first + i, poses_[i], config_->arena_half_m);
  }
}

void World::observe(unsigned sensors, std::span<RobotObservation> out, StepContext& context) const {
  check_context(context);
  if (sensors & kLaneSensors) {
    context.lanes_.resize(poses_.size());
    stage_lanes(context.lanes_, 0);
    sense_lanes(sensors, *config_, context.lanes_);
  }
  observe_staged(sensors, out, context, context.lanes_, 0);
}

void observe_batch(std::span<const World* const> worlds, std::span<const uint8_t> active,
                   unsigned sensors, std::span<RobotObservation> out,
                   std::span<StepContext> contexts, SensorLanes& lanes) {
  std::size_t robots = 0, staged = 0;
  const WorldConfig& first = worlds.front()->config();
  for (std::size_t t = 0; t < worlds.size(); ++t) {
    worlds[t]->check_context(contexts[t]);
    const WorldConfig& c = worlds[t]->config();
    if (c.light_height_m != first.light_height_m || c.robot_radius_m != first.robot_radius_m ||
        c.range_reach_m != first.range_reach_m) {
      throw std::logic_error("observe_batch: the worlds' lights or range sensors differ");
    }
    if (active[t]) robots += static_cast<std::size_t>(worlds[t]->robot_count());
  }
  if (robots == 0) return;
  if (sensors & kLaneSensors) {
    lanes.resize(robots);
    for (std::size_t t = 0; t < worlds.size(); ++t) {
      if (!active[t]) continue;
      worlds[t]->stage_lanes(lanes, staged);
      staged += static_cast<std::size_t>(worlds[t]->robot_count());
    }
    sense_lanes(sensors, first, lanes);
  }
  std::size_t at = 0;  // where world t's observations start
  staged = 0;
  for (std::size_t t = 0; t < worlds.size(); ++t) {
    const auto n = static_cast<std::size_t>(worlds[t]->robot_count());
    if (active[t]) {
      worlds[t]->observe_staged(sensors, out.subspan(at, n), contexts[t], lanes, staged);
      staged += n;
    }
    at += n;
  }
}

FORAGE_MULTIVERSION void World::observe_staged(unsigned sensors, std::span<RobotObservation> out,
                                               StepContext& context, const SensorLanes& lanes,
                                               std::size_t first) const {
  const WorldConfig& c = *config_;
  const std::size_t n = poses_.size();
  const bool localisation_error = c.errors.position_noise_m > 0 || c.errors.odometry_drift > 0;
  for (std::size_t i = 0; i < n; ++i) {
    RobotObservation& o = out[i];
    const RobotPose& pose = poses_[i];
    o.position = localisation_error ? believed_position(static_cast<int>(i)) : pose.position;
    o.heading_rad = pose.heading_rad;
    o.facing = pose.facing;
    o.holding = carrying_[i] >= 0;
    o.picked_up = picked_up_[i] != 0;
    o.delivered = delivered_[i] != 0;
    o.inputs.fill(0.0f);
    o.inputs[kInBias] = 1.0f;
    if (sensors & kSenseLight) {
      for (int e = 0; e < 4; ++e) o.inputs[kInLightFront + e] = lanes.light_reading(e, first + i);
    }
    if (sensors & kSenseRange) {
      if (sensors & kSenseObstacle) {
        sense_range<true, true>(static_cast<int>(i), o, lanes, first + i);
      } else {
        sense_range<true, false>(static_cast<int>(i), o, lanes, first + i);
      }
    } else if (sensors & kSenseObstacle) {
      sense_range<false, true>(static_cast<int>(i), o, lanes, first + i);
    }
    if (c.errors.sensor_noise > 0) add_sensor_noise(sensors, static_cast<int>(i), o);
    if (sensors & kSenseProximity) sense_proximity(static_cast<int>(i), o);
    if (sensors & kSenseCompass) {
      const double s = pose.facing.y, co = pose.facing.x;
      o.inputs[kInCompassNorth] = static_cast<float>(std::max(0.0, s));
      o.inputs[kInCompassSouth] = static_cast<float>(std::max(0.0, -s));
      o.inputs[kInCompassEast] = static_cast<float>(std::max(0.0, co));
      o.inputs[kInCompassWest] = static_cast<float>(std::max(0.0, -co));
    }
    if (sensors & kSenseHolding) o.inputs[kInHolding] = pm1(o.holding);
    if (sensors & kSenseSeedHere) {
      o.inputs[kInSeedHere] = pm1(!known_no_seed_within_reach(static_cast<int>(i), context) &&
                                  any_seed_on_ground_within(pose.position, sensing_.radius_m));
    }
    if (sensors & kSensePheromone) {
      o.inputs[kInPheromoneHere] = pm1(pheromones_.any_within(
          pose.position, c.pheromone_sense_radius_m, &context.sense_hint_[i]));
    }
  }
}

// Sensor noise on the light and range inputs asked for (the readings NeatFA's network sees).
void World::add_sensor_noise(unsigned sensors, int robot, RobotObservation& o) const {
  Rng rng = error_stream(trial_seed_, ErrorKind::sensors, robot, tick_);
  const double s = config_->errors.sensor_noise;
  auto add = [&](int first) {
    for (int k = first; k < first + 4; ++k) {
      o.inputs[k] = static_cast<float>(std::clamp(o.inputs[k] + rng.normal(0.0, s), 0.0, 1.0));
    }
  };
  if (sensors & kSenseLight) add(kInLightFront);
  if (sensors & kSenseRange) add(kInRangeFront);
}

// Range detectors: four 90-degree sectors seeing robots and walls up to range_reach_m beyond
// the body; reading 1 - gap / reach. A robot is seen in the sector holding the bearing of its
// centre, at the gap between the two bodies. A wall is seen along the sector's ray closest to
// the wall's normal, at the gap along that ray (the lanes' SenseWalls). With `sectors` the four
// readings are set, with `nearest` the nearest obstacle (obstacle_gap_m, obstacle_direction).
template <bool sectors, bool nearest>
void World::sense_range(int i, RobotObservation& o, const SensorLanes& lanes,
                        std::size_t lane) const {
  const WorldConfig& c = *config_;
  const double r = c.robot_radius_m;
  const double reach = c.range_reach_m;
  const RobotPose& pose = poses_[i];
  double gap[4];
  for (int s = 0; s < 4; ++s) gap[s] = sectors ? lanes.wall_gap_in(s, lane) : reach;
  if (nearest) o.obstacle_gap_m = std::numeric_limits<double>::infinity();
  // Robots: classify by the bearing of their centre without trigonometry, in the robot's frame
  // (ahead, to the left); the nearest one's bearing is computed once at the end. A sector's
  // reading is the least gap of its robots: every robot in sight is taken into all four minima,
  // its own sector's chosen by a select, so that the gaps stay in registers (an indexed update
  // waited on its last store; 1-2 % of a NeatFA robot-tick). The gap is non-decreasing in the
  // squared distance, so for the nearest obstacle a robot farther than the nearest one so far
  // cannot change it, and its square root is skipped.
  const Vec2 dir = pose.facing;
  const double seen = c.range_sight_m();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec2 nearest_robot_rel{0.0, 0.0};
  double nearest_robot_gap = kInf, nearest_d2 = kInf;
  auto gap_at = [r](double d2) { return std::max(0.0, std::sqrt(d2) - 2 * r); };
  for (const int j : near_.of(static_cast<std::size_t>(i))) {
    const Vec2 d = poses_[j].position - pose.position;
    const double d2 = d.norm2();
    if (!(d2 < seen * seen)) continue;  // NaN too, which no minimum below may take
    const double ahead = d.x * dir.x + d.y * dir.y;
    const double left = dir.x * d.y - dir.y * d.x;
    if (sectors) {
      const int s =
          ahead >= std::abs(left) ? 0 : (-ahead > std::abs(left) ? 2 : (left > 0 ? 1 : 3));
      const double g = gap_at(d2);
      for (int k = 0; k < 4; ++k) gap[k] = k == s ? std::min(gap[k], g) : gap[k];
    }
    if (nearest && d2 <= nearest_d2) {
      nearest_d2 = d2;
      const double g = gap_at(d2);
      if (g < nearest_robot_gap) {
        nearest_robot_gap = g;
        nearest_robot_rel = {ahead, left};
      }
    }
  }
  if (nearest && nearest_robot_gap < reach) {
    o.obstacle_gap_m = nearest_robot_gap;
    o.obstacle_direction = nearest_robot_rel;
  }
  // Walls, for the nearest obstacle.
  const std::array<double, 4> wall_dist = wall_distances(c.arena_half_m, pose.position);
  const bool near_wall = nearest && near_a_wall(c, pose.position);
  for (int w = 0; near_wall && w < 4; ++w) {
    const double dist = wall_dist[w];
    if (dist - r < reach && dist - r < o.obstacle_gap_m) {
      o.obstacle_gap_m = std::max(0.0, dist - r);
      o.obstacle_direction = unit(wrap_angle(w * 0.5 * kPi - pose.heading_rad));
    }
  }
  for (int s = 0; sectors && s < 4; ++s) {
    o.inputs[kInRangeFront + s] = static_cast<float>(reading_at(gap[s], reach));
  }
}

}  // namespace forage

namespace forage {

// Each ray starts at the body's surface and sees up to range_reach_m beyond it: a robot where
// the ray meets its disc, a wall where the ray crosses it. A ray reads 1 - gap / reach for the
// nearest thing it meets, 0 for nothing.
FORAGE_MULTIVERSION void World::sense_proximity(int i, RobotObservation& o) const {
  const WorldConfig& c = *config_;
  const double r = c.robot_radius_m, reach = c.range_reach_m;
  const RobotPose& pose = poses_[i];
  const Vec2 f = pose.facing;
  double robot_gap[kProximityRays], wall_gap[kProximityRays];
  std::fill(std::begin(robot_gap), std::end(robot_gap), reach);
  const double seen = c.range_sight_m();
  bool in_sight = false;  // a robot within sight
  for (const int j : near_.of(static_cast<std::size_t>(i))) {
    const Vec2 d = poses_[j].position - pose.position;
    if (d.norm2() >= seen * seen) continue;
    in_sight = true;
    const Vec2 rel{d.x * f.x + d.y * f.y, f.x * d.y - f.y * d.x};  // ahead, to the left
    // Every ray at once, without branches, so that the loop vectorises: a ray that misses
    // offers `reach`, which changes nothing (every gap is at most reach).
    for (int k = 0; k < kProximityRays; ++k) {
      const double along = kRays.x[k] * rel.x + kRays.y[k] * rel.y;
      const double across = kRays.x[k] * rel.y - kRays.y[k] * rel.x;
      const bool hit = (along > 0) & (std::abs(across) < r);
      const double chord = std::sqrt(std::max(0.0, r * r - across * across));
      const double gap = std::max(0.0, along - chord - r);
      robot_gap[k] = std::min(robot_gap[k], hit ? gap : reach);
    }
  }
  int robot_rays = 0;  // rays meeting a robot within reach (counted: the loop vectorises)
  if (in_sight) {
    for (int k = 0; k < kProximityRays; ++k) robot_rays += robot_gap[k] < reach;
  }
  const bool walls = sense_wall_rays(pose, wall_gap);
  o.proximity_resultant = o.proximity_robots = {0.0, 0.0};
  if (robot_rays == 0 && !walls) return;
  // The readings; the divisions vectorise. Without a wall in reach both sets are the robots'.
  double reading[kProximityRays], robot_reading[kProximityRays];  // 0 for nothing seen
  for (int k = 0; k < kProximityRays; ++k) robot_reading[k] = reading_at(robot_gap[k], reach);
  if (walls) {
    for (int k = 0; k < kProximityRays; ++k) {
      reading[k] = reading_at(std::min(robot_gap[k], wall_gap[k]), reach);
    }
  }
  // Summed in ray order over the rays that read anything, in registers rather than through `o`.
  auto sum = [](const double* reading) {
    Vec2 total{0.0, 0.0};
    for (int k = 0; k < kProximityRays; ++k) {
      if (reading[k] != 0.0) total = total + reading[k] * kRays.dir(k);
    }
    return total;
  };
  const Vec2 robots = sum(robot_reading);
  const Vec2 all = walls ? sum(reading) : robots;
  o.proximity_resultant = all;
  o.proximity_robots = robots;
}

// The proximity rays' gaps to the walls (reach where a ray meets none within reach); returns
// whether any ray meets one (without, `wall_gap` may be left unset). Only the walls within reach of
// the body are crossed: a farther wall's crossing is at least its distance along the normal (up to
// a rounding of the ray's direction, far inside the 1e-9 m margin), so it can neither be a ray's
// nearest crossing within reach nor change one. The crossings computed are the same divisions as
// over every wall, so the gaps are the same bits.
FORAGE_MULTIVERSION bool World::sense_wall_rays(const RobotPose& pose,
                                                double (&wall_gap)[kProximityRays]) const {
  const WorldConfig& c = *config_;
  const double r = c.robot_radius_m, reach = c.range_reach_m, h = c.arena_half_m;
  const Vec2 p = pose.position, f = pose.facing;
  if (!near_a_wall(c, p)) return false;
  // The rays in the world frame, and each ray's nearest crossing of a wall within reach: one
  // loop over the rays per such wall, without branches, so that the divisions vectorise (a
  // ray pointing away from the wall takes the select's other side).
  double wx[kProximityRays], wy[kProximityRays], t[kProximityRays];
  for (int k = 0; k < kProximityRays; ++k) {
    wx[k] = f.x * kRays.x[k] - f.y * kRays.y[k];
    wy[k] = f.x * kRays.y[k] + f.y * kRays.x[k];
    t[k] = std::numeric_limits<double>::infinity();
  }
  const double beyond = reach + r + 1e-9;  // a wall farther than this is out of every ray's reach
  auto cross = [&t](const double(&w)[kProximityRays], double offset, bool positive) {
    for (int k = 0; k < kProximityRays; ++k) {
      const double crossing = offset / w[k];
      const bool toward = positive ? w[k] > 0 : w[k] < 0;
      t[k] = std::min(t[k], toward ? crossing : std::numeric_limits<double>::infinity());
    }
  };
  if (h - p.x < beyond) cross(wx, h - p.x, true);    // east
  if (h + p.x < beyond) cross(wx, -h - p.x, false);  // west
  if (h - p.y < beyond) cross(wy, h - p.y, true);    // north
  if (h + p.y < beyond) cross(wy, -h - p.y, false);  // south
  int seen = 0;
  for (int k = 0; k < kProximityRays; ++k) {
    const double gap = t[k] - r;
    seen += gap < reach;
    wall_gap[k] = gap < reach ? std::max(0.0, gap) : reach;
  }
  return seen > 0;
}

}  // namespace forage
