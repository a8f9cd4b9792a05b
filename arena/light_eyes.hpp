#pragma once
// The light sensor of a whole swarm at once (SPEC 2): four eyes a robot, front, left, back and
// right, each reading exp(-2d/3) * max(0, 1 - 2 delta / pi) clamped to [0, 1], d the 3D
// distance to the light above the nest and delta the angle between the eye's axis and the
// bearing to the nest. A Highway kernel over double lanes (every SIMD level the same bits:
// common/portable_math_lanes-inl.h), so that the exp and atan2 of 8 robots take one pass.
#include <cstddef>
#include <vector>

#include "arena/geometry.hpp"
#include "arena/physics.hpp"

namespace forage {

// The eyes' (and the range sectors') axes in the robot's frame: front, left, back, right.
inline constexpr double kEyeOffsets[4] = {0.0, 0.5 * kPi, kPi, -0.5 * kPi};

// Inputs and outputs are padded to whole vectors of this many robots (the widest level's).
inline constexpr std::size_t kLightLanes = 8;
constexpr std::size_t light_padded(std::size_t robots) {
  return (robots + kLightLanes - 1) / kLightLanes * kLightLanes;
}

// The kernel's inputs and outputs for a number of robots: one world's, or a whole lockstep
// batch's (World::observe, observe_batch), where the lanes of every world fill the vectors.
struct LightLanes {
  std::size_t padded = 0;
  std::vector<double> x, y, heading;  // by robot; the padding is zero
  std::vector<float> readings;        // eye e of robot i at e * padded + i

  void resize(std::size_t robots);
  void set(std::size_t i, const RobotPose& pose) {
    x[i] = pose.position.x;
    y[i] = pose.position.y;
    heading[i] = pose.heading_rad;
  }
  void sense(double light_height_m);  // the readings of the robots set
  float reading(int eye, std::size_t i) const { return readings[eye * padded + i]; }
};

}  // namespace forage
