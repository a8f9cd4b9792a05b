// cpfa_usage: how much a CPFA parameter set uses its memory on each distribution. Runs trials
// and counts, per trial, the pheromones laid, the departures by site fidelity, by pheromone
// and uninformed, and the searches given up, from the robots' state changes. The published
// CPFA uses pheromones and site fidelity more as the seeds are more clustered.
//   cpfa_usage [--params FILE] [--robots 6] [--trials 10] [--seed 1]
#include <cstdio>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "algorithms/cpfa/cpfa.hpp"
#include "arena/trial.hpp"
#include "common/error.hpp"
#include "common/stats.hpp"

namespace forage {
namespace {

struct Usage {
  double percent = 0, laid = 0, fidelity = 0, pheromone = 0, uninformed = 0, gave_up = 0;
};

class UsageCounter final : public TrialObserver {
 public:
  UsageCounter(int trials, int robots)
      : robots_(robots), previous_(trials * robots), usage_(trials) {}

  void on_start(int trial, const World&, const SwarmController& c) override { remember(trial, c); }
  void on_tick(int trial, const World&, const SwarmController& c) override {
    for (int r = 0; r < robots_; ++r) {
      const std::string_view now = c.robot_state(trial, r);
      std::string_view& before = previous_[trial * robots_ + r];
      if (now == before) continue;
      Usage& u = usage_[trial];
      const CpfaState entered = state_named(now);
      if (entered == CpfaState::departing_to_site) ++u.fidelity;
      if (entered == CpfaState::departing_to_pheromone) ++u.pheromone;
      if (entered == CpfaState::departing_uninformed) ++u.uninformed;
      if (entered == CpfaState::returning && before.starts_with("searching")) ++u.gave_up;
      before = now;
    }
  }
  void on_end(int trial, const World& w, const TrialResult& r) override {
    usage_[trial].laid = static_cast<double>(w.pheromones().laid_total());
    usage_[trial].percent = r.percent_collected;
  }
  const std::vector<Usage>& usage() const { return usage_; }

 private:
  void remember(int trial, const SwarmController& c) {
    for (int r = 0; r < robots_; ++r) previous_[trial * robots_ + r] = c.robot_state(trial, r);
  }
  static CpfaState state_named(std::string_view name) {
    for (int s = 0; s <= static_cast<int>(CpfaState::returning); ++s) {
      if (cpfa_state_name(static_cast<CpfaState>(s)) == name) return static_cast<CpfaState>(s);
    }
    return CpfaState::surveying;  // an unnamed state counts as nothing
  }

  int robots_;
  std::vector<std::string_view> previous_;
  std::vector<Usage> usage_;
};

std::string mean_sd(const std::vector<Usage>& all, double Usage::*field) {
  std::vector<double> xs;
  for (const Usage& u : all) xs.push_back(u.*field);
  const Summary s = summarize(xs);
  return fmt::format("{:.1f} ± {:.1f}", s.mean, s.stddev);
}

void report(const std::string& params, int robots, int trials, uint64_t seed) {
  WorldConfig world;
  Settings settings;
  settings.set("params", params);
  const auto algorithm = make_cpfa(settings, world);
  settings.finish("cpfa");
  std::printf(
      "| distribution | percent collected | pheromones laid | fidelity departures | "
      "pheromone departures | uninformed departures | searches given up |\n"
      "|---|---|---|---|---|---|---|\n");
  for (const std::string& name : world.distribution_names()) {
    std::vector<TrialSpec> specs;
    for (int k = 0; k < trials; ++k)
      specs.push_back({trial_seed(seed, k), &world.distribution(name)});
    BatchSetup setup;
    setup.config = &world;
    setup.robots = robots;
    UsageCounter counter(trials, robots);
    run_batch(*algorithm, setup, specs, &counter);
    const auto& u = counter.usage();
    std::printf("| %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(),
                mean_sd(u, &Usage::percent).c_str(), mean_sd(u, &Usage::laid).c_str(),
                mean_sd(u, &Usage::fidelity).c_str(), mean_sd(u, &Usage::pheromone).c_str(),
                mean_sd(u, &Usage::uninformed).c_str(), mean_sd(u, &Usage::gave_up).c_str());
  }
}

}  // namespace
}  // namespace forage

int main(int argc, char** argv) {
  CLI::App app{"Counts CPFA's pheromone and site-fidelity use per trial on each distribution"};
  std::string params = "published";
  int robots = 6, trials = 10;
  uint64_t seed = 1;
  app.add_option("--params", params, "Parameter file or preset name")->capture_default_str();
  app.add_option("--robots,-n", robots, "Swarm size")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--trials,-k", trials, "Trials per distribution")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--seed,-s", seed, "Master seed")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    forage::report(params, robots, trials, seed);
  } catch (const forage::UserError& e) {
    std::fprintf(stderr, "cpfa_usage: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
