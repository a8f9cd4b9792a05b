#include "algorithms/ddsa/ddsa.hpp"

#include "algorithms/ddsa/ddsa_brain.hpp"
#include "arena/per_robot_controller.hpp"

namespace forage {
namespace {

class Ddsa final : public Algorithm {
 public:
  explicit Ddsa(DdsaParams p) : p_(p) {}
  std::string name() const override { return "ddsa"; }
  // The range detectors feed obstacle avoidance; position, heading and holding come always.
  unsigned sensors() const override { return navigation_sensors(p_.navigation); }
  // DDSA-ARGoS: within 0.13 m, every tick.
  SeedSensing original_seed_sensing(const WorldConfig&) const override { return {0.13, 1}; }
  std::unique_ptr<SwarmController> make_controller() const override {
    return std::make_unique<PerRobotController<DdsaBrain, DdsaParams>>(p_);
  }

 private:
  DdsaParams p_;
};

}  // namespace

std::shared_ptr<const Algorithm> make_ddsa(Settings& s, const WorldConfig& world) {
  DdsaParams p;
  p.navigation = navigation_params_for(world);
  // The IROS 2016 code the paper's DDSA curve came from (SPEC 4); its other settings are the
  // world's (start = "grid", rules = "originals").
  if (s.take_choice("preset", 0, {"default", "iros2016"}) == 1) {
    p.gap_m = 0.18;
    p.max_circuits = 30;
    p.clamp_outside = true;
  }
  take_navigation_settings(s, p.navigation);
  p.return_to = take_return_to(s);
  p.look_always = s.take_choice("look", 0, {"spiral", "always"}) == 1;
  // A gap below 1 cm would make plans of millions of waypoints per robot.
  p.gap_m = s.take_number("gap_m", p.gap_m, 0.01, world.arena_half_m);
  p.area_half_m = s.take_number("area_half_m", p.area_half_m, p.gap_m, world.arena_half_m);
  p.max_circuits = s.take_int("circuits", p.max_circuits, 0, 1'000'000);
  p.clamp_outside = s.take_bool("clamp_outside", p.clamp_outside);
  // Below the arrival tolerance the navigator would stop short of the resume radius for good.
  p.resume_radius_m = s.take_number("resume_radius_m", p.resume_radius_m,
                                    p.navigation.arrival_tolerance_m, world.arena_half_m);
  return std::make_shared<Ddsa>(p);
}

}  // namespace forage
