#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "experiments/runner/experiment_runner.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {
namespace fs = std::filesystem;

const std::string kExperiments = std::string(FORAGE_SOURCE_DIR) + "/experiments/";

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / "experiments" / name;
  fs::remove_all(d);
  return d;
}

ExperimentOutcome run(const std::string& file, const fs::path& out, bool resume = false) {
  ExperimentOptions o;
  o.scale = "smoke";
  o.out = out;
  o.resume = resume;
  auto backend = make_thread_backend(2);
  return run_experiment(load_experiment(kExperiments + file), o, *backend);
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

// Runs experiments 1, 2 (which reads 1's controllers) and 3 once for the whole suite.
class Experiments : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs this suite's tests as parallel processes.
    root_ = new fs::path(scratch("smoke-" + std::to_string(::getpid())));
    for (const char* name : {"experiment1", "experiment2", "experiment3"}) {
      ASSERT_EQ(run(std::string(name) + ".toml", *root_ / name), ExperimentOutcome::finished);
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static fs::path* root_;
};
fs::path* Experiments::root_ = nullptr;

TEST_F(Experiments, WriteWellFormedTidyCsvs) {
  // experiment 1: 9 sizes x (neatfa, cpfa and levy at their training size, ddsa) x 2 trials.
  const std::map<std::string, std::size_t> expected_rows{
      {"experiment1", 9 * 4 * 2},
      // 3 controllers x 3 distributions, with and without pheromones; experiment 1's 9
      // controllers with and without.
      {"experiment2", (9 + 9 + 9 + 9) * 2},
      {"experiment3", 27 * 2}};
  for (const auto& [name, rows] : expected_rows) {
    const auto trials = read_csv(*root_ / name / "trials.csv");
    ASSERT_EQ(trials.size(), rows + 1) << name;
    EXPECT_EQ(trials[0][0], "experiment");
    for (const auto& row : trials) ASSERT_EQ(row.size(), 14u) << name;
    for (std::size_t i = 1; i < trials.size(); ++i) {
      const double percent = std::stod(trials[i][11]);
      EXPECT_GE(percent, 0.0);
      EXPECT_LE(percent, 100.0);
    }
    const auto summary = read_csv(*root_ / name / "summary.csv");
    EXPECT_GT(summary.size(), 1u);
    // Each summary row is one group's trials: none mixes two controllers of the same name.
    for (std::size_t i = 1; i < summary.size(); ++i)
      EXPECT_EQ(summary[i][8], "2") << name << " row " << i;
    const auto manifest = nlohmann::json::parse(read_file(*root_ / name / "manifest.json"));
    EXPECT_TRUE(manifest["finished"].get<bool>());
    EXPECT_EQ(manifest["scale"], "smoke");
    EXPECT_TRUE(manifest.contains("git_commit"));
  }
}

TEST_F(Experiments, BaselinesShareTheEnvironments) {
  // At a given size, every controller of experiment 1 met the same trial seeds.
  std::map<std::string, std::set<std::string>> seeds_by_controller;
  for (const auto& row : read_csv(*root_ / "experiment1" / "trials.csv")) {
    if (row[7] == "6") seeds_by_controller[row[2]].insert(row[9]);
  }
  ASSERT_EQ(seeds_by_controller.size(), 4u);
  EXPECT_EQ(seeds_by_controller["neatfa"], seeds_by_controller["ddsa"]);
  EXPECT_EQ(seeds_by_controller["cpfa"], seeds_by_controller["ddsa"]);
  EXPECT_EQ(seeds_by_controller["levy"], seeds_by_controller["ddsa"]);
}

TEST_F(Experiments, RefuseToOverwriteAFinishedRun) {
  EXPECT_THROW(run("experiment3.toml", *root_ / "experiment3"), UserError);
}

TEST_F(Experiments, PlotScriptDrawsTheFigures) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0) {
    GTEST_SKIP() << "python3-matplotlib is not installed (scripts/bootstrap installs it)";
  }
  const fs::path figures = *root_ / "figures";
  const auto r = testing::run_forage(
      "plot " + (*root_ / "experiment1").string() + " " + (*root_ / "experiment2").string() + " " +
      (*root_ / "experiment3").string() + " --out " + figures.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f :
       {"figure6.png", "figure6.svg", "figure7.png", "figure8.png", "ablation.png"}) {
    EXPECT_TRUE(fs::exists(figures / f)) << f;
  }
  // Drawn again, every figure is the same bytes (no date, fixed SVG ids).
  const fs::path again = *root_ / "figures-again";
  ASSERT_EQ(testing::run_forage("plot " + (*root_ / "experiment1").string() + " " +
                                (*root_ / "experiment2").string() + " " +
                                (*root_ / "experiment3").string() + " --out " + again.string())
                .status,
            0);
  for (const auto& f : fs::directory_iterator(figures)) {
    EXPECT_EQ(read_file(f.path()), read_file(again / f.path().filename())) << f.path();
  }
}

