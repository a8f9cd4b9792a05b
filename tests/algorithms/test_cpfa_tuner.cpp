// The tuners on CPFA at tiny budgets: configuration checks, the GA improving on its initial
// population, identical results for any thread count, NLopt within its budget, and stopped runs
// that resume to exactly the uninterrupted run.
#include <gtest/gtest.h>

#include <filesystem>

#include "algorithms/cpfa/parameters.hpp"
#include "algorithms/registry.hpp"
#include "algorithms/training/tuning/tuner.hpp"
#include "algorithms/training/tuning/tuning_checkpoint.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"

namespace forage {
namespace {

// Evaluations run through the trials job, which builds algorithms with the registry.
const bool kJobsRegistered = (register_algorithm_jobs(), true);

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
    for (const TuningRow& row : r.progress.rows)
      EXPECT_LE(row.best, r.progress.best.fitness) << algorithm;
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

// Requests a stop after the given row (as SIGINT would).
struct StopAfterRow final : TuningObserver {
  std::size_t row;
  explicit StopAfterRow(std::size_t r) : row(r) {}
  void on_row(const TuningProgress& p) override {
    if (p.rows.size() == row) request_stop();
  }
};

void expect_same_run(const TuningResult& a, const TuningResult& b) {
  ASSERT_EQ(a.progress.rows.size(), b.progress.rows.size());
  for (std::size_t i = 0; i < a.progress.rows.size(); ++i) {
    EXPECT_EQ(a.progress.rows[i].best, b.progress.rows[i].best) << i;
    EXPECT_EQ(a.progress.rows[i].mean, b.progress.rows[i].mean) << i;
    EXPECT_EQ(a.progress.rows[i].stddev, b.progress.rows[i].stddev) << i;
    EXPECT_EQ(a.progress.rows[i].evaluations, b.progress.rows[i].evaluations) << i;
  }
  EXPECT_EQ(a.progress.best.genes, b.progress.best.genes);
  EXPECT_EQ(a.progress.best.fitness, b.progress.best.fitness);
  EXPECT_EQ(a.progress.best.how, b.progress.best.how);
  EXPECT_EQ(a.progress.evaluations, b.progress.evaluations);
  EXPECT_EQ(a.stop_reason, b.stop_reason);
}

TEST(Tuners, StoppedAndResumedRunsEqualAnUninterruptedOne) {
  const ParameterSpace& space = cpfa_parameter_space();
  auto backend = make_thread_backend(2);
  for (const std::string& text :
       {ga_config(8, 5, 120), nlopt_config("GN_CRS2_LM", 40), nlopt_config("GN_ISRES", 40)}) {
    const TuningConfig c = parse_tuning_config(text, "tune.toml");
    const TuningResult whole = run_tuner(space, c, *backend);
    StopAfterRow stop(2);
    const TuningResult part = run_tuner(space, c, *backend, &stop);
    clear_stop_request();
    ASSERT_TRUE(part.interrupted) << text;
    ASSERT_EQ(part.progress.rows.size(), 2u) << text;
    // Through the checkpoint file, as a resumed process would read it.
    const auto file = std::filesystem::path(::testing::TempDir()) / "tuning-checkpoint.json";
    save_tuning_checkpoint(file, text, part.progress);
    const TuningProgress loaded = load_tuning_checkpoint(file, text);
    const TuningResult resumed = run_tuner(space, c, *backend, nullptr, &loaded);
    EXPECT_FALSE(resumed.interrupted);
    expect_same_run(whole, resumed);
  }
}

TEST(Tuners, CheckpointsRefuseAnotherConfigurationOrAnotherTuner) {
  const ParameterSpace& space = cpfa_parameter_space();
  auto backend = make_thread_backend(2);
  const std::string ga = ga_config(6, 3, 60);
  const TuningConfig c = parse_tuning_config(ga, "tune.toml");
  StopAfterRow stop(1);
  const TuningResult part = run_tuner(space, c, *backend, &stop);
  clear_stop_request();
  const auto file = std::filesystem::path(::testing::TempDir()) / "tuning-checkpoint-2.json";
  save_tuning_checkpoint(file, ga, part.progress);
  EXPECT_THROW(load_tuning_checkpoint(file, ga + "\n# edited\n"), UserError);
  // A GA's state handed to NLopt is refused with a message, not a crash.
  const TuningConfig nlopt = parse_tuning_config(nlopt_config("GN_ESCH", 10), "nlopt.toml");
  EXPECT_THROW(run_tuner(space, nlopt, *backend, nullptr, &part.progress), UserError);
  write_file_atomically(file, "{\"format\": \"forage-tuning-checkpoint\", \"version\": 1}");
  EXPECT_THROW(load_tuning_checkpoint(file, ga), UserError);
}

}  // namespace
}  // namespace forage
