// The phenome: hand-computed activations in both modes, the documented recurrent delay,
// batch == one lane at a time, every SIMD level giving the same bits, pruning, NaN safety, and
// cycle detection.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "algorithms/neatfa/neat/network.hpp"
#include "algorithms/neatfa/neat/network_kernel.hpp"
#include "algorithms/neatfa/neat/tasks/xor.hpp"
#include "common/error.hpp"
#include "common/rng.hpp"
#include "tests/neat/neat_test_util.hpp"
#include "tests/simd_levels.hpp"

namespace forage::neat {
namespace {

using testing::make_genome;

double sig(double x) {
  return activate_scalar(Activation::kSteepenedSigmoid, x);
}

TEST(NeatNetwork, FeedForwardMatchesHandComputation) {
  // in0, in1, bias(2), out(3), hidden 4: h = s(0.5 in0 - in1 + 0.25), out = s(2 h - 0.5 in0)
  const Genome g = make_genome(
      2, true, 1, {4},
      {{0, 0, 4, 0.5}, {1, 1, 4, -1.0}, {2, 2, 4, 0.25}, {3, 4, 3, 2.0}, {4, 0, 3, -0.5}});
  const Network net(g, Activation::kSteepenedSigmoid, NetworkMode::kFeedForward);
  NetworkState state(net, 1);
  double out = 0;
  const double in[2] = {0.3, 0.8};
  net.activate(state, in, std::span<double>(&out, 1));
  const double h = sig(0.5 * 0.3 - 0.8 + 0.25);
  EXPECT_NEAR(out, sig(2 * h - 0.5 * 0.3), 1e-6);
}

TEST(NeatNetwork, BiasNodeHoldsTheGivenValue) {
  // in0, bias(1), out(2): out = tanh(0.5 in0 + 2 bias).
  const Genome g = make_genome(1, true, 1, {}, {{0, 0, 2, 0.5}, {1, 1, 2, 2.0}});
  for (const double bias : {1.0, 0.5}) {
    const Network net(g, Activation::kTanh, NetworkMode::kRecurrent, bias);
    NetworkState state(net, 2);
    state.inputs().setConstant(0.4f);
    net.step(state);
    state.reset_lane(1);  // restores lane 1's bias too
    state.inputs().setConstant(0.4f);
    net.step(state);
    for (int lane = 0; lane < 2; ++lane) {
      EXPECT_NEAR(state.outputs()(lane, 0), std::tanh(0.5 * 0.4 + 2 * bias), 1e-6) << bias;
    }
  }
}

TEST(NeatNetwork, RecurrentDelayIsOneStepPerHop) {
  // in0 -> hidden 2 -> out 1: the output sees an input one step after the hidden node does.
  const Genome g = make_genome(1, false, 1, {2}, {{0, 0, 2, 1.0}, {1, 2, 1, 1.0}});
  const Network net(g, Activation::kTanh, NetworkMode::kRecurrent);
  NetworkState state(net, 1);
  double out = 0;
  const double one = 1.0, zero = 0.0;
  net.activate(state, std::span<const double>(&one, 1), std::span<double>(&out, 1));
  EXPECT_NEAR(out, std::tanh(0.0), 1e-6);  // hidden was 0 in the previous step
  net.activate(state, std::span<const double>(&zero, 1), std::span<double>(&out, 1));
  EXPECT_NEAR(out, std::tanh(std::tanh(1.0)), 1e-6);  // the pulse arrives one step later
  net.activate(state, std::span<const double>(&zero, 1), std::span<double>(&out, 1));
  EXPECT_NEAR(out, std::tanh(std::tanh(0.0)), 1e-6);
}

TEST(NeatNetwork, TwoStepLoopAndSelfLoop) {
  // Loop: out 1 <-> hidden 2 (weights 1.5 and -0.7), input into the output; and a self-loop
  // on the output (0.4). Computed by hand step by step.
  const Genome g = make_genome(1, false, 1, {2},
                               {{0, 0, 1, 1.0}, {1, 1, 2, 1.5}, {2, 2, 1, -0.7}, {3, 1, 1, 0.4}});
  const Network net(g, Activation::kBipolarSigmoid, NetworkMode::kRecurrent);
  NetworkState state(net, 1);
  auto f = [](double x) { return activate_scalar(Activation::kBipolarSigmoid, x); };
  double o = 0, h = 0;
  const double inputs[4] = {1.0, -0.5, 0.0, 2.0};
  for (double in : inputs) {
    const double o_next = f(in + -0.7 * h + 0.4 * o);
    const double h_next = f(1.5 * o);
    o = o_next;
    h = h_next;
    double out = 0;
    net.activate(state, std::span<const double>(&in, 1), std::span<double>(&out, 1));
    EXPECT_NEAR(out, o, 1e-6);
  }
}

TEST(NeatNetwork, FeedForwardRejectsCycles) {
  const Genome g = make_genome(1, false, 1, {2}, {{0, 0, 2, 1.0}, {1, 2, 1, 1.0}, {2, 1, 2, 1.0}});
  EXPECT_THROW(Network(g, Activation::kTanh, NetworkMode::kFeedForward), UserError);
  const Genome self = make_genome(1, false, 1, {}, {{0, 0, 1, 1.0}, {1, 1, 1, 1.0}});
  EXPECT_THROW(Network(self, Activation::kTanh, NetworkMode::kFeedForward), UserError);
  EXPECT_NO_THROW(Network(g, Activation::kTanh, NetworkMode::kRecurrent));
}

TEST(NeatNetwork, PrunesNodesThatCannotReachAnOutput) {
  const Genome g =
      make_genome(1, false, 1, {2, 3}, {{0, 0, 1, 1.0}, {1, 0, 2, 1.0}, {2, 2, 3, 1.0}});
  const Network net(g, Activation::kTanh, NetworkMode::kRecurrent);
  EXPECT_EQ(net.columns(), 2);
  EXPECT_EQ(net.connections(), 1);
}

Genome random_recurrent_genome(uint64_t seed, int inputs, int outputs, int hidden, int links) {
  Rng rng(seed);
  Genome g;
  for (int i = 0; i < inputs; ++i) g.nodes.push_back({i, NodeType::kInput});
  for (int i = 0; i < outputs; ++i) g.nodes.push_back({inputs + i, NodeType::kOutput});
  for (int i = 0; i < hidden; ++i) g.nodes.push_back({inputs + outputs + i, NodeType::kHidden});
  const int n = inputs + outputs + hidden;
  int64_t innovation = 0;
  while (static_cast<int>(g.connections.size()) < links) {
    const int from = static_cast<int>(rng.below(n));
    const int to = inputs + static_cast<int>(rng.below(n - inputs));
    if (g.has_connection(from, to)) continue;
    g.connections.push_back({innovation++, from, to, rng.uniform(-3, 3), rng.bernoulli(0.9)});
  }
  return g;
}

TEST(NeatNetwork, BatchEqualsOneLaneAtATime) {
  const Genome g = random_recurrent_genome(7, 5, 3, 12, 60);
  const Network net(g, Activation::kBipolarSigmoid, NetworkMode::kRecurrent);
  constexpr int kLanes = 37;  // not a multiple of the block size
  NetworkState batch(net, kLanes);
  std::vector<NetworkState> singles(kLanes, NetworkState(net, 1));
  Rng rng(3);
  for (int step = 0; step < 20; ++step) {
    std::vector<std::vector<double>> in(kLanes, std::vector<double>(5));
    for (int l = 0; l < kLanes; ++l) {
      for (int i = 0; i < 5; ++i) {
        in[l][i] = static_cast<float>(rng.uniform(-2, 2));
        batch.inputs()(l, i) = static_cast<float>(in[l][i]);
      }
    }
    net.step(batch);
    for (int l = 0; l < kLanes; ++l) {
      double out[3];
      net.activate(singles[l], in[l], out);
      for (int j = 0; j < 3; ++j) ASSERT_EQ(static_cast<float>(out[j]), batch.outputs()(l, j));
    }
  }
}

// Every SIMD level the CPU runs (AVX-512 down to plain C++) computes the same bits: the
// activations over a dense grid, and 40 steps of a recurrent network over 37 lanes.
TEST(NeatNetwork, EverySimdLevelGivesTheSameBits) {
  std::vector<float> grid(100001);
  for (std::size_t i = 0; i < grid.size(); ++i) grid[i] = -30.0f + 60.0f * i / (grid.size() - 1);
  const Genome g = random_recurrent_genome(11, 5, 3, 20, 90);
  const Network net(g, Activation::kBipolarSigmoid, NetworkMode::kRecurrent);
  auto run = [&] {
    std::vector<float> values;
    for (int a = 0; a < static_cast<int>(activation_names().size()); ++a) {
      std::vector<float> y = grid;
      activate_floats(static_cast<Activation>(a), y.data(), static_cast<int>(y.size()));
      values.insert(values.end(), y.begin(), y.end());
    }
    NetworkState state(net, 37);
    Rng rng(5);
    for (int step = 0; step < 40; ++step) {
      for (int l = 0; l < 37; ++l) {
        for (int i = 0; i < 5; ++i) state.inputs()(l, i) = static_cast<float>(rng.uniform(-3, 3));
      }
      net.step(state);
      for (int l = 0; l < 37; ++l) {
        for (int j = 0; j < 3; ++j) values.push_back(state.outputs()(l, j));
      }
    }
    return values;
  };
  const std::vector<float> reference = run();
  at_every_simd_level([&] {
    const std::vector<float> values = run();
    ASSERT_EQ(values.size(), reference.size());
    EXPECT_EQ(std::memcmp(values.data(), reference.data(), values.size() * sizeof(float)), 0);
  });
  EXPECT_THROW(use_simd_target("no-such-level"), UserError);
}

// The float kernel's activations are within 2e-7 of the double formulas.
TEST(NeatNetwork, FloatActivationsMatchTheScalarFormulas) {
  for (int a = 0; a < static_cast<int>(activation_names().size()); ++a) {
    std::vector<float> x(20001);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = -20.0f + 40.0f * i / (x.size() - 1);
    std::vector<float> y = x;
    activate_floats(static_cast<Activation>(a), y.data(), static_cast<int>(y.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_NEAR(y[i], activate_scalar(static_cast<Activation>(a), x[i]), 2e-7)
          << activation_names()[a] << " at " << x[i];
    }
  }
}

TEST(NeatNetwork, ResetLaneRestartsOnlyThatLane) {
  const Genome g = random_recurrent_genome(11, 2, 1, 4, 12);
  const Network net(g, Activation::kTanh, NetworkMode::kRecurrent);
  NetworkState a(net, 2), fresh(net, 2);
  a.inputs().setConstant(0.5f);
  fresh.inputs().setConstant(0.5f);
  net.step(a);
  net.step(a);
  a.reset_lane(1);
  net.step(a);
  net.step(fresh);
  EXPECT_EQ(a.outputs()(1, 0), fresh.outputs()(1, 0));
}

TEST(NeatNetwork, NonFiniteInputsNeverReachOutputs) {
  const Genome g = random_recurrent_genome(5, 3, 2, 6, 25);
  for (Activation a : {Activation::kSteepenedSigmoid, Activation::kSigmoid,
                       Activation::kBipolarSigmoid, Activation::kTanh}) {
    const Network net(g, a, NetworkMode::kRecurrent);
    NetworkState state(net, 3);
    const float bad[3] = {std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(), -1e30f};
    for (int step = 0; step < 5; ++step) {
      for (int l = 0; l < 3; ++l) state.inputs().row(l).setConstant(bad[l]);
      net.step(state);
      EXPECT_TRUE(state.outputs().isFinite().all()) << activation_name(a);
    }
  }
}

TEST(NeatNetwork, HandBuiltXorIsSolved) {
  // h = s(in0 + in1 - 1.5) (AND), out = s(in0 + in1 - 2 h - 0.5)
  const Genome g = make_genome(2, true, 1, {4},
                               {{0, 0, 4, 1.0},
                                {1, 1, 4, 1.0},
                                {2, 2, 4, -1.5},
                                {3, 0, 3, 1.0},
                                {4, 1, 3, 1.0},
                                {5, 4, 3, -2.0},
                                {6, 2, 3, -0.5}});
  const tasks::Outcome o = tasks::evaluate_xor(g, tasks::xor_config());
  EXPECT_TRUE(o.solved);
  EXPECT_GT(o.fitness, 11.0);
}

}  // namespace
}  // namespace forage::neat
