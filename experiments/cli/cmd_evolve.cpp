// forage evolve NAME: trains an algorithm with its trainer (algorithms/training/trainer.hpp), one
// subcommand per algorithm of the registry that has one.
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "algorithms/registry.hpp"
#include "common/interrupt.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/options.hpp"
#include "experiments/cli/scenario.hpp"

namespace forage::cli {
namespace {

struct EvolveOptions {
  std::string algorithm;
  std::string config;
  std::string out;
  std::optional<int> threads;
  std::optional<std::string> seed;
  bool resume = false;
};

void evolve(const EvolveOptions& o) {
  const Trainer* trainer = find_trainer(o.algorithm);
  EvolveRequest request{o.config, o.out, std::nullopt, o.resume};
  if (o.seed) request.seed = parse_seed(*o.seed, "--seed");
  auto backend = make_backend(backend_threads(o.threads));
  install_stop_handlers();
  if (trainer->evolve(request, *backend) == TrainOutcome::interrupted) {
    // The seed is part of what the checkpoint must match, so the command repeats it.
    const std::string seed = o.seed ? " --seed " + *o.seed : "";
    std::fprintf(stderr,
                 "\nforage: interrupted; the last step is checkpointed. Resume with:\n"
                 "  forage evolve %s --config %s --out %s%s --resume\n",
                 o.algorithm.c_str(), o.config.c_str(), o.out.c_str(), seed.c_str());
    std::exit(130);
  }
}

}  // namespace

void add_evolve_command(CLI::App& app) {
  CLI::App* parent = app.add_subcommand("evolve", "Evolve or tune an algorithm's parameters");
  parent->require_subcommand(1);
  for (const std::string& name : trainable_algorithm_names()) {
    auto opts = std::make_shared<EvolveOptions>();
    opts->algorithm = name;
    CLI::App* c = parent->add_subcommand(name, find_trainer(name)->summary());
    c->add_option("--config", opts->config, "Training configuration (TOML)")
        ->required()
        ->check(non_empty());
    c->add_option("--out", opts->out, "Output folder")->required()->check(non_empty());
    add_threads_option(*c, opts->threads);
    c->add_option("--seed,-s", opts->seed, "Master seed (default: the configuration's)")
        ->check(non_empty());
    c->add_flag("--resume", opts->resume, "Continue the run in --out from its checkpoint");
    c->callback([opts] { evolve(*opts); });
  }
}

}  // namespace forage::cli
