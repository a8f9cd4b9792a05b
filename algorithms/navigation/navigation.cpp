#include "algorithms/navigation/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include "common/portable_math.hpp"

namespace forage {

NavigationParams navigation_params_for(const WorldConfig& world) {
  NavigationParams p;
  p.drive_speed_mps = world.max_wheel_speed_mps;
  p.turn_speed_mps = 0.5 * world.max_wheel_speed_mps;
  p.area_half_m = world.arena_half_m - world.robot_radius_m;
  p.wall_half_m = world.arena_half_m;
  p.avoid_drive_ticks = std::max(
      1,
      static_cast<int>(std::ceil(p.avoid_distance_m / (p.drive_speed_mps * world.dt_s()) - 1e-9)));
  p.wall_reach_m = world.robot_radius_m + world.range_reach_m;
  return p;
}

unsigned navigation_sensors(const NavigationParams& params) {
  return params.avoidance == Avoidance::rays ? kSenseProximity : kSenseObstacle;
}

void take_navigation_settings(Settings& settings, NavigationParams& params) {
  params.avoidance = static_cast<Avoidance>(
      settings.take_choice("avoidance", static_cast<int>(params.avoidance), {"rays", "nearest"}));
}

ReturnTo take_return_to(Settings& settings) {
  return static_cast<ReturnTo>(settings.take_choice("return_to", 0, {"centre", "rim"}));
}

Navigator::Navigator(const NavigationParams& params)
    : p_(&params),
      tan_tolerance_(pmath::tan(params.heading_tolerance_rad)),
      tan_avoid_(pmath::tan(params.avoid_angle_rad)) {}

void Navigator::go_to(Vec2 target, const RobotObservation& o) {
  const double h = p_->area_half_m;
  auto inside = [h](Vec2 t) { return std::abs(t.x) <= h && std::abs(t.y) <= h; };
  if (!inside(target)) {
    const Vec2 d = target - o.position;
    const double dist = d.norm();
    double angle = pmath::atan2(d.y, d.x);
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

Vec2 Navigator::resultant_for_target(const RobotObservation& o) const {
  const double edge = p_->wall_half_m - p_->wall_reach_m;
  const bool next_to_wall =
      mode_ == Mode::go && (std::abs(target_.x) > edge || std::abs(target_.y) > edge);
  return next_to_wall ? o.proximity_robots : o.proximity_resultant;
}

// `limit2` (nearest-obstacle avoidance): the squared distance within which an obstacle ahead
// is in the way.
bool Navigator::obstacle_in_the_way(const RobotObservation& o, double limit2) const {
  // Within the avoidance angle of straight ahead (directions are in the robot's frame).
  auto ahead = [this](Vec2 d) { return d.x > 0 && std::abs(d.y) < tan_avoid_ * d.x; };
  if (p_->avoidance == Avoidance::rays) return ahead(resultant_for_target(o));
  if (!std::isfinite(o.obstacle_gap_m)) return false;
  if (!ahead(o.obstacle_direction)) return false;
  return o.obstacle_gap_m * o.obstacle_gap_m < limit2;
}

// With h the heading's unit vector and d the way to the target, the heading error e has
// cos e ~ h.d and sin e ~ h x d; |e| <= tolerance < pi/2 is h.d > 0 and |h x d| <= tan(tol) h.d.
RobotCommand Navigator::head_for_target(const RobotObservation& o, Vec2 d) {
  const Vec2 h = o.facing;
  const double along = h.dot(d);
  const double across = h.x * d.y - h.y * d.x;  // positive: the target lies to the left
  if (along > 0 && std::abs(across) <= tan_tolerance_ * along) {
    return {p_->drive_speed_mps, p_->drive_speed_mps, LayPheromone::no, {}};
  }
  // A target straight behind is an error of -pi (wrap_angle's range): turn right.
  return turn_toward(across > 0 ? 1.0 : -1.0);
}

RobotCommand Navigator::start_avoiding(const RobotObservation& o) {
  // Turn away: 37.5 degrees plus the obstacle's (or the resultant's) bearing, to the side away
  // from it.
  const Vec2 d = p_->avoidance == Avoidance::rays ? resultant_for_target(o) : o.obstacle_direction;
  const double b = pmath::atan2(d.y, d.x);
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
      avoid_ticks_left_ = p_->avoid_drive_ticks;
      [[fallthrough]];
    }
    case Mode::avoid_drive: {
      const double inf = std::numeric_limits<double>::infinity();
      if (obstacle_in_the_way(o, inf)) return start_avoiding(o);
      const double a = p_->avoid_distance_m;
      const bool driving = p_->avoidance == Avoidance::rays
                               ? avoid_ticks_left_-- > 0
                               : distance2(o.position, avoid_start_) < a * a;
      if (driving) {
        return {p_->drive_speed_mps, p_->drive_speed_mps, LayPheromone::no, {}};
      }
      mode_ = Mode::go;
      [[fallthrough]];
    }
    case Mode::go: {
      const Vec2 d = target_ - o.position;
      const double d2 = d.norm2();
      const double tol = p_->arrival_tolerance_m;
      if (d2 <= tol * tol) {
        mode_ = Mode::idle;
        return halt;
      }
      // An obstacle beyond the target does not block the way to it.
      if (obstacle_in_the_way(o, d2)) return start_avoiding(o);
      return head_for_target(o, d);
    }
  }
  return halt;
}

}  // namespace forage
