#pragma once
// What a robot senses (SPEC 2) and what it may do. The arena computes only the sensor groups a
// controller asks for.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "arena/geometry.hpp"
#include "common/portable_math.hpp"

namespace forage {

// Sensor groups, as bit flags.
enum SensorGroup : unsigned {
  kSenseLight = 1u << 0,      // inputs 1-4
  kSenseRange = 1u << 1,      // inputs 5-8
  kSenseCompass = 1u << 2,    // inputs 9-12
  kSenseHolding = 1u << 3,    // input 13
  kSenseSeedHere = 1u << 4,   // input 14
  kSensePheromone = 1u << 5,  // input 15
  kSenseAll = (1u << 6) - 1,  // the six NeatFA input groups
  // The nearest obstacle (obstacle_gap_m, obstacle_direction), by the range detectors: all that
  // obstacle avoidance needs. Asked for on its own, since the sector readings do not need it.
  kSenseObstacle = 1u << 6,
  // The originals' 24 proximity rays, 15 degrees apart, each reading 1 - gap / range reach
  // along the ray (SPEC 3): their resultant (proximity_resultant) for obstacle avoidance.
  kSenseProximity = 1u << 7,
};

inline constexpr int kProximityRays = 24;

// Indices of the 16 NeatFA inputs, in the paper's order.
enum NeatInput : int {
  kInLightFront = 0,
  kInLightLeft,
  kInLightBack,
  kInLightRight,
  kInRangeFront,
  kInRangeLeft,
  kInRangeBack,
  kInRangeRight,
  kInCompassNorth,
  kInCompassSouth,
  kInCompassEast,
  kInCompassWest,
  kInHolding,
  kInSeedHere,
  kInPheromoneHere,
  kInBias,
  kNeatInputCount
};

struct RobotObservation {
  std::array<float, kNeatInputCount> inputs{};  // groups not asked for stay 0 (bias is 1)
  // Localisation, for the algorithms that assume it (CPFA, DDSA): always filled.
  Vec2 position;
  double heading_rad = 0.0;
  Vec2 facing{1.0, 0.0};  // unit vector of the heading
  bool holding = false;
  bool picked_up = false;  // a seed was picked up during the previous tick
  bool delivered = false;  // a seed was delivered during the previous tick
  // The nearest robot or wall within range reach (kSenseObstacle): gap from this
  // robot's body to the obstacle's surface, and its direction in the robot's frame (x ahead, y to
  // the left; not normalised), from which the bearing follows (left positive).
  double obstacle_gap_m = std::numeric_limits<double>::infinity();
  Vec2 obstacle_direction{1.0, 0.0};
  double obstacle_bearing_rad() const {
    return pmath::atan2(obstacle_direction.y, obstacle_direction.x);
  }
  // kSenseProximity: the sum of the 24 rays' readings times their directions, in the robot's
  // frame (x ahead, y to the left); and the same sum over the rays' robot sightings alone (walls
  // left out), for a target next to a wall.
  Vec2 proximity_resultant{0.0, 0.0};
  Vec2 proximity_robots{0.0, 0.0};
};

enum class LayPheromone : uint8_t {
  no,
  here,      // at the robot's position, only if no marker lies within the lay clearance
  at_point,  // at `pheromone_point` (a localised robot marking a remembered site)
};

struct RobotCommand {
  double left_mps = 0.0;  // clamped to +/- the maximum wheel speed
  double right_mps = 0.0;
  LayPheromone lay = LayPheromone::no;
  Vec2 pheromone_point;
  // Whether the robot looks for seeds this tick: the arena picks one up only then (SPEC 1: the
  // controller's own rule; CPFA only while searching, DDSA only on its spiral).
  bool looking = true;
};

}  // namespace forage