// Synthetic experiments 1-3 with known numbers, for results/claims.py: three trials a group at
// percents base + 0, 1, 2 (so the mean is base + 1 and the sd 1).
fs::path synthetic_experiments(const fs::path& root) {
  const int sizes[] = {2, 4, 6, 8, 10, 15, 20, 25, 30};
  const char* const distributions[] = {"random", "semi-clustered", "clustered"};
  std::map<std::string, std::string> trials;
  auto group = [&](const std::string& experiment, const std::string& label,
                   const std::string& algorithm, const std::string& controller,
                   const std::string& trained_on, int trained_robots,
                   const std::string& evaluated_on, int robots, double base) {
    for (int t = 0; t < 3; ++t) {
      trials[experiment] +=
          fmt::format("{},{},{},{},{},{},{},{},{},1,1,{},1,1\n", experiment, label, algorithm,
                      controller, trained_on, trained_robots, evaluated_on, robots, t, base + t);
    }
  };
  for (int n : sizes) {
    group("experiment1", "main", "neatfa", fmt::format("neatfa-semi-clustered-{}", n),
          "semi-clustered", n, "semi-clustered", n, n);
    group("experiment1", "main", "cpfa", fmt::format("cpfa-semi-clustered-{}", n), "semi-clustered",
          n, "semi-clustered", n, 2 * n);
    group("experiment1", "main", "ddsa", "ddsa", "-", 0, "semi-clustered", n, 50 - std::abs(n - 8));
    for (const char* label : {"experiment1-with-pheromones", "experiment1-no-pheromones"}) {
      group("experiment2", label, "neatfa", fmt::format("neatfa-semi-clustered-{}", n),
            "semi-clustered", n, "semi-clustered", n, label[12] == 'w' ? 20 : 1);
    }
    for (const char* d : distributions) {
      group("experiment3", "main", "neatfa", "neatfa-general-random+semi-clustered+clustered-6",
            "random+semi-clustered+clustered", 6, d, n, n + 5 + (d[0] == 'r'));
    }
  }
  // Experiment 2's three controllers on every distribution: the one evolved on clustered
  // collects 4 points more on clustered; without pheromones each keeps 1.5 of 11 (or 15) at
  // home and 1 of 11 away. Written clustered first, so statistics.csv pairs the one evolved
  // on random second and the claims must turn the pair round.
  for (const std::string trained : {"clustered", "semi-clustered", "random"}) {
    for (const std::string d : distributions) {
      const bool home = trained == d;
      const double with = trained == "clustered" && home ? 14 : 10;
      group("experiment2", "main", "neatfa", "neatfa-" + trained + "-6", trained, 6, d, 6, with);
      group("experiment2", "no-pheromones", "neatfa", "neatfa-" + trained + "-6", trained, 6, d, 6,
            home ? 0.5 : 0);
    }
  }
  for (const auto& [experiment, rows] : trials) {
    fs::create_directories(root / experiment);
    write_file_atomically(root / experiment / "trials.csv",
                          "experiment,label,algorithm,controller,trained_on,trained_robots,"
                          "evaluated_on,robots,trial,trial_seed,seeds_collected,percent,fitness,"
                          "fitness_percent\n" +
                              rows);
    EXPECT_EQ(testing::run_forage("stats " + (root / experiment).string()).status, 0);
  }
  // A learning curve whose champion gains 10 fitness percent (76.8 fitness) a generation.
  std::string generations =
      "generation,best,mean,species,mean_nodes,mean_connections,evaluations,held_out_best,"
      "champion_held_out\n";
  for (int g = 0; g < 8; ++g) generations += fmt::format("{},1,1,1,1,1,1,1,{}\n", g, 76.8 * g);
  const fs::path curve = root / "experiment1" / "controllers" / "neatfa-semi-clustered-2";
  fs::create_directories(curve);
  write_file_atomically(curve / "generations.csv", generations);
  const fs::path champion = root / "experiment3" / "controllers" /
                            "neatfa-general-random+semi-clustered+clustered-6" / "champion.json";
  fs::create_directories(champion.parent_path());
  write_file_atomically(champion, R"({"nodes": [{"id": 0, "type": "input"}, {"id": 1, "type":
      "hidden"}, {"id": 2, "type": "output"}], "connections": [{"from": 0, "to": 1, "enabled":
      true}, {"from": 1, "to": 2, "enabled": false}]})");
  return root;
}

