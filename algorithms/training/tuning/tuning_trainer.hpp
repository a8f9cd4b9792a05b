#pragma once
// The trainer of an algorithm whose controller is a parameter set: the GA (or NLopt) of
// tuner.hpp over its ParameterSpace. An algorithm with such parameters gets its trainer from one
// call: `static const ParameterTrainer trainer(space, summary);`.
//   budget keys (experiment scales): <algorithm>_population, _generations, _trials
//   artifact: best.toml, loaded by the setting `params`
//   forage evolve <algorithm> --config FILE: a tuning configuration (tuning_config.hpp)
#include "algorithms/training/parameter_space.hpp"
#include "algorithms/training/trainer.hpp"

namespace forage {

class ParameterTrainer final : public Trainer {
 public:
  ParameterTrainer(ParameterSpace space, std::string summary)
      : space_(std::move(space)), summary_(std::move(summary)) {}

  const ParameterSpace& space() const { return space_; }
  std::string summary() const override { return summary_; }
  std::span<const BudgetKey> budget_keys() const override;
  bool trains_on_several_distributions() const override { return false; }
  std::string artifact() const override { return "best.toml"; }
  std::string artifact_setting() const override { return "params"; }
  TrainOutcome train(const TrainingPlan& plan, const std::filesystem::path& dir,
                     EvaluationBackend& backend, bool resume) const override;
  TrainOutcome evolve(const EvolveRequest& request, EvaluationBackend& backend) const override;

 private:
  ParameterSpace space_;
  std::string summary_;
};

}  // namespace forage
