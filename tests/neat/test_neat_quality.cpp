// NEAT's quality on the paper's benchmarks must not regress silently. A run's evaluation count
// is a function of the master seed, so a fixed set of runs gives one exact figure per build;
// each test fails when that figure rises above a ceiling a little above what this library
// measured when the test was written. A change that makes NEAT worse (a rule switched
// off, a worse default) fails here the day it lands; one that makes it better should lower the
// ceiling.
//
// The figures are the same on every x86-64 CPU: the network's kernel computes the same bits at
// every SIMD level, and the cart's physics uses the portable sine and cosine
// (docs/reproducibility.md). Any change to that arithmetic sends every run another course (a
// change of the network's rounding once moved `forage neat xor --seed 1` from 4,525 to 5,664
// evaluations). The XOR set is large enough (a standard error of about 4% of its mean) to stay
// under its ceiling through such a change; the double-pole set is smaller for time (about 13%),
// so after such a change re-measure it before trusting its ceiling.
#include <gtest/gtest.h>

#include "algorithms/neatfa/neat/tasks/benchmark.hpp"
#include "algorithms/neatfa/neat/tasks/pole.hpp"
#include "algorithms/neatfa/neat/tasks/xor.hpp"

namespace forage::neat::tasks {
namespace {

TEST(NeatQuality, XorEvaluationsStayUnderTheCeiling) {
  // Measured: 4,651 mean evaluations over these 200 runs (the paper: 4,755).
  const Config c = xor_config();
  const BenchmarkSummary s = run_benchmark(c, xor_task(c), 200, 100, 1, 2);
  EXPECT_EQ(s.failures, 0);
  EXPECT_LT(s.mean_evaluations, 5000.0);
}

TEST(NeatQuality, DoublePoleEvaluationsStayUnderTheCeiling) {
  // Measured: 4,736 mean evaluations over these 40 runs (the paper: 3,600; seeds 2-4 give
  // 3,627, 3,984 and 5,102; with libm's sine and cosine in the cart, 4,535, and seeds 2-4
  // 3,884, 4,274 and 4,516). The ceiling is 10% up: a change that only reroutes the random
  // stream moves a set this small by about 13%.
  const Config c = pole_config();
  const BenchmarkSummary s = run_benchmark(c, pole_task(c, PoleSettings{}), 40, 200, 1, 2);
  EXPECT_EQ(s.failures, 0);
  EXPECT_LT(s.mean_evaluations, 5200.0);
}

}  // namespace
}  // namespace forage::neat::tasks
