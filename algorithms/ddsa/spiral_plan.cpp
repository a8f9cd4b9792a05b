#include "algorithms/ddsa/spiral_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/error.hpp"

namespace forage {

std::vector<Vec2> plan_spiral(const SpiralSpec& s) {
  if (s.swarm < 1 || s.robot < 1 || s.robot > s.swarm) {
    fail("spiral plan: robot {} of a swarm of {} (robots are numbered 1..N)", s.robot, s.swarm);
  }
  if (!(s.gap_m > 0) || !(s.area_half_m > 0) || s.max_circuits < 0) {
    fail("spiral plan: the gap ({}) and area ({}) must be positive, circuits ({}) not negative",
         s.gap_m, s.area_half_m, s.max_circuits);
  }
  if (s.clamp_outside && s.max_circuits == 0) {
    fail("spiral plan: clamping waypoints onto the area needs a number of circuits");
  }
  // Each waypoint is the previous planned one moved by one step of g. Positions are kept in
  // whole steps and scaled on output, so that no rounding accumulates along a long plan and
  // every robot's rings stay exactly on the shared lattice of g.
  const double bound = s.area_half_m + 1e-9 * s.gap_m;  // a lattice point on the edge is inside
  int64_t x = 0, y = 0;
  std::vector<Vec2> plan{{0.0, 0.0}};
  std::size_t inside = 0;  // waypoints that lay inside the area, clamped ones not counted
  auto leg = [&](int dx, int dy, int64_t steps) {
    for (int64_t k = 0; k < steps; ++k) {
      x += dx;
      y += dy;
      const Vec2 p{x * s.gap_m, y * s.gap_m};
      if (std::abs(p.x) <= bound && std::abs(p.y) <= bound) {
        plan.push_back(p);
        ++inside;
      } else if (s.clamp_outside) {
        const Vec2 q{std::clamp(p.x, -s.area_half_m, s.area_half_m),
                     std::clamp(p.y, -s.area_half_m, s.area_half_m)};
        if (!(plan.back() == q)) plan.push_back(q);
      }
    }
  };
  const int64_t i = s.robot, n = s.swarm;
  for (int64_t j = 0; s.max_circuits == 0 || j < s.max_circuits; ++j) {
    const int64_t north_east = j == 0 ? i : 2 * i + (2 * j - 1) * n;
    const int64_t south_west = 2 * i + 2 * j * n;
    const std::size_t before = inside;
    leg(0, 1, north_east);
    leg(1, 0, north_east);
    leg(0, -1, south_west);
    leg(-1, 0, south_west);
    // Rings only grow: once a circuit lies wholly outside, every later one does too.
    // (Clamped circuits run along the walls: they go on to max_circuits.)
    if (inside == before && !s.clamp_outside) break;
  }
  return plan;
}

}  // namespace forage
