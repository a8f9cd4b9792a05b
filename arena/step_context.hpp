#pragma once
// The look-up caches and scratch that World::observe() and World::step() carry from call to
// call, kept beside the World (as Box2D keeps its b2StepContext beside b2World) so that the
// World holds only the trial's state and observe() is const. None of them changes an answer: a
// fresh context gives the same observations and steps as a used one, only with more look-ups.
// A context is made for one world; observe() and step() refuse another world's.
#include <cstdint>
#include <vector>

#include "arena/geometry.hpp"
#include "arena/sensor_lanes.hpp"

namespace forage {

class World;

class StepContext {
 public:
  explicit StepContext(const World& world);

 private:
  friend class World;
  const World* world_;
  // Per robot, the pheromone marker its last "pheromone here" sensing and its last
  // lay-clearance check found: PheromoneField::any_within hints.
  std::vector<int64_t> sense_hint_, lay_hint_;
  // Per robot, a point around which no seed lay on the ground within pickup radius + a margin
  // when last looked (World::known_no_seed_within_reach), and whether it is valid (> 0) or how
  // many ticks to wait before trying to find one again (<= 0).
  std::vector<Vec2> seed_free_centre_;
  std::vector<int> seed_free_state_;
  // observe()'s scratch for the lane sensors: this world's robots in the kernels' lanes.
  SensorLanes lanes_;
};

}  // namespace forage
