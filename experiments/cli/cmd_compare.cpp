// forage compare: the main job. CPFA, DDSA and the general NeatFA controller committed in
// results/ evaluated in the same arena (experiments/compare.toml), the table printed, the CSVs
// and the figure written.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/comparison_table.hpp"
#include "experiments/cli/options.hpp"
#include "experiments/runner/experiment_runner.hpp"

#ifndef FORAGE_SOURCE_DIR
#define FORAGE_SOURCE_DIR "."
#endif

namespace forage::cli {

void plot_results(const std::vector<std::string>& dirs, const std::string& out);

namespace {

struct CompareOptions {
  std::string out = "out/compare";
  std::string scale = "standard";
  std::optional<int> threads;
  bool no_plot = false;
};

// A comparison is cheap to redo, so it always runs afresh: into OUT.partial, moved over OUT only
// once finished, so that an interrupted or failed one leaves the previous comparison whole.
void replace_folder(const std::filesystem::path& with, const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  const fs::path old = out.string() + ".old";
  std::error_code ec;
  fs::remove_all(old, ec);
  if (fs::exists(out)) fs::rename(out, old, ec);
  if (!ec) fs::rename(with, out, ec);
  if (ec) fail("{}: cannot move the finished comparison there: {}", out.string(), ec.message());
  fs::remove_all(old, ec);
}

void compare(const CompareOptions& o) {
  const ExperimentSpec spec =
      load_experiment(std::string(FORAGE_SOURCE_DIR) + "/experiments/compare.toml");
  std::filesystem::path out = std::filesystem::path(o.out).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();  // "results/compare/"
  ExperimentOptions options;
  options.scale = o.scale;
  options.out = out.string() + ".partial";
  options.force = true;
  auto backend = make_backend(backend_threads(o.threads));
  install_stop_handlers();
  if (run_experiment(spec, options, *backend) == ExperimentOutcome::interrupted) std::exit(130);
  replace_folder(options.out, out);
  print_comparison(out);
  const std::string folder = out.string();
  std::printf(
      "trials: %s/trials.csv, summary: %s/summary.csv, intervals and rank tests: "
      "%s/statistics.csv\n",
      folder.c_str(), folder.c_str(), folder.c_str());
  if (!o.no_plot) {
    plot_results({folder}, "");
    std::printf("figures: %s/figures/\n", folder.c_str());
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto opts = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand(
      "compare", "Compare CPFA, DDSA and NeatFA in the same arena (the main job)");
  c->add_option("--out", opts->out, "Output folder")->capture_default_str()->check(non_empty());
  c->add_option("--scale", opts->scale, "standard (10 full trials each) or smoke")
      ->capture_default_str();
  add_threads_option(*c, opts->threads);
  c->add_flag("--no-plot", opts->no_plot, "Skip the figures");
  c->callback([opts] { compare(*opts); });
}

}  // namespace forage::cli
