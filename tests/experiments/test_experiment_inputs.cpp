// Resuming an experiment: what must match the run it continues (experiment_inputs.hpp), and a
// finished run resumed doing nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "experiments/runner/experiment_runner.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {
namespace fs = std::filesystem;

// One random-walk evaluation of one short trial: a run takes milliseconds.
const std::string kTiny = R"(# a tiny experiment
[experiment]
name = "tiny"
description = "a random walk"
seed = 3

[scales.smoke]
eval_trials = 1
duration_s = 5

[[controller]]
name = "walk"
algorithm = "random"

[[evaluation]]
label = "main"
controllers = ["walk"]
distributions = ["random"]
robots = [2]
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    out_ = fs::path(::testing::TempDir()) / "resume" / test->name();
    fs::remove_all(out_);
    ASSERT_EQ(run(kTiny, false), ExperimentOutcome::finished);
  }

  ExperimentOutcome run(const std::string& text, bool resume, const std::string& scale = "smoke") {
    ExperimentOptions o;
    o.scale = scale;
    o.out = out_;
    o.resume = resume;
    auto backend = make_thread_backend(1);
    return run_experiment(parse_experiment(text, "tiny.toml"), o, *backend);
  }

  // What an interrupted run leaves: the same folder with an unfinished manifest.
  void mark_unfinished() {
    auto manifest = nlohmann::ordered_json::parse(read_file(out_ / "manifest.json"));
    manifest["finished"] = false;
    write_file_atomically(out_ / "manifest.json", manifest.dump(2) + "\n");
  }

  // Expects resuming with `text` to be refused with a message holding `fragment`, leaving the
  // folder's manifest as it was.
  void expect_refused(const std::string& text, const std::string& fragment,
                      const std::string& scale = "smoke") {
    const std::string before = read_file(out_ / "manifest.json");
    try {
      run(text, true, scale);
      ADD_FAILURE() << "resumed despite: " << fragment;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    EXPECT_EQ(read_file(out_ / "manifest.json"), before);
  }

  fs::path out_;
};

// Comments, layout, the description, another scale, a default written out and 5 for 5.0 do not
// change the results, so they do not stop a run from resuming.
TEST_F(Resume, ContinuesWhateverDoesNotDetermineResults) {
  const std::string trials = read_file(out_ / "trials.csv");
  std::string edited = replaced(kTiny, "description = \"a random walk\"", "description = \"walk\"");
  edited = replaced(edited, "duration_s = 5", "duration_s = 5.0  # seconds");
  edited = replaced(edited, "algorithm = \"random\"", "train = \"none\"\nalgorithm = \"random\"");
  edited += "\n# the paper's budget, added later\n[scales.paper]\neval_trials = 10\n";
  mark_unfinished();
  EXPECT_EQ(run(edited, true), ExperimentOutcome::finished);
  EXPECT_EQ(read_file(out_ / "trials.csv"), trials);
  EXPECT_EQ(run(edited, true), ExperimentOutcome::complete);
  EXPECT_EQ(run(kTiny, true), ExperimentOutcome::complete);
}

// A finished run resumed is complete: nothing is rewritten. Without --resume it is refused.
TEST_F(Resume, AFinishedRunIsComplete) {
  const std::string manifest = read_file(out_ / "manifest.json");
  EXPECT_EQ(run(kTiny, true), ExperimentOutcome::complete);
  EXPECT_EQ(read_file(out_ / "manifest.json"), manifest);
  EXPECT_THROW(run(kTiny, false), UserError);
}

// A changed definition, budget, seed or world refuses, naming what changed, whether the run
// is finished (which must not then be called complete) or not.
TEST_F(Resume, RefusesChangedInputsNamingTheDifference) {
  for (bool finished : {true, false}) {
    SCOPED_TRACE(finished ? "finished" : "unfinished");
    if (!finished) mark_unfinished();
    expect_refused(replaced(kTiny, "eval_trials = 1", "eval_trials = 2"),
                   "scales.smoke.eval_trials: 1 in the run, 2 in the file");
    expect_refused(replaced(kTiny, "robots = [2]", "robots = [2, 4]"),
                   "evaluation[0].robots: [2] in the run, [2,4] in the file");
    expect_refused(replaced(kTiny, "seed = 3", "seed = 4"), "experiment.seed: 3 in the run");
    expect_refused(replaced(kTiny, "algorithm = \"random\"",
                            "algorithm = \"random\"\nsettings = { step_m = 0.2 }"),
                   "controller[0].settings.step_m: absent in the run");
    expect_refused(kTiny + "[world]\nnest_radius_m = 0.3\n",
                   "world.nest_radius_m: absent in the run, 0.3 in the file");
    expect_refused(kTiny +
                       "[[evaluation]]\ncontrollers = [\"walk\"]\nlabel = \"more\"\n"
                       "distributions = [\"clustered\"]\nrobots = [2]\n",
                   "evaluation: 1 entry in the run, 2 entries in the file");
    expect_refused(kTiny + "[scales.other]\n", "at scale 'smoke', not 'other'", "other");
  }
}

TEST_F(Resume, ADamagedManifestIsAClearError) {
  for (const char* manifest : {"{\"finished\": false}", "{\"finished\": \"yes\"}", "[1]"}) {
    write_file_atomically(out_ / "manifest.json", manifest);
    expect_refused(kTiny, "manifest.json: not an experiment's manifest");
  }
}

// The command line: a requeued cluster job resumes a finished run and exits 0.
TEST(ResumeCli, AFinishedRunResumedSaysItIsComplete) {
  const fs::path dir = fs::path(::testing::TempDir()) / "resume-cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "tiny.toml").string();
  write_file_atomically(file, kTiny);
  const std::string args =
      "experiment " + file + " --scale smoke --threads 1 --out " + (dir / "out").string();
  ASSERT_EQ(testing::run_forage(args).status, 0);
  const auto r = testing::run_forage(args + " --resume");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("tiny (smoke scale): already complete in"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  testing::expect_user_error(args, "holds a finished experiment; pass --force");
}

}  // namespace
}  // namespace forage
