#include "algorithms/neatfa/neat/tasks/pole.hpp"

#include <cmath>
#include <numbers>

#include "common/portable_math.hpp"

namespace forage::neat::tasks {
namespace {

constexpr double kGravity = -9.8;
constexpr double kCartMass = 1.0;
constexpr double kPoleMass[2] = {0.1, 0.01};
constexpr double kHalfLength[2] = {0.5, 0.05};
constexpr double kHingeFriction = 0.000002;
constexpr double kForceMax = 10.0;
constexpr double kTimeStep = 0.01;
constexpr double kTrackLimit = 2.4;
constexpr double kAngleLimit = 36.0 * std::numbers::pi / 180.0;

CartPole::State add_scaled(const CartPole::State& a, const CartPole::State& d, double h) {
  CartPole::State r;
  for (int i = 0; i < 6; ++i) r[i] = a[i] + h * d[i];
  return r;
}

}  // namespace

CartPole::CartPole(const PoleSettings& settings) : integration_steps_(settings.integration_steps) {
  state_[2] = settings.initial_angle_degrees * std::numbers::pi / 180.0;
}

CartPole::CartPole(const State& start, int integration_steps)
    : state_(start), integration_steps_(integration_steps) {}

CartPole::State CartPole::derivatives(const State& s, double force) const {
  // Wieland's equations for N poles on a cart: each pole contributes an effective force and
  // an effective mass to the cart's acceleration.
  double f_sum = 0, m_sum = 0;
  double cos_t[2], g_sin_t[2], friction[2];
  for (int p = 0; p < 2; ++p) {
    const double theta = s[2 + 2 * p], omega = s[3 + 2 * p];
    const double ml = kHalfLength[p] * kPoleMass[p];
    // The portable sine and cosine: libm's differ between CPUs (glibc's FMA variants), and a
    // benchmark's figures should not. The poles stay within 36 degrees while a run counts, so
    // mostly below 0.5 rad, where the shortcut gives sincos's bits without its reduction.
    const pmath::SinCos sc = pmath::sincos_for_small_angles(theta);
    cos_t[p] = sc.cos;
    g_sin_t[p] = kGravity * sc.sin;
    friction[p] = kHingeFriction * omega / ml;
    f_sum +=
        ml * omega * omega * sc.sin + 0.75 * kPoleMass[p] * cos_t[p] * (friction[p] + g_sin_t[p]);
    m_sum += kPoleMass[p] * (1.0 - 0.75 * cos_t[p] * cos_t[p]);
  }
  State d;
  d[0] = s[1];
  d[1] = (force + f_sum) / (m_sum + kCartMass);
  for (int p = 0; p < 2; ++p) {
    d[2 + 2 * p] = s[3 + 2 * p];
    d[3 + 2 * p] = -0.75 * (d[1] * cos_t[p] + g_sin_t[p] + friction[p]) / kHalfLength[p];
  }
  return d;
}

void CartPole::act(double force) {
  const double h = kTimeStep;
  for (int i = 0; i < integration_steps_; ++i) {
    const State k1 = derivatives(state_, force);
    const State k2 = derivatives(add_scaled(state_, k1, h / 2), force);
    const State k3 = derivatives(add_scaled(state_, k2, h / 2), force);
    const State k4 = derivatives(add_scaled(state_, k3, h), force);
    for (int j = 0; j < 6; ++j) state_[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
}

bool CartPole::failed() const {
  return std::abs(state_[0]) > kTrackLimit || std::abs(state_[2]) > kAngleLimit ||
         std::abs(state_[4]) > kAngleLimit;
}

std::array<double, 6> CartPole::inputs() const {
  return {state_[0] / 4.8, state_[1] / 2.0,  state_[2] / 0.52,
          state_[3] / 2.0, state_[4] / 0.52, state_[5] / 2.0};
}

std::array<double, 3> CartPole::position_inputs() const {
  return {state_[0] / 4.8, state_[2] / 0.52, state_[4] / 0.52};
}

double CartPole::force(double output) {
  return (output - 0.5) * 2.0 * kForceMax;
}

Network pole_network(const Genome& g, const Config& c) {
  return Network(g, c.activation,
                 c.allow_recurrent ? NetworkMode::kRecurrent : NetworkMode::kFeedForward,
                 c.bias_value);
}

Config pole_config() {
  return Config::paper(6, 1);
}

Outcome evaluate_pole(const Genome& g, const Config& c, const PoleSettings& settings) {
  const Network net = pole_network(g, c);
  NetworkState state(net, 1);
  CartPole cart(settings);
  const int steps = balance(net, state, cart, settings.max_steps, true, [](const CartPole&) {});
  return {static_cast<double>(steps), steps == settings.max_steps};
}

Task pole_task(const Config& c, const PoleSettings& settings) {
  return {[c, settings](const Genome& g, uint64_t) { return evaluate_pole(g, c, settings); }, {}};
}

}  // namespace forage::neat::tasks
