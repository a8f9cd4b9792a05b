#include "algorithms/cpfa/cpfa.hpp"

#include "arena/per_robot_controller.hpp"

namespace forage {
namespace {

class Cpfa final : public Algorithm {
 public:
  explicit Cpfa(const CpfaModel& model) : model_(model) {}
  std::string name() const override { return "cpfa"; }
  unsigned sensors() const override { return navigation_sensors(model_.navigation); }
  // CPFA-ARGoS picks up within 0.13 m, at each of its decisions.
  SeedSensing original_seed_sensing(const WorldConfig&) const override {
    return {model_.constants.original_pickup_radius_m, model_.decision_period_ticks};
  }
  std::unique_ptr<SwarmController> make_controller() const override {
    return std::make_unique<PerRobotController<CpfaBrain, CpfaModel>>(model_);
  }
  double pheromone_decay_per_s(const WorldConfig&) const override {
    return model_.params.lambda_pd_per_s;
  }

 private:
  CpfaModel model_;
};

}  // namespace

std::shared_ptr<const Algorithm> make_cpfa_algorithm(const CpfaParams& params,
                                                     const WorldConfig& world,
                                                     const CpfaConstants& constants) {
  return std::make_shared<Cpfa>(make_cpfa_model(params, constants, world));
}

std::shared_ptr<const Algorithm> make_cpfa(Settings& s, const WorldConfig& world) {
  const CpfaParams params = take_cpfa_params(s);
  CpfaConstants c;
  c.search_step_m = s.take_number("search_step_m", c.search_step_m, 0.001, 10.0);
  c.site_radius_m = s.take_number("site_radius_m", c.site_radius_m, 0.0, 10.0);
  c.decisions_per_second =
      s.take_number("decisions_per_second", c.decisions_per_second, 0.01, world.ticks_per_second);
  c.original_pickup_radius_m =
      s.take_number("original_pickup_radius_m", c.original_pickup_radius_m, 0.001, 2.0);
  c.return_to = take_return_to(s);
  c.look_always = s.take_choice("look", 0, {"searching", "always"}) == 1;
  NavigationParams navigation;
  take_navigation_settings(s, navigation);
  c.avoidance = navigation.avoidance;
  return make_cpfa_algorithm(params, world, c);
}

}  // namespace forage
