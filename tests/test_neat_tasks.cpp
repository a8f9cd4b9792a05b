// The paper's benchmarks as library tasks: XOR solved in a few runs; the cart-pole physics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "algorithms/neatfa/neat/tasks/benchmark.hpp"
#include "algorithms/neatfa/neat/tasks/pole.hpp"
#include "algorithms/neatfa/neat/tasks/xor.hpp"

namespace forage::neat::tasks {
namespace {

TEST(NeatTasks, XorIsSolvedInAFewRuns) {
  const Config c = xor_config();
  const auto task = [&](const Genome& g, uint64_t) { return evaluate_xor(g, c); };
  const BenchmarkSummary s = run_benchmark(c, task, 5, 100, 1, 2);
  EXPECT_EQ(s.failures, 0);
  EXPECT_GT(s.mean_hidden_nodes, 0.9);  // XOR needs a hidden node
  EXPECT_LT(s.mean_evaluations, 15000);
}

TEST(NeatTasks, BenchmarkIsIndependentOfThreads) {
  const Config c = xor_config();
  const auto task = [&](const Genome& g, uint64_t) { return evaluate_xor(g, c); };
  const BenchmarkSummary a = run_benchmark(c, task, 4, 30, 9, 1);
  const BenchmarkSummary b = run_benchmark(c, task, 4, 30, 9, 2);
  EXPECT_EQ(a.mean_evaluations, b.mean_evaluations);
  EXPECT_EQ(a.mean_connections, b.mean_connections);
  EXPECT_EQ(a.failures, b.failures);
}

TEST(NeatTasks, UnpushedCartFallsAndFailsInTime) {
  PoleSettings p;
  p.initial_angle_degrees = 4.5;
  CartPole cart(p);
  int steps = 0;
  while (!cart.failed() && steps < 10000) {
    cart.act(0.0);
    ++steps;
  }
  // Falling from 4.5 degrees to 36 takes around a second (2 x 0.01 s per step).
  EXPECT_GT(steps, 20);
  EXPECT_LT(steps, 200);
  EXPECT_GT(cart.state()[2], 0.0);  // the long pole fell the way it leaned
  EXPECT_LT(cart.state()[0], 0.0);  // pushing the cart back
}

TEST(NeatTasks, PoleInputsAreScaled) {
  PoleSettings p;
  p.initial_angle_degrees = 1.0;
  const CartPole cart(p);
  EXPECT_NEAR(cart.inputs()[2], (std::numbers::pi / 180) / 0.52, 1e-12);
  EXPECT_EQ(cart.inputs()[0], 0.0);
}

}  // namespace
}  // namespace forage::neat::tasks
