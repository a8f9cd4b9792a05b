// forage compare: the main job. Until the paper's comparison is assembled, one trial of every
// registered algorithm on the same environment, as a table.
#include <cstdio>

#include "algorithms/registry.hpp"
#include "common/parallel.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/scenario.hpp"

namespace forage::cli {
namespace {

void compare(const ScenarioOptions& base) {
  std::printf("%-10s  %-15s  %6s  %10s  %8s\n", "algorithm", "distribution", "robots", "delivered",
              "percent");
  for (const std::string& name : algorithm_names()) {
    ScenarioOptions o = base;
    o.algorithm = name;
    auto sc = resolve_scenario(o);
    const TrialSpec spec{trial_seed(sc->seed, 0), sc->distribution};
    const TrialResult r = run_batch(*sc->algorithm, sc->setup, std::span(&spec, 1))[0];
    std::printf("%-10s  %-15s  %6d  %10d  %7.2f%%\n", name.c_str(), sc->distribution->name.c_str(),
                r.robots, r.deliveries, r.percent_collected);
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto opts = std::make_shared<ScenarioOptions>();
  CLI::App* c = app.add_subcommand("compare", "Compare the algorithms in the same arena");
  c->add_option("--distribution,-d", opts->distribution, "Seed distribution")->capture_default_str();
  c->add_option("--robots,-n", opts->robots, "Swarm size")->capture_default_str();
  c->add_option("--seed,-s", opts->seed, "Master seed")->capture_default_str();
  c->callback([opts] { compare(*opts); });
}

}  // namespace forage::cli
