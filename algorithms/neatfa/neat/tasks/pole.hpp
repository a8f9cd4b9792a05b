#pragma once
// Double pole balancing with velocities (Wieland 1991; the Markovian benchmark of Stanley &
// Miikkulainen 2002, section 4.2). A 1 kg cart on a 4.8 m track carries a 1.0 m pole
// (0.1 kg) and a 0.1 m pole (0.01 kg), hinged side by side; the network pushes it with
// +-10 N. The equations of motion (with hinge friction 2e-6) are integrated by 4th-order
// Runge-Kutta in 0.01 s steps, integration_steps per network decision (the standard
// experiment code uses 2). A trial fails when the cart leaves +-2.4 m or a pole passes
// +-36 degrees; it succeeds after max_steps decisions.
#include <array>

#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/tasks/task.hpp"

namespace forage::neat::tasks {

struct PoleSettings {
  double initial_angle_degrees = 1.0;  // long pole; the short pole and the cart start at rest
  int max_steps = 100000;
  int integration_steps = 2;
};

class CartPole {
 public:
  // x, x', theta1, theta1', theta2', theta2' (m, m/s, rad, rad/s).
  using State = std::array<double, 6>;

  explicit CartPole(const PoleSettings& settings);
  // One network decision: `force` in newtons held for integration_steps RK4 steps.
  void act(double force);
  bool failed() const;
  const State& state() const { return state_; }
  // The network's inputs, scaled as in the standard experiment code: x / 4.8, x' / 2,
  // theta / 0.52, theta' / 2 (the bias node supplies the constant).
  std::array<double, 6> inputs() const;

 private:
  State derivatives(const State& s, double force) const;
  State state_{};
  int integration_steps_;
};

// Population 150 etc. (the paper), 6 inputs + bias, 1 output, feed-forward.
Config pole_config();
// Fitness: decisions survived. The output o in (0, 1) is mapped to the force (o - 0.5) * 20 N.
Outcome evaluate_pole(const Genome& g, const Config& c, const PoleSettings& settings);

}  // namespace forage::neat::tasks
