#pragma once
// The DDSA planner (SPEC 4): robot i of N gets a square spiral centred on the nest, as a list of
// waypoints. A pure function of its arguments, so plans can be checked by hand and shared.
#include <vector>

#include "arena/geometry.hpp"

namespace forage {

struct SpiralSpec {
  int robot = 1;             // i, 1..swarm
  int swarm = 1;             // N
  double gap_m = 0.16;       // g: the distance between neighbouring rings (of any robots)
  double area_half_m = 4.9;  // the foraging area is the square +/- area_half_m
  int max_circuits = 0;      // 0: until the robot's rings leave the area
  // Waypoints outside the area: left out (false), or moved onto its edge (true: the IROS 2016
  // code's robots then run along the walls; consecutive repeats are merged).
  bool clamp_outside = false;
};

// The nest centre (the origin), then circuits j = 0, 1, ... of four legs (north, east, south,
// west), each leg of n steps of g, one waypoint per step:
//   n_north(0) = n_east(0) = i,  n_north(j) = n_east(j) = 2i + (2j - 1) N  (j >= 1),
//   n_south(j) = n_west(j) = 2i + 2jN,
// so circuit j closes the ring of half-width (i + jN) g. Waypoints outside the area are left
// out (or clamped onto its edge) while the geometry carries on, and the plan ends before the
// first circuit with no waypoint inside (or after max_circuits). Invalid arguments are a
// UserError.
std::vector<Vec2> plan_spiral(const SpiralSpec& spec);

}  // namespace forage