// results/claims.py: one row per claim, each number the one its CSVs hold (experiment 1's
// summary, the cross-experiment rows from `forage stats --against` on the main evaluations);
// a missing experiment is one error line with status 2 and no file.
TEST(BeyondThePaper, ClaimsTableComesFromTheCsvs) {
  const fs::path root = synthetic_experiments(scratch("claims-" + std::to_string(::getpid())));
  const std::string script = std::string(FORAGE_SOURCE_DIR) + "/results/claims.py";
  const fs::path out = root / "claims.md";
  ASSERT_EQ(std::system(fmt::format("{} {} --forage {} --out {} >/dev/null", script, root.string(),
                                    FORAGE_BINARY, out.string())
                            .c_str()),
            0);
  const std::string md = read_file(out);
  int rows = 0;
  for (std::size_t at = md.find("\n| "); at != std::string::npos; at = md.find("\n| ", at + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 1 + 22 + 1 + 1) << md;  // the claims with their header, one learning curve
  for (const char* expected :
       {"| NeatFA (exp. 1) at 2 robots | 9.7 % | 3.0 ± 1.0 % [0.5, 5.5] | not met (-6.7 points)",
        "| NeatFA / DDSA at 8 robots (goal: at least half) | 53.7 % | 17.6 % (9.0 / 51.0) |",
        "| DDSA falls off beyond 15 robots (nest crowding) | yes | peak 51.0 % at 8 robots, "
        "29.0 % at 30 | met |",
        "at 30 robots | comparable | 36.0 against 61.0 %: -25.0 [",
        "(6 robots, on random) | yes | 13.0 against 11.0 %: +2.0 [",
        "best on random at 9 of 9 sizes | met |",
        "| 15 of 18 controller-distribution pairs; share kept 0.09 to 0.14 | mostly |",
        "| the controller evolved on random is the best on random (exp. 2, 6 robots) | yes | "
        "11.0 against 11.0 % (neatfa-semi-clustered-6): +0.0 [",
        "| the controller evolved on random is the best on clustered (exp. 2, 6 robots) | yes | "
        "11.0 against 15.0 % (neatfa-clustered-6): -4.0 [-",
        "Holm p = 0.1 | level (lower, not significantly) | experiment2 |",
        "| 3 nodes (1 hidden), 1 enabled connections |",
        "| experiment 1 | neatfa-semi-clustered-2 | 8 | 10.0 | 30.0 | 50.0 | 70.0 | +20.0 | "
        "still rising |"}) {
    EXPECT_NE(md.find(expected), std::string::npos) << expected << "\n" << md;
  }
  fs::remove_all(root / "experiment2");
  const fs::path none = root / "none.md";
  EXPECT_EQ(WEXITSTATUS(std::system(fmt::format("{} {} --forage {} --out {} 2>/dev/null", script,
                                                root.string(), FORAGE_BINARY, none.string())
                                        .c_str())),
            2);
  EXPECT_FALSE(fs::exists(none));
  fs::remove_all(root);
}

// Experiment 2 evaluates experiment 1's controllers. When one of them changes after experiment
// 2 ran (experiment 1 run again), --resume evaluates that controller's groups again and keeps
// every other file; unchanged, --resume has nothing to do.
TEST(ExperimentResume, ChangedImportedControllerIsEvaluatedAgain) {
  const fs::path root = scratch("imports-" + std::to_string(::getpid()));
  ASSERT_EQ(run("experiment1.toml", root / "experiment1"), ExperimentOutcome::finished);
  ASSERT_EQ(run("experiment2.toml", root / "experiment2"), ExperimentOutcome::finished);
  EXPECT_EQ(run("experiment2.toml", root / "experiment2", true), ExperimentOutcome::complete);
  // A sentinel in two groups' files: only the changed controller's is evaluated again.
  const fs::path evaluations = root / "experiment2" / "evaluations";
  const fs::path changed = evaluations /
                           "experiment1-with-pheromones__neatfa-semi-clustered-2__"
                           "semi-clustered__2.csv",
                 kept = evaluations /
                        "experiment1-with-pheromones__neatfa-semi-clustered-4__"
                        "semi-clustered__4.csv";
  auto with_sentinel = [](const std::string& csv) {
    std::string out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) {
      const std::size_t cut = line.rfind(',', line.rfind(',', line.rfind(',') - 1) - 1);
      out += line.substr(0, cut) + ",77.000000,1,1.000000\n";
    }
    return out;
  };
  write_file_atomically(changed, with_sentinel(read_file(changed)));
  write_file_atomically(kept, with_sentinel(read_file(kept)));
  const fs::path controllers = root / "experiment1" / "controllers";
  fs::copy_file(controllers / "neatfa-semi-clustered-4" / "champion.json",
                controllers / "neatfa-semi-clustered-2" / "champion.json",
                fs::copy_options::overwrite_existing);
  const std::string trained =
      read_file(root / "experiment2" / "controllers" / "neatfa-random-6" / "champion.json");
  ASSERT_EQ(run("experiment2.toml", root / "experiment2", true), ExperimentOutcome::finished);
  EXPECT_EQ(read_file(changed).find(",77.000000,"), std::string::npos) << read_file(changed);
  EXPECT_NE(read_file(kept).find(",77.000000,"), std::string::npos) << read_file(kept);
  EXPECT_NE(read_file(root / "experiment2" / "trials.csv").find(",77.000000,"), std::string::npos);
  EXPECT_EQ(read_file(root / "experiment2" / "controllers" / "neatfa-random-6" / "champion.json"),
            trained);
  EXPECT_EQ(run("experiment2.toml", root / "experiment2", true), ExperimentOutcome::complete);
  fs::remove_all(root);
}

TEST(ExperimentResume, InterruptedRunResumesToTheSameCsvs) {
  const fs::path whole = scratch("whole"), parts = scratch("parts");
  ASSERT_EQ(run("experiment3.toml", whole), ExperimentOutcome::finished);
  request_stop();  // interrupts the evolution after its first generation
  EXPECT_EQ(run("experiment3.toml", parts), ExperimentOutcome::interrupted);
  clear_stop_request();
  EXPECT_THROW(run("experiment3.toml", parts), UserError);  // unfinished: needs --resume
  ASSERT_EQ(run("experiment3.toml", parts, true), ExperimentOutcome::finished);
  EXPECT_EQ(read_file(whole / "trials.csv"), read_file(parts / "trials.csv"));
  EXPECT_EQ(read_file(whole / "summary.csv"), read_file(parts / "summary.csv"));
}

