#pragma once
// One DDSA robot (SPEC 4): follows its spiral plan with the shared Navigator, looking for seeds
// only while on it; on a pickup it remembers where, drives straight to the nest centre
// (delivering on the way in), drives back to the pickup point and resumes the spiral there,
// heading for the waypoint it was heading for; when its plan is finished it stops.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "algorithms/navigation/navigation.hpp"
#include "arena/controller.hpp"

namespace forage {

struct DdsaParams {
  double gap_m = 0.16;
  double area_half_m = 4.9;
  int max_circuits = 0;        // 0: until the rings leave the area
  bool clamp_outside = false;  // waypoints outside the area moved onto its edge (iros2016)
  ReturnTo return_to = ReturnTo::centre;
  bool look_always = false;  // look for seeds in every phase (the first SPEC's rule)
  // return_to = rim: back on the path once this near the remembered waypoint.
  double resume_radius_m = 0.25;
  NavigationParams navigation;
};

class DdsaBrain {
 public:
  // Robot `robot` (0-based) of the trial is DDSA robot i = robot + 1 of N = trial.robots.
  DdsaBrain(const DdsaParams& params, const TrialContext& trial, int robot);

  RobotCommand step(const RobotObservation& o, const World& world);
  std::string_view state_name() const;

 private:
  // returning: to the nest (centre); to_pickup: back to the pickup point (return_to = centre);
  // resuming: to the remembered waypoint (return_to = rim).
  enum class Phase { spiral, returning, to_pickup, resuming, done };
  RobotCommand step_phase(const RobotObservation& o);
  RobotCommand follow_plan(const RobotObservation& o);
  // The spiral carries on after waypoint `index`, or the robot is done.
  void continue_after(std::size_t index);
  // Back on the spiral, heading for the waypoint it was heading for.
  void resume_spiral();

  const DdsaParams* p_;
  std::vector<Vec2> plan_;
  Navigator nav_;
  Phase phase_ = Phase::spiral;
  // The waypoint the spiral heads for; while away at the nest, the one to come back to. In
  // the spiral phase an idle navigator means this target has not been handed to it yet.
  std::size_t next_ = 0;
  Vec2 pickup_point_;
};

}  // namespace forage
