#include "algorithms/ddsa/ddsa_brain.hpp"

#include <algorithm>

#include "algorithms/ddsa/spiral_plan.hpp"

namespace forage {

namespace {
constexpr Vec2 kNestCentre{0.0, 0.0};
}  // namespace

DdsaBrain::DdsaBrain(const DdsaParams& p, const TrialContext& trial, int robot)
    : p_(&p),
      plan_(plan_spiral(
          {robot + 1, trial.robots, p.gap_m, p.area_half_m, p.max_circuits, p.clamp_outside})),
      nav_(p.navigation) {}

RobotCommand DdsaBrain::step(const RobotObservation& o, const World&) {
  RobotCommand c = step_phase(o);
  // The spiral starts at the nest centre: the robot looks once it is on its way out.
  c.looking = p_->look_always || (phase_ == Phase::spiral && next_ > 0);
  return c;
}

RobotCommand DdsaBrain::step_phase(const RobotObservation& o) {
  // Pickups and deliveries are automatic (the world's); the brain reacts to what it holds.
  if (o.holding && phase_ != Phase::returning) {
    // A finished robot nudged onto a seed brings it home and comes back to its last waypoint.
    next_ = std::min(next_, plan_.size() - 1);
    pickup_point_ = o.position;
    phase_ = Phase::returning;
    nav_.go_to(kNestCentre, o);
  } else if (!o.holding && phase_ == Phase::returning) {
    if (p_->return_to == ReturnTo::rim) {
      phase_ = Phase::resuming;
      nav_.go_to(plan_[next_], o);
    } else if (nav_.arrived()) {  // on at the centre after the drop, then back to the pickup
      phase_ = Phase::to_pickup;
      nav_.go_to(pickup_point_, o);
    }
  }
  if (phase_ == Phase::resuming) {
    const double r = p_->resume_radius_m;
    if (distance2(o.position, plan_[next_]) <= r * r) continue_after(next_);
  }
  if (phase_ == Phase::to_pickup && nav_.arrived()) resume_spiral();
  switch (phase_) {
    case Phase::spiral:
      return follow_plan(o);
    case Phase::returning:
    case Phase::to_pickup:
    case Phase::resuming:
      return nav_.step(o);
    case Phase::done:
      break;
  }
  return {};
}

// A waypoint reached hands the next one to the navigator in the same tick: consecutive
// waypoints on a leg are collinear, so the robot drives on without a halted tick between them.
RobotCommand DdsaBrain::follow_plan(const RobotObservation& o) {
  for (;;) {
    if (nav_.arrived()) nav_.go_to(plan_[next_], o);
    const RobotCommand command = nav_.step(o);
    if (!nav_.arrived()) return command;
    continue_after(next_);
    if (phase_ == Phase::done) return command;
  }
}

void DdsaBrain::continue_after(std::size_t index) {
  next_ = index + 1;
  nav_.stop();
  phase_ = next_ < plan_.size() ? Phase::spiral : Phase::done;
}

void DdsaBrain::resume_spiral() {
  nav_.stop();
  phase_ = Phase::spiral;
}

std::string_view DdsaBrain::state_name() const {
  switch (phase_) {
    case Phase::spiral:
      return "spiral";
    case Phase::returning:
      return "returning";
    case Phase::to_pickup:
      return "to pickup";
    case Phase::resuming:
      return "resuming";
    case Phase::done:
      return "done";
  }
  return "";
}

}  // namespace forage
