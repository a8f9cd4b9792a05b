// Limits (docs/limits.md): absurd sizes are refused with an error naming the key or flag rather
// than exhausting memory, and scaled-down versions of the large cases run to completion with
// memory that does not grow with what they do not hold.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/test_helpers.hpp"

namespace forage {
namespace {

namespace fs = std::filesystem;
using testing::expect_user_error;
using testing::run_forage;

// Unique names in the shared temporary folder.
std::string config_file(const std::string& name, const std::string& contents) {
  return testing::temp_file("limits_" + name, contents);
}

TEST(Limits, AbsurdFlagsAreRefused) {
  expect_user_error("run -n 10001", "--robots");
  expect_user_error("run -k 1000001", "--trials");
  expect_user_error("run --duration 1e7", "--duration");
  expect_user_error("neat xor --population 1000000", "--population");
  expect_user_error("neat xor --generations 2000000", "--generations");
}

TEST(Limits, AbsurdConfigValuesAreRefused) {
  const auto arena = config_file("arena.toml", "[world]\narena_half_m = 501\n");
  expect_user_error("run --config " + arena, "world.arena_half_m: must be in [0.5, 500]");
  const auto week = config_file("week.toml", "[world]\nduration_s = 700000\n");
  expect_user_error("run --config " + week, "world.duration_s: must be in");
  const auto seeds = config_file("seeds.toml",
                                 "[world]\n[[world.distributions]]\nname = \"d\"\n"
                                 "cluster_sides = [10, 1]\ncluster_counts = [9000, 200000]\n");
  expect_user_error("run --config " + seeds, "more than 1000000 seeds");
  const auto ga = config_file("ga.toml", "[ga]\npopulation = 200000\n");
  expect_user_error("evolve cpfa --out /nonexistent/x --config " + ga, "ga.population: must be in");
  const auto neat = config_file("neat.toml",
                                "[evolution]\ndistributions = [\"random\"]\n"
                                "[neat]\npopulation_size = 100001\n");
  expect_user_error("evolve neatfa --out /nonexistent/x --config " + neat,
                    "neat.population_size: must be in");
  const auto lanes = config_file("lanes.toml",
                                 "[evolution]\ndistributions = [\"random\", \"clustered\"]\n"
                                 "robots = 1000\ntrials = 1000\n");
  expect_user_error("evolve neatfa --out /nonexistent/x --config " + lanes,
                    "robots x trials x distributions must be at most 1000000");
}

// The large cases of docs/limits.md, scaled to a second or two each.
TEST(Limits, ScaledDownLargeCasesRunToCompletion) {
  const auto many = config_file("many.toml",
                                "[world]\narena_half_m = 10\nseed_bound_m = 9.9\nduration_s = 5\n"
                                "[[world.distributions]]\nname = \"many\"\ncluster_sides = [1]\n"
                                "cluster_counts = [10000]\n");
  const auto big = config_file("big.toml", "[world]\narena_half_m = 50\nseed_bound_m = 49.9\n");
  const auto hour = config_file("hour.toml",
                                "[world]\nduration_s = 3600\n"
                                "end_when_all_delivered = false\n");
  struct Case {
    std::string args;
    int robots, seeds;
    int64_t ticks;
  };
  const Case cases[] = {
      {"-a random -n 300 --duration 5", 300, 256, 5 * 16},
      {"-a cpfa -n 6 -d many --config " + many, 6, 10000, 5 * 16},
      {"-a ddsa -n 6 --duration 30 --config " + big, 6, 256, 30 * 16},
      {"-a cpfa -n 4 --config " + hour, 4, 256, 3600 * 16},
  };
  for (const Case& c : cases) {
    const auto r = run_forage("run --threads 1 --json " + c.args);
    ASSERT_EQ(r.status, 0) << c.args << "\n" << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["robots"], c.robots) << c.args;
    EXPECT_EQ(j["seeds_total"], c.seeds) << c.args;
    EXPECT_EQ(j["ticks"], c.ticks) << c.args;
  }
}

// Trials run in batches of bounded size: 20,000 trials once held all 20,000 worlds at once
// (about 2 GB); now memory stays that of a few batches.
TEST(Limits, MemoryDoesNotGrowWithTheNumberOfTrials) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine dominate the peak RSS";
#endif
  const auto r = run_forage("run -a random -n 2 --duration 1 -k 20000 --threads 1");
  ASSERT_EQ(r.status, 0) << r.err;
  rusage usage{};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  EXPECT_LT(usage.ru_maxrss, 200 * 1024) << "peak RSS of forage, KiB";
}

}  // namespace
}  // namespace forage
