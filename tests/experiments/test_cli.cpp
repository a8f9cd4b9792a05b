#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

using testing::expect_user_error;
using testing::run_forage;
using testing::temp_file;

TEST(Cli, HelpListsTheSubcommands) {
  const auto r = run_forage("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* sub : {"run", "bench", "compare"}) EXPECT_NE(r.out.find(sub), std::string::npos);
}

TEST(Cli, RunJsonIsParseableAndRepeatable) {
  const std::string args = "run -a random -d random -n 4 -s 12 -k 2 --duration 60 --json";
  const auto a = run_forage(args), b = run_forage(args);
  ASSERT_EQ(a.status, 0) << a.err;
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (const char* key : {"algorithm", "distribution", "robots", "seed", "trials", "physics",
                          "seeds_total", "seeds_collected_mean", "percent_collected_mean",
                          "percent_collected_std", "fitness_mean", "ticks", "wall_seconds"}) {
    EXPECT_TRUE(ja.contains(key)) << key;
  }
  EXPECT_EQ(ja["seeds_total"], 256);
  EXPECT_EQ(ja["ticks"], 2 * 60 * 16);
  ja.erase("wall_seconds");
  jb.erase("wall_seconds");
  EXPECT_EQ(ja, jb);
}

TEST(Cli, BenchMeasuresAtTheAlgorithmsTrainingBatch) {
  // NeatFA evolution steps a genome's 10 trials in lockstep; the others run trial by trial.
  for (const auto& [args, batch] :
       {std::pair{"bench -a neatfa --duration 5 -t 0.01 --json", 10},
        std::pair{"bench -a cpfa --duration 5 -t 0.01 --json", 1},
        std::pair{"bench -a cpfa --duration 5 -t 0.01 --batch 3 --json", 3}}) {
    const auto r = run_forage(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["batch"], batch) << args;
    EXPECT_EQ(j["trials"].get<int>() % batch, 0) << args;
    EXPECT_GT(j["robot_ticks_per_second"].get<double>(), 0) << args;
  }
  // The grown benchmark genome: the paper's size, the same robots.
  const auto grown = run_forage(
      "run -a neatfa -k 2 -s 4 --duration 120 --set grow_nodes=50 --set grow_connections=251 "
      "--json");
  const auto plain = run_forage("run -a neatfa -k 2 -s 4 --duration 120 --json");
  ASSERT_EQ(grown.status, 0) << grown.err;
  auto jg = nlohmann::json::parse(grown.out), jp = nlohmann::json::parse(plain.out);
  jg.erase("wall_seconds");
  jp.erase("wall_seconds");
  EXPECT_EQ(jg, jp);
}

TEST(Cli, BadFlagsAreClearErrors) {
  expect_user_error("run -a nosuch", "unknown algorithm 'nosuch'");
  expect_user_error("run -d spiral", "unknown distribution 'spiral'");
  expect_user_error("run --physics ode", "unknown physics engine 'ode'");
  expect_user_error("run -n 0", "--robots");
  expect_user_error("run -n 1000000000", "--robots");
  expect_user_error("run --duration -5", "--duration");
  expect_user_error("run --duration 0.0 --duration -1", "--duration");
  expect_user_error("run -s -3", "--seed");
  expect_user_error("run -k 0", "--trials");
  expect_user_error("run --set nonsense", "key=value");
  expect_user_error("run --set speed=3", "no setting 'speed'");
  expect_user_error("run --set step_m=abc", "not a number");
  expect_user_error("bench --seconds 0", "--seconds");
  expect_user_error("bench --batch 0", "--batch");
  expect_user_error("run -a neatfa --set grow_nodes=10", "grow_nodes");
  expect_user_error("run --bogus", "bogus");
  expect_user_error("frobnicate", "frobnicate");
}

// A value typed on the command line is checked, never read as "the default": 0 threads, a
// zero duration or an empty file name are errors, as out-of-range values are.
TEST(Cli, TypedZerosAndEmptyValuesAreErrorsNotDefaults) {
  expect_user_error("run --duration 0", "--duration: must be a positive number");
  expect_user_error("bench --duration 0", "--duration");
  for (const char* command : {"run", "compare", "experiment experiments/experiment3.toml",
                              "evolve neatfa --config x.toml --out y", "neat xor"}) {
    expect_user_error(std::string(command) + " --threads 0", "--threads");
    expect_user_error(std::string(command) + " -j 1025", "--threads");
  }
  expect_user_error("neat xor --population 0", "--population");
  for (const char* option : {"--config", "--params", "--genome", "--trace"}) {
    expect_user_error(std::string("run ") + option + " ''",
                      std::string(option) + ": must not be empty");
  }
  expect_user_error("run --trace-every 1", "--trace-every: needs --trace");
  expect_user_error("evolve cpfa --config x.toml --out y --seed ''", "--seed");
  expect_user_error("experiment experiments/experiment3.toml --out ''", "--out: must not be empty");
  expect_user_error("compare --out ''", "--out: must not be empty");
  expect_user_error("plot ''", "must not be empty");
  expect_user_error("plot --pictures ''", "--pictures: must not be empty");
}

// What a path given as a file is, when it is not one: a folder or a FIFO is not "missing" (and
// a FIFO must not block the read).
TEST(Cli, AConfigThatIsNotAFileSaysWhatItIs) {
  const std::string dir = ::testing::TempDir() + "cli-not-a-file";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  expect_user_error("run --config " + dir, dir + ": is a folder, not a file");
  const std::string fifo = dir + "/fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_user_error("run --config " + fifo, "fifo.toml: is a FIFO (named pipe), not a file");
  expect_user_error("run --genome " + fifo + " -a neatfa", "is a FIFO");
  expect_user_error("view " + fifo, "is a FIFO");
  std::filesystem::create_symlink(dir + "/gone.toml", dir + "/link.toml");
  expect_user_error("run --config " + dir + "/link.toml", "a symbolic link to nothing");
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadConfigFilesAreClearErrors) {
  expect_user_error("run --config /nonexistent.toml", "/nonexistent.toml: no such file");
  const auto syntax = temp_file("syntax.toml", "[world\nrobot_radius_m = 1\n");
  expect_user_error("run --config " + syntax, "syntax.toml: line 1");
  const auto unknown = temp_file("unknown.toml", "[world]\nrobot_radius = 0.1\n");
  expect_user_error("run --config " + unknown, "world.robot_radius: unknown key");
  const auto range = temp_file("range.toml", "[world]\nrobot_radius_m = -3\n");
  expect_user_error("run --config " + range, "world.robot_radius_m: must be in");
  const auto type = temp_file("type.toml", "[world]\nduration_s = \"long\"\n");
  expect_user_error("run --config " + type, "world.duration_s: must be a number");
  const auto nan = temp_file("nan.toml", "[world]\nduration_s = nan\n");
  expect_user_error("run --config " + nan, "world.duration_s: must be a finite number");
  const auto binary = temp_file("binary.toml", std::string("\x7f"
                                                           "ELF\0\0\x01",
                                                           7));
  expect_user_error("run --config " + binary, "binary.toml");
  const auto top = temp_file("top.toml", "robots = 3\n");
  expect_user_error("run --config " + top, "robots: unknown key");
  const auto crowded = temp_file("crowded.toml",
                                 "[world]\nplacement_attempts = 50\n[[world.distributions]]\nname "
                                 "= \"dense\"\ncluster_sides = [1]\ncluster_counts = [100000]\n");
  expect_user_error("run -d dense --config " + crowded, "could not place");
}

TEST(Cli, AWorldConfigChangesTheWorld) {
  const auto cfg = temp_file("small.toml",
                             "[world]\nduration_s = 30\n[[world.distributions]]\nname = \"few\"\n"
                             "cluster_sides = [2]\ncluster_counts = [3]\n");
  const auto r = run_forage("run -d few -n 2 --json --config " + cfg);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seeds_total"], 12);
  EXPECT_EQ(j["ticks"], 30 * 16);
}

TEST(Cli, APoissonClusterDistributionAndErrorModelsComeFromTheWorldFile) {
  const auto cfg = temp_file("poisson.toml",
                             "[world]\nduration_s = 30\ndetection_miss = 0.5\n"
                             "[[world.distributions]]\nname = \"scatter\"\npoisson_centres = 5\n"
                             "poisson_seeds_per_centre = 20\npoisson_spread_m = 0.3\n");
  const auto r = run_forage("run -d scatter -n 2 --json --config " + cfg);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seeds_total"], 100);
  EXPECT_EQ(j["world_rules"]["errors"]["detection_miss"], 0.5);
  EXPECT_EQ(j["world_rules"]["errors"]["wheel_noise"], 0.0);
  const auto bad = temp_file("poisson-bad.toml",
                             "[world]\n[[world.distributions]]\nname = \"scatter\"\n"
                             "poisson_centres = 5\n");
  expect_user_error("run -d scatter --config " + bad, "poisson_seeds_per_centre: missing");
  const auto noisy = temp_file("noisy.toml", "[world]\nwheel_noise = -1\n");
  expect_user_error("run --config " + noisy, "wheel_noise");
}

// forage stats (and compare) print each group's 95 % interval and, per size, the leader against
// the runner-up with the difference's interval and the Holm-corrected p.
TEST(Cli, StatsPrintsIntervalsAndTheLeaderOfEachGroup) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / ("stats-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string csv =
      "experiment,label,algorithm,controller,trained_on,trained_robots,evaluated_on,robots,trial,"
      "trial_seed,seeds_collected,percent,fitness,fitness_percent\n";
  for (int robots : {2, 4}) {
    for (int t = 0; t < 5; ++t) {
      for (const auto& [name, base] : {std::pair{"a", 10.0}, {"b", 20.0 + robots}}) {
        csv +=
            fmt::format("e,l,{0},{0},-,0,random,{1},{2},1,1,{3},1,1\n", name, robots, t, base + t);
      }
    }
  }
  std::ofstream(dir / "trials.csv") << csv;
  const auto r = run_forage("stats " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  // a: 10..14, mean 12, sd 1.58, t(0.975, 4) = 2.776: [10.0, 14.0].
  EXPECT_NE(r.out.find("12.00%     1.58  [10.0, 14.0]"), std::string::npos) << r.out;
  // b leads everywhere; U = 0, exact p 0.0079, Holm over the two sizes 0.016.
  EXPECT_NE(r.out.find("random               2  b 24.0% leads a 12.0%: +12.0 ["), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("b 26.0% leads a 12.0%: +14.0 [11.7, 16.3], p 0.016"), std::string::npos)
      << r.out;
  fs::remove_all(dir);
}

// forage compare always runs afresh, beside --out, and moves the finished comparison over the
// old one: a rerun replaces the folder whole, and an interrupted one leaves it as it was.
TEST(Cli, CompareReplacesItsFolderWholeAndAnInterruptedOneLeavesItAsItWas) {
  namespace fs = std::filesystem;
  const fs::path out = fs::path(::testing::TempDir()) / ("compare-" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  std::ofstream(out / "stale.txt") << "from an older run";
  const auto r =
      run_forage("compare --scale smoke --no-plot --threads 2 --out " + out.string() + "/");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_TRUE(fs::exists(out / "summary.csv"));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  EXPECT_FALSE(fs::exists(out.string() + ".old"));
  const std::string summary = read_file(out / "summary.csv");

  const pid_t pid = testing::start_forage(
      {"compare", "--no-plot", "--threads", "2", "--out", out.string()}, "/dev/null");
  const fs::path partial = out.string() + ".partial";
  for (int k = 0; k < 400 && !fs::exists(partial / "manifest.json"); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ::kill(pid, SIGINT);
  EXPECT_EQ(testing::wait_for(pid), 130);
  EXPECT_EQ(read_file(out / "summary.csv"), summary);
  fs::remove_all(out);
  fs::remove_all(partial);
}

}  // namespace
}  // namespace forage
