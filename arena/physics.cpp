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

double contact_reach_m(const WorldConfig& c) {
  return 2 * c.robot_radius_m + 2 * c.max_wheel_speed_mps * c.dt_s() + 1e-9;
}

std::unique_ptr<PhysicsEngine> make_physics_engine(PhysicsKind kind, const WorldConfig& config,
                                                   const std::vector<RobotPose>& initial) {
  if (kind == PhysicsKind::box2d) return make_box2d_engine(config, initial);
  return make_kinematic_engine(config);
}

}  // namespace forage
