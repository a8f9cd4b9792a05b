// Compatibility distance, species assignment, offspring allotment and the stagnation guard.
#include <gtest/gtest.h>

#include <numeric>

#include "algorithms/neatfa/neat/distance.hpp"
#include "algorithms/neatfa/neat/reproduction.hpp"
#include "algorithms/neatfa/neat/speciation.hpp"
#include "tests/neat/neat_test_util.hpp"

namespace forage::neat {
namespace {

using testing::make_genome;

// a: innovations 0 1 2 4 6 7; b: 0 1 3 5 (matching 0,1; disjoint 2,3,4,5; excess 6,7).
Genome genome_a() {
  return make_genome(2, false, 1, {3, 5},
                     {{0, 0, 2, 1.0},
                      {1, 1, 2, 2.0},
                      {2, 0, 3, 0.5},
                      {4, 3, 2, 1.0},
                      {6, 0, 5, 1.0},
                      {7, 5, 2, 1.0}});
}
Genome genome_b() {
  return make_genome(2, false, 1, {3, 4},
                     {{0, 0, 2, 0.0}, {1, 1, 2, 2.5}, {3, 1, 3, 1.0}, {5, 4, 2, 1.0}});
}

TEST(NeatDistance, CountsAndFormula) {
  const GeneAlignment r = align_genes(genome_a(), genome_b());
  EXPECT_EQ(r.matching, 2);
  EXPECT_EQ(r.disjoint, 4);
  EXPECT_EQ(r.excess, 2);
  EXPECT_DOUBLE_EQ(r.weight_difference, 1.5);
  Config c;
  c.excess_coefficient = 2.0;
  c.disjoint_coefficient = 0.5;
  c.weight_coefficient = 0.4;
  EXPECT_DOUBLE_EQ(compatibility_distance(genome_a(), genome_b(), c), 2 * 2 + 0.5 * 4 + 0.4 * 0.75);
  EXPECT_DOUBLE_EQ(compatibility_distance(genome_a(), genome_b(), c),
                   compatibility_distance(genome_b(), genome_a(), c));
  c.normalize_distance = true;
  c.normalize_min_genes = 6;  // the larger genome has 6 genes: N = 6
  EXPECT_DOUBLE_EQ(compatibility_distance(genome_a(), genome_b(), c),
                   (2 * 2 + 0.5 * 4) / 6.0 + 0.4 * 0.75);
  c.normalize_min_genes = 7;  // "small genomes": N = 1
  EXPECT_DOUBLE_EQ(compatibility_distance(genome_a(), genome_b(), c), 2 * 2 + 0.5 * 4 + 0.4 * 0.75);
  EXPECT_DOUBLE_EQ(compatibility_distance(genome_a(), genome_a(), c), 0.0);
}

TEST(NeatSpeciation, FirstCompatibleSpeciesElseANewOne) {
  Config c;
  const Genome base = make_genome(1, false, 1, {}, {{0, 0, 1, 0.0}});
  auto with_weight = [&](double w) {
    Genome g = base;
    g.connections[0].weight = w;
    return g;
  };
  // Distances to the representative (weight 0): 0.4 |w|; threshold 1: |w| < 2.5 joins.
  std::vector<Species> species(2);
  species[0].id = 10;
  species[0].representative = with_weight(0.0);
  species[1].id = 11;
  species[1].representative = with_weight(0.5);  // also within reach of weight 1
  const std::vector<Genome> genomes = {with_weight(1.0), with_weight(4.0), with_weight(10.0),
                                       with_weight(4.2)};
  uint64_t next_id = 12;
  speciate(genomes, c, 1.0, species, next_id);
  ASSERT_EQ(species.size(), 3u);  // species 11 lost all members: genome 0 went to 10 first
  EXPECT_EQ(species[0].id, 10u);
  EXPECT_EQ(species[0].members, std::vector<int>{0});
  EXPECT_EQ(species[1].id, 12u);  // founded by genome 1, which genome 3 then joins
  EXPECT_EQ(species[1].members, (std::vector<int>{1, 3}));
  EXPECT_EQ(species[2].members, std::vector<int>{2});
  EXPECT_EQ(next_id, 14u);
}

TEST(NeatSpeciation, AdaptiveThreshold) {
  Config c;
  EXPECT_DOUBLE_EQ(adapt_threshold(3.0, 50, c), 3.0);  // off by default
  c.target_species = 10;
  EXPECT_DOUBLE_EQ(adapt_threshold(3.0, 4, c), 2.7);
  EXPECT_DOUBLE_EQ(adapt_threshold(3.0, 14, c), 3.3);
  EXPECT_DOUBLE_EQ(adapt_threshold(0.4, 4, c), 0.3);
}

TEST(NeatReproduction, AllotmentIsProportionalAndExact) {
  EXPECT_EQ(allot_offspring(std::vector<double>{1, 1, 2}, 100), (std::vector<int>{25, 25, 50}));
  EXPECT_EQ(allot_offspring(std::vector<double>{1, 1, 1}, 100), (std::vector<int>{34, 33, 33}));
  EXPECT_EQ(allot_offspring(std::vector<double>{0, 0}, 3), (std::vector<int>{2, 1}));
  EXPECT_EQ(allot_offspring(std::vector<double>{5, 0}, 7), (std::vector<int>{7, 0}));
  Rng rng(3);
  for (int t = 0; t < 200; ++t) {
    std::vector<double> scores(1 + rng.below(30));
    for (double& s : scores) s = rng.uniform() < 0.2 ? 0.0 : rng.uniform(0, 100);
    const int total = 1 + static_cast<int>(rng.below(500));
    const auto counts = allot_offspring(scores, total);
    ASSERT_EQ(std::accumulate(counts.begin(), counts.end(), 0), total);
  }
}

EvolutionState two_species_state(StagnationMode mode) {
  EvolutionState s;
  s.config = Config::paper(1, 1);
  s.config.stagnation_mode = mode;
  s.config.population_size = 4;
  const Genome g = make_genome(1, true, 1, {}, {{0, 0, 2, 1.0}, {1, 1, 2, 1.0}});
  s.genomes = {g, g, g, g};
  s.fitness = {10.0, 1.0, 2.0, 2.0};
  s.species.resize(2);
  s.species[0].members = {0, 1};
  s.species[1].members = {2, 3};
  for (auto& sp : s.species) sp.stagnant_generations = 100;  // both stagnant
  s.evaluated = true;
  return s;
}

TEST(NeatReproduction, StagnationNeverHitsTheSpeciesWithTheBestGenome) {
  for (StagnationMode mode : {StagnationMode::kStop, StagnationMode::kPenalty}) {
    EvolutionState s = two_species_state(mode);
    const auto scores = species_scores(s, best_genome_index(s.fitness));
    EXPECT_DOUBLE_EQ(scores[0], 5.5);  // mean fitness, not penalised: it holds genome 0
    EXPECT_DOUBLE_EQ(scores[1], mode == StagnationMode::kStop ? 0.0 : 0.02);
    reproduce(s);  // and the run goes on with the population intact
    EXPECT_EQ(s.genomes.size(), 4u);
    EXPECT_GE(s.species.size(), 1u);
  }
}

TEST(NeatReproduction, NegativeFitnessIsShifted) {
  EvolutionState s = two_species_state(StagnationMode::kStop);
  for (auto& sp : s.species) sp.stagnant_generations = 0;
  s.fitness = {-1.0, -3.0, -2.0, -2.0};
  const auto scores = species_scores(s, 0);
  EXPECT_DOUBLE_EQ(scores[0], 1.0);  // (2 + 0) / 2
  EXPECT_DOUBLE_EQ(scores[1], 1.0);
}

}  // namespace
}  // namespace forage::neat
