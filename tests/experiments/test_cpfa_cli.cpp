// The CPFA command lines: `run --algorithm cpfa` with a parameter file, and `evolve cpfa`
// writing its folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/atomic_file.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string output;  // stdout and stderr
};

Outcome forage(const std::string& args) {
  const auto r = testing::run_forage(args);
  return {r.status, r.out + r.err};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("forage_test_cpfa_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(CpfaCli, RunsWithThePublishedSetAndRejectsABadFile) {
  const Outcome ok = forage("run --algorithm cpfa --duration 60 --trials 1");
  EXPECT_EQ(ok.status, 0) << ok.output;
  const fs::path dir = fresh_dir("params");
  std::ofstream(dir / "bad.toml") << "p_s = 0.5\np_r = 2\nomega_rad = 0.1\nlambda_id = 1\n"
                                     "lambda_sf = 1\nlambda_lp = 1\nlambda_pd_per_s = 0.1\n";
  const Outcome bad = forage("run --algorithm cpfa --params " + (dir / "bad.toml").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("bad.toml: p_r: must be in [0, 1], got 2"), std::string::npos)
      << bad.output;
}

TEST(CpfaCli, EvolveWritesGenerationsAndALoadableBestSet) {
  const fs::path dir = fresh_dir("evolve");
  const std::string config =
      std::string(FORAGE_SOURCE_DIR) + "/algorithms/cpfa/tuning/smoke-ga.toml";
  const std::string args = "evolve cpfa --config " + config + " --out " + (dir / "out").string() +
                           " --threads 2 --seed 5";
  ::unsetenv("FORAGE_QUIET");  // CI sets it; this test checks the progress line
  const Outcome run = forage(args);
  ASSERT_EQ(run.status, 0) << run.output;
  const std::string csv = read_file(dir / "out" / "generations.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "generation,best,mean,std,evaluations");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + 3 generations
  EXPECT_NE(run.output.find("eta"), std::string::npos);
  const std::string best = read_file(dir / "out" / "best.toml");
  EXPECT_NE(best.find("--seed 5"), std::string::npos);
  const Outcome reuse =
      forage("run --algorithm cpfa --duration 60 --params " + (dir / "out" / "best.toml").string());
  EXPECT_EQ(reuse.status, 0) << reuse.output;
  // A folder that holds a run is never overwritten.
  const Outcome again = forage(args);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.output.find("already holds a tuning run"), std::string::npos) << again.output;
  // One killed between its first row and its first checkpoint holds nothing to continue: it
  // starts again and writes the same files.
  fs::remove(dir / "out" / "checkpoint.json");
  const std::string first_row = csv.substr(0, csv.find('\n', csv.find('\n') + 1) + 1);
  std::ofstream(dir / "out" / "generations.csv", std::ios::trunc) << first_row;
  const Outcome restart = forage(args);
  ASSERT_EQ(restart.status, 0) << restart.output;
  EXPECT_EQ(read_file(dir / "out" / "generations.csv"), csv);
}

}  // namespace
}  // namespace forage
