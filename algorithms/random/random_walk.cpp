#include "algorithms/random/random_walk.hpp"

#include "algorithms/navigation/navigation.hpp"
#include "arena/per_robot_controller.hpp"
#include "common/rng.hpp"

namespace forage {
namespace {

struct RandomWalkParams {
  double step_m = 0.5;            // length of one straight step
  double turn_stddev_rad = 0.75;  // standard deviation of the turn between steps
  NavigationParams navigation;
};

class RandomWalkBrain {
 public:
  RandomWalkBrain(const RandomWalkParams& p, const TrialContext& t, int robot)
      : p_(&p),
        nav_(p.navigation),
        rng_(derive_seed(t.trial_seed, {kTagController, uint64_t(robot)})) {}

  RobotCommand step(const RobotObservation& o, const World&) {
    if (o.holding != homing_ || nav_.arrived()) {
      homing_ = o.holding;
      if (homing_) {
        nav_.go_to({0.0, 0.0}, o);
      } else {
        nav_.go_to(
            o.position + p_->step_m * unit(o.heading_rad + rng_.normal(0, p_->turn_stddev_rad)), o);
      }
    }
    return nav_.step(o);
  }

  std::string_view state_name() const { return homing_ ? "returning" : "searching"; }

 private:
  const RandomWalkParams* p_;
  Navigator nav_;
  Rng rng_;
  bool homing_ = false;
};

class RandomWalk final : public Algorithm {
 public:
  explicit RandomWalk(RandomWalkParams p) : p_(p) {}
  std::string name() const override { return "random"; }
  unsigned sensors() const override { return kSenseObstacle; }
  std::unique_ptr<SwarmController> make_controller() const override {
    return std::make_unique<PerRobotController<RandomWalkBrain, RandomWalkParams>>(p_);
  }

 private:
  RandomWalkParams p_;
};

}  // namespace

std::shared_ptr<const Algorithm> make_random_walk(Settings& s, const WorldConfig& world) {
  RandomWalkParams p;
  p.step_m = s.take_number("step_m", p.step_m, 0.01, 100.0);
  p.turn_stddev_rad = s.take_number("turn_stddev_rad", p.turn_stddev_rad, 0.0, 10.0);
  p.navigation = navigation_params_for(world);
  return std::make_shared<RandomWalk>(p);
}

}  // namespace forage
