// Crossover on hand-built genomes, and the exact disable rate.
#include <gtest/gtest.h>

#include "algorithms/neatfa/neat/crossover.hpp"
#include "tests/neat/neat_test_util.hpp"

namespace forage::neat {
namespace {

using testing::make_genome;

// The paper's figure 4, in spirit: parents sharing innovations 0-2, each with its own others.
Genome fitter_parent() {
  return make_genome(2, false, 1, {3, 5},
                     {{0, 0, 2, 1.0},
                      {1, 1, 2, 2.0},
                      {2, 0, 3, 3.0},
                      {4, 3, 2, 4.0},
                      {6, 0, 5, 5.0},
                      {7, 5, 2, 6.0}});
}
Genome other_parent() {
  return make_genome(2, false, 1, {3, 4},
                     {{0, 0, 2, -1.0},
                      {1, 1, 2, -2.0},
                      {2, 0, 3, -3.0},
                      {3, 1, 3, -4.0},
                      {5, 4, 2, -5.0},
                      {8, 4, 3, -6.0}});
}

TEST(NeatCrossover, ChildHasTheFitterParentsGenes) {
  Config c;
  c.mate_average_prob = 0.0;
  Rng rng(1);
  int from_other = 0;
  const Genome fitter = fitter_parent();
  for (int i = 0; i < 200; ++i) {
    const Genome child = crossover(fitter, other_parent(), c, rng);
    child.validate("child");
    ASSERT_EQ(child.nodes, fitter.nodes);
    ASSERT_EQ(child.connections.size(), 6u);
    for (std::size_t k = 0; k < 6; ++k) {
      const auto& gene = child.connections[k];
      const auto& mine = fitter.connections[k];
      EXPECT_EQ(gene.innovation, mine.innovation);
      if (k < 3) {  // matching: either parent's weight
        EXPECT_TRUE(gene.weight == mine.weight || gene.weight == -mine.weight);
        from_other += gene.weight < 0;
      } else {  // disjoint and excess: the fitter parent's
        EXPECT_EQ(gene.weight, mine.weight);
      }
    }
  }
  EXPECT_NEAR(from_other / 600.0, 0.5, 0.06);
}

TEST(NeatCrossover, AveragingMatchingWeights) {
  Config c;
  c.mate_average_prob = 1.0;
  Rng rng(1);
  const Genome child = crossover(fitter_parent(), other_parent(), c, rng);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(child.connections[k].weight, 0.0);
}

TEST(NeatCrossover, DisableRateIsExactlyTheConfiguredOne) {
  // Matching gene disabled in one parent (either), and a disjoint gene disabled in its parent.
  const Genome a =
      make_genome(1, false, 1, {2}, {{0, 0, 1, 1.0, false}, {1, 0, 2, 1.0, false}, {2, 2, 1, 1.0}});
  const Genome b = make_genome(1, false, 1, {}, {{0, 0, 1, 1.0, true}});
  Config c;
  Rng rng(7);
  const int n = 40000;
  int disabled_matching = 0, disabled_disjoint = 0, disabled_enabled = 0;
  for (int i = 0; i < n; ++i) {
    const bool a_first = i % 2 == 0;  // the disabled copy in the fitter or the other parent
    const Genome child = a_first ? crossover(a, b, c, rng) : crossover(b, a, c, rng);
    disabled_matching += !child.connections[0].enabled;
    if (a_first) {
      disabled_disjoint += !child.connections[1].enabled;
      disabled_enabled += !child.connections[2].enabled;
    }
  }
  // Binomial standard error at n = 40000: 0.0022; neat-python's bug would give 0.875.
  EXPECT_NEAR(double(disabled_matching) / n, 0.75, 0.01);
  EXPECT_NEAR(double(disabled_disjoint) / (n / 2), 0.75, 0.015);
  EXPECT_EQ(disabled_enabled, 0);  // enabled in every parent that has it: always enabled
}

TEST(NeatCrossover, FitterParentOnTiesIsTheSmaller) {
  const Genome small = make_genome(1, false, 1, {}, {{0, 0, 1, 1.0}});
  const Genome big = make_genome(1, false, 1, {2}, {{0, 0, 1, 1.0}, {1, 0, 2, 1.0}});
  EXPECT_TRUE(first_is_fitter(small, 1.0, big, 1.0));
  EXPECT_FALSE(first_is_fitter(big, 1.0, small, 1.0));
  EXPECT_TRUE(first_is_fitter(big, 2.0, small, 1.0));
}

}  // namespace
}  // namespace forage::neat
