// Each reproduction rule of the NEAT paper, checked so that switching it off fails a test:
// truncation, the champion copy, interspecies mating, the species representative, weight
// replacement versus perturbation, and enable toggling. Genomes here share one structure and
// carry a tag in their weights, so a child's weights tell which parents it came from.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "algorithms/neatfa/neat/mutation.hpp"
#include "algorithms/neatfa/neat/reproduction.hpp"
#include "tests/neat/neat_test_util.hpp"

namespace forage::neat {
namespace {

using testing::make_genome;

// One input, the bias and one output; both connections carry the weight `w`.
Genome tagged(double w, uint64_t id) {
  return make_genome(1, true, 1, {}, {{0, 0, 2, w}, {1, 1, 2, w}}, id);
}

double tag(const Genome& g) {
  return g.connections[0].weight;
}

// Children are parents' copies (mutation only, and no mutation does anything) unless the
// test asks for crossover.
Config copying_config(int population) {
  Config c = Config::paper(1, 1);
  c.population_size = population;
  c.mutate_only_prob = 1.0;
  c.weight_mutation_prob = 0.0;
  c.add_node_prob = 0.0;
  c.add_link_prob = 0.0;
  c.interspecies_mating = 0.0;
  return c;
}

// Crossover children that average their parents' weights and are not mutated afterwards.
Config averaging_config(int population) {
  Config c = copying_config(population);
  c.mutate_only_prob = 0.0;
  c.mate_only_prob = 1.0;
  c.mate_average_prob = 1.0;
  return c;
}

// Species k holds the genomes whose tags are species_tags[k]; a genome's fitness is its tag
// times fitness_scale[k].
EvolutionState state_of(const Config& c, const std::vector<std::vector<double>>& species_tags,
                        const std::vector<double>& fitness_scale, uint64_t seed) {
  EvolutionState s;
  s.config = c;
  s.rng.reseed(seed);
  s.threshold = c.compatibility_threshold;
  s.next_innovation = 2;
  s.next_node_id = 3;
  for (std::size_t k = 0; k < species_tags.size(); ++k) {
    Species sp;
    sp.id = s.next_species_id++;
    for (double t : species_tags[k]) {
      sp.members.push_back(static_cast<int>(s.genomes.size()));
      s.genomes.push_back(tagged(t, s.next_genome_id++));
      s.fitness.push_back(t * fitness_scale[k]);
    }
    sp.representative = s.genomes[sp.members.front()];
    s.species.push_back(sp);
  }
  s.evaluated = true;
  return s;
}

std::vector<double> range_tags(int n) {
  std::vector<double> tags;
  for (int i = 0; i < n; ++i) tags.push_back(i);
  return tags;
}

TEST(NeatReproductionRules, OnlyTheBestOfASpeciesParent) {
  // 20 members, survival fraction 0.2: the best floor(0.2 * 20) + 1 = 5 (tags 15..19) breed.
  for (const Config& c : {copying_config(20), averaging_config(20)}) {
    EvolutionState s = state_of(c, {range_tags(20)}, {1.0}, 7);
    reproduce(s);
    std::set<double> tags;
    for (const Genome& g : s.genomes) {
      EXPECT_GE(tag(g), 15.0);
      tags.insert(tag(g));
    }
    EXPECT_GE(tags.size(), 3u);  // not the champion alone: the survivors breed
  }
}

TEST(NeatReproductionRules, TheChampionOfASpeciesOfMoreThanFiveIsCopiedUnchanged) {
  for (int size : {5, 6}) {
    Config c = copying_config(size);
    c.weight_mutation_prob = 1.0;  // every other child differs from its parent
    EvolutionState s = state_of(c, {range_tags(size)}, {1.0}, 3);
    const Genome champion = s.genomes[size - 1];
    const uint64_t first_new_id = s.next_genome_id;
    reproduce(s);
    const auto copies = std::count(s.genomes.begin(), s.genomes.end(), champion);
    const auto old_ids = std::count_if(s.genomes.begin(), s.genomes.end(),
                                       [&](const Genome& g) { return g.id < first_new_id; });
    EXPECT_EQ(copies, size > 5 ? 1 : 0) << "species of " << size;
    EXPECT_EQ(old_ids, copies) << "species of " << size;
  }
}

TEST(NeatReproductionRules, InterspeciesMatesAreTheOtherSpeciesChampion) {
  // Species A: tags 1..5 (fitness = tag); species B: tags 1000..5000 (fitness = tag / 1000).
  // Both breed from their best two (floor(0.2 * 5) + 1), averaging weights with the mate.
  const std::vector<std::vector<double>> tags = {{1, 2, 3, 4, 5}, {1000, 2000, 3000, 4000, 5000}};
  for (double rate : {0.0, 1.0}) {
    Config c = averaging_config(40);
    c.interspecies_mating = rate;
    EvolutionState s = state_of(c, tags, {1.0, 0.001}, 11);
    reproduce(s);
    // With rate 1 every mate is the other species' best (5000 for A, 5 for B).
    const std::set<double> allowed = rate == 1.0 ? std::set<double>{2502, 2502.5, 2002.5}
                                                 : std::set<double>{4, 4.5, 5, 4000, 4500, 5000};
    for (const Genome& g : s.genomes) EXPECT_TRUE(allowed.count(tag(g))) << tag(g);
  }
}

TEST(NeatReproductionRules, RepresentativeIsARandomMemberOfThePreviousGeneration) {
  // Ten members close enough to stay one species; mutated children differ from all of them.
  std::vector<double> tags;
  for (int i = 0; i < 10; ++i) tags.push_back(0.1 * i);
  std::set<double> chosen;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    Config c = copying_config(10);
    c.weight_mutation_prob = 1.0;
    c.weight_power = 0.01;
    EvolutionState s = state_of(c, {tags}, {1.0}, seed);
    const uint64_t id = s.species[0].id;
    reproduce(s);
    ASSERT_EQ(s.species.front().id, id);
    const double t = tag(s.species.front().representative);
    EXPECT_TRUE(std::count(tags.begin(), tags.end(), t)) << "seed " << seed << ": " << t;
    chosen.insert(t);
  }
  EXPECT_GE(chosen.size(), 5u);  // random, not always the champion
}

TEST(NeatReproductionRules, WeightsAreReplacedOrPerturbedAtTheConfiguredRate) {
  Config c = Config::paper(1, 1);
  c.weight_power = 1.0;
  Rng rng(5);
  for (double replace : {0.0, 0.1, 1.0}) {
    c.weight_replace_prob = replace;
    int replaced = 0;
    double low = 6, high = 4;
    const int kTrials = 4000;
    for (int t = 0; t < kTrials; ++t) {
      Genome g = tagged(5.0, 0);
      mutate_weights(g, c, rng);
      for (const ConnectionGene& conn : g.connections) {
        const bool fresh = std::abs(conn.weight) < 1.0;           // a new value in (-1, 1)
        EXPECT_TRUE(fresh || std::abs(conn.weight - 5.0) < 1.0);  // or 5 perturbed by < 1
        replaced += fresh;
        if (!fresh) {
          low = std::min(low, conn.weight);
          high = std::max(high, conn.weight);
        }
      }
    }
    EXPECT_NEAR(replaced / (2.0 * kTrials), replace, 0.02) << "replace " << replace;
    if (replace < 1.0) {
      EXPECT_LT(low, 4.1);  // perturbations cover (-power, power)
      EXPECT_GT(high, 5.9);
    }
  }
}

TEST(NeatReproductionRules, AGenomesWeightsAreMutatedAtTheConfiguredRate) {
  Config c = copying_config(1);
  c.weight_mutation_prob = 0.8;
  Rng rng(9);
  InnovationTracker tracker(2, 3);
  int mutated = 0;
  for (int t = 0; t < 2000; ++t) {
    Genome g = tagged(0.5, 0);
    mutate(g, c, rng, tracker);
    mutated += tag(g) != 0.5;
  }
  EXPECT_NEAR(mutated / 2000.0, 0.8, 0.03);
}

TEST(NeatReproductionRules, ToggleFlipsExactlyOneConnectionEitherWay) {
  Config c = copying_config(1);
  Rng rng(4);
  InnovationTracker tracker(2, 3);
  for (double p : {0.0, 1.0}) {
    c.toggle_enable_prob = p;
    int enabled_again = 0;
    for (int t = 0; t < 200; ++t) {
      Genome g = tagged(0.5, 0);
      g.connections[1].enabled = false;
      const Genome before = g;
      mutate(g, c, rng, tracker);
      int flipped = 0;
      for (std::size_t i = 0; i < g.connections.size(); ++i) {
        flipped += g.connections[i].enabled != before.connections[i].enabled;
      }
      EXPECT_EQ(flipped, p == 1.0 ? 1 : 0);
      enabled_again += g.connections[1].enabled;
    }
    if (p == 1.0) {
      EXPECT_GT(enabled_again, 50);  // the disabled one is re-enabled too
    }
  }
}

}  // namespace
}  // namespace forage::neat
