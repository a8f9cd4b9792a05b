// Crash safety: a training run (NEAT, the GA, NLopt) killed with SIGKILL at arbitrary moments
// and resumed must end with exactly the outputs of an uninterrupted run, and a killed run never
// leaves a torn file.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/rng.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {
namespace fs = std::filesystem;

const char* kNeatConfig = R"([evolution]
seed = 5
generations = 8
robots = 4
distributions = ["semi-clustered"]
trials = 2
environments = "common"
champion_candidates = 2
held_out_trials = 2
final_trials = 2
[neat]
population_size = 16
[world]
duration_s = 60
)";

// Trials long enough that a run lasts about a second, to be killed in the middle of.
const char* kGaConfig = R"([tuner]
kind = "ga"
seed = 4
[evaluation]
robots = 6
trials = 2
[ga]
population = 10
generations = 8
[world]
duration_s = 900
)";

const char* kNloptConfig = R"([tuner]
kind = "nlopt"
seed = 4
[evaluation]
robots = 6
trials = 2
[nlopt]
algorithm = "GN_ESCH"
evaluations = 60
evaluations_per_row = 6
[world]
duration_s = 900
)";

using testing::start_forage;
using testing::wait_for;

// Starts `forage evolve ALGORITHM` and returns its pid.
pid_t start_evolution(const char* algorithm, const fs::path& config, const fs::path& out,
                      bool resume) {
  std::vector<std::string> args{"evolve", algorithm,    "--config",  config.string(),
                                "--out",  out.string(), "--threads", "2"};
  if (resume) args.push_back("--resume");
  return start_forage(args);
}

// A tuned file records the command that made it, --out folder included.
std::string without_command_line(const std::string& text) {
  const std::size_t at = text.find("# command: ");
  return at == std::string::npos ? text : text.substr(0, at) + text.substr(text.find('\n', at));
}

void expect_kills_change_nothing(const char* algorithm, const char* config_text,
                                 std::initializer_list<const char*> files) {
  const fs::path root =
      fs::path(::testing::TempDir()) /
      (std::string("crash-") + algorithm + std::to_string(std::hash<std::string>{}(config_text)));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path config = root / "config.toml";
  std::ofstream(config) << config_text;
  const fs::path whole = root / "whole";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(wait_for(start_evolution(algorithm, config, whole, false)), 0);
  const double run_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Rng rng(2026);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const fs::path out = root / ("killed" + std::to_string(attempt));
    // Kill at a random moment of the run, then resume (or restart, if killed before the first
    // checkpoint) until it finishes, killing again now and then.
    bool finished = false;
    for (int round = 0; round < 20 && !finished; ++round) {
      const bool resume = fs::exists(out / "checkpoint.json");
      const pid_t pid = start_evolution(algorithm, config, out, resume);
      if (round < 2) {
        std::this_thread::sleep_for(
            std::chrono::duration<double>(rng.uniform(0.05, 0.9) * run_seconds));
        ::kill(pid, SIGKILL);
        wait_for(pid);
        // Whatever the moment, the files on disk are whole: the checkpoint parses.
        if (fs::exists(out / "checkpoint.json")) {
          EXPECT_EQ(read_file(out / "checkpoint.json").back(), '}');
        }
      } else {
        finished = wait_for(pid) == 0;
      }
    }
    ASSERT_TRUE(finished) << out;
    for (const char* f : files) {
      EXPECT_EQ(without_command_line(read_file(whole / f)),
                without_command_line(read_file(out / f)))
          << f << " after kills, attempt " << attempt;
    }
  }
}

TEST(CrashSafety, KilledAndResumedNeatRunsEqualAnUninterruptedRun) {
  expect_kills_change_nothing(
      "neatfa", kNeatConfig,
      {"generations.csv", "champion.json", "checkpoint.json", "champion-eval.csv"});
}

TEST(CrashSafety, KilledAndResumedGaRunsEqualAnUninterruptedRun) {
  expect_kills_change_nothing("cpfa", kGaConfig,
                              {"generations.csv", "best.toml", "checkpoint.json"});
}

TEST(CrashSafety, KilledAndResumedNloptRunsEqualAnUninterruptedRun) {
  expect_kills_change_nothing("cpfa", kNloptConfig,
                              {"generations.csv", "best.toml", "checkpoint.json"});
}

// Ctrl-C checkpoints and prints the command that resumes the run, --seed included (the seed is
// part of what the checkpoint must match); that command finishes the run.
TEST(CrashSafety, AnInterruptedRunPrintsTheCommandThatResumesIt) {
  const fs::path root = fs::path(::testing::TempDir()) / "interrupted-evolution";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path config = root / "config.toml";
  std::ofstream(config) << "[evolution]\ngenerations = 60\nrobots = 4\n"
                           "distributions = [\"semi-clustered\"]\ntrials = 2\n"
                           "[neat]\npopulation_size = 16\n[world]\nduration_s = 60\n";
  const fs::path out = root / "run";
  const pid_t pid = start_forage({"evolve", "neatfa", "--config", config.string(), "--out",
                                  out.string(), "--seed", "7", "--threads", "2"},
                                 "", (root / "stderr").string());
  for (int k = 0; k < 200 && !fs::exists(out / "checkpoint.json"); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGINT);
  ASSERT_EQ(wait_for(pid), 130);
  const std::string err = read_file(root / "stderr");
  const std::string expected = "--out " + out.string() + " --seed 7 --resume";
  ASSERT_NE(err.find(expected), std::string::npos) << err;
  const std::size_t at = err.find("  forage evolve ");
  ASSERT_NE(at, std::string::npos) << err;
  std::string command = err.substr(at + 9, err.find('\n', at) - at - 9);  // after "  forage "
  // Without the seed the checkpoint would not match and the resume would be refused.
  const testing::CommandResult resumed = testing::run_forage(command);
  EXPECT_EQ(resumed.status, 0) << command << "\n" << resumed.err;
  EXPECT_TRUE(fs::exists(out / "champion.json"));
}

}  // namespace
}  // namespace forage
