// forage evolve neatfa: evolves a NeatFA network with NEAT (algorithms/neatfa/neatfa_evolution.hpp).
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "algorithms/neatfa/neatfa_evolution.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/options.hpp"

namespace forage::cli {
namespace {

struct EvolveNeatfaOptions {
  std::string config;
  std::string out;
  std::optional<int> threads;
  bool resume = false;
};

void evolve_neatfa(const EvolveNeatfaOptions& o) {
  const auto config = read_neatfa_evolution_config(read_file(o.config), o.config);
  auto backend = make_backend(backend_threads(o.threads));
  install_stop_handlers();
  if (run_neatfa_evolution(config, o.out, *backend, o.resume) == RunOutcome::interrupted) {
    std::fprintf(stderr,
                 "\nforage: interrupted; the last generation is checkpointed. Resume with:\n"
                 "  forage evolve neatfa --config %s --out %s --resume\n",
                 o.config.c_str(), o.out.c_str());
    std::exit(130);
  }
}

}  // namespace

void add_evolve_neatfa_command(CLI::App& evolve) {
  auto opts = std::make_shared<EvolveNeatfaOptions>();
  CLI::App* c = evolve.add_subcommand("neatfa", "Evolve a NeatFA network with NEAT");
  c->add_option("--config", opts->config, "Evolution configuration (TOML)")
      ->required()
      ->check(non_empty());
  c->add_option("--out", opts->out, "Output folder")->required()->check(non_empty());
  add_threads_option(*c, opts->threads);
  c->add_flag("--resume", opts->resume, "Continue the run in --out from its checkpoint");
  c->callback([opts] { evolve_neatfa(*opts); });
}

}  // namespace forage::cli
