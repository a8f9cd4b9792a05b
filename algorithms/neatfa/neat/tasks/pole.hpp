#pragma once
// Double pole balancing (Wieland 1991; Stanley & Miikkulainen 2002, section 4.2). A 1 kg cart on
// a 4.8 m track carries a 1.0 m pole (0.1 kg) and a 0.1 m pole (0.01 kg), hinged side by side;
// the network pushes it with +-10 N. The equations of motion (with hinge friction 2e-6) are
// integrated by 4th-order Runge-Kutta in 0.01 s steps, integration_steps per network decision
// (the standard experiment code uses 2). A trial fails when the cart leaves +-2.4 m or a pole
// passes +-36 degrees.
//
// This file: the cart, and the variant with velocities (the network sees the whole state; it
// succeeds after max_steps decisions). pole_nv.hpp has the variant without velocities.
#include <array>

#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/network.hpp"
#include "algorithms/neatfa/neat/tasks/task.hpp"

namespace forage::neat::tasks {

struct PoleSettings {
  double initial_angle_degrees = 1.0;  // long pole; the short pole and the cart start at rest
  int max_steps = 100000;
  int integration_steps = 2;
};

class CartPole {
 public:
  // x, x', theta1, theta1', theta2, theta2' (m, m/s, rad, rad/s).
  using State = std::array<double, 6>;

  // At rest but for the long pole's angle (settings.initial_angle_degrees).
  explicit CartPole(const PoleSettings& settings);
  CartPole(const State& start, int integration_steps);
  // One network decision: `force` in newtons held for integration_steps RK4 steps.
  void act(double force);
  bool failed() const;
  const State& state() const { return state_; }
  // The network's inputs, scaled as in the standard experiment code: x / 4.8, x' / 2,
  // theta / 0.52, theta' / 2 (the bias node supplies the constant).
  std::array<double, 6> inputs() const;
  // The same without the velocities: x / 4.8, theta1 / 0.52, theta2 / 0.52.
  std::array<double, 3> position_inputs() const;
  // The network's output o in (0, 1) as a force: (o - 0.5) * 20 N.
  static double force(double output);

 private:
  State derivatives(const State& s, double force) const;
  State state_{};
  int integration_steps_;
};

// The network of lane 0 of `state` pushes the cart until it fails or max_steps decisions have
// passed; returns the decisions survived. The network sees inputs() with `velocities`, else
// position_inputs(). `after_step(cart)` is called after each decision the cart survives.
template <typename AfterStep>
int balance(const Network& net, NetworkState& state, CartPole& cart, int max_steps, bool velocities,
            AfterStep&& after_step) {
  double out = 0;
  int steps = 0;
  while (steps < max_steps) {
    if (velocities) {
      const auto in = cart.inputs();
      net.activate(state, in, std::span<double>(&out, 1));
    } else {
      const auto in = cart.position_inputs();
      net.activate(state, in, std::span<double>(&out, 1));
    }
    cart.act(CartPole::force(out));
    if (cart.failed()) break;
    ++steps;
    after_step(cart);
  }
  return steps;
}

// The decoded network of `g` in the mode `c` asks for (recurrent when allow_recurrent).
Network pole_network(const Genome& g, const Config& c);

// Population 150 etc. (the paper), 6 inputs + bias, 1 output, feed-forward.
Config pole_config();
// Fitness: decisions survived; solved after max_steps.
Outcome evaluate_pole(const Genome& g, const Config& c, const PoleSettings& settings);
// evaluate_pole as a benchmark task.
Task pole_task(const Config& c, const PoleSettings& settings);

}  // namespace forage::neat::tasks
