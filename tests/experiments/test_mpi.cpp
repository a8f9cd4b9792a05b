// The MPI backend, through real `mpirun` jobs: a smoke evolution (NeatFA, CPFA) or experiment
// under 2 or 3 ranks equals the threaded run byte for byte, rank 0 alone equals the serial run,
// and a rank that dies makes the run fail (not hang) with a checkpoint that resumes exactly.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/mpi.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {
namespace fs = std::filesystem;
using forage::testing::run_forage;

const char* kNeatfa = forage::testing::kSmokeNeatfaEvolution;

// Long enough (a few seconds) to be killed while it runs.
const char* kLongNeatfa = R"([evolution]
seed = 3
generations = 40
robots = 4
distributions = ["semi-clustered"]
trials = 2
environments = "fixed"
final_trials = 1
[neat]
population_size = 16
[world]
duration_s = 120
)";

class Mpi : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!mpi_built()) GTEST_SKIP() << "this build has no MPI (OpenMPI was not found)";
    root_ = fs::path(::testing::TempDir()) / ("mpi_" + std::to_string(::getpid()));
    fs::create_directories(root_);
    ::setenv("FORAGE_QUIET", "1", 1);
    // Containers often forbid the cross-memory attach of OpenMPI's shared-memory transport.
    ::setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 1);
    // Under AddressSanitizer, leak checking stays on for every other test but not for the
    // ranks: OpenMPI keeps allocations from MPI_Init until exit, without stacks to suppress.
    const char* asan = std::getenv("ASAN_OPTIONS");
    ::setenv("ASAN_OPTIONS", (std::string(asan ? asan : "") + ":detect_leaks=0").c_str(), 1);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path file(const std::string& name, const std::string& text) {
    std::ofstream(root_ / name) << text;
    return root_ / name;
  }
  // `forage ARGS` under `mpirun -np RANKS` (ranks 0: without mpirun).
  static std::string command(int ranks, const std::string& args) {
    if (ranks == 0) return std::string(FORAGE_BINARY) + " " + args;
    return std::string(FORAGE_MPIEXEC) + " --oversubscribe --allow-run-as-root -np " +
           std::to_string(ranks) + " " + FORAGE_BINARY + " " + args;
  }
  static int run(int ranks, const std::string& args) {
    const std::string cmd = command(ranks, args) + " >/dev/null 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }

  fs::path root_;
};

void expect_same_files(const fs::path& a, const fs::path& b,
                       std::initializer_list<const char*> files) {
  for (const char* f : files) {
    ASSERT_TRUE(fs::exists(a / f) && fs::exists(b / f)) << f;
    EXPECT_EQ(read_file(a / f), read_file(b / f)) << f << ": " << a << " vs " << b;
  }
}

constexpr std::initializer_list<const char*> kNeatfaOutputs = {
    "generations.csv", "champion.json", "champion.dot", "checkpoint.json", "champion-eval.csv"};

TEST_F(Mpi, NeatfaEvolutionUnderTwoOrThreeRanksEqualsTheThreadedRun) {
  const fs::path config = file("neatfa.toml", kNeatfa);
  const std::string evolve = "evolve neatfa --config " + config.string() + " --out ";
  ASSERT_EQ(run(0, evolve + (root_ / "threads").string() + " --threads 2"), 0);
  ASSERT_EQ(run(2, evolve + (root_ / "ranks2").string() + " --threads 1"), 0);
  ASSERT_EQ(run(3, evolve + (root_ / "ranks3").string() + " --threads 1"), 0);
  expect_same_files(root_ / "threads", root_ / "ranks2", kNeatfaOutputs);
  expect_same_files(root_ / "threads", root_ / "ranks3", kNeatfaOutputs);
}

TEST_F(Mpi, RankZeroAloneEqualsTheSerialRun) {
  const fs::path config = file("neatfa.toml", kNeatfa);
  const std::string evolve = "evolve neatfa --config " + config.string() + " --threads 1 --out ";
  ASSERT_EQ(run(0, evolve + (root_ / "serial").string()), 0);
  ASSERT_EQ(run(1, evolve + (root_ / "rank0").string()), 0);
  expect_same_files(root_ / "serial", root_ / "rank0", kNeatfaOutputs);
}

