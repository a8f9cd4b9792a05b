#include "algorithms/levy/levy.hpp"

#include <cmath>

#include "algorithms/levy/levy_params.hpp"
#include "algorithms/navigation/navigation.hpp"
#include "algorithms/training/tuning/tuning_trainer.hpp"
#include "arena/per_robot_controller.hpp"
#include "common/rng.hpp"

namespace forage {
namespace {

constexpr Vec2 kNestCentre{0.0, 0.0};

struct LevyModel {
  LevyParams params;
  double longest_step_m = 0.0;  // the arena's diagonal: no step needs to be longer
  NavigationParams navigation;
  ReturnTo return_to = ReturnTo::centre;
};

class LevyBrain {
 public:
  LevyBrain(const LevyModel& m, const TrialContext& t, int robot)
      : m_(&m),
        nav_(m.navigation),
        rng_(derive_seed(t.trial_seed, {kTagController, static_cast<uint64_t>(robot)})) {}

  RobotCommand step(const RobotObservation& o, const World&) {
    if (homing_) {
      // The seed is delivered on entering the nest; the robot drives on to the centre, as CPFA
      // and DDSA do, unless it turns at the rim (return_to = rim).
      if (!o.holding && (m_->return_to == ReturnTo::rim || nav_.arrived())) start_step(o);
    } else if (o.holding) {
      homing_ = true;
      nav_.go_to(kNestCentre, o);
    } else if (nav_.arrived()) {
      start_step(o);
    }
    RobotCommand c = nav_.step(o);
    c.looking = !homing_;  // a robot carrying a seed home does not look for another
    return c;
  }

  std::string_view state_name() const { return homing_ ? "returning" : "searching"; }

 private:
  void start_step(const RobotObservation& o) {
    homing_ = false;
    // The two draws in statements of their own: as operands of one expression their order was
    // the compiler's (GCC drew the direction first, clang the length). GCC's order is kept, the
    // one every committed result was made with.
    const double direction = rng_.uniform(0.0, 2 * kPi);
    const double length = step_length();
    nav_.go_to(o.position + length * unit(direction), o);
  }

  double step_length() {
    return levy_step_length(m_->params, 1.0 - rng_.uniform(), m_->longest_step_m);
  }

  const LevyModel* m_;
  Navigator nav_;
  Rng rng_;
  bool homing_ = false;
};

class Levy final : public Algorithm {
 public:
  explicit Levy(const LevyModel& m) : m_(m) {}
  std::string name() const override { return "levy"; }
  unsigned sensors() const override { return navigation_sensors(m_.navigation); }
  std::unique_ptr<SwarmController> make_controller() const override {
    return std::make_unique<PerRobotController<LevyBrain, LevyModel>>(m_);
  }

 private:
  LevyModel m_;
};

}  // namespace

std::shared_ptr<const Algorithm> make_levy(Settings& s, const WorldConfig& world) {
  LevyModel m;
  m.params = take_levy_params(s);
  m.longest_step_m = 2 * std::sqrt(2.0) * world.arena_half_m;
  m.navigation = navigation_params_for(world);
  take_navigation_settings(s, m.navigation);
  m.return_to = take_return_to(s);
  return std::make_shared<Levy>(m);
}

const Trainer* levy_trainer() {
  static const ParameterTrainer trainer(
      levy_parameter_space(), "Tune the Levy walk's mu and step scale (GA or NLopt, per [tuner])");
  return &trainer;
}

}  // namespace forage
