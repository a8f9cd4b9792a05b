// forage evolve cpfa: tunes CPFA's seven parameters with the GA or an NLopt optimiser
// (algorithms/cpfa/tuner.hpp), writing generations.csv, best.toml and config.toml to --out.
#include <cstdio>
#include <optional>

#include <fmt/format.h>

#include "algorithms/cpfa/tuner.hpp"
#include "algorithms/cpfa/tuning_output.hpp"
#include "common/error.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/options.hpp"
#include "experiments/cli/scenario.hpp"

namespace forage::cli {
namespace {

struct EvolveCpfaOptions {
  std::string config_file;
  std::string out_dir;
  std::optional<int> threads;
  std::optional<std::string> seed;  // default: the config's tuner.seed
};

std::string command_line(const EvolveCpfaOptions& o, uint64_t seed) {
  return fmt::format("forage evolve cpfa --config {} --out {} --seed {}", o.config_file, o.out_dir,
                     seed);
}

void evolve_cpfa(const EvolveCpfaOptions& o) {
  TuningConfig config = load_tuning_config(o.config_file);
  if (o.seed) config.seed = parse_seed(*o.seed, "--seed");
  auto backend = make_backend(backend_threads(o.threads));
  TuningOutput output(o.out_dir, config, command_line(o, config.seed));
  const TuningResult result = run_cpfa_tuner(config, *backend, &output);
  output.finish(result);
  std::printf("%s: best fitness %g (%s) after %ld evaluations on %s; %s/best.toml\n",
              config.kind.c_str(), result.best.fitness, result.best.how.c_str(), result.evaluations,
              backend->describe().c_str(), o.out_dir.c_str());
}

}  // namespace

void add_evolve_cpfa_command(CLI::App& evolve) {
  auto opts = std::make_shared<EvolveCpfaOptions>();
  CLI::App* c = evolve.add_subcommand(
      "cpfa", "Tune CPFA's seven parameters (GA or NLopt, per the config's [tuner] kind)");
  c->add_option("--config", opts->config_file, "Tuning configuration (TOML)")
      ->required()
      ->check(non_empty());
  c->add_option("--out", opts->out_dir, "Output folder (generations.csv, best.toml)")
      ->required()
      ->check(non_empty());
  add_threads_option(*c, opts->threads);
  c->add_option("--seed,-s", opts->seed, "Master seed (default: the config's tuner.seed)")
      ->check(non_empty());
  c->callback([opts] { evolve_cpfa(*opts); });
}

}  // namespace forage::cli