// best.toml without its comments (they name the output folder).
std::string parameters_of(const fs::path& best) {
  std::istringstream in(read_file(best));
  std::string line, out;
  while (std::getline(in, line)) {
    if (!line.starts_with("#")) out += line + "\n";
  }
  return out;
}

TEST_F(Mpi, CpfaTuningUnderTwoRanksEqualsTheThreadedRun) {
  const std::string evolve = "evolve cpfa --config " + std::string(FORAGE_SOURCE_DIR) +
                             "/algorithms/cpfa/tuning/smoke-ga.toml --seed 5 --out ";
  ASSERT_EQ(run(0, evolve + (root_ / "threads").string() + " --threads 2"), 0);
  ASSERT_EQ(run(2, evolve + (root_ / "ranks2").string() + " --threads 1"), 0);
  expect_same_files(root_ / "threads", root_ / "ranks2", {"generations.csv"});
  EXPECT_EQ(parameters_of(root_ / "threads" / "best.toml"),
            parameters_of(root_ / "ranks2" / "best.toml"));
}

TEST_F(Mpi, ExperimentUnderThreeRanksEqualsTheThreadedRun) {
  const std::string experiment = "experiment " + std::string(FORAGE_SOURCE_DIR) +
                                 "/experiments/experiment1.toml --scale smoke --out ";
  ASSERT_EQ(run(0, experiment + (root_ / "threads").string() + " --threads 2"), 0);
  ASSERT_EQ(run(3, experiment + (root_ / "ranks3").string() + " --threads 1"), 0);
  expect_same_files(root_ / "threads", root_ / "ranks3", {"trials.csv", "summary.csv"});
  expect_same_files(root_ / "threads" / "controllers" / "neatfa-semi-clustered-6",
                    root_ / "ranks3" / "controllers" / "neatfa-semi-clustered-6",
                    {"generations.csv", "champion.json", "checkpoint.json"});
}

// The ranks mpirun started: its children whose environment says which rank they are.
pid_t find_rank(pid_t mpirun, int rank) {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string pid, comm, state;
    pid_t parent = 0;
    stat >> pid >> comm >> state >> parent;
    if (parent != mpirun) continue;
    std::ifstream env(entry.path() / "environ");
    std::string var;
    while (std::getline(env, var, '\0')) {
      if (var == wanted) return std::stoi(name);
    }
  }
  return 0;
}

TEST_F(Mpi, ADeadRankFailsTheRunAndTheCheckpointResumesExactly) {
  const fs::path config = file("long.toml", kLongNeatfa);
  const std::string evolve = "evolve neatfa --config " + config.string() + " --threads 1 --out ";
  ASSERT_EQ(run(0, evolve + (root_ / "whole").string()), 0);

  const fs::path out = root_ / "killed";
  const pid_t mpirun = ::fork();
  if (mpirun == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    const std::string c = config.string(), o = out.string();
    ::execl(FORAGE_MPIEXEC, "mpirun", "--oversubscribe", "--allow-run-as-root", "-np", "2",
            FORAGE_BINARY, "evolve", "neatfa", "--config", c.c_str(), "--out", o.c_str(),
            "--threads", "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Once a few generations are checkpointed, kill rank 1.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "timing.csv") || read_file(out / "timing.csv").size() < 40) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the MPI run did not start";
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const pid_t worker = find_rank(mpirun, 1);
  ASSERT_GT(worker, 0) << "rank 1 not found among mpirun's children";
  ::kill(worker, SIGKILL);

  // The job ends, with a failure, well before the uninterrupted run would have.
  int status = 0;
  pid_t done = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while ((done = ::waitpid(mpirun, &status, WNOHANG)) == 0 &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (done == 0) ::kill(mpirun, SIGKILL);
  ASSERT_EQ(done, mpirun) << "the run hung after its worker died";
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  // The last checkpoint is intact: resuming (here without MPI) ends as the uninterrupted run.
  ASSERT_EQ(run(0, evolve + out.string() + " --resume"), 0);
  expect_same_files(root_ / "whole", out, kNeatfaOutputs);
}

}  // namespace
}  // namespace forage
