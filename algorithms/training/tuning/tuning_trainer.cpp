#include "algorithms/training/tuning/tuning_trainer.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "algorithms/training/tuning/tuner.hpp"
#include "algorithms/training/tuning/tuning_output.hpp"
#include "common/limits.hpp"

namespace forage {
namespace fs = std::filesystem;

namespace {

constexpr BudgetKey kBudget[] = {
    {"population", 100, 2, kMaxPopulation, true, "GA population"},
    {"generations", 100, 1, kMaxGenerations, true, "GA generations"},
    {"trials", 8, 1, 10000, true, "trials per evaluation"},
};

TrainOutcome run(const ParameterSpace& space, const TuningConfig& config, const fs::path& out,
                 EvaluationBackend& backend, const std::string& command, bool resume,
                 TuningResult* result_out = nullptr) {
  TuningOutput output(out, space, config, command, resume);
  TuningResult result = run_tuner(space, config, backend, &output, output.resumed());
  if (result.interrupted) return TrainOutcome::interrupted;
  output.finish(result);
  if (result_out) *result_out = std::move(result);
  return TrainOutcome::finished;
}

}  // namespace

std::span<const BudgetKey> ParameterTrainer::budget_keys() const {
  return kBudget;
}

TrainOutcome ParameterTrainer::train(const TrainingPlan& plan, const fs::path& dir,
                                     EvaluationBackend& backend, bool resume) const {
  const toml::table config{
      {"tuner", toml::table{{"kind", "ga"}, {"seed", static_cast<int64_t>(plan.seed >> 1)}}},
      {"evaluation", toml::table{{"robots", plan.robots},
                                 {"distribution", plan.distributions.at(0)},
                                 {"trials", plan.budget_int("trials")}}},
      {"ga", toml::table{{"population", plan.budget_int("population")},
                         {"generations", plan.budget_int("generations")}}},
      {"world", plan.world}};
  const TuningConfig tuning =
      parse_tuning_config(toml_text(config), (dir / "config.toml").string());
  return run(space_, tuning, dir, backend, plan.command, resume);
}

TrainOutcome ParameterTrainer::evolve(const EvolveRequest& r, EvaluationBackend& backend) const {
  TuningConfig config = load_tuning_config(r.config_file);
  if (r.seed) config.seed = *r.seed;
  const std::string command =
      fmt::format("forage evolve {} --config {} --out {} --seed {}", space_.algorithm,
                  r.config_file, r.out.string(), config.seed);
  TuningResult result;
  if (run(space_, config, r.out, backend, command, r.resume, &result) ==
      TrainOutcome::interrupted) {
    return TrainOutcome::interrupted;
  }
  const TuningProgress& p = result.progress;
  std::printf("%s: best fitness %g (%s) after %ld evaluations on %s; %s/best.toml\n",
              config.kind.c_str(), p.best.fitness, p.best.how.c_str(), p.evaluations,
              backend.describe().c_str(), r.out.string().c_str());
  return TrainOutcome::finished;
}

}  // namespace forage
