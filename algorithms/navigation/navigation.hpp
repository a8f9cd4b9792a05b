#pragma once
// Waypoint navigation for robots that know their pose (SPEC 3, shared by CPFA and DDSA): turn in
// place until the heading is within a tolerance of the bearing to the target, then drive
// straight; the target counts as reached within a tolerance. Obstacle avoidance runs every
// tick, even while turning: with `rays` (the originals', SPEC 3) when the resultant of the 24
// proximity rays points within the avoidance angle of straight ahead; with `nearest` (the first
// SPEC's) when the nearest obstacle lies within that angle and nearer than the target. Either
// interrupts the move: turn away from it, drive a short way, then head for the target again.
// Walls are not in the way of a target next to them, so targets near a wall stay reachable.
//
// Following a target costs no trigonometry: distances are compared squared, and the heading
// and obstacle tests use the unit vectors the observation carries (facing, obstacle
// direction); only starting an avoidance takes an angle.
#include <cstdint>

#include "arena/config.hpp"
#include "arena/geometry.hpp"
#include "arena/observation.hpp"
#include "common/settings.hpp"

namespace forage {

enum class Avoidance : uint8_t { rays, nearest };

struct NavigationParams {
  Avoidance avoidance = Avoidance::rays;
  double drive_speed_mps = 0.16;
  double turn_speed_mps = 0.08;        // each wheel, opposite signs
  double heading_tolerance_rad = 0.1;  // below pi/2
  double arrival_tolerance_m = 0.05;
  double avoid_angle_rad = 37.5 * kPi / 180.0;
  double avoid_distance_m = 0.08;
  // With `rays`, the drive away is open-loop, as the originals' moves: it lasts as many ticks as
  // the distance takes at full speed, whether or not the robot is blocked (which is what lets a
  // crowd's robots give up a push and try again).
  int avoid_drive_ticks = 8;
  double area_half_m = 4.915;  // targets outside the square are deflected (see below)
  double wall_half_m = 5.0;    // the walls, for "a target next to a wall"
  double wall_reach_m =
      0.185;  // robot radius + range reach: a target this near a wall is next to it
};

// Where a returning robot turns back (CPFA, DDSA): at the nest centre after the drop (the
// originals' open-loop moves, SPEC 1), or at the rim, the moment it delivers (the first SPEC's).
enum class ReturnTo : uint8_t { centre, rim };
// Reads "return_to" ("centre" or "rim") from an algorithm's settings.
ReturnTo take_return_to(Settings& settings);

// The sensor groups a navigator with these parameters reads.
unsigned navigation_sensors(const NavigationParams& params);
// Reads "avoidance" ("rays" or "nearest") from an algorithm's settings into `params`.
void take_navigation_settings(Settings& settings, NavigationParams& params);

// The defaults above, with speeds and the area taken from the world.
NavigationParams navigation_params_for(const WorldConfig& world);

class Navigator {
 public:
  Navigator() = default;
  explicit Navigator(const NavigationParams& params);

  // Heads for `target`. A target outside the foraging area is replaced by a point at the same
  // distance reached after turning 37.5 degrees to the right, repeated until it lies inside.
  void go_to(Vec2 target, const RobotObservation& o);
  // Turns in place to an absolute heading, then reports arrival.
  void turn_to(double heading_rad);
  void stop() { mode_ = Mode::idle; }

  // The command for this tick; after it, arrived() says whether the move is complete.
  RobotCommand step(const RobotObservation& o);
  bool arrived() const { return mode_ == Mode::idle; }
  Vec2 target() const { return target_; }
  bool avoiding() const { return mode_ == Mode::avoid_turn || mode_ == Mode::avoid_drive; }

 private:
  enum class Mode { idle, go, turn, avoid_turn, avoid_drive };
  RobotCommand turn_toward(double heading_error) const;
  // Drives toward target_ if the heading is within the tolerance of its bearing, else turns
  // toward it (left if it lies to the left).
  RobotCommand head_for_target(const RobotObservation& o, Vec2 to_target);
  bool obstacle_in_the_way(const RobotObservation& o, double limit2) const;
  // The proximity resultant that counts for the current target (robots alone next to a wall).
  Vec2 resultant_for_target(const RobotObservation& o) const;
  RobotCommand start_avoiding(const RobotObservation& o);

  const NavigationParams* p_ = nullptr;
  double tan_tolerance_ = 0.0;  // of the heading tolerance and the avoidance angle, once
  double tan_avoid_ = 0.0;
  Mode mode_ = Mode::idle;
  Vec2 target_;
  double heading_goal_ = 0.0;
  Vec2 avoid_start_;
  int avoid_ticks_left_ = 0;
};

}  // namespace forage
