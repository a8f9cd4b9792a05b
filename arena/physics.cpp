#include "arena/physics.hpp"

#include <cmath>

#include "common/error.hpp"

namespace forage {

PhysicsKind parse_physics(const std::string& name) {
  if (name == "kinematic") return PhysicsKind::kinematic;
  if (name == "box2d") return PhysicsKind::box2d;
  fail("unknown physics engine '{}' (expected kinematic or box2d)", name);
}

const char* physics_name(PhysicsKind kind) {
  return kind == PhysicsKind::kinematic ? "kinematic" : "box2d";
}

RobotPose drive(RobotPose pose, WheelSpeeds wheels, double wheel_separation_m, double dt_s) {
  const double v = 0.5 * (wheels.left_mps + wheels.right_mps);
  const double omega = (wheels.right_mps - wheels.left_mps) / wheel_separation_m;
  const double turn = omega * dt_s;
  const double h = pose.heading_rad;
  if (std::abs(turn) < 1e-9) {
    pose.position = pose.position + (v * dt_s) * unit(h);
  } else {
    const double radius = v / omega;
    pose.position.x += radius * (std::sin(h + turn) - std::sin(h));
    pose.position.y -= radius * (std::cos(h + turn) - std::cos(h));
  }
  pose.heading_rad = wrap_angle(h + turn);
  return pose;
}

std::unique_ptr<PhysicsEngine> make_physics_engine(PhysicsKind kind, const WorldConfig& config,
                                                   const std::vector<RobotPose>& initial) {
  if (kind == PhysicsKind::box2d) return make_box2d_engine(config, initial);
  return make_kinematic_engine(config, static_cast<int>(initial.size()));
}

}  // namespace forage
