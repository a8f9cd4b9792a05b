#include <gtest/gtest.h>

#include <cmath>

#include "arena/seed_layout.hpp"
#include "common/error.hpp"

namespace forage {
namespace {

std::vector<Vec2> layout(const std::string& name, uint64_t seed, const WorldConfig& c = {}) {
  Rng rng(seed);
  return place_seeds(c, c.distribution(name), rng);
}

// Every seed inside the bound, clear of the nest and at least the separation from every other.
void expect_valid_layout(const std::vector<Vec2>& seeds, const WorldConfig& c) {
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    EXPECT_LE(std::abs(seeds[i].x), c.seed_bound_m);
    EXPECT_LE(std::abs(seeds[i].y), c.seed_bound_m);
    EXPECT_GE(seeds[i].norm(), c.nest_clearance_m);
    for (std::size_t j = i + 1; j < seeds.size(); ++j) {
      ASSERT_GE(distance(seeds[i], seeds[j]), c.seed_separation_m - 1e-12);
    }
  }
}

class EveryDistribution : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDistribution, Has256SeedsInsideBoundsClearOfNestAndEachOther) {
  const WorldConfig c;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const auto seeds = layout(GetParam(), seed);
    ASSERT_EQ(seeds.size(), 256u);
    expect_valid_layout(seeds, c);
  }
}

TEST_P(EveryDistribution, SameSeedSameLayoutOtherSeedOtherLayout) {
  EXPECT_EQ(layout(GetParam(), 7), layout(GetParam(), 7));
  EXPECT_NE(layout(GetParam(), 7), layout(GetParam(), 8));
}

INSTANTIATE_TEST_SUITE_P(Distributions, EveryDistribution,
                         ::testing::Values("random", "semi-clustered", "clustered"));

// Counts the seeds that have a grid neighbour 0.15 m away: every seed of an 8x8 cluster does.
int seeds_with_grid_neighbour(const std::vector<Vec2>& seeds) {
  int n = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (std::size_t j = 0; j < seeds.size(); ++j) {
      if (i != j && std::abs(distance(seeds[i], seeds[j]) - 0.15) < 1e-9) {
        ++n;
        break;
      }
    }
  }
  return n;
}

TEST(SeedLayout, ClusteredIsFourEightByEightGrids) {
  const auto seeds = layout("clustered", 3);
  EXPECT_EQ(seeds_with_grid_neighbour(seeds), 256);
  // Cluster k occupies seeds [64k, 64k + 64): an 8x8 grid with 0.15 m spacing.
  for (int k = 0; k < 4; ++k) {
    const Vec2 origin = seeds[64 * k];
    for (int i = 0; i < 8; ++i) {
      for (int j = 0; j < 8; ++j) {
        const Vec2 s = seeds[64 * k + 8 * i + j];
        EXPECT_NEAR(s.x - origin.x, 0.15 * i, 1e-9);
        EXPECT_NEAR(s.y - origin.y, 0.15 * j, 1e-9);
      }
    }
  }
}

TEST(SeedLayout, SemiClusteredHasSixtyFourSingles) {
  const auto seeds = layout("semi-clustered", 5);
  // 64 + 4x16 + 16x4 seeds are in clusters; 64 singles may sit near others only by chance.
  EXPECT_GE(seeds_with_grid_neighbour(seeds), 192);
  EXPECT_LT(seeds_with_grid_neighbour(seeds), 256);
}

TEST(SeedLayout, ImpossibleLayoutIsAnErrorNotALoop) {
  WorldConfig c;
  c.placement_attempts = 200;
  c.distributions.push_back({"packed", {{1, 20000}}, {}});  // 20,000 seeds 0.1 m apart in 96 m^2
  Rng rng(1);
  EXPECT_THROW(place_seeds(c, c.distribution("packed"), rng), UserError);
  c.distributions.push_back({"huge", {{80, 1}}, {}});  // 11.85 m wide
  EXPECT_THROW(place_seeds(c, c.distribution("huge"), rng), UserError);
}

TEST(SeedLayout, UnknownDistributionNamesTheKnownOnes) {
  const WorldConfig c;
  try {
    c.distribution("spiral");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("semi-clustered"), std::string::npos);
  }
}

WorldConfig with_poisson(double spread_m) {
  WorldConfig c;
  Distribution d;
  d.name = "poisson";
  d.poisson = {8, 32, spread_m};
  c.distributions.push_back(d);
  return c;
}

// Mean distance from each seed to its nearest other seed.
double mean_nearest_neighbour(const std::vector<Vec2>& seeds) {
  double sum = 0.0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    double best = INFINITY;
    for (std::size_t j = 0; j < seeds.size(); ++j) {
      if (i != j) best = std::min(best, distance(seeds[i], seeds[j]));
    }
    sum += best;
  }
  return sum / static_cast<double>(seeds.size());
}

TEST(PoissonClusters, KeepTheBoundsTheNestClearanceAndTheSeparation) {
  const WorldConfig c = with_poisson(0.4);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const auto seeds = layout("poisson", seed, c);
    ASSERT_EQ(seeds.size(), 256u);
    expect_valid_layout(seeds, c);
  }
  EXPECT_EQ(layout("poisson", 3, c), layout("poisson", 3, c));
}

// The spread sets how clustered the layout is: a tight spread packs the seeds as closely as the
// separation allows, a wide one approaches the random layout.
TEST(PoissonClusters, TheSpreadSetsHowClusteredTheyAre) {
  const double tight = mean_nearest_neighbour(layout("poisson", 5, with_poisson(0.15)));
  const double wide = mean_nearest_neighbour(layout("poisson", 5, with_poisson(3.0)));
  const double random = mean_nearest_neighbour(layout("random", 5));
  EXPECT_LT(tight, 0.2);
  EXPECT_LT(tight, 0.5 * wide);
  EXPECT_GT(wide, 0.5 * random);
}

TEST(PoissonClusters, AnImpossibleLayoutIsAnErrorNotALoop) {
  WorldConfig c = with_poisson(0.0);  // every seed on its centre: the second one cannot fit
  c.placement_attempts = 100;
  Rng rng(1);
  EXPECT_THROW(place_seeds(c, c.distribution("poisson"), rng), UserError);
}

}  // namespace
}  // namespace forage
