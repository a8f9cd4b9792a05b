// forage evolve ALGORITHM: the evolutions that design controllers (NeatFA networks; CPFA
// parameter sets).
#include <cstdio>

#include "algorithms/neatfa/neatfa_evolution.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/parallel.hpp"
#include "experiments/cli/commands.hpp"

namespace forage::cli {
namespace {

struct EvolveOptions {
  std::string config;
  std::string out;
  int threads = 0;
  bool resume = false;
};

void add_common_options(CLI::App& c, EvolveOptions& o) {
  c.add_option("--config", o.config, "Evolution configuration (TOML)")->required();
  c.add_option("--out", o.out, "Output folder")->required();
  c.add_option("--threads,-j", o.threads, "Threads (default: all cores)");
  c.add_flag("--resume", o.resume, "Continue the run in --out from its checkpoint");
}

int thread_count(const EvolveOptions& o) {
  if (o.threads < 0 || o.threads > 1024) fail("--threads: must be between 0 and 1024, got {}", o.threads);
  return o.threads > 0 ? o.threads : default_thread_count();
}

void evolve_neatfa(const EvolveOptions& o) {
  const auto config = read_neatfa_evolution_config(read_file(o.config), o.config);
  auto backend = make_thread_backend(thread_count(o));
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

void add_evolve_command(CLI::App& app) {
  CLI::App* evolve = app.add_subcommand("evolve", "Evolve controllers (NeatFA) or tune parameters (CPFA)");
  evolve->require_subcommand(1);
  auto neatfa = std::make_shared<EvolveOptions>();
  CLI::App* n = evolve->add_subcommand("neatfa", "Evolve a NeatFA network with NEAT");
  add_common_options(*n, *neatfa);
  n->callback([neatfa] { evolve_neatfa(*neatfa); });
}

}  // namespace forage::cli
