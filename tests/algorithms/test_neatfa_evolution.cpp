#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "algorithms/neatfa/neatfa_evolution.hpp"
#include "algorithms/registry.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/settings.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

// Evaluations run through the trials job, which builds algorithms with the registry.
const bool kJobsRegistered = (register_algorithm_jobs(), true);
namespace fs = std::filesystem;

const char* kSmoke = forage::testing::kSmokeNeatfaEvolution;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("neatfa_" + name);
  fs::remove_all(d);
  return d;
}

std::string slurp(const fs::path& p) {
  return read_file(p);
}

void expect_same_outputs(const fs::path& a, const fs::path& b) {
  for (const char* f : {"generations.csv", "champion.json", "champion.dot", "checkpoint.json",
                        "champion-eval.csv", "config.toml"}) {
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
}

TEST(NeatfaEvolution, ImprovesOnItsFirstGeneration) {
  const auto c = read_neatfa_evolution_config(kSmoke, "smoke.toml");
  const fs::path out = fresh_dir("improves");
  auto backend = make_thread_backend(2);
  ASSERT_EQ(run_neatfa_evolution(c, out, *backend, false), RunOutcome::finished);
  std::istringstream csv(slurp(out / "generations.csv"));
  std::string header, first, line, last;
  std::getline(csv, header);
  std::getline(csv, first);
  while (std::getline(csv, line)) last = line;
  auto best = [](const std::string& row) { return std::stod(row.substr(row.find(',') + 1)); };
  EXPECT_GT(best(last), best(first)) << first << "\n" << last;
  // Held-out champion selection by default (the smoke configuration does not mention it).
  EXPECT_NE(header.find(",held_out_best,champion_held_out"), std::string::npos) << header;
  EXPECT_TRUE(fs::exists(out / "champion-eval.csv"));
  EXPECT_TRUE(fs::exists(out / "timing.csv"));
}

TEST(NeatfaEvolution, SameSeedSameRunWithOneTwoOrFourThreads) {
  const auto c = read_neatfa_evolution_config(kSmoke, "smoke.toml");
  const fs::path one = fresh_dir("one"), two = fresh_dir("two"), four = fresh_dir("four");
  run_neatfa_evolution(c, one, *make_thread_backend(1), false);
  run_neatfa_evolution(c, two, *make_thread_backend(2), false);
  run_neatfa_evolution(c, four, *make_thread_backend(4), false);
  expect_same_outputs(one, two);
  expect_same_outputs(one, four);
}

TEST(NeatfaEvolution, ResumedRunEqualsUninterruptedRun) {
  const auto c = read_neatfa_evolution_config(kSmoke, "smoke.toml");
  const fs::path whole = fresh_dir("whole"), parts = fresh_dir("parts");
  auto backend = make_thread_backend(2);
  run_neatfa_evolution(c, whole, *backend, false);
  request_stop();  // stops after the first generation
  EXPECT_EQ(run_neatfa_evolution(c, parts, *backend, false), RunOutcome::interrupted);
  clear_stop_request();
  EXPECT_FALSE(fs::exists(parts / "champion-eval.csv"));
  EXPECT_THROW(run_neatfa_evolution(c, parts, *backend, false), UserError);  // no overwrite
  EXPECT_EQ(run_neatfa_evolution(c, parts, *backend, true), RunOutcome::finished);
  expect_same_outputs(whole, parts);
}

TEST(NeatfaEvolution, ResumeRefusesAnotherConfiguration) {
  const auto c = read_neatfa_evolution_config(kSmoke, "smoke.toml");
  const fs::path out = fresh_dir("other");
  auto backend = make_thread_backend(2);
  request_stop();
  run_neatfa_evolution(c, out, *backend, false);
  clear_stop_request();
  std::string text = kSmoke;
  text.replace(text.find("seed = 11"), 9, "seed = 12");
  const auto other = read_neatfa_evolution_config(text, "other.toml");
  EXPECT_THROW(run_neatfa_evolution(other, out, *backend, true), UserError);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(NeatfaEvolution, CommonEnvironmentsAreSharedByAGenerationAndRedrawnByTheNext) {
  const auto c =
      read_neatfa_evolution_config(replaced(kSmoke, "\"fixed\"", "\"common\""), "common.toml");
  ASSERT_EQ(c.environments, NeatfaEvolutionConfig::Environments::common);
  auto seeds = [](const std::vector<TrialSpec>& t) {
    std::vector<uint64_t> s;
    for (const TrialSpec& x : t) s.push_back(x.seed);
    return s;
  };
  EXPECT_EQ(seeds(neatfa_fitness_trials(c, 1, 3)), seeds(neatfa_fitness_trials(c, 2, 3)));
  EXPECT_NE(seeds(neatfa_fitness_trials(c, 1, 3)), seeds(neatfa_fitness_trials(c, 1, 4)));
  // Fresh environments follow the genome; held-out ones are none of the training ones.
  const auto fresh =
      read_neatfa_evolution_config(replaced(kSmoke, "\"fixed\"", "\"fresh\""), "fresh.toml");
  EXPECT_NE(seeds(neatfa_fitness_trials(fresh, 1, 3)), seeds(neatfa_fitness_trials(fresh, 2, 3)));
  for (const uint64_t h : seeds(neatfa_held_out_trials(c))) {
    for (int g = 0; g < 5; ++g) {
      for (const uint64_t t : seeds(neatfa_fitness_trials(c, 1, g))) EXPECT_NE(h, t);
    }
  }
}

// A genome's trials are a pure function of the genome (not its id) and its environments, so
// the backend answers a repeat from memory: a clone in a generation on common environments, an
// elite back on the fixed ones.
TEST(NeatfaEvolution, RepeatedGenomesAreAnsweredWithoutRunningTheirTrials) {
  const char* kClones = R"([evolution]
seed = 5
generations = 10
robots = 4
distributions = ["semi-clustered"]
trials = 2
environments = "common"
champion_candidates = 0
[neat]
population_size = 20
[world]
duration_s = 60
)";
  auto backend = make_thread_backend(2);
  run_neatfa_evolution(read_neatfa_evolution_config(kClones, "clones.toml"), fresh_dir("clones"),
                       *backend, false);
  EXPECT_GT(backend->repeats_answered(), 0);  // a clone, of another id, in one generation
  auto fixed = make_thread_backend(2);
  run_neatfa_evolution(read_neatfa_evolution_config(kSmoke, "smoke.toml"), fresh_dir("elites"),
                       *fixed, false);
  EXPECT_GT(fixed->repeats_answered(), 0);
}

// The remembered answers are the bits that running again gives: a run made one generation a
// process (each resumed with a new backend, which remembers nothing) equals the whole run.
TEST(NeatfaEvolution, RememberedAnswersEqualRunningAgain) {
  const auto c = read_neatfa_evolution_config(kSmoke, "smoke.toml");
  const fs::path whole = fresh_dir("remembered"), parts = fresh_dir("forgotten");
  auto backend = make_thread_backend(2);
  run_neatfa_evolution(c, whole, *backend, false);
  ASSERT_GT(backend->repeats_answered(), 0);
  long repeats = 0;
  RunOutcome outcome = RunOutcome::interrupted;
  for (int run = 0; run <= c.generations && outcome != RunOutcome::finished; ++run) {
    request_stop();  // one generation
    auto fresh = make_thread_backend(2);
    outcome = run_neatfa_evolution(c, parts, *fresh, run > 0);
    repeats += fresh->repeats_answered();
  }
  clear_stop_request();
  ASSERT_EQ(outcome, RunOutcome::finished);
  EXPECT_LT(repeats, backend->repeats_answered());
  expect_same_outputs(whole, parts);
}

// With held-out selection the champion is the genome with the best held-out score, which
// generations.csv reports beside the training scores, and re-evaluating it on the held-out
// environments gives that score again.
TEST(NeatfaEvolution, HeldOutSelectionPicksTheBestHeldOutScore) {
  const std::string text = replaced(kSmoke, "[evolution]\n",
                                    "[evolution]\nchampion_candidates = 3\nheld_out_trials = 3\n");
  const auto c = read_neatfa_evolution_config(text, "held-out.toml");
  const fs::path out = fresh_dir("held_out");
  ASSERT_EQ(run_neatfa_evolution(c, out, *make_thread_backend(2), false), RunOutcome::finished);
  std::istringstream csv(slurp(out / "generations.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "generation,best,mean,species,mean_nodes,mean_connections,evaluations,held_out_best,"
            "champion_held_out");
  double best_held_out = -1, champion = -1;
  while (std::getline(csv, line)) {
    const std::size_t last = line.rfind(','), before = line.rfind(',', last - 1);
    const double held_out_best = std::stod(line.substr(before + 1, last - before - 1));
    const double champion_now = std::stod(line.substr(line.rfind(',') + 1));
    best_held_out = std::max(best_held_out, held_out_best);
    EXPECT_GE(champion_now, champion);  // never falls
    champion = champion_now;
  }
  EXPECT_EQ(champion, best_held_out);
  Settings s;
  s.set("genome", (out / "champion.json").string());
  const auto algorithm = make_algorithm("neatfa", s, c.world);
  const auto trials = neatfa_held_out_trials(c);
  const auto results = run_trials(*algorithm, {&c.world, c.robots, c.physics, 0}, trials, 1,
                                  static_cast<int>(trials.size()));
  double sum = 0;
  for (const TrialResult& r : results) sum += r.fitness;
  EXPECT_DOUBLE_EQ(sum / results.size(), champion);
}

// The original run's dense start (SPEC 2: 0-5 hidden nodes, every link, recurrent ones) as
// a configuration choice: generation 0 has hidden nodes and more links than the minimal start's
// 16 x 3.
TEST(NeatfaEvolution, DenseStartBeginsWithHiddenNodesAndEveryLink) {
  auto first_row = [](const std::string& text, const std::string& name) {
    const auto c = read_neatfa_evolution_config(text, name);
    const fs::path out = fresh_dir(name);
    run_neatfa_evolution(c, out, *make_thread_backend(2), false);
    std::istringstream csv(slurp(out / "generations.csv"));
    std::string line;
    std::getline(csv, line);
    std::getline(csv, line);
    std::vector<double> fields;
    std::istringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(std::stod(f));
    return fields;  // generation, best, mean, species, mean_nodes, mean_connections, ...
  };
  const auto minimal = first_row(kSmoke, "minimal");
  const auto dense = first_row(
      replaced(kSmoke, "[neat]\n", "[neat]\ninitial_topology = \"random_hidden\"\n"), "dense");
  EXPECT_EQ(minimal[4], 19.0);  // 16 inputs and 3 outputs
  EXPECT_EQ(minimal[5], 48.0);
  EXPECT_GT(dense[4], 19.5);
  EXPECT_GT(dense[5], 57.0 - 1e-9);  // every link among inputs, hidden and outputs
}

TEST(NeatfaEvolution, ConfigErrorsNameTheKey) {
  auto expect_error = [](const std::string& text, const std::string& fragment) {
    try {
      read_neatfa_evolution_config(text, "bad.toml");
      FAIL() << "accepted: " << text;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error("[evolution]\nrobots = 0\n", "evolution.robots");
  expect_error("[evolution]\nenvironments = \"sometimes\"\n", "evolution.environments");
  expect_error("[evolution]\ndistributions = [\"spiral\"]\n", "spiral");
  expect_error("[evolution]\ngenerashuns = 3\n", "evolution.generashuns: unknown key");
  expect_error("[neat]\ninputs = 4\n", "16 inputs");
  expect_error("[evolution]\nchampion_candidates = -1\n", "evolution.champion_candidates");
  expect_error("[evolution]\nheld_out_trials = 0\n", "evolution.held_out_trials");
}

}  // namespace
}  // namespace forage
