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

namespace {

// cos and sin of the last turns: controllers turn in place at one or two fixed speeds tick after
// tick, so most calls repeat an angle. A pure memo: the values are exactly std::cos/std::sin's.
struct TurnMemo {
  double turn[2] = {0.0, 0.0};
  double cos[2] = {1.0, 1.0};
  double sin[2] = {0.0, 0.0};
  int next = 0;

  void cos_sin(double t, double& c, double& s) {
    for (int k = 0; k < 2; ++k) {
      if (turn[k] == t) {
        c = cos[k];
        s = sin[k];
        return;
      }
    }
    c = std::cos(t);
    s = std::sin(t);
    turn[next] = t;
    cos[next] = c;
    sin[next] = s;
    next ^= 1;
  }
};

}  // namespace

RobotPose drive(RobotPose pose, WheelSpeeds wheels, double wheel_separation_m, double dt_s) {
  const double v = 0.5 * (wheels.left_mps + wheels.right_mps);
  const double omega = (wheels.right_mps - wheels.left_mps) / wheel_separation_m;
  const double turn = omega * dt_s;
  if (std::abs(turn) < 1e-9) {
    pose.position = pose.position + (v * dt_s) * pose.facing;
    pose.heading_rad = wrap_angle(pose.heading_rad + turn);
    return pose;
  }
  // Rotate the facing vector by the turn; the arc's chord follows from the two facings.
  const Vec2 f = pose.facing;
  static thread_local TurnMemo memo;
  double c, s;
  memo.cos_sin(turn, c, s);
  const Vec2 g{f.x * c - f.y * s, f.x * s + f.y * c};
  if (v != 0.0) {
    const double radius = v / omega;
    pose.position.x += radius * (g.y - f.y);
    pose.position.y -= radius * (g.x - f.x);
  }
  pose.heading_rad = wrap_angle(pose.heading_rad + turn);
  pose.facing = g;
  return pose;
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
