#include "algorithms/neatfa/neat/tasks/xor.hpp"

#include <cmath>

#include "algorithms/neatfa/neat/network.hpp"

namespace forage::neat::tasks {

Config xor_config() {
  Config c = Config::paper(2, 1);
  c.weight_power = 6.0;
  return c;
}

Outcome evaluate_xor(const Genome& g, const Config& c) {
  static constexpr float kIn[4][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
  static constexpr bool kTarget[4] = {false, true, true, false};
  const Network net(g, c.activation,
                    c.allow_recurrent ? NetworkMode::kRecurrent : NetworkMode::kFeedForward,
                    c.bias_value);
  NetworkState state(net, 4);
  for (int p = 0; p < 4; ++p) {
    state.inputs()(p, 0) = kIn[p][0];
    state.inputs()(p, 1) = kIn[p][1];
  }
  net.step(state);
  double error = 0;
  bool solved = true;
  for (int p = 0; p < 4; ++p) {
    const double out = state.outputs()(p, 0);
    error += std::abs(out - (kTarget[p] ? 1.0 : 0.0));
    solved = solved && ((out >= 0.5) == kTarget[p]);
  }
  return {(4.0 - error) * (4.0 - error), solved};
}

Task xor_task(const Config& c) {
  return {[c](const Genome& g, uint64_t) { return evaluate_xor(g, c); }, {}};
}

}  // namespace forage::neat::tasks
