// forage stats DIR: recomputes DIR/summary.csv and DIR/statistics.csv from DIR/trials.csv (an
// experiment's or `forage compare`'s output folder), as the runner writes them at the end of a
// run: 95 % intervals and Holm-corrected Mann-Whitney U tests (experiments/runner/
// trial_statistics.hpp).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/runner/trial_statistics.hpp"

namespace forage::cli {

void add_stats_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "stats", "Recompute a finished run's summary.csv and statistics.csv from its trials.csv");
  static std::string dir;
  cmd->add_option("dir", dir, "Output folder of an experiment or of forage compare")->required();
  cmd->callback([] {
    const std::filesystem::path trials = std::filesystem::path(dir) / "trials.csv";
    if (!std::filesystem::is_regular_file(trials)) {
      fail("stats: {}: no trials.csv (give the output folder of a finished run)", dir);
    }
    const std::string text = read_file(trials);
    if (text.rfind("experiment,label,algorithm,controller,", 0) != 0) {
      fail("stats: {}: not an experiment's trials.csv (its header)", trials.string());
    }
    // Both computed before either is written: a bad row leaves both files as they were.
    const std::vector<TrialGroup> groups = read_trial_groups(text);
    const std::string summary = summary_csv(groups), statistics = statistics_csv(groups);
    write_file_atomically(std::filesystem::path(dir) / "summary.csv", summary);
    write_file_atomically(std::filesystem::path(dir) / "statistics.csv", statistics);
    std::printf("%s/summary.csv, %s/statistics.csv\n", dir.c_str(), dir.c_str());
  });
}

}  // namespace forage::cli
