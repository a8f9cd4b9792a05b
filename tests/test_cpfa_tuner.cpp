// The CPFA tuners on tiny budgets: configuration checks, the GA improving on its initial
// population, identical results for any thread count, NLopt within its budget.
#include <gtest/gtest.h>

#include "algorithms/cpfa/parameters.hpp"
#include "algorithms/training/tuning/tuner.hpp"
#include "common/error.hpp"

namespace forage {
namespace {

// Short trials keep each run well under a second.
std::string ga_config(int population, int generations, double duration_s) {
  return fmt::format(R"(
[tuner]
kind = "ga"
seed = 3
[evaluation]
robots = 6
trials = 2
[ga]
population = {}
generations = {}
[world]
duration_s = {}
)",
                     population, generations, duration_s);
}

std::string nlopt_config(const std::string& algorithm, int evaluations) {
  return fmt::format(R"(
[tuner]
kind = "nlopt"
seed = 3
[evaluation]
robots = 4
trials = 2
[nlopt]
algorithm = "{}"
evaluations = {}
evaluations_per_row = 10
[world]
duration_s = 120
)",
                     algorithm, evaluations);
}

std::string error_of(const std::string& text) {
  try {
    parse_tuning_config(text, "tune.toml");
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(CpfaTuningConfig, DefaultsAreTheSpecGa) {
  const TuningConfig c = parse_tuning_config("", "empty.toml");
  EXPECT_EQ(c.kind, "ga");
  EXPECT_EQ(c.ga.population, 100);
  EXPECT_EQ(c.ga.generations, 100);
  EXPECT_EQ(c.ga.tournament, 2);
  EXPECT_EQ(c.ga.crossover_rate, 1.0);
  EXPECT_EQ(c.ga.mutation_rate, 0.1);
  EXPECT_EQ(c.ga.mutation_stddev, 0.05);
  EXPECT_EQ(c.ga.elitism, 1);
  EXPECT_EQ(c.evaluation.trials, 8);
  EXPECT_EQ(c.evaluation.robots, 6);
  EXPECT_EQ(c.world.duration_s, 1800.0);
}

TEST(CpfaTuningConfig, BadValuesAreClearErrors) {
  EXPECT_NE(error_of("[ga]\npopulation = 1\n").find("tune.toml: ga.population"), std::string::npos);
  EXPECT_NE(error_of("[ga]\npopulaton = 10\n").find("populaton"), std::string::npos);
  EXPECT_NE(error_of("[tuner]\nkind = \"pso\"\n").find("tuner.kind"), std::string::npos);
  EXPECT_NE(error_of("[nlopt]\nevaluations = 10\n").find("nlopt: is not used"), std::string::npos);
  EXPECT_NE(error_of("[tuner]\nkind = \"nlopt\"\n[nlopt]\nalgorithm = \"LN_COBYLA\"\n")
                .find("nlopt.algorithm"),
            std::string::npos);
  EXPECT_NE(error_of("[evaluation]\ndistribution = \"ring\"\n").find("evaluation.distribution"),
            std::string::npos);
  EXPECT_NE(error_of("[world]\nduration_s = -1\n").find("world.duration_s"), std::string::npos);
  EXPECT_NE(error_of("[ga]\npopulation = 4\nelitism = 4\n").find("ga.elitism"), std::string::npos);
}

TEST(CpfaGa, ImprovesOnItsInitialPopulation) {
  const TuningConfig c = parse_tuning_config(ga_config(12, 5, 240), "ga.toml");
  auto backend = make_thread_backend(2);
  const TuningResult r = run_ga(cpfa_parameter_space(), c, *backend, nullptr, nullptr);
  ASSERT_EQ(r.progress.rows.size(), 5u);
  EXPECT_EQ(r.progress.evaluations, 60);
  EXPECT_EQ(r.progress.rows.back().evaluations, 60);
  EXPECT_GT(r.progress.rows.back().mean, r.progress.rows.front().mean);
  EXPECT_EQ(r.progress.best.fitness, r.progress.rows.back().best);
}

TEST(CpfaGa, SameResultsForOneTwoAndFourThreads) {
  const TuningConfig c = parse_tuning_config(ga_config(8, 4, 120), "ga.toml");
  auto one = make_thread_backend(1);
  const TuningResult a = run_ga(cpfa_parameter_space(), c, *one, nullptr, nullptr);
  for (int threads : {2, 4}) {
    auto backend = make_thread_backend(threads);
    const TuningResult b = run_ga(cpfa_parameter_space(), c, *backend, nullptr, nullptr);
    ASSERT_EQ(a.progress.rows.size(), b.progress.rows.size());
    for (std::size_t i = 0; i < a.progress.rows.size(); ++i) {
      EXPECT_EQ(a.progress.rows[i].best, b.progress.rows[i].best) << threads;
      EXPECT_EQ(a.progress.rows[i].mean, b.progress.rows[i].mean) << threads;
      EXPECT_EQ(a.progress.rows[i].stddev, b.progress.rows[i].stddev) << threads;
    }
    EXPECT_EQ(a.progress.best.genes, b.progress.best.genes) << threads;
  }
}

TEST(CpfaNlopt, EachAlgorithmFinishesWithinItsBudget) {
  auto backend = make_thread_backend(2);
  for (const char* algorithm : {"GN_ESCH", "GN_CRS2_LM", "GN_ISRES"}) {
    const TuningConfig c = parse_tuning_config(nlopt_config(algorithm, 25), "nlopt.toml");
    long rows_total = 0;
    const TuningResult r = run_nlopt(cpfa_parameter_space(), c, *backend, nullptr, nullptr);
    for (const TuningRow& row : r.progress.rows) rows_total = row.evaluations;
    EXPECT_LE(r.progress.evaluations, 25) << algorithm;
    EXPECT_GT(r.progress.evaluations, 0) << algorithm;
    EXPECT_EQ(rows_total, r.progress.evaluations) << algorithm;
    EXPECT_FALSE(r.stop_reason.empty()) << algorithm;
    for (const TuningRow& row : r.progress.rows) EXPECT_LE(row.best, r.progress.best.fitness) << algorithm;
  }
}

TEST(CpfaNlopt, SeededRunsRepeat) {
  const TuningConfig c = parse_tuning_config(nlopt_config("GN_ESCH", 15), "nlopt.toml");
  auto one = make_thread_backend(1);
  auto two = make_thread_backend(2);
  const TuningResult a = run_nlopt(cpfa_parameter_space(), c, *one, nullptr, nullptr);
  const TuningResult b = run_nlopt(cpfa_parameter_space(), c, *two, nullptr, nullptr);
  EXPECT_EQ(a.progress.best.genes, b.progress.best.genes);
  EXPECT_EQ(a.progress.best.fitness, b.progress.best.fitness);
}

}  // namespace
}  // namespace forage
