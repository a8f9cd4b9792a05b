// forage experiment FILE: trains and evaluates everything an experiment definition says.
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/options.hpp"
#include "experiments/runner/experiment_runner.hpp"

namespace forage::cli {
namespace {

struct ExperimentCliOptions {
  std::string file;
  std::string scale = "paper";
  std::string out;
  std::optional<int> threads;
  bool resume = false;
  bool force = false;
};

void experiment(const ExperimentCliOptions& o) {
  const ExperimentSpec spec = load_experiment(o.file);
  budget_of(spec, o.scale);  // an unknown scale fails before anything is written
  ExperimentOptions options;
  options.scale = o.scale;
  options.out = o.out.empty() ? "out/" + spec.name + "-" + o.scale : o.out;
  options.resume = o.resume;
  options.force = o.force;
  auto backend = make_backend(backend_threads(o.threads));
  install_stop_handlers();
  const ExperimentOutcome outcome = run_experiment(spec, options, *backend);
  if (outcome == ExperimentOutcome::interrupted) std::exit(130);
  if (outcome == ExperimentOutcome::complete) {
    std::printf("%s (%s scale): already complete in %s; nothing to do (--force runs it again)\n",
                spec.name.c_str(), o.scale.c_str(), options.out.string().c_str());
    return;
  }
  std::printf("%s (%s scale): results in %s (trials.csv, summary.csv, manifest.json)\n",
              spec.name.c_str(), o.scale.c_str(), options.out.string().c_str());
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto opts = std::make_shared<ExperimentCliOptions>();
  CLI::App* c =
      app.add_subcommand("experiment", "Run an experiment definition (experiments/*.toml)");
  c->add_option("file", opts->file, "Experiment definition (TOML)")->required()->check(non_empty());
  c->add_option("--scale", opts->scale, "Named budget: paper, smoke, or one the file defines")
      ->capture_default_str();
  c->add_option("--out", opts->out, "Output folder (default: out/NAME-SCALE)")->check(non_empty());
  add_threads_option(*c, opts->threads);
  c->add_flag("--resume", opts->resume,
              "Continue an interrupted run in --out (a finished one: nothing to do)");
  c->add_flag("--force", opts->force, "Overwrite a finished run in --out");
  c->callback([opts] { experiment(*opts); });
}

}  // namespace forage::cli
