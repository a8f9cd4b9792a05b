#include "algorithms/neatfa/neat/tasks/pole_nv.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace forage::neat::tasks {

Config pole_nv_config() {
  Config c = Config::paper(3, 1);
  c.bias_value = 0.5;
  c.allow_recurrent = true;
  c.allow_self_loops = true;
  c.population_size = 1000;
  c.weight_coefficient = 3.0;
  c.compatibility_threshold = 4.0;
  c.survival_fraction = 0.4;
  c.weight_power = 1.8;
  c.add_node_prob = 0.01;
  c.add_link_prob = 0.3;
  c.toggle_enable_prob = 0.1;
  return c;
}

double gruau_fitness(const std::vector<double>& jiggle) {
  const auto t = static_cast<int>(jiggle.size());
  const double f1 = static_cast<double>(t) / kGruauSteps;
  if (t < 100) return 0.1 * f1;
  const double last_100 = std::accumulate(jiggle.end() - 100, jiggle.end(), 0.0);
  // The state is never exactly still, but a finite fitness must not hang on that.
  return 0.1 * f1 + 0.9 * 0.75 / std::max(last_100, 1e-12);
}

Outcome evaluate_pole_nv(const Genome& g, const Config& c, const PoleSettings& settings) {
  const Network net = pole_network(g, c);
  NetworkState state(net, 1);
  CartPole cart(settings);
  std::vector<double> jiggle;
  jiggle.reserve(kGruauSteps);
  balance(net, state, cart, kGruauSteps, false, [&](const CartPole& cp) {
    const CartPole::State& s = cp.state();
    jiggle.push_back(std::abs(s[0]) + std::abs(s[1]) + std::abs(s[2]) + std::abs(s[3]));
  });
  return {gruau_fitness(jiggle), false};
}

std::vector<CartPole::State> generalisation_starts() {
  constexpr double kFraction[5] = {0.05, 0.25, 0.5, 0.75, 0.95};
  constexpr double kDegree = std::numbers::pi / 180.0;
  // Half-ranges of x, x', theta1, theta1'.
  constexpr double kRange[4] = {2.16, 1.35, 3.6 * kDegree, 8.6 * kDegree};
  auto value = [&](int var, int k) { return (2.0 * kFraction[k] - 1.0) * kRange[var]; };
  std::vector<CartPole::State> starts;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b)
      for (int d = 0; d < 5; ++d)
        for (int e = 0; e < 5; ++e)
          starts.push_back({value(0, a), value(1, b), value(2, d), value(3, e), 0.0, 0.0});
  return starts;
}

std::vector<int> generalisation_steps(const Genome& g, const Config& c, int integration_steps) {
  // All start states at once, one lane each: a lane's values do not depend on the others, so
  // this equals 625 separate runs from fresh network states.
  const std::vector<CartPole::State> starts = generalisation_starts();
  const int n = static_cast<int>(starts.size());
  const Network net = pole_network(g, c);
  NetworkState state(net, n);
  std::vector<CartPole> carts;
  for (const auto& s : starts) carts.emplace_back(s, integration_steps);
  std::vector<int> steps(n, 0);
  for (int step = 0; step < kGeneralisationSteps; ++step) {
    for (int l = 0; l < n; ++l) {
      const auto in = carts[l].position_inputs();
      for (int i = 0; i < 3; ++i) state.inputs()(l, i) = static_cast<float>(in[i]);
    }
    net.step(state);
    for (int l = 0; l < n; ++l) {
      if (steps[l] < step) continue;  // failed earlier
      carts[l].act(CartPole::force(state.outputs()(l, 0)));
      if (!carts[l].failed()) ++steps[l];
    }
  }
  return steps;
}

int generalisation_score(const Genome& g, const Config& c, int integration_steps) {
  const std::vector<int> steps = generalisation_steps(g, c, integration_steps);
  return static_cast<int>(std::count(steps.begin(), steps.end(), kGeneralisationSteps));
}

ChampionVerdict champion_test_nv(const Genome& g, const Config& c, const PoleSettings& settings) {
  const Network net = pole_network(g, c);
  NetworkState state(net, 1);
  CartPole cart(settings);
  const int steps = balance(net, state, cart, settings.max_steps, false, [](const CartPole&) {});
  if (steps < settings.max_steps) return {};
  const int score = generalisation_score(g, c, settings.integration_steps);
  return {score >= kGeneralisationNeeded, score};
}

Task pole_nv_task(const Config& c, const PoleSettings& settings) {
  return {[c, settings](const Genome& g, uint64_t) { return evaluate_pole_nv(g, c, settings); },
          [c, settings](const Genome& g) { return champion_test_nv(g, c, settings); }};
}

}  // namespace forage::neat::tasks
