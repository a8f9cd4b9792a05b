#pragma once
// The sensors that cost the same for every robot, for a whole swarm (or lockstep batch) at once,
// in Highway lanes (every SIMD level the same bits: each lane does the same IEEE operations in
// the same order, with our own polynomials and no fused multiply-adds,
// common/portable_math_lanes-inl.h):
// - the light eyes (SPEC 2), in float32 lanes, 16 robots an AVX-512 vector: four eyes, front,
//   left, back and right, each reading exp(-2d/3) * max(0, 1 - 2 delta / pi) clamped to [0, 1],
//   d the 3D distance to the light above the nest and delta the angle between the eye's axis
//   and the bearing to the nest; within a float32 step or two of the formula in double;
// - the walls as the four range sectors see them, in double lanes, 8 robots a vector: along the
//   sector's ray nearest to a wall's normal, the gap from the body to the nearest wall (the
//   robots in sight are the scalar code's, World::sense_range). Double, because an evolved
//   controller can sit on a knife edge of these readings: one of experiment 1's lost 8 points
//   when its range inputs read 2 float32 steps high, and float32 gaps were that far off in
//   places (results/neatfa/float32-sensors.md); in double the readings round once, as the
//   formula's.
// The staging computes in double what the kernels need in the robot's frame, so that no
// float32 difference of near-equal values loses digits.
#include <array>
#include <cstddef>
#include <vector>

#include "arena/geometry.hpp"
#include "arena/physics.hpp"

namespace forage {

// The eyes' (and the range sectors') axes in the robot's frame: front, left, back, right.
inline constexpr double kEyeOffsets[4] = {0.0, 0.5 * kPi, kPi, -0.5 * kPi};

// The distance from p to each wall along its outward normal: east, north, west, south (wall w's
// normal at w quarter turns), the order both range sensors take the walls in.
inline std::array<double, 4> wall_distances(double arena_half_m, Vec2 p) {
  return {arena_half_m - p.x, arena_half_m - p.y, arena_half_m + p.x, arena_half_m + p.y};
}

// Inputs and outputs are padded to whole vectors of this many robots (the widest level's, of
// floats: a whole number of vectors of doubles too).
inline constexpr std::size_t kSensorLanes = 16;
constexpr std::size_t sensor_padded(std::size_t robots) {
  return (robots + kSensorLanes - 1) / kSensorLanes * kSensorLanes;
}

// The kernels' inputs and outputs for a number of robots: one world's, or a whole lockstep
// batch's (World::observe, observe_batch), where the lanes of every world fill the vectors.
struct SensorLanes {
  std::size_t padded = 0;
  // By robot (the padding is zero): the nest's centre in the robot's frame (ahead, to the
  // left); the facing turned 45 degrees left, the first of the range sectors' edge rays; and the
  // distance to each wall (east, north, west, south) along its outward normal.
  std::vector<float> nest_ahead, nest_left;
  std::vector<double> diagonal_x, diagonal_y;
  std::vector<double> wall_distance;  // wall w of robot i at w * padded + i
  std::vector<float> light;           // eye e of robot i at e * padded + i
  std::vector<double> wall_gap;       // sector s of robot i at s * padded + i; reach if no wall

  void resize(std::size_t robots);
  void set(std::size_t i, const RobotPose& pose, double arena_half_m) {
    const Vec2 p = pose.position, f = pose.facing;
    nest_ahead[i] = static_cast<float>(-(p.x * f.x + p.y * f.y));
    nest_left[i] = static_cast<float>(f.y * p.x - f.x * p.y);
    diagonal_x[i] = (f.x - f.y) * kHalfRoot2;
    diagonal_y[i] = (f.x + f.y) * kHalfRoot2;
    const std::array<double, 4> distance = wall_distances(arena_half_m, p);
    for (int w = 0; w < 4; ++w) wall_distance[w * padded + i] = distance[w];
  }
  // The readings of the robots set: the eyes, and the sectors' wall gaps (for robots of radius r
  // whose sectors reach `reach` beyond the body).
  void sense_light(double light_height_m);
  void sense_walls(double robot_radius_m, double reach_m);
  float light_reading(int eye, std::size_t i) const { return light[eye * padded + i]; }
  double wall_gap_in(int sector, std::size_t i) const { return wall_gap[sector * padded + i]; }

 private:
  static constexpr double kHalfRoot2 = 0.70710678118654752;  // cos and sin of 45 degrees
};

}  // namespace forage
