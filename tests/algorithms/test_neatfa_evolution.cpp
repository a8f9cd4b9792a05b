#include <gtest/gtest.h>

#include <filesystem>

#include "algorithms/neatfa/neatfa_evolution.hpp"
#include "algorithms/registry.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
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
}

}  // namespace
}  // namespace forage
