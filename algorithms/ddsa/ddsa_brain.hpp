#pragma once
// One DDSA robot (SPEC 4): follows its spiral plan with the shared Navigator; on a pickup it
// remembers the waypoint it was heading for, drives straight to the nest, delivers, drives
// back and resumes the spiral once near that waypoint; when its plan is finished it stops.
#include <cstddef>
#include <string_view>
#include <vector>

#include "algorithms/navigation/navigation.hpp"
#include "arena/controller.hpp"

namespace forage {

struct DdsaParams {
  double gap_m = 0.16;
  double area_half_m = 4.9;
  int max_circuits = 0;           // 0: until the rings leave the area
  double resume_radius_m = 0.25;  // back on the path once this near the remembered waypoint
  NavigationParams navigation;
};

class DdsaBrain {
 public:
  // Robot `robot` (0-based) of the trial is DDSA robot i = robot + 1 of N = trial.robots.
  DdsaBrain(const DdsaParams& params, const TrialContext& trial, int robot);

  RobotCommand step(const RobotObservation& o, const World& world);
  std::string_view state_name() const;

 private:
  enum class Phase { spiral, returning, resuming, done };
  RobotCommand follow_plan(const RobotObservation& o);
  // The spiral carries on after waypoint `index`, or the robot is done.
  void continue_after(std::size_t index);

  const DdsaParams* p_;
  std::vector<Vec2> plan_;
  Navigator nav_;
  Phase phase_ = Phase::spiral;
  // The waypoint the spiral heads for; while away at the nest, the one to come back to. In
  // the spiral phase an idle navigator means this target has not been handed to it yet.
  std::size_t next_ = 0;
};

}  // namespace forage
