// forage stats DIR: recomputes DIR/summary.csv and DIR/statistics.csv from DIR/trials.csv (an
// experiment's or `forage compare`'s output folder), as the runner writes them at the end of a
// run (95 % intervals and Holm-corrected Mann-Whitney U tests: experiments/runner/
// trial_statistics.hpp), and prints the table `forage compare` prints. With --against OTHER
// --out FILE it compares two runs instead (every controller of DIR against every one of OTHER
// on the same distribution and size) and writes FILE alone.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/comparison_table.hpp"
#include "experiments/runner/trial_statistics.hpp"

namespace forage::cli {
namespace {

namespace fs = std::filesystem;

std::vector<TrialGroup> read_run(const std::string& dir) {
  const fs::path trials = fs::path(dir) / "trials.csv";
  if (!fs::is_regular_file(trials)) {
    fail("stats: {}: no trials.csv (give the output folder of a finished run)", dir);
  }
  const std::string text = read_file(trials);
  if (text.rfind("experiment,label,algorithm,controller,", 0) != 0) {
    fail("stats: {}: not an experiment's trials.csv (its header)", trials.string());
  }
  return read_trial_groups(text);
}

}  // namespace

void add_stats_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "stats", "Recompute a finished run's summary.csv and statistics.csv from its trials.csv");
  static std::string dir, against, out;
  cmd->add_option("dir", dir, "Output folder of an experiment or of forage compare")->required();
  cmd->add_option("--against", against,
                  "Compare with another run's folder instead (unpaired: other environments)");
  cmd->add_option("--out", out, "With --against: the statistics file to write");
  cmd->callback([] {
    if (against.empty() != out.empty()) fail("stats: --against and --out go together");
    // Everything computed before anything is written: a bad row leaves every file as it was.
    const std::vector<TrialGroup> groups = read_run(dir);
    if (!against.empty()) {
      const std::string statistics = statistics_between_csv(groups, read_run(against));
      write_file_atomically(out, statistics);
      std::printf("%s\n", out.c_str());
      return;
    }
    const std::string summary = summary_csv(groups), statistics = statistics_csv(groups);
    write_file_atomically(fs::path(dir) / "summary.csv", summary);
    write_file_atomically(fs::path(dir) / "statistics.csv", statistics);
    print_comparison(dir);
    std::printf("%s/summary.csv, %s/statistics.csv\n", dir.c_str(), dir.c_str());
  });
}

}  // namespace forage::cli