TEST(ExperimentFiles, BadDefinitionsAreClearErrors) {
  auto expect_error = [](const std::string& text, const std::string& fragment) {
    try {
      parse_experiment(text, "bad.toml");
      FAIL() << text;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const std::string head = "[experiment]\nname = \"x\"\n[scales.s]\neval_trials = 1\n";
  expect_error("[experiment]\n", "experiment.name");
  expect_error(head + "[[controller]]\nname = \"a\"\nalgorithm = \"alpha\"\n",
               "unknown value 'alpha'");
  expect_error(head + "[[controller]]\nname = \"a\"\nalgorithm = \"ddsa\"\ntrain = \"evolve\"\n",
               "ddsa has no trainer");
  expect_error(
      head +
          "[[evaluation]]\ncontrollers = [\"ghost\"]\ndistributions = [\"random\"]\nrobots = [2]\n",
      "no controller named 'ghost'");
  expect_error(head + "[scales.t]\neval_trials = 0\n", "scales.t.eval_trials");
  const auto r = testing::run_forage("experiment " + kExperiments +
                                     "experiment1.toml --scale huge --out /tmp/never");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no scale 'huge'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/never"));
}

TEST(ExperimentFiles, AControllerEvaluatedTwiceUnderOneLabelIsAClearError) {
  // Both groups would write one file and one summary row (as experiment 1's and experiment 2's
  // controllers of the same name once did): refused before anything is written.
  const std::string evaluation =
      "[[evaluation]]\nlabel = \"main\"\ncontrollers = [\"ddsa\"]\ndistributions = [\"random\"]\n"
      "robots = [2]\n";
  const auto spec = parse_experiment(
      "[experiment]\nname = \"x\"\n[scales.smoke]\neval_trials = 1\n"
      "[[controller]]\nname = \"ddsa\"\nalgorithm = \"ddsa\"\n" +
          evaluation + evaluation,
      "clash.toml");
  const fs::path out = scratch("clash");
  ExperimentOptions o;
  o.scale = "smoke";
  o.out = out;
  auto backend = make_thread_backend(1);
  try {
    run_experiment(spec, o, *backend);
    FAIL() << "ran";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("a second time"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

// Experiments 4 and 5 at the smoke scale: every condition evaluated, its world rules in the
// manifest, and the scripts that read the results accept them.
TEST(BeyondThePaper, Experiment4EvaluatesEveryErrorLevel) {
  const fs::path out = scratch("experiment4-" + std::to_string(::getpid()));
  ASSERT_EQ(run("experiment4.toml", out), ExperimentOutcome::finished);
  // "none": 5 controllers; position noise: 4 levels x 5 (with the re-tuned CPFA); the other
  // five models: 4 levels x 4; each at 2 sizes, 1 trial.
  EXPECT_EQ(read_csv(out / "trials.csv").size(), 1u + (5 + 4 * 5 + 5 * 4 * 4) * 2);
  const auto manifest = nlohmann::json::parse(read_file(out / "manifest.json"));
  EXPECT_EQ(manifest["world_rules"]["errors"]["detection_miss"], 0.0);
  EXPECT_EQ(manifest["evaluation_world_rules"]["detection_miss-0.9"]["errors"]["detection_miss"],
            0.9);
  EXPECT_FALSE(manifest["evaluation_world_rules"].contains("none"));
  const std::string script = std::string(FORAGE_SOURCE_DIR) + "/results/robustness.py ";
  EXPECT_EQ(std::system((script + out.string() + " >/dev/null").c_str()), 0);
  EXPECT_TRUE(fs::exists(out / "robustness.md"));
  fs::remove_all(out);
}

TEST(BeyondThePaper, Experiment5EvaluatesEveryNewCondition) {
  const fs::path out = scratch("experiment5-" + std::to_string(::getpid()));
  ASSERT_EQ(run("experiment5.toml", out), ExperimentOutcome::finished);
  // 4 controllers: 3 training distributions, poisson, 3 seed counts at 2 sizes; the 20 m arena.
  EXPECT_EQ(read_csv(out / "trials.csv").size(), 1u + 4 * ((3 + 1 + 3) * 2 + 1));
  const auto manifest = nlohmann::json::parse(read_file(out / "manifest.json"));
  EXPECT_EQ(manifest["evaluation_world_rules"].size(), 1u);  // the 20 m arena's
  const std::string script = std::string(FORAGE_SOURCE_DIR) + "/results/generalisation.py ";
  EXPECT_EQ(std::system((script + out.string() + " >/dev/null").c_str()), 0);
  fs::remove_all(out);
}

// A NeatFA evolution of seconds (2 generations of 6 genomes, 20 s trials, held-out selection)
// for the tests of the scripts that read evolution folders.
constexpr const char* kTinyEvolution = R"([evolution]
generations = 2
robots = 2
distributions = ["random"]
trials = 1
champion_candidates = 2
held_out_trials = 1
final_trials = 2
[neat]
population_size = 6
[world]
duration_s = 20
)";

// Runs `forage evolve neatfa` on `config` with `seed` into `out`; false if it failed.
bool evolve_quietly(const fs::path& config, int seed, const fs::path& out) {
  const std::string run =
      fmt::format("FORAGE_QUIET=1 {} evolve neatfa --config {} --seed {} --out {} -j 1 >/dev/null",
                  FORAGE_BINARY, config.string(), seed, out.string());
  return std::system(run.c_str()) == 0;
}

// The methodology study's variants (results/method.py's VARIANTS).
constexpr const char* kStudyVariants[] = {"base",       "dense",       "common",      "fixed",
                                          "ten-trials", "no-held-out", "dense-common"};

// results/method.py over a study folder shaped like results/neatfa/method: three tiny runs
// (two of the base variant, one dense) are counted, scored, compared at equal spend and drawn;
// the hand-written choice.md closes the report only once all 35 runs have finished.
TEST(BeyondThePaper, MethodStudyReportCountsFinishedRunsAndDrawsTheCurves) {
  const fs::path dir = scratch("method-" + std::to_string(::getpid()));
  fs::create_directories(dir / "configs");
  for (const char* v : kStudyVariants) {
    write_file_atomically(dir / "configs" / (std::string(v) + ".toml"), kTinyEvolution);
  }
  write_file_atomically(dir / "choice.md", "## The chosen method\n\nThe base, by test.\n");
  for (const auto& [variant, seed] : {std::pair{"base", 1}, {"base", 2}, {"dense", 1}}) {
    ASSERT_TRUE(evolve_quietly(dir / "configs" / (std::string(variant) + ".toml"), seed,
                               dir / "runs" / fmt::format("{}-{}", variant, seed)))
        << variant << " " << seed;
  }
  const std::string script = std::string(FORAGE_SOURCE_DIR) + "/results/method.py ";
  ASSERT_EQ(std::system((script + dir.string() + " >/dev/null").c_str()), 0);
  const std::string md = read_file(dir / "method.md");
  EXPECT_NE(md.find("Finished runs: 3 of 35."), std::string::npos) << md;
  // 2 generations x (6 genomes x 1 trial + 2 candidates x 1 held-out trial).
  EXPECT_NE(md.find("after 16 trial evaluations (the base's 2 generations)"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| base | 2 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| dense | 2 | 1 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("The base, by test."), std::string::npos) << md;
  EXPECT_NE(md.find("is added when every run has finished."), std::string::npos) << md;
  EXPECT_NE(
      md.find("| base | fresh environments, 3 trials, held-out selection, minimal start | 2 |"),
      std::string::npos)
      << md;
  EXPECT_TRUE(fs::exists(dir / "learning-curves.png"));
  // Every run finished (copies of one): the choice closes the report.
  for (const char* v : kStudyVariants) {
    for (int seed = 1; seed <= 5; ++seed) {
      const fs::path run = dir / "runs" / fmt::format("{}-{}", v, seed);
      if (!fs::exists(run)) fs::copy(dir / "runs" / "base-1", run);
    }
  }
  ASSERT_EQ(std::system((script + dir.string() + " >/dev/null").c_str()), 0);
  const std::string whole = read_file(dir / "method.md");
  EXPECT_NE(whole.find("Finished runs: 35 of 35."), std::string::npos) << whole;
  EXPECT_LT(whole.find("| dense-common | 2 | 5 |"), whole.find("The base, by test.")) << whole;
  // Bad input: a folder without runs is one error line, status 2.
  EXPECT_EQ(
      WEXITSTATUS(std::system((script + (dir / "configs").string() + " 2>/dev/null").c_str())), 2);
  fs::remove_all(dir);
}

// results/neatfa/select_general.py: of the finished runs in general/runs/seed-S, the one whose
// champion scores best on the validation set becomes general/champion.json; an unfinished run
// is listed and skipped; no finished run is one error line; --no-choice only reports.
TEST(BeyondThePaper, SelectGeneralCopiesTheBestRunOnTheValidationSet) {
  const fs::path dir = scratch("select-general-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "runs");
  write_file_atomically(dir / "config.toml", kTinyEvolution);
  const std::string script = std::string(FORAGE_SOURCE_DIR) + "/results/neatfa/select_general.py";
  const std::string select =
      fmt::format("{} --forage {} --general {} --large 3", script, FORAGE_BINARY, dir.string());
  EXPECT_EQ(WEXITSTATUS(std::system((select + " >/dev/null 2>&1").c_str())), 2);
  for (int seed : {1, 2}) {
    ASSERT_TRUE(
        evolve_quietly(dir / "config.toml", seed, dir / "runs" / fmt::format("seed-{}", seed)))
        << seed;
  }
  fs::create_directories(dir / "runs" / "seed-3");  // started, not finished
  ASSERT_EQ(std::system((select + " >/dev/null").c_str()), 0);
  const std::string md = read_file(dir / "selection.md");
  const std::size_t chosen = md.find(" (chosen) |");
  ASSERT_NE(chosen, std::string::npos) << md;
  const std::string winner = md.substr(md.rfind("seed-", chosen), 6);
  EXPECT_EQ(read_file(dir / "champion.json"), read_file(dir / "runs" / winner / "champion.json"));
  EXPECT_NE(md.find("Unfinished, not considered: seed-3."), std::string::npos) << md;
  // The chosen row has the highest mean (its last cell).
  auto mean_of = [&](const std::string& run) {
    const std::size_t row = md.find("| " + run);
    const std::size_t end = md.find(" |\n", row);
    return std::stod(md.substr(md.rfind("| ", end - 1) + 2, end));
  };
  for (const char* run : {"seed-1", "seed-2"}) EXPECT_GE(mean_of(winner), mean_of(run)) << md;
  // The large swarm's validation is reported for every run, after the choice.
  const std::size_t large = md.find("The same validation at 3 robots");
  ASSERT_NE(large, std::string::npos) << md;
  for (const char* run : {"seed-1", "seed-2"}) {
    EXPECT_NE(md.find(std::string("| ") + run + " | ", large), std::string::npos) << md;
  }
  // --no-choice reports the same runs and copies nothing.
  fs::remove(dir / "champion.json");
  ASSERT_EQ(std::system((select + " --no-choice >/dev/null").c_str()), 0);
  const std::string report = read_file(dir / "selection.md");
  EXPECT_FALSE(fs::exists(dir / "champion.json"));
  EXPECT_EQ(report.find(" (chosen) |"), std::string::npos) << report;
  EXPECT_NE(report.find("| " + winner + " (best) |"), std::string::npos) << report;
  fs::remove_all(dir);
}

// results/neatfa/crowd.py: a row per swarm size and wheel noise, its percent the one `forage run`
// reports for the same trial, and the shares of standing still within 0..100; bad input is one
// error line with exit status 2 and writes nothing.
TEST(BeyondThePaper, CrowdMeasuresWhereTheRobotsStandStill) {
  const fs::path dir = scratch("crowd-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string script = std::string(FORAGE_SOURCE_DIR) + "/results/neatfa/crowd.py";
  const std::string crowd =
      fmt::format("{} --forage {} --out {}", script, FORAGE_BINARY, (dir / "crowd.md").string());
  EXPECT_EQ(WEXITSTATUS(std::system((crowd + " --trials 0 >/dev/null 2>&1").c_str())), 2);
  EXPECT_FALSE(fs::exists(dir / "crowd.md"));
  ASSERT_EQ(std::system((crowd + " --trials 1 >/dev/null").c_str()), 0);
  const std::string md = read_file(dir / "crowd.md");
  const testing::CommandResult trial =
      testing::run_forage("run -a neatfa -d semi-clustered -n 30 -s 1 --json --genome " +
                          std::string(FORAGE_SOURCE_DIR) + "/results/neatfa/general/champion.json");
  ASSERT_EQ(trial.status, 0) << trial.err;
  const double percent = nlohmann::json::parse(trial.out)["percent_collected_mean"];
  const std::size_t row = md.find("| 30 | 0.0 | ");
  ASSERT_NE(row, std::string::npos) << md;
  EXPECT_EQ(md.substr(row + 13, md.find(" ±", row) - row - 13), fmt::format("{:.1f}", percent));
  int rows = 0;
  for (std::size_t at = md.find("\n| "); at != std::string::npos; at = md.find("\n| ", at + 1)) {
    const std::string line = md.substr(at + 1, md.find('\n', at + 1) - at - 1);
    if (line.starts_with("| robots")) continue;
    ++rows;
    double still = 0;
    for (std::size_t c = line.find(" %"); c != std::string::npos; c = line.find(" %", c + 1)) {
      const double share = std::stod(line.substr(line.rfind("| ", c) + 2));
      EXPECT_GE(share, 0) << line;
      still += share;
    }
    EXPECT_LE(still, 100.5) << line;
  }
  EXPECT_EQ(rows, 4) << md;
  fs::remove_all(dir);
}

// results/same_controllers.py: the same controller under two builds. With one build as both, every
// trial is the same, so the paired difference is exactly zero; bad input is one error line with
// exit status 2 and writes nothing.
TEST(BeyondThePaper, SameControllersUnderOneBuildDifferByNothing) {
  const fs::path dir = scratch("same-controllers-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / "same.md";
  const std::string script =
      fmt::format("{}/results/same_controllers.py --old {} --new {} --at HEAD --trials 2 --out {} ",
                  FORAGE_SOURCE_DIR, FORAGE_BINARY, FORAGE_BINARY, out.string());
  const std::string genome = "results/neatfa/general/champion.json";
  ASSERT_EQ(std::system((script + genome + ":2").c_str()), 0);
  const std::string md = read_file(out);
  const std::size_t row = md.find("| `" + genome + "` | 2 | ");
  ASSERT_NE(row, std::string::npos) << md;
  EXPECT_NE(md.find("| +0.0 [+0.0, +0.0] |", row), std::string::npos) << md;
  fs::remove(out);
  const fs::path err = dir / "err.txt";
  EXPECT_EQ(WEXITSTATUS(std::system((script + genome + " 2> " + err.string()).c_str())), 2);
  EXPECT_EQ(read_file(err), "same_controllers.py: error: " + genome +
                                ": expected GENOME:ROBOTS with ROBOTS a positive count\n");
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

// results/summary_diff.py puts runs side by side: a column per file in the order given, a row
// per row of the last file, an empty cell where an earlier file lacks the row; mismatched
// labels are one error line.
TEST(BeyondThePaper, SummaryDiffPutsRunsSideBySide) {
  const fs::path dir = scratch("summary-diff-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string header = "label,controller,evaluated_on,robots,percent_mean,percent_std\n";
  write_file_atomically(dir / "a.csv", header + "main,cpfa,random,6,40.04,2\n");
  write_file_atomically(dir / "b.csv", header + "main,cpfa,random,6,45,3.26\n");
  write_file_atomically(dir / "c.csv",
                        header + "main,cpfa,random,6,50,1\nmain,ddsa,random,6,60,2\n");
  const std::string script = std::string(FORAGE_SOURCE_DIR) + "/results/summary_diff.py ";
  const std::string files = fmt::format("{0}/a.csv {0}/b.csv {0}/c.csv", dir.string());
  const fs::path out = dir / "out.md";
  ASSERT_EQ(std::system((script + files + " --labels 'old, mid, new' > " + out.string()).c_str()),
            0);
  EXPECT_EQ(read_file(out),
            "| label | controller | evaluated on | robots | old | mid | new |\n"
            "|---|---|---|---|---|---|---|\n"
            "| main | cpfa | random | 6 | 40.0 ± 2.0 | 45.0 ± 3.3 | 50.0 ± 1.0 |\n"
            "| main | ddsa | random | 6 |  |  | 60.0 ± 2.0 |\n");
  const int bad = std::system((script + files + " --labels x,y 2> " + out.string()).c_str());
  EXPECT_EQ(WEXITSTATUS(bad), 2);
  EXPECT_EQ(read_file(out), "summary_diff.py: error: --labels: 2 labels for 3 files\n");
  fs::remove_all(dir);
}

// A tiny experiment: one NeatFA controller evolved for 3 generations at 2 robots on random and
// evaluated there; `scale` and `controller` add lines to its smoke scale and its controller.
std::string tiny_neatfa_experiment(const std::string& scale, const std::string& controller) {
  return "[experiment]\nname = \"tiny-neatfa\"\nseed = 3\n[scales.smoke]\n"
         "neatfa_population = 6\nneatfa_generations = 3\nneatfa_trials = 1\n" +
         scale +
         "eval_trials = 1\nduration_s = 20\n[[controller]]\nname = \"nf\"\n"
         "algorithm = \"neatfa\"\ntrain = \"evolve\"\ndistributions = [\"random\"]\n"
         "robots = [2]\n" +
         controller +
         "[[evaluation]]\nlabel = \"main\"\ncontrollers = [\"nf\"]\n"
         "distributions = [\"random\"]\nrobots = [2]\n";
}

// An experiment's NeatFA controller can train with common environments and held-out champion
// selection (scale keys neatfa_champion_candidates, neatfa_held_out_trials): its
// generations.csv then reports the held-out scores, and the chosen champion is the best of them.
TEST(ExperimentFiles, NeatfaTrainsWithHeldOutSelectionWhenTheScaleAsks) {
  const fs::path dir = scratch("held-out-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomically(dir / "e.toml", tiny_neatfa_experiment("neatfa_champion_candidates = 2\n"
                                                               "neatfa_held_out_trials = 2\n",
                                                               "environments = \"common\"\n"));
  const auto run =
      testing::run_forage(fmt::format("experiment {} --scale smoke -j 1 --out {}",
                                      (dir / "e.toml").string(), (dir / "out").string()));
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path trained = dir / "out" / "controllers" / "nf-random-2";
  const auto rows = read_csv(trained / "generations.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& header = rows[0];
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t best = column("held_out_best"), champion = column("champion_held_out");
  double top = -1;
  for (std::size_t g = 1; g < rows.size(); ++g) top = std::max(top, std::stod(rows[g][best]));
  EXPECT_EQ(std::stod(rows.back()[champion]), top);
  fs::remove_all(dir);
}

// A NeatFA controller's own `neat` table reaches its evolution (here the dense start), and a
// bad one is refused when the file is read, before anything is trained or written, including
// one that only a scale's population makes bad.
TEST(ExperimentFiles, ANeatfaControllersNeatTableReachesItsEvolution) {
  const fs::path dir = scratch("neat-table-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string experiment = tiny_neatfa_experiment(
      "", "neat = { initial_topology = \"random_hidden\", add_node_prob = 0.05 }\n");
  write_file_atomically(dir / "e.toml", experiment);
  const auto run = [&](const std::string& file, const std::string& out) {
    return testing::run_forage(fmt::format("experiment {} --scale smoke -j 1 --out {}",
                                           (dir / file).string(), (dir / out).string()));
  };
  const auto good = run("e.toml", "out");
  ASSERT_EQ(good.status, 0) << good.err;
  const std::string config = read_file(dir / "out" / "controllers" / "nf-random-2" / "config.toml");
  EXPECT_NE(config.find("initial_topology = 'random_hidden'"), std::string::npos) << config;
  EXPECT_NE(config.find("population_size = 6"), std::string::npos) << config;
  // Held-out champion selection is on unless a scale turns it off (SPEC 2, "The champion").
  EXPECT_NE(config.find("champion_candidates = 3"), std::string::npos) << config;

  const std::map<std::string, std::pair<std::string, std::string>> bad = {
      {"value", {"initial_topology = \"random_hidden\"", "initial_topology = \"everything\""}},
      {"fixed", {"add_node_prob = 0.05", "population_size = 40"}},
      {"algorithm", {"algorithm = \"neatfa\"", "algorithm = \"cpfa\""}},
      // Wrong for the scale's population of 6 only: checked against each scale's budget.
      {"population", {"add_node_prob = 0.05", "target_species = 7"}},
  };
  for (const auto& [name, edit] : bad) {
    std::string text = experiment;
    text.replace(text.find(edit.first), edit.first.size(), edit.second);
    write_file_atomically(dir / (name + ".toml"), text);
    const auto r = run(name + ".toml", "bad-" + name);
    EXPECT_EQ(r.status, 2) << name << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("forage: error: ", 0), 0u) << name << "\n" << r.err;
    EXPECT_NE(r.err.find(name + ".toml"), std::string::npos) << name << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / ("bad-" + name))) << name;
  }
  EXPECT_NE(run("population.toml", "bad-population")
                .err.find("controller 'nf' (scale 'smoke'): neat: target_species (7) exceeds "
                          "population_size (6)"),
            std::string::npos);
  fs::remove_all(dir);
}

// The training evaluations (trials) one controller of `c` costs at a scale: NeatFA's
// population x generations x trials per genome and distribution (in every environment mode),
// plus the held-out scores of the champion candidates; a tuner's population x generations x
// trials.
double training_trials(const ControllerSpec& c, const Budget& b) {
  const BudgetValues& v = b.training.at(c.algorithm);
  if (c.algorithm != "neatfa") return v.at("population") * v.at("generations") * v.at("trials");
  const double distributions =
      c.per_distribution ? 1.0 : static_cast<double>(c.distributions.size());
  return v.at("generations") * distributions *
         (v.at("population") * v.at("trials") +
          v.at("champion_candidates") * v.at("held_out_trials"));
}

// Issue 21's rule for the `tenth` scale: every trained controller of experiments 1-3 costs at
// most a tenth of the training evaluations it costs at the paper's scale.
TEST(ExperimentFiles, TheTenthScaleSpendsAtMostATenthOfThePapersEvaluations) {
  for (const char* name : {"experiment1", "experiment2", "experiment3"}) {
    const ExperimentSpec spec =
        load_experiment(std::string(FORAGE_SOURCE_DIR) + "/experiments/" + name + ".toml");
    int trained = 0;
    for (const ControllerSpec& c : spec.controllers) {
      if (c.train != "evolve") continue;
      ++trained;
      const double paper = training_trials(c, budget_of(spec, "paper"));
      const double tenth = training_trials(c, budget_of(spec, "tenth"));
      EXPECT_LE(tenth, paper / 10) << name << " / " << c.name;
      EXPECT_GT(tenth, paper / 20) << name << " / " << c.name << ": far below the allowance";
      if (c.algorithm == "neatfa") {
        EXPECT_GT(budget_of(spec, "tenth").training.at("neatfa").at("champion_candidates"), 0)
            << name << ": NeatFA's champion is chosen on held-out environments";
      }
    }
    EXPECT_GT(trained, 0) << name;
  }
}

// scripts/regenerate-results: every step listed in dependency order, a dry run prints the
// commands without running any or writing its state file (with --again whatever the committed
// state says is done), an unknown step is one error line.
TEST(Regeneration, StepsListInOrderAndADryRunTouchesNothing) {
  const std::string script =
      std::string(FORAGE_SOURCE_DIR) + "/scripts/regenerate-results --forage " + FORAGE_BINARY;
  const std::string state = std::string(FORAGE_SOURCE_DIR) + "/results/regenerate-state.json";
  const bool had_state = fs::exists(state);
  const std::string before = had_state ? read_file(state) : "";
  const fs::path listed = scratch("regenerate-" + std::to_string(::getpid()) + ".txt");
  ASSERT_EQ(std::system((script + " --list > " + listed.string()).c_str()), 0);
  const std::string list = read_file(listed);
  const std::vector<std::string> order = {
      "cpfa-sets",   "cpfa-behaviour", "levy",     "general-controller", "crowd",
      "compare",     "experiment4",    "fidelity", "pictures",           "experiment3",
      "experiment1", "experiment2",    "figures",  "benchmarks"};
  std::size_t at = 0;
  for (const std::string& step : order) {
    const std::size_t found = list.find(step, at);
    ASSERT_NE(found, std::string::npos) << step << " missing or out of order in\n" << list;
    at = found;
  }
  ASSERT_EQ(std::system((script + " --dry-run --again --only compare experiment1 figures > " +
                         listed.string())
                            .c_str()),
            0);
  const std::string dry = read_file(listed);
  EXPECT_NE(dry.find("results/claims.py --forage"), std::string::npos) << dry;
  EXPECT_NE(dry.find("compare --out results/compare"), std::string::npos) << dry;
  EXPECT_NE(dry.find("experiments/experiment1.toml --scale tenth"), std::string::npos) << dry;
  EXPECT_EQ(fs::exists(state), had_state);
  if (had_state) {
    EXPECT_EQ(read_file(state), before);
  }
  const int bad = std::system((script + " --only nonsense 2> " + listed.string()).c_str());
  EXPECT_EQ(WEXITSTATUS(bad), 2);
  EXPECT_EQ(read_file(listed).rfind("regenerate-results: error: unknown step 'nonsense'", 0), 0u)
      << read_file(listed);
  fs::remove(listed);
}

}  // namespace
}  // namespace forage
