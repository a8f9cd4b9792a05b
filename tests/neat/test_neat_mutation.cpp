// Mutations and innovation numbering.
#include <gtest/gtest.h>

#include "algorithms/neatfa/neat/mutation.hpp"
#include "tests/neat/neat_test_util.hpp"

namespace forage::neat {
namespace {

using testing::Link;
using testing::make_genome;

Config ff_config() {
  return Config::paper(2, 1);
}

TEST(NeatInnovation, SameMutationInOneGenerationGetsSameNumbers) {
  InnovationTracker t(10, 20);
  EXPECT_EQ(t.link(1, 5), 10);
  EXPECT_EQ(t.link(2, 5), 11);
  EXPECT_EQ(t.link(1, 5), 10);  // a second genome adding 1 -> 5
  const auto a = t.split(3, 0, 4);
  const auto b = t.split(3, 0, 4);  // another genome splitting innovation 3
  EXPECT_EQ(a.node, 20);
  EXPECT_EQ(a.in_innovation, 12);
  EXPECT_EQ(a.out_innovation, 13);
  EXPECT_EQ(b.node, a.node);
  EXPECT_EQ(b.in_innovation, a.in_innovation);
  EXPECT_EQ(t.link(0, 20), 12);  // add-link of a split's pair matches the split
  // The next generation's tracker continues the counters: the same mutation is new again.
  InnovationTracker next(t.next_innovation(), t.next_node_id());
  EXPECT_EQ(next.link(1, 5), 14);
  EXPECT_EQ(next.split(3, 0, 4).node, 21);
}

TEST(NeatInnovation, InitialGenomesShareInnovations) {
  Config c = ff_config();
  Rng rng(1);
  InnovationTracker t = initial_tracker(c);
  const Genome a = initial_genome(c, rng, t);
  const Genome b = initial_genome(c, rng, t);
  ASSERT_EQ(a.connections.size(), 3u);  // 2 inputs + bias -> 1 output
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.connections[i].innovation, b.connections[i].innovation);
    EXPECT_EQ(a.connections[i].from, b.connections[i].from);
  }
  EXPECT_NE(a.connections[0].weight, b.connections[0].weight);
}

TEST(NeatMutation, RandomHiddenStartIsFullyAndRecurrentlyConnected) {
  Config c;  // NeatFA: recurrent, self-loops
  c.inputs = 2;
  c.outputs = 1;
  c.initial_topology = InitialTopology::kRandomHidden;
  Rng rng(5);
  InnovationTracker t = initial_tracker(c);
  for (int i = 0; i < 20; ++i) {
    const Genome g = initial_genome(c, rng, t);
    g.validate("initial");
    const int h = g.count(NodeType::kHidden);
    EXPECT_LE(h, 5);
    // Sources: 2 inputs + h hidden + 1 output; targets: h hidden + 1 output (self-loops too).
    EXPECT_EQ(static_cast<int>(g.connections.size()), (2 + h + 1) * (h + 1));
  }
}

TEST(NeatMutation, AddNodeSplitsAndNeverSplitsTheBias) {
  const Genome start = make_genome(1, true, 1, {}, {{0, 0, 2, 0.7}, {1, 1, 2, 0.3}});
  Rng rng(2);
  for (int i = 0; i < 50; ++i) {
    Genome g = start;
    InnovationTracker t(2, 3);
    ASSERT_TRUE(mutate_add_node(g, rng, t));
    g.validate("after add-node");
    EXPECT_FALSE(g.connections[0].enabled);  // 0 -> 2, the only splittable one
    EXPECT_TRUE(g.connections[1].enabled);
    ASSERT_EQ(g.connections.size(), 4u);
    EXPECT_EQ(g.connections[2].from, 0);
    EXPECT_EQ(g.connections[2].to, 3);
    EXPECT_EQ(g.connections[2].weight, 1.0);
    EXPECT_EQ(g.connections[3].weight, 0.7);
  }
}

// How often add-node splits each connection of a genome with `inputs` inputs (and the bias),
// all connected to one output: the split connection is the one add-node disables.
std::vector<double> split_frequencies(int inputs) {
  std::vector<Link> links;
  for (int i = 0; i <= inputs; ++i) links.push_back({i, i, inputs + 1, 0.5});  // i == inputs: bias
  const Genome start = make_genome(inputs, true, 1, {}, links);
  std::vector<double> freq(inputs, 0.0);
  Rng rng(8);
  const int kTrials = 4000;
  for (int t = 0; t < kTrials; ++t) {
    Genome g = start;
    InnovationTracker tracker(inputs + 1, inputs + 2);
    EXPECT_TRUE(mutate_add_node(g, rng, tracker));
    for (int i = 0; i < inputs; ++i) freq[i] += !g.connections[i].enabled / double(kTrials);
  }
  return freq;
}

TEST(NeatMutation, AddNodePrefersOldConnectionsInSmallGenomes) {
  // 5 splittable connections (6 genes): the k-th oldest with probability 0.7 x 0.3^k, the
  // newest taking the rest (0.3^4).
  const std::vector<double> small = split_frequencies(5);
  const double expected[5] = {0.7, 0.21, 0.063, 0.0189, 0.0081};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(small[k], expected[k], 0.02) << "connection " << k;
  // 20 splittable connections (21 genes): uniform.
  for (double f : split_frequencies(20)) EXPECT_NEAR(f, 0.05, 0.015);
}

TEST(NeatMutation, AddLinkNeverCreatesACycleWithoutRecurrence) {
  Config c = ff_config();
  c.add_node_prob = 0.3;
  c.add_link_prob = 0.9;
  Rng rng(9);
  for (int trial = 0; trial < 30; ++trial) {
    InnovationTracker t = initial_tracker(c);
    Genome g = initial_genome(c, rng, t);
    for (int i = 0; i < 60; ++i) {
      mutate(g, c, rng, t);
      mutate_toggle_enable(g, rng);
      g.validate("mutated");
      // Acyclic over all connections, so no enabling can ever close a cycle.
      Genome all_enabled = g;
      for (auto& conn : all_enabled.connections) conn.enabled = true;
      ASSERT_FALSE(has_enabled_cycle(all_enabled));
    }
  }
}

TEST(NeatMutation, AddLinkMayCloseCyclesWhenAllowed) {
  Config c;  // recurrent with self-loops
  c.inputs = 1;
  c.outputs = 1;
  Rng rng(4);
  bool self_loop = false;
  for (int trial = 0; trial < 50 && !self_loop; ++trial) {
    Genome g = make_genome(1, false, 1, {}, {{0, 0, 1, 0.5}});
    InnovationTracker t(1, 2);
    if (mutate_add_link(g, c, rng, t)) self_loop = g.has_connection(1, 1);
  }
  EXPECT_TRUE(self_loop);
}

TEST(NeatMutation, WeightsStayWithinTheLimit) {
  Config c = ff_config();
  c.weight_power = 5;
  c.weight_limit = 2;
  Genome g = make_genome(2, true, 1, {}, {{0, 0, 3, 1.9}, {1, 1, 3, -1.9}, {2, 2, 3, 0}});
  Rng rng(1);
  for (int i = 0; i < 100; ++i) {
    mutate_weights(g, c, rng);
    for (const auto& conn : g.connections) ASSERT_LE(std::abs(conn.weight), 2.0);
  }
}

}  // namespace
}  // namespace forage::neat
