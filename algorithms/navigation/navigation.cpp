#include "algorithms/navigation/navigation.hpp"

#include <cmath>

namespace forage {

NavigationParams navigation_params_for(const WorldConfig& world) {
  NavigationParams p;
  p.drive_speed_mps = world.max_wheel_speed_mps;
  p.turn_speed_mps = 0.5 * world.max_wheel_speed_mps;
  p.area_half_m = world.arena_half_m - world.robot_radius_m;
  return p;
}

void Navigator::go_to(Vec2 target, const RobotObservation& o) {
  const double h = p_->area_half_m;
  auto inside = [h](Vec2 t) { return std::abs(t.x) <= h && std::abs(t.y) <= h; };
  if (!inside(target)) {
    const Vec2 d = target - o.position;
    const double dist = d.norm();
    double angle = std::atan2(d.y, d.x);
    Vec2 t = target;
    // Ten right turns of 37.5 degrees sweep all directions; the robot's own position (inside)
    // is the fallback.
    for (int i = 0; i < 10 && !inside(t); ++i) {
      angle -= p_->avoid_angle_rad;
      t = o.position + dist * unit(angle);
    }
    target = inside(t) ? t : o.position;
  }
  target_ = target;
  mode_ = Mode::go;
}

void Navigator::turn_to(double heading_rad) {
  heading_goal_ = heading_rad;
  mode_ = Mode::turn;
}

RobotCommand Navigator::turn_toward(double heading_error) const {
  const double s = heading_error > 0 ? p_->turn_speed_mps : -p_->turn_speed_mps;
  return {-s, s, LayPheromone::no, {}};
}

bool Navigator::obstacle_in_the_way(const RobotObservation& o, bool toward_target) const {
  if (!std::isfinite(o.obstacle_gap_m)) return false;
  // Within the avoidance angle of straight ahead, tested without trigonometry.
  const Vec2 d = o.obstacle_direction;
  if (!(d.x > 0 && std::abs(d.y) < std::tan(p_->avoid_angle_rad) * d.x)) return false;
  // An obstacle beyond the target does not block the way to it.
  return !toward_target || o.obstacle_gap_m < distance(o.position, target_);
}

RobotCommand Navigator::start_avoiding(const RobotObservation& o) {
  // Turn away: 37.5 degrees plus the obstacle's bearing, to the side away from it.
  const double b = o.obstacle_bearing_rad();
  const double away = b >= 0 ? -(p_->avoid_angle_rad + b) : (p_->avoid_angle_rad - b);
  heading_goal_ = wrap_angle(o.heading_rad + away);
  mode_ = Mode::avoid_turn;
  return turn_toward(away);
}

RobotCommand Navigator::step(const RobotObservation& o) {
  const RobotCommand halt{};
  switch (mode_) {
    case Mode::idle:
      return halt;
    case Mode::turn: {
      const double e = wrap_angle(heading_goal_ - o.heading_rad);
      if (std::abs(e) <= p_->heading_tolerance_rad) {
        mode_ = Mode::idle;
        return halt;
      }
      return turn_toward(e);
    }
    case Mode::avoid_turn: {
      const double e = wrap_angle(heading_goal_ - o.heading_rad);
      if (std::abs(e) > p_->heading_tolerance_rad) return turn_toward(e);
      mode_ = Mode::avoid_drive;
      avoid_start_ = o.position;
      [[fallthrough]];
    }
    case Mode::avoid_drive:
      if (obstacle_in_the_way(o, false)) return start_avoiding(o);
      if (distance(o.position, avoid_start_) < p_->avoid_distance_m) {
        return {p_->drive_speed_mps, p_->drive_speed_mps, LayPheromone::no, {}};
      }
      mode_ = Mode::go;
      [[fallthrough]];
    case Mode::go: {
      if (distance(o.position, target_) <= p_->arrival_tolerance_m) {
        mode_ = Mode::idle;
        return halt;
      }
      if (obstacle_in_the_way(o, true)) return start_avoiding(o);
      const double e = wrap_angle(bearing(o.position, target_) - o.heading_rad);
      if (std::abs(e) > p_->heading_tolerance_rad) return turn_toward(e);
      return {p_->drive_speed_mps, p_->drive_speed_mps, LayPheromone::no, {}};
    }
  }
  return halt;
}

}  // namespace forage
