// The paper's benchmarks as library tasks: XOR solved in a few runs; the cart-pole physics;
// the double pole without velocities (Gruau's fitness, the generalisation test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "algorithms/neatfa/neat/tasks/benchmark.hpp"
#include "algorithms/neatfa/neat/tasks/pole.hpp"
#include "algorithms/neatfa/neat/tasks/pole_nv.hpp"
#include "algorithms/neatfa/neat/tasks/xor.hpp"
#include "tests/neat/neat_test_util.hpp"

namespace forage::neat::tasks {
namespace {

TEST(NeatTasks, XorIsSolvedInAFewRuns) {
  const Config c = xor_config();
  const Task task = xor_task(c);
  const BenchmarkSummary s = run_benchmark(c, task, 5, 100, 1, 2);
  EXPECT_EQ(s.failures, 0);
  EXPECT_GT(s.mean_hidden_nodes, 0.9);  // XOR needs a hidden node
  EXPECT_LT(s.mean_evaluations, 15000);
}

TEST(NeatTasks, BenchmarkIsIndependentOfThreads) {
  const Config c = xor_config();
  const Task task = xor_task(c);
  const BenchmarkSummary a = run_benchmark(c, task, 4, 30, 9, 1);
  const BenchmarkSummary b = run_benchmark(c, task, 4, 30, 9, 2);
  EXPECT_EQ(a.mean_evaluations, b.mean_evaluations);
  EXPECT_EQ(a.mean_connections, b.mean_connections);
  EXPECT_EQ(a.failures, b.failures);
}

Species species_of(uint64_t id, std::vector<int> members, int stagnant_generations) {
  Species sp;
  sp.id = id;
  sp.members = std::move(members);
  sp.stagnant_generations = stagnant_generations;
  return sp;
}

TEST(NeatTasks, ChampionPickerTriesEachSpeciesChampionUntilOneImproves) {
  // Species 1's champion (index 1) is the fittest, then species 2's (3), then species 3's (4).
  const std::vector<double> fitness = {0.2, 0.9, 0.1, 0.5, 0.3};
  std::vector<Species> species = {species_of(1, {0, 1}, 1), species_of(2, {2, 3}, 1),
                                  species_of(3, {4}, 1)};
  ChampionPicker picker;
  EXPECT_EQ(picker.pick(species, fitness), 1);
  EXPECT_EQ(picker.pick(species, fitness), 3);  // species 1 was tried and has not improved
  EXPECT_EQ(picker.pick(species, fitness), 4);
  EXPECT_EQ(picker.pick(species, fitness), 1);  // all tried: the fittest again
  species[1].stagnant_generations = 0;          // species 2's best rose
  EXPECT_EQ(picker.pick(species, fitness), 3);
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

void expect_state(const CartPole::State& got, const CartPole::State& want) {
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << "state[" << i << "]";
}

TEST(NeatTasks, CartFollowsWielandsEquationsUnderRk4) {
  // Reference values from an independent implementation of the standard equations (Wieland
  // 1991 as in Gruau et al. 1996: half-lengths 0.5 / 0.05 m, masses 0.1 / 0.01 kg, cart 1 kg,
  // hinge friction 2e-6, g = 9.8), classic RK4 with h = 0.01 s, two steps per decision.
  CartPole cart({0.1, -0.2, 0.05, 0.1, -0.03, 0.2}, 2);
  cart.act(7.0);
  expect_state(cart.state(), {0.097355535056620812, -0.064443386917379886, 0.050117248882073848,
                              -0.088273788526106151, -0.047262851645543232, -1.9341361708447238});
  CartPole pushed_back({0.1, -0.2, 0.05, 0.1, -0.03, 0.2}, 2);
  for (int i = 0; i < 10; ++i) pushed_back.act(-3.0);
  expect_state(pushed_back.state(),
               {0.00057386359559562401, -0.7943869194862111, 0.18071845023763763,
                1.2684612535714777, 1.2792114914585404, 17.205232154298681});
  EXPECT_TRUE(pushed_back.failed());  // the short pole is past 36 degrees
}

// The cart's physics takes its sines and cosines from common/portable_math.hpp, so a
// trajectory is the same bits on every CPU (libm's differ between glibc's SSE2 and FMA
// variants). Pinned here; scripts/cross-cpu-check also runs this on emulated SSE2-only and
// AVX2 CPUs.
TEST(NeatTasks, CartTrajectoryIsPinnedBitForBit) {
  CartPole cart({0.1, -0.2, 0.05, 0.1, -0.03, 0.2}, 2);
  for (int i = 0; i < 300; ++i) cart.act(i % 3 == 0 ? 9.0 : -4.5);
  const CartPole::State want = {-0x1.15affee7b66c8p-1, -0x1.36086a9f64201p-2,
                                -0x1.f384ece95088fp+0, -0x1.9b5534049dc2ap+2,
                                -0x1.3b25050dcb1c3p+2, -0x1.960d760e61f76p+0};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(cart.state()[i], want[i])
        << "state[" << i << "] = " << std::hexfloat << cart.state()[i];
  }
}

TEST(NeatTasks, GruauFitnessRewardsACalmCart) {
  EXPECT_DOUBLE_EQ(gruau_fitness(std::vector<double>(50, 1.0)), 0.1 * 0.05);  // t < 100: f1 only
  std::vector<double> jiggle(1000, 9.0);
  std::fill(jiggle.end() - 100, jiggle.end(), 0.5);  // only the last 100 decisions count
  EXPECT_DOUBLE_EQ(gruau_fitness(jiggle), 0.1 + 0.9 * 0.75 / 50.0);
}

TEST(NeatTasks, GeneralisationStartsSpanTheRanges) {
  const auto starts = generalisation_starts();
  ASSERT_EQ(starts.size(), 625u);
  const double degree = std::numbers::pi / 180;
  expect_state(starts.front(),
               {-0.9 * 2.16, -0.9 * 1.35, -0.9 * 3.6 * degree, -0.9 * 8.6 * degree, 0, 0});
  expect_state(starts.back(),
               {0.9 * 2.16, 0.9 * 1.35, 0.9 * 3.6 * degree, 0.9 * 8.6 * degree, 0, 0});
  expect_state(starts[312], {0, 0, 0, 0, 0, 0});  // the middle one: 0.5 of every range
}

// Positions only, a recurrent self-loop on the output so that the network has a memory.
Genome recurrent_pole_genome(double w_x, double w_theta1, double w_self) {
  return testing::make_genome(
      3, true, 1, {}, {{0, 0, 4, w_x}, {1, 1, 4, w_theta1}, {2, 3, 4, 0.1}, {3, 4, 4, w_self}});
}

TEST(NeatTasks, GeneralisationRunsEqualSeparateRunsFromFreshStates) {
  const Config c = pole_nv_config();
  const Genome g = recurrent_pole_genome(0.5, 3.0, -0.4);
  const auto starts = generalisation_starts();
  const std::vector<int> batched = generalisation_steps(g, c, 2);
  ASSERT_EQ(batched.size(), starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Network net = pole_network(g, c);
    NetworkState state(net, 1);
    CartPole cart(starts[i], 2);
    ASSERT_EQ(batched[i],
              balance(net, state, cart, kGeneralisationSteps, false, [](const CartPole&) {}))
        << "start " << i;
  }
  EXPECT_NE(*std::min_element(batched.begin(), batched.end()),
            *std::max_element(batched.begin(), batched.end()));  // the starts differ
}

TEST(NeatTasks, PoleWithoutVelocitiesSeesOnlyPositions) {
  PoleSettings p;
  p.initial_angle_degrees = 4.5;
  const Config c = pole_nv_config();
  EXPECT_EQ(c.inputs, 3);
  EXPECT_TRUE(c.allow_recurrent);
  const CartPole cart({0.48, 1.0, 0.052, 1.0, -0.026, 1.0}, 2);
  const auto in = cart.position_inputs();
  EXPECT_DOUBLE_EQ(in[0], 0.1);
  EXPECT_DOUBLE_EQ(in[1], 0.1);
  EXPECT_DOUBLE_EQ(in[2], -0.05);
  // A network that never pushes cannot hold the poles: fitness t / 10000 with t < 100, and no
  // champion test passes.
  const Genome idle = recurrent_pole_genome(0, 0, 0);
  const Outcome o = evaluate_pole_nv(idle, c, p);
  EXPECT_FALSE(o.solved);
  EXPECT_GT(o.fitness, 0.0);
  EXPECT_LT(o.fitness, 0.01);
  EXPECT_FALSE(champion_test_nv(idle, c, p).solved);
}

}  // namespace
}  // namespace forage::neat::tasks
